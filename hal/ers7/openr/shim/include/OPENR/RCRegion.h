// OPEN-R shim: a reference-counted shared-memory region, the unit OPEN-R passes between objects.
// The shim never frees a region (no heap): the owner keeps it for the object's lifetime.
#ifndef AIBO_OPENR_SHIM_RCREGION_H
#define AIBO_OPENR_SHIM_RCREGION_H

#include <OPENR/OPENR.h>

class RCRegion {
 public:
  RCRegion(MemoryRegionID id, std::size_t offset, void* base, std::size_t size)
      : id_(id), offset_(offset), base_(static_cast<byte*>(base)), size_(size) {}
  RCRegion(const RCRegion&) = delete;
  RCRegion& operator=(const RCRegion&) = delete;

  byte* Base() const { return base_; }
  std::size_t Size() const { return size_; }
  MemoryRegionID MemID() const { return id_; }
  std::size_t Offset() const { return offset_; }
  void AddReference() { ++references_; }
  void RemoveReference() {
    if (references_ > 0) --references_;
  }
  int NumberOfReference() const { return references_; }

 private:
  MemoryRegionID id_;
  std::size_t offset_;
  byte* base_;
  std::size_t size_;
  int references_ = 1;
};

#endif
