#include "openr_shim/memory_stick.h"

namespace openr_shim {

using aibo::hal::Status;

namespace {
MemoryStick g_memory_stick;

bool same(const char* a, const char* b) {
  for (std::size_t i = 0; i < aibo::hal::ers7::kMsNameBytes; ++i) {
    if (a[i] != b[i]) return false;
    if (a[i] == '\0') return true;
  }
  return false;
}

bool copy(const char* from, char (&to)[aibo::hal::ers7::kMsNameBytes]) {
  for (std::size_t i = 0; i < aibo::hal::ers7::kMsNameBytes; ++i) {
    to[i] = from[i];
    if (from[i] == '\0') return true;
  }
  return false;
}
}  // namespace

MemoryStick& memory_stick() { return g_memory_stick; }

}  // namespace openr_shim

aibo::hal::ers7::FilePort& aibo::hal::ers7::memory_stick_port() {
  return openr_shim::memory_stick();
}

namespace openr_shim {

void MemoryStick::format() {
  for (File& f : files_) f.used = false;
  ops_left_ = -1;
  capacity_bytes_ = static_cast<std::size_t>(kMaxFiles) * kMaxFileBytes;
  operations_ = 0;
}

int MemoryStick::files() const {
  int n = 0;
  for (const File& f : files_) n += f.used ? 1 : 0;
  return n;
}

MemoryStick::File* MemoryStick::find(const char* name) {
  if (name == nullptr) return nullptr;
  for (File& f : files_) {
    if (f.used && same(f.name, name)) return &f;
  }
  return nullptr;
}

bool MemoryStick::spend_op() {
  ++operations_;
  if (ops_left_ < 0) return true;
  if (ops_left_ == 0) return false;
  --ops_left_;
  return true;
}

std::size_t MemoryStick::used_bytes() const {
  std::size_t n = 0;
  for (const File& f : files_) n += f.used ? f.bytes : 0;
  return n;
}

Status MemoryStick::size(const char* name, std::size_t* bytes) {
  if (bytes == nullptr) return Status::kNullArgument;
  if (!spend_op()) return Status::kIoError;
  const File* f = find(name);
  if (f == nullptr) return Status::kNotFound;
  *bytes = f->bytes;
  return Status::kOk;
}

Status MemoryStick::read(const char* name, std::uint8_t* buffer, std::size_t bytes) {
  if (!spend_op()) return Status::kIoError;
  const File* f = find(name);
  if (f == nullptr) return Status::kNotFound;
  if (bytes != f->bytes || (buffer == nullptr && bytes > 0)) return Status::kBufferTooSmall;
  if (bytes > 0) std::memcpy(buffer, f->data, bytes);
  return Status::kOk;
}

Status MemoryStick::write(const char* name, const std::uint8_t* data, std::size_t bytes) {
  if (name == nullptr || (data == nullptr && bytes > 0)) return Status::kNullArgument;
  File* f = find(name);
  const std::size_t old_bytes = f != nullptr ? f->bytes : 0;
  if (bytes > kMaxFileBytes || used_bytes() - old_bytes + bytes > capacity_bytes_) {
    return Status::kNoSpace;
  }
  if (f == nullptr) {
    for (File& g : files_) {
      if (!g.used) {
        f = &g;
        break;
      }
    }
    if (f == nullptr) return Status::kNoSpace;
    if (!copy(name, f->name)) return Status::kBadName;
  }
  const bool powered = spend_op();
  // Creating and truncating happen before the data goes down: a cut leaves half of it.
  const std::size_t written = powered ? bytes : bytes / 2;
  if (written > 0) std::memcpy(f->data, data, written);
  f->bytes = written;
  f->used = true;
  return powered ? Status::kOk : Status::kIoError;
}

Status MemoryStick::rename(const char* from, const char* to) {
  if (from == nullptr || to == nullptr) return Status::kNullArgument;
  if (!spend_op()) return Status::kIoError;
  File* f = find(from);
  if (f == nullptr) return Status::kNotFound;
  if (find(to) != nullptr) return Status::kExists;
  if (!copy(to, f->name)) return Status::kBadName;
  return Status::kOk;
}

Status MemoryStick::remove(const char* name) {
  if (!spend_op()) return Status::kIoError;
  File* f = find(name);
  if (f == nullptr) return Status::kNotFound;
  f->used = false;
  return Status::kOk;
}

}  // namespace openr_shim
