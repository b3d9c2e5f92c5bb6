// Joint and body sensor input: one SensorFrame per 8 ms OPEN-R sensor frame.
//
// OPEN-R delivers sensor frames every 8 ms, four per buffer; each backend splits a buffer into
// SensorFrames and pushes them into a SensorFrameQueue, from which the firmware reads them in
// order (SensorInput::read_frame) or takes the newest (SensorInput::latest).
// Units: joint angles in micro-radians (OPEN-R's odataJOINT_VALUE); body acceleration in
// micro-metres per second squared (OPEN-R's odataACCELERATION, 10^-6 m/s^2) along the body's
// x (forward), y (left), z (up) axes; timestamps in microseconds of the simulator's or the
// robot's sensor clock (frame_number * 8000 on the robot).
// Outcomes: head angles outside the ERS-7 limits are clamped (joint_limits.h) and the frame's
// clamped_joints mask says which; a full queue drops its oldest frame and counts it in
// overruns() (the freshest data matters most to a vision loop). Memory: 40 bytes per frame,
// kSensorQueueFrames frames per queue.
#ifndef AIBO_HAL_SENSORS_H
#define AIBO_HAL_SENSORS_H

#include <cstdint>

#include "firmware/runtime/fatal.h"
#include "hal/joint_limits.h"
#include "hal/status.h"

namespace aibo::hal {

inline constexpr std::uint32_t kSensorFramePeriodUs = 8000;  // OPEN-R sensor frame period
inline constexpr int kSensorFramesPerBuffer = 4;             // frames per OPEN-R sensor buffer

struct Acceleration {
  std::int32_t x_um_s2;
  std::int32_t y_um_s2;
  std::int32_t z_um_s2;
};

struct SensorFrame {
  std::uint64_t timestamp_us;
  std::uint32_t frame_number;  // OPEN-R sensor frame number (8 ms each)
  HeadAngles head;
  Acceleration body_accel;
  std::uint8_t clamped_joints;  // JointBit mask: which head readings were clamped
};
AIBO_ERS7_SIZE(SensorFrame, 40);

// The newest frame, as the firmware sees it when a camera frame is processed.
using SensorSnapshot = SensorFrame;

class SensorInput {
 public:
  SensorInput(const SensorInput&) = delete;
  SensorInput& operator=(const SensorInput&) = delete;
  // Oldest unread frame; kNotReady when none is waiting.
  virtual Status read_frame(SensorFrame* out) = 0;
  // Newest frame received (read or not); kNotReady before the first one.
  virtual Status latest(SensorSnapshot* out) const = 0;

 protected:
  constexpr SensorInput() = default;
  ~SensorInput() = default;
};

// Four camera frames' worth (4 x 33.3 ms = 133 ms >= 16 x 8 ms): a firmware loop that misses up
// to three camera frames still sees every sensor frame.
inline constexpr int kSensorQueueFrames = 16;

// Fixed-capacity FIFO shared by both backends.
class SensorFrameQueue {
 public:
  constexpr SensorFrameQueue() = default;

  // Clamps the head angles (kClamped if any moved), then enqueues, dropping the oldest if full.
  Status push(const SensorFrame& in) {
    SensorFrame f = in;
    std::uint8_t moved = 0;
    const Status s = clamp_head_angles(in.head, &f.head, &moved);
    f.clamped_joints = moved;
    if (count_ == kSensorQueueFrames) {
      head_ = (head_ + 1) % kSensorQueueFrames;
      --count_;
      if (overruns_ != UINT32_MAX) ++overruns_;
    }
    frames_[(head_ + count_) % kSensorQueueFrames] = f;
    ++count_;
    latest_ = f;
    has_latest_ = true;
    return s;
  }

  Status pop(SensorFrame* out) {
    if (out == nullptr) return Status::kNullArgument;
    if (count_ == 0) return Status::kNotReady;
    *out = frames_[head_];
    head_ = (head_ + 1) % kSensorQueueFrames;
    --count_;
    return Status::kOk;
  }

  Status latest(SensorSnapshot* out) const {
    if (out == nullptr) return Status::kNullArgument;
    if (!has_latest_) return Status::kNotReady;
    *out = latest_;
    return Status::kOk;
  }

  int size() const { return count_; }
  // Frames dropped because the queue was full (saturates instead of wrapping).
  std::uint32_t overruns() const { return overruns_; }
  void clear() { *this = SensorFrameQueue(); }

 private:
  SensorFrame frames_[kSensorQueueFrames] = {};
  SensorFrame latest_ = {};
  int head_ = 0;
  int count_ = 0;
  std::uint32_t overruns_ = 0;
  bool has_latest_ = false;
};

}  // namespace aibo::hal

#endif
