// The log sink: fixed-size binary records instead of printf (firmware has no stdio).
//
// A record is a timestamp, a source (module id), a code (module-defined, e.g. a Status), a level
// and four integers. Backends store records (the robot: a RAM ring a memory-stick dump or a
// debugger reads; the simulator: a host-side list) and never block. When a backend's store is
// full it drops the oldest record and counts the drop. Memory: 32 bytes per record.
#ifndef AIBO_HAL_LOG_SINK_H
#define AIBO_HAL_LOG_SINK_H

#include <cstdint>

#include "firmware/runtime/fatal.h"

namespace aibo::hal {

enum class LogLevel : std::uint8_t { kDebug = 0, kInfo = 1, kWarning = 2, kError = 3 };

// Module ids for LogRecord::source; firmware modules add theirs here.
enum class LogSource : std::uint16_t { kHal = 1, kOpenrBinding = 2, kStorage = 3, kVision = 16 };

inline constexpr int kLogValues = 4;  // enough for a position, a size and a count

struct LogRecord {
  std::uint64_t timestamp_us;
  LogSource source;
  std::uint16_t code;
  LogLevel level;
  std::int32_t values[kLogValues];
};
AIBO_ERS7_SIZE(LogRecord, 32);

class LogSink {
 public:
  LogSink(const LogSink&) = delete;
  LogSink& operator=(const LogSink&) = delete;
  virtual void write(const LogRecord& record) = 0;

 protected:
  constexpr LogSink() = default;
  ~LogSink() = default;
};

}  // namespace aibo::hal

#endif
