#include "hal/ers7/ms_storage.h"

namespace aibo::hal::ers7 {

bool make_twin_name(const char* name, char tag, char (&out)[kMsNameBytes]) {
  if (check_file_name(name) != Status::kOk) return false;
  // check_file_name() bounds the base to kMaxBaseNameChars and the rest to 1 + kMaxExtensionChars;
  // the explicit limits keep every index visibly inside `out` as well.
  std::size_t i = 0;
  std::size_t o = 0;
  for (; i < static_cast<std::size_t>(kMaxBaseNameChars) && name[i] != '\0' && name[i] != '.';
       ++i) {
    out[o++] = name[i];
  }
  out[o++] = '~';
  out[o++] = tag;
  for (int e = 0; e <= kMaxExtensionChars && name[i] != '\0'; ++e) out[o++] = name[i++];
  out[o] = '\0';
  return true;
}

namespace {
bool exists(FilePort& port, const char* name, Status* error) {
  std::size_t bytes = 0;
  const Status s = port.size(name, &bytes);
  if (s != Status::kOk && s != Status::kNotFound) *error = s;
  return s == Status::kOk;
}
}  // namespace

Status MsStorage::recover(const char* name) {
  char fresh[kMsNameBytes];
  char old[kMsNameBytes];
  if (!make_twin_name(name, 'N', fresh) || !make_twin_name(name, 'O', old)) {
    return name == nullptr ? Status::kNullArgument : Status::kBadName;
  }
  Status error = Status::kOk;
  const bool has_main = exists(port(), name, &error);
  const bool has_old = exists(port(), old, &error);
  const bool has_fresh = exists(port(), fresh, &error);
  if (error != Status::kOk) return error;
  if (has_old) {
    const Status s = has_main ? port().remove(old) : port().rename(old, name);
    if (s != Status::kOk) return s;
  }
  if (has_fresh) {
    const Status s = port().remove(fresh);
    if (s != Status::kOk) return s;
  }
  return Status::kOk;
}

Status MsStorage::read(const char* name, std::uint8_t* buffer, std::size_t capacity,
                       std::size_t* bytes_read) {
  const Status ns = check_file_name(name);
  if (ns != Status::kOk) return ns;
  if (bytes_read == nullptr || (buffer == nullptr && capacity > 0)) return Status::kNullArgument;
  *bytes_read = 0;
  const Status rs = recover(name);
  if (rs != Status::kOk) return rs;
  std::size_t size = 0;
  const Status ss = port().size(name, &size);
  if (ss != Status::kOk) return ss;
  if (size > capacity) {
    *bytes_read = size;
    return Status::kBufferTooSmall;
  }
  const Status r = port().read(name, buffer, size);
  if (r != Status::kOk) return r == Status::kNotFound ? r : Status::kIoError;
  *bytes_read = size;
  return Status::kOk;
}

Status MsStorage::write(const char* name, const std::uint8_t* data, std::size_t bytes) {
  return store(name, data, bytes, true);
}

Status MsStorage::replace(const char* name, const std::uint8_t* data, std::size_t bytes) {
  return store(name, data, bytes, false);
}

Status MsStorage::store(const char* name, const std::uint8_t* data, std::size_t bytes,
                        bool must_be_new) {
  const Status ns = check_file_name(name);
  if (ns != Status::kOk) return ns;
  if (data == nullptr && bytes > 0) return Status::kNullArgument;
  const Status rs = recover(name);
  if (rs != Status::kOk) return rs;
  char fresh[kMsNameBytes];
  char old[kMsNameBytes];
  make_twin_name(name, 'N', fresh);
  make_twin_name(name, 'O', old);
  Status error = Status::kOk;
  const bool has_main = exists(port(), name, &error);
  if (error != Status::kOk) return error;
  if (must_be_new && has_main) return Status::kExists;

  const Status ws = port().write(fresh, data, bytes);
  if (ws != Status::kOk) {
    static_cast<void>(port().remove(fresh));  // best effort; recover() removes it otherwise
    return ws == Status::kNoSpace ? ws : Status::kIoError;
  }
  if (has_main) {
    const Status s = port().rename(name, old);
    if (s != Status::kOk) {
      static_cast<void>(port().remove(fresh));
      return Status::kIoError;
    }
  }
  const Status ps = port().rename(fresh, name);
  if (ps != Status::kOk) {
    if (has_main) static_cast<void>(port().rename(old, name));
    static_cast<void>(port().remove(fresh));
    return Status::kIoError;
  }
  // The new file is in place; a failed clean-up is finished by the next recover().
  if (has_main) static_cast<void>(port().remove(old));
  return Status::kOk;
}

}  // namespace aibo::hal::ers7
