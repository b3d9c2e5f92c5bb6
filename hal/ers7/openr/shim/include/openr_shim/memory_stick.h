// OPEN-R shim: a simulated memory stick (FAT-like: rename never replaces) for the ERS-7 storage
// backend, with fault injection: a capacity limit and a power cut after a chosen number of file
// operations (a write cut in the middle leaves half of its bytes behind, as a real cut might).
// Capacities: kMaxFiles files of up to kMaxFileBytes each, in static memory (tests only need a
// handful of small files).
#ifndef AIBO_OPENR_SHIM_MEMORY_STICK_H
#define AIBO_OPENR_SHIM_MEMORY_STICK_H

#include <cstddef>
#include <cstdint>

#include "hal/ers7/ms_storage.h"

namespace openr_shim {

class MemoryStick final : public aibo::hal::ers7::FilePort {
 public:
  static constexpr int kMaxFiles = 16;
  static constexpr std::size_t kMaxFileBytes = 4096;

  constexpr MemoryStick() = default;
  aibo::hal::Status size(const char* name, std::size_t* bytes) override;
  aibo::hal::Status read(const char* name, std::uint8_t* buffer, std::size_t bytes) override;
  aibo::hal::Status write(const char* name, const std::uint8_t* data, std::size_t bytes) override;
  aibo::hal::Status rename(const char* from, const char* to) override;
  aibo::hal::Status remove(const char* name) override;

  void format();
  // Total bytes the stick holds (at most kMaxFiles * kMaxFileBytes).
  void set_capacity_bytes(std::size_t bytes) { capacity_bytes_ = bytes; }
  // After `ops` more successful operations every operation fails until restore_power().
  void cut_power_after(int ops) { ops_left_ = ops; }
  void restore_power() { ops_left_ = -1; }
  int files() const;
  std::uint32_t operations() const { return operations_; }

 private:
  struct File {
    char name[aibo::hal::ers7::kMsNameBytes];
    std::uint8_t data[kMaxFileBytes];
    std::size_t bytes;
    bool used;
  };
  File* find(const char* name);
  bool spend_op();  // false once the power is cut
  std::size_t used_bytes() const;

  File files_[kMaxFiles] = {};
  std::size_t capacity_bytes_ = static_cast<std::size_t>(kMaxFiles) * kMaxFileBytes;
  int ops_left_ = -1;
  std::uint32_t operations_ = 0;
};

// The stick memory_stick_port() returns in the shim build.
MemoryStick& memory_stick();

}  // namespace openr_shim

#endif
