// ERS-7 backend of the HAL: the driver objects behind hal() on the robot, fed by the OPEN-R
// binding (aibo_vision.h). They are file-static objects (openr_backend.cpp), constant-initialised,
// so nothing depends on the order of static construction.
//
// - OpenrCamera: the newest checked frame from the image observer.
// - OpenrSensors: the 8 ms sensor frames from the sensor observer (SensorFrameQueue).
// - OpenrMotion: the newest sanitised command; the binding takes it when the effector is ready.
// - OpenrClock: OPEN-R's system time (OPENR::GetTime), in microseconds.
// - MsStorage on the memory stick (ms_storage.h).
// - RamLog: a ring of kRamLogRecords records in RAM, for a debugger or a memory-stick dump.
#ifndef AIBO_HAL_ERS7_OPENR_BACKEND_H
#define AIBO_HAL_ERS7_OPENR_BACKEND_H

#include <cstdint>

#include "firmware/runtime/fatal.h"
#include "hal/ers7/ms_storage.h"
#include "hal/hal.h"

namespace aibo::hal::ers7 {

class OpenrCamera final : public Camera {
 public:
  constexpr OpenrCamera() = default;
  void accept(const FrameView& view, const FrameStamp& stamp) {
    pending_ = view;
    stamp_ = stamp;
    has_pending_ = view.valid();
  }
  Status read_frame(FrameView* view, FrameStamp* stamp) override;
  void clear() { pending_ = FrameView(), has_pending_ = false; }

 private:
  FrameView pending_;
  FrameStamp stamp_{};
  bool has_pending_ = false;
};

class OpenrSensors final : public SensorInput {
 public:
  constexpr OpenrSensors() = default;
  Status read_frame(SensorFrame* out) override { return queue_.pop(out); }
  Status latest(SensorSnapshot* out) const override { return queue_.latest(out); }
  SensorFrameQueue& queue() { return queue_; }

 private:
  SensorFrameQueue queue_;
};

class OpenrMotion final : public MotionOutput {
 public:
  constexpr OpenrMotion() = default;
  Status send(const MotionCommand& command) override;
  // The newest head target / walk request not yet taken; false when there is none.
  bool take_head(HeadAngles* out);
  bool take_walk(WalkRequest* out);
  std::uint32_t clamped() const { return clamped_; }
  void clear() {
    has_head_ = false;
    has_walk_ = false;
    clamped_ = 0;
  }

 private:
  HeadAngles head_{};
  WalkRequest walk_{};
  bool has_head_ = false;
  bool has_walk_ = false;
  std::uint32_t clamped_ = 0;
};

class OpenrClock final : public Clock {
 public:
  constexpr OpenrClock() = default;
  std::uint64_t now_us() const override;
};

// 8 KiB of RAM: a few seconds of warnings at frame rate, enough to see what led up to a fault.
inline constexpr int kRamLogRecords = 256;

class RamLog final : public LogSink {
 public:
  constexpr RamLog() = default;
  void write(const LogRecord& record) override;
  int size() const { return count_; }
  // i = 0 is the oldest record kept; null when i is out of range.
  const LogRecord* at(int i) const;
  std::uint32_t dropped() const { return dropped_; }
  void clear() {
    head_ = 0;
    count_ = 0;
    dropped_ = 0;
  }

 private:
  LogRecord records_[kRamLogRecords] = {};
  int head_ = 0;
  int count_ = 0;
  std::uint32_t dropped_ = 0;
};

// The backend's objects, for the binding (and the tests) that feed and drain them.
OpenrCamera& camera();
OpenrSensors& sensors();
OpenrMotion& motion();
RamLog& log();
MsStorage& storage();
// The HAL the firmware gets on the robot.
const Hal& hal();

}  // namespace aibo::hal::ers7

#endif
