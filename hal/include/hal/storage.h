// Persistent storage of named files, as on the robot's memory stick: read, create, atomic replace.
//
// Names: a memory stick is FAT with 8.3 names, and both backends keep two private names per
// file for the replace protocol (the base name plus "~N" / "~O"), so a legal name here is 1-6
// characters of A-Z 0-9 _, optionally '.' and 1-3 more. Anything else is kBadName; the check
// reads at most kMaxFileNameChars + 1 characters, so an unterminated name is safe too.
// Outcomes: read() into a buffer shorter than the file is kBufferTooSmall with *bytes_read set
// to the file's size and the buffer untouched; a missing file is kNotFound; write() of an
// existing file is kExists; a medium without room is kNoSpace; a medium failure is kIoError.
// A failed or interrupted write() or replace() never loses or damages the previous file: after
// the failure (or a power cut and restart) a read gives the complete old or the complete new
// contents, never a mix and never "missing" for a file that existed. Memory: none (the caller
// owns every buffer).
#ifndef AIBO_HAL_STORAGE_H
#define AIBO_HAL_STORAGE_H

#include <cstddef>
#include <cstdint>

#include "hal/status.h"

namespace aibo::hal {

inline constexpr int kMaxBaseNameChars = 6;       // 8.3 base minus the two protocol characters
inline constexpr int kMaxExtensionChars = 3;      // FAT 8.3
inline constexpr int kMaxFileNameChars = kMaxBaseNameChars + 1 + kMaxExtensionChars;

constexpr bool is_file_name_char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

constexpr Status check_file_name(const char* name) {
  if (name == nullptr) return Status::kNullArgument;
  int base = 0;
  while (base <= kMaxBaseNameChars && is_file_name_char(name[base])) ++base;
  if (base == 0 || base > kMaxBaseNameChars) return Status::kBadName;
  if (name[base] == '\0') return Status::kOk;
  if (name[base] != '.') return Status::kBadName;
  int ext = 0;
  while (ext <= kMaxExtensionChars && is_file_name_char(name[base + 1 + ext])) ++ext;
  if (ext == 0 || ext > kMaxExtensionChars) return Status::kBadName;
  return name[base + 1 + ext] == '\0' ? Status::kOk : Status::kBadName;
}

class Storage {
 public:
  Storage(const Storage&) = delete;
  Storage& operator=(const Storage&) = delete;
  virtual Status read(const char* name, std::uint8_t* buffer, std::size_t capacity,
                      std::size_t* bytes_read) = 0;
  // Creates a new file; kExists if the name is taken (use replace() to overwrite).
  virtual Status write(const char* name, const std::uint8_t* data, std::size_t bytes) = 0;
  // Creates or atomically replaces the file.
  virtual Status replace(const char* name, const std::uint8_t* data, std::size_t bytes) = 0;

 protected:
  constexpr Storage() = default;
  ~Storage() = default;
};

}  // namespace aibo::hal

#endif
