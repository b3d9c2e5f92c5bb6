#include "firmware/vision/cube_store.h"

namespace aibo::vision {

const char* cube_store_status_name(CubeStoreStatus s) {
  switch (s) {
    case CubeStoreStatus::kOk:
      return "ok";
    case CubeStoreStatus::kBadSetup:
      return "no buffer, or active and staging cube are the same";
    case CubeStoreStatus::kBadName:
      return "bad file name or bank index";
    case CubeStoreStatus::kNotFound:
      return "file not found";
    case CubeStoreStatus::kFileTooLarge:
      return "file larger than the buffer (not a cube of this format)";
    case CubeStoreStatus::kBufferTooSmall:
      return "buffer too small for this cube";
    case CubeStoreStatus::kBadFile:
      return "file refused";
    case CubeStoreStatus::kNoSpace:
      return "storage full";
    case CubeStoreStatus::kIoError:
      return "storage i/o error";
  }
  return "unknown status";
}

const char* cube_store_reason(const CubeStoreResult& r) {
  if (r.status == CubeStoreStatus::kBadFile) return cube_io_status_name(r.format);
  return cube_store_status_name(r.status);
}

bool cube_bank_name(int index, char (&out)[kCubeBankNameBytes]) {
  out[0] = '\0';
  if (index < 0 || index >= kCubeBankSize) return false;
  constexpr char kStem[] = "CUBE0.BIN";
  static_assert(sizeof(kStem) == kCubeBankNameBytes, "name buffer fits the bank names");
  std::memcpy(out, kStem, sizeof(kStem));
  out[4] = static_cast<char>('0' + index);
  return true;
}

namespace cube_store_detail {

CubeStoreStatus from_storage(hal::Status s) {
  switch (s) {
    case hal::Status::kOk:
      return CubeStoreStatus::kOk;
    case hal::Status::kBadName:
    case hal::Status::kNullArgument:  // a null name; the store's own pointers are checked first
      return CubeStoreStatus::kBadName;
    case hal::Status::kNotFound:
      return CubeStoreStatus::kNotFound;
    case hal::Status::kBufferTooSmall:
      return CubeStoreStatus::kFileTooLarge;
    case hal::Status::kNoSpace:
      return CubeStoreStatus::kNoSpace;
    default:
      return CubeStoreStatus::kIoError;
  }
}

CubeStoreResult make_result(CubeStoreStatus st, hal::Status storage, CubeIoStatus format,
                            std::size_t bytes) {
  return CubeStoreResult{st, storage, format, bytes};
}

}  // namespace cube_store_detail
}  // namespace aibo::vision
