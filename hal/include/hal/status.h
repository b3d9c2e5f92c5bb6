// Status codes every HAL call returns: bad input is never fatal, it gets one of these.
//
// One project-wide enum (not one per interface) so that a log record can carry any of them as a
// 16-bit code and a test can name the exact outcome it expects. Memory: one byte.
#ifndef AIBO_HAL_STATUS_H
#define AIBO_HAL_STATUS_H

#include <cstdint>

namespace aibo::hal {

enum class Status : std::uint8_t {
  kOk = 0,
  kClamped,         // accepted after clamping into the legal range (the result says how)
  kNotReady,        // nothing new to read yet
  kNullArgument,    // a required pointer was null
  kBadSize,         // frame width/height is not the 208x160 layer
  kBadType,         // OPEN-R data type is not odataFBK_YCrCb_HPF
  kBadLayer,        // not the H layer
  kBadStride,       // row stride is not 6*width
  kBufferTooSmall,  // the data (or the caller's buffer) is shorter than needed
  kBadValue,        // malformed record (invalid sensor signal, inconsistent counts, ...)
  kOutOfRange,      // a value outside its legal range where clamping is not the contract
  kBadName,         // storage file name is not a legal memory-stick name
  kNotFound,        // no such file
  kExists,          // create of a file that already exists
  kNoSpace,         // the storage medium is full
  kIoError,         // the medium failed (or was cut off) during the operation
  kCount
};

constexpr const char* status_name(Status s) {
  switch (s) {
    case Status::kOk: return "ok";
    case Status::kClamped: return "clamped";
    case Status::kNotReady: return "not-ready";
    case Status::kNullArgument: return "null-argument";
    case Status::kBadSize: return "bad-size";
    case Status::kBadType: return "bad-type";
    case Status::kBadLayer: return "bad-layer";
    case Status::kBadStride: return "bad-stride";
    case Status::kBufferTooSmall: return "buffer-too-small";
    case Status::kBadValue: return "bad-value";
    case Status::kOutOfRange: return "out-of-range";
    case Status::kBadName: return "bad-name";
    case Status::kNotFound: return "not-found";
    case Status::kExists: return "exists";
    case Status::kNoSpace: return "no-space";
    case Status::kIoError: return "io-error";
    case Status::kCount: break;
  }
  return "?";
}

// kClamped counts as success: the value was used, in its legal form.
constexpr bool succeeded(Status s) { return s == Status::kOk || s == Status::kClamped; }

}  // namespace aibo::hal

#endif
