// Saving and loading colour cubes through the HAL's storage (issue 4: "the previous map stays in
// use").
//
// A CubeStore owns nothing: the caller gives it the storage, two cubes of the same format (the
// active map and a staging map) and a serialisation buffer. save() serialises the active cube with
// cube_io.h (versioned header, resolution, packing, label set, FNV-1a checksum) into the buffer and
// writes it with Storage::replace, so a failed or interrupted save leaves the old file complete.
// load() reads the whole file into the buffer, verifies all of it (header, version, resolution,
// label set, payload size, checksum, every cell) and decodes it into the staging cube; only then
// are the two cube pointers swapped, so active() is the new map and the old one becomes the next
// staging cube. Any failure returns a CubeStoreResult naming the reason (cube_store_reason()) and
// leaves active() exactly as it was, same object, same bytes.
// A bank of kCubeBankSize named maps, CUBE0.BIN..CUBE7.BIN, is addressed by index (save_bank,
// load_bank) for per-illumination maps.
// Memory: two pointers, a buffer pointer and its capacity, a counter; the cubes and the buffer are
// the caller's (no heap, no statics). The buffer needs cube_file_capacity_bytes<Cube>() bytes: the
// largest file any cube of that format can produce, so every valid file fits and a longer file is
// refused by the storage read itself (kFileTooLarge) without touching anything. For the default
// cube (32x64x64 bytes) that is 131,096 bytes. Cost: one memcpy of the file into the buffer and one
// verification pass over it per load; one pass over the cells (label mask) per save.
#ifndef AIBO_FIRMWARE_VISION_CUBE_STORE_H
#define AIBO_FIRMWARE_VISION_CUBE_STORE_H

#include <cstddef>
#include <cstdint>

#include "firmware/vision/colour_cube.h"
#include "firmware/vision/cube_io.h"
#include "hal/status.h"
#include "hal/storage.h"

namespace aibo::vision {

enum class CubeStoreStatus : std::uint8_t {
  kOk = 0,
  kBadSetup = 1,        // no buffer, or the active and staging cubes are the same object
  kBadName = 2,         // not a legal storage name (or a bank index outside 0..kCubeBankSize-1)
  kNotFound = 3,        // no such file
  kFileTooLarge = 4,    // the file is longer than the buffer: no valid file of this format is
  kBufferTooSmall = 5,  // save: the caller's buffer cannot hold this cube's file
  kBadFile = 6,         // read completely but refused; CubeStoreResult::format says why
  kNoSpace = 7,         // save: the medium is full (the old file is kept)
  kIoError = 8,         // the medium failed or the power was cut
};

struct CubeStoreResult {
  CubeStoreStatus status;
  hal::Status storage;  // the storage call's own outcome (kOk if it succeeded or was not reached)
  CubeIoStatus format;  // the serialisation outcome (kOk unless it failed)
  std::size_t file_bytes;  // bytes written or read (the file's size for kFileTooLarge)
  bool ok() const { return status == CubeStoreStatus::kOk; }
};

// A short human-readable reason ("ok", "file not found", "checksum mismatch (corrupt)", ...);
// for kBadFile it is the cube_io reason. Static strings.
const char* cube_store_reason(const CubeStoreResult& r);
const char* cube_store_status_name(CubeStoreStatus s);

// Eight maps: enough for the illumination conditions the later issue switches between (the paper
// uses a few per venue), and one decimal digit keeps the names in the 8.3 rule (storage.h).
inline constexpr int kCubeBankSize = 8;
inline constexpr std::size_t kCubeBankNameBytes = 10;  // "CUBE7.BIN" and its NUL
// "CUBE<index>.BIN"; false (and out = "") for an index outside 0..kCubeBankSize-1.
bool cube_bank_name(int index, char (&out)[kCubeBankNameBytes]);

// The largest file a cube of this format serialises to: header + payload, where a two-level cube's
// payload is its used-block count (2 bytes) plus top entries and every detail block.
template <typename Cube>
constexpr std::size_t cube_file_capacity_bytes() {
  return kCubeHeaderBytes + (Cube::kPacking == CubePacking::kTwoLevel ? 2u : 0u) + Cube::kBytes;
}

namespace cube_store_detail {
CubeStoreStatus from_storage(hal::Status s);
CubeStoreResult make_result(CubeStoreStatus st, hal::Status storage, CubeIoStatus format,
                            std::size_t bytes);
}  // namespace cube_store_detail

template <typename Cube>
class CubeStore {
 public:
  // `active` is the map in use and `staging` the one loads decode into; both must outlive the
  // store, and the caller reads the map through active() (the pointers swap on every load).
  CubeStore(hal::Storage& storage, Cube& active, Cube& staging, std::uint8_t* buffer,
            std::size_t buffer_bytes)
      : storage_(&storage),
        active_(&active),
        staging_(&staging),
        buffer_(buffer),
        buffer_bytes_(buffer_bytes) {}
  CubeStore(const CubeStore&) = delete;
  CubeStore& operator=(const CubeStore&) = delete;

  const Cube& active() const { return *active_; }
  // For training or editing the map in place before a save.
  Cube& active_mut() { return *active_; }
  // Counts successful loads, so a user holding active() can tell the map changed.
  std::uint32_t loads() const { return loads_; }

  CubeStoreResult save(const char* name) {
    using cube_store_detail::make_result;
    if (!setup_ok()) return make_result(CubeStoreStatus::kBadSetup, hal::Status::kOk,
                                        CubeIoStatus::kOk, 0);
    std::size_t n = 0;
    const CubeIoStatus f = save_cube(*active_, buffer_, buffer_bytes_, &n);
    if (f != CubeIoStatus::kOk)
      return make_result(CubeStoreStatus::kBufferTooSmall, hal::Status::kOk, f, 0);
    const hal::Status s = storage_->replace(name, buffer_, n);
    return make_result(cube_store_detail::from_storage(s), s, CubeIoStatus::kOk,
                       s == hal::Status::kOk ? n : 0);
  }

  CubeStoreResult load(const char* name) {
    using cube_store_detail::make_result;
    if (!setup_ok()) return make_result(CubeStoreStatus::kBadSetup, hal::Status::kOk,
                                        CubeIoStatus::kOk, 0);
    std::size_t n = 0;
    const hal::Status s = storage_->read(name, buffer_, buffer_bytes_, &n);
    if (s != hal::Status::kOk) return make_result(cube_store_detail::from_storage(s), s,
                                                  CubeIoStatus::kOk, n);
    if (n > buffer_bytes_)  // a misbehaving backend must not make us read past the buffer
      return make_result(CubeStoreStatus::kIoError, s, CubeIoStatus::kOk, n);
    const CubeIoStatus f = load_cube(buffer_, n, *staging_);
    if (f != CubeIoStatus::kOk) return make_result(CubeStoreStatus::kBadFile, s, f, n);
    Cube* const previous = active_;
    active_ = staging_;
    staging_ = previous;
    ++loads_;
    return make_result(CubeStoreStatus::kOk, s, f, n);
  }

  CubeStoreResult save_bank(int index) {
    char name[kCubeBankNameBytes];
    if (!cube_bank_name(index, name)) return bad_index();
    return save(name);
  }
  CubeStoreResult load_bank(int index) {
    char name[kCubeBankNameBytes];
    if (!cube_bank_name(index, name)) return bad_index();
    return load(name);
  }

 private:
  bool setup_ok() const { return buffer_ != nullptr && active_ != staging_; }
  static CubeStoreResult bad_index() {
    return cube_store_detail::make_result(CubeStoreStatus::kBadName, hal::Status::kOk,
                                          CubeIoStatus::kOk, 0);
  }

  hal::Storage* storage_;
  Cube* active_;
  Cube* staging_;
  std::uint8_t* buffer_;
  std::size_t buffer_bytes_;
  std::uint32_t loads_ = 0;  // wraps after 2^32 loads; only compared for change
};

}  // namespace aibo::vision

#endif
