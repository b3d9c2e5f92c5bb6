// HostDirStorage: the memory stick as a host directory. A file is written to a private temporary
// name first (".~" + name, never a legal HAL name), flushed, then renamed onto its real name:
// POSIX rename replaces atomically, so a reader or a crash sees the old or the new file whole.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <system_error>

#include "hal/sim/sim_backend.h"

namespace aibo::hal::sim {
namespace {

bool write_all(int fd, const std::uint8_t* data, std::size_t bytes) {
  std::size_t done = 0;
  while (done < bytes) {
    const ssize_t n = ::write(fd, data + done, bytes - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

HostDirStorage::HostDirStorage(std::string root) : root_(std::move(root)) {
  std::error_code ec;
  std::filesystem::create_directories(root_, ec);
}

std::uint64_t HostDirStorage::used_bytes_except(const std::string& path) const {
  std::uint64_t used = 0;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(root_, ec)) {
    if (e.path() == path || !e.is_regular_file(ec)) continue;
    const auto name = e.path().filename().string();
    if (check_file_name(name.c_str()) != Status::kOk) continue;  // temporaries are transient
    used += e.file_size(ec);
  }
  return used;
}

Status HostDirStorage::read(const char* name, std::uint8_t* buffer, std::size_t capacity,
                            std::size_t* bytes_read) {
  const Status ns = check_file_name(name);
  if (ns != Status::kOk) return ns;
  if (bytes_read == nullptr || (buffer == nullptr && capacity > 0)) return Status::kNullArgument;
  *bytes_read = 0;
  const std::string path = root_ + "/" + name;
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return errno == ENOENT ? Status::kNotFound : Status::kIoError;
  struct stat st {};
  if (::fstat(fd, &st) != 0 || st.st_size < 0) {
    ::close(fd);
    return Status::kIoError;
  }
  const auto size = static_cast<std::size_t>(st.st_size);
  if (size > capacity) {
    ::close(fd);
    *bytes_read = size;
    return Status::kBufferTooSmall;
  }
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::read(fd, buffer + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  ::close(fd);
  if (done != size) return Status::kIoError;
  *bytes_read = size;
  return Status::kOk;
}

Status HostDirStorage::write(const char* name, const std::uint8_t* data, std::size_t bytes) {
  return store(name, data, bytes, true);
}

Status HostDirStorage::replace(const char* name, const std::uint8_t* data, std::size_t bytes) {
  return store(name, data, bytes, false);
}

Status HostDirStorage::store(const char* name, const std::uint8_t* data, std::size_t bytes,
                             bool must_be_new) {
  const Status ns = check_file_name(name);
  if (ns != Status::kOk) return ns;
  if (data == nullptr && bytes > 0) return Status::kNullArgument;
  const std::string path = root_ + "/" + name;
  const std::string temp = root_ + "/.~" + name;
  std::error_code ec;
  if (must_be_new && std::filesystem::exists(path, ec)) return Status::kExists;
  if (capacity_bytes_ != 0 && used_bytes_except(path) + bytes > capacity_bytes_) {
    return Status::kNoSpace;
  }
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) return Status::kIoError;
  std::size_t to_write = bytes;
  const bool cut = cut_armed_ && cut_after_ < bytes;
  if (cut) to_write = static_cast<std::size_t>(cut_after_);
  cut_armed_ = false;
  const bool ok = write_all(fd, data, to_write) && ::fsync(fd) == 0;
  ::close(fd);
  // A power cut leaves the partial temporary behind, as a real one would; the next store of the
  // same name truncates it, and a read never looks at it.
  if (cut) return Status::kIoError;
  if (!ok) {
    ::unlink(temp.c_str());
    return Status::kIoError;
  }
  if (must_be_new) {
    // link() fails if the name appeared meanwhile: creation stays exclusive.
    const int rc = ::link(temp.c_str(), path.c_str());
    ::unlink(temp.c_str());
    if (rc != 0) return errno == EEXIST ? Status::kExists : Status::kIoError;
    return Status::kOk;
  }
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    ::unlink(temp.c_str());
    return Status::kIoError;
  }
  return Status::kOk;
}

}  // namespace aibo::hal::sim
