// OPEN-R shim: the events the inter-object communication delivers to an object's entry points.
#ifndef AIBO_OPENR_SHIM_OBJCOMMEVENT_H
#define AIBO_OPENR_SHIM_OBJCOMMEVENT_H

#include <OPENR/RCRegion.h>

// "An observer of yours received data": which observer, and the data (one region per message).
class ONotifyEvent {
 public:
  ONotifyEvent(int obs_index, RCRegion* region, const void* data, std::size_t size)
      : obs_index_(obs_index), region_(region), data_(data), size_(size) {}
  int ObsIndex() const { return obs_index_; }
  int NumOfData() const { return data_ != nullptr ? 1 : 0; }
  const void* Data(int i) const { return i == 0 ? data_ : nullptr; }
  RCRegion* RCData(int i) const { return i == 0 ? region_ : nullptr; }
  std::size_t Size(int i) const { return i == 0 ? size_ : 0; }

 private:
  int obs_index_;
  RCRegion* region_;
  const void* data_;
  std::size_t size_;
};

// "An observer of your subject asserted (or withdrew) readiness to receive".
class OReadyEvent {
 public:
  OReadyEvent(int sbj_index, bool assert_ready) : sbj_index_(sbj_index), assert_(assert_ready) {}
  int SbjIndex() const { return sbj_index_; }
  bool IsAssert() const { return assert_; }
  bool IsDeassert() const { return !assert_; }

 private:
  int sbj_index_;
  bool assert_;
};

#endif
