// ERS-7 storage: HAL Storage on the memory stick, with a replace protocol that survives a power
// cut at any step.
//
// The memory stick is FAT: rename() cannot replace an existing file and nothing is atomic beyond
// one rename. So a file NAME.EXT is replaced through two private names, NAME~N.EXT (new) and
// NAME~O.EXT (old): write ~N completely; rename NAME -> ~O; rename ~N -> NAME; remove ~O.
// recover() (run before every access to a name) completes or undoes an interrupted sequence:
// NAME missing but ~O present -> ~O back to NAME (the old contents; the crash was between the two
// renames); NAME and ~O present -> remove ~O; a stale ~N is always removed (it may be partial).
// So a read after any failure gives the whole old or the whole new file. Cost: a replace needs
// room for both copies at once. The file operations come from a FilePort: on the robot a thin
// wrapper of OPEN-R's file calls (openr/ms_file_port_openr.cpp, built with the SDK only), here the
// shim's simulated stick with power-cut injection. Memory: none beyond a few name buffers.
#ifndef AIBO_HAL_ERS7_MS_STORAGE_H
#define AIBO_HAL_ERS7_MS_STORAGE_H

#include <cstddef>
#include <cstdint>

#include "hal/storage.h"

namespace aibo::hal::ers7 {

// Names: HAL names (storage.h) and their private "~N"/"~O" twins; NUL included.
inline constexpr std::size_t kMsNameBytes = static_cast<std::size_t>(kMaxFileNameChars) + 3;

// Primitive file operations on the stick; every call completes or fails (kIoError, kNoSpace).
class FilePort {
 public:
  FilePort(const FilePort&) = delete;
  FilePort& operator=(const FilePort&) = delete;
  virtual Status size(const char* name, std::size_t* bytes) = 0;  // kNotFound if absent
  virtual Status read(const char* name, std::uint8_t* buffer, std::size_t bytes) = 0;
  // Creates or truncates, writes all bytes, closes. May leave a partial file when it fails.
  virtual Status write(const char* name, const std::uint8_t* data, std::size_t bytes) = 0;
  virtual Status rename(const char* from, const char* to) = 0;  // kExists if `to` exists
  virtual Status remove(const char* name) = 0;                  // kNotFound if absent

 protected:
  constexpr FilePort() = default;
  ~FilePort() = default;
};

class MsStorage final : public Storage {
 public:
  // A function, not a reference, so a file-static MsStorage is constant-initialised.
  explicit constexpr MsStorage(FilePort& (*port_fn)()) : port_fn_(port_fn) {}
  Status read(const char* name, std::uint8_t* buffer, std::size_t capacity,
              std::size_t* bytes_read) override;
  Status write(const char* name, const std::uint8_t* data, std::size_t bytes) override;
  Status replace(const char* name, const std::uint8_t* data, std::size_t bytes) override;
  // Completes or undoes an interrupted replace of `name` (see above).
  Status recover(const char* name);

 private:
  Status store(const char* name, const std::uint8_t* data, std::size_t bytes, bool must_be_new);
  FilePort& port() const { return port_fn_(); }
  FilePort& (*port_fn_)();
};

// "NAME.EXT" -> "NAME~X.EXT"; false if `name` is not a legal HAL name.
bool make_twin_name(const char* name, char tag, char (&out)[kMsNameBytes]);

// The stick the ERS-7 backend's storage uses: defined by the OPEN-R file wrapper on the robot and
// by the shim's simulated stick here.
FilePort& memory_stick_port();

}  // namespace aibo::hal::ers7

#endif
