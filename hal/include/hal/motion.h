// Motion output: a walk velocity request and head joint targets, as one MotionCommand.
//
// Units: walk velocities in mm/s (forward = +x, left = +y) and mrad/s (counter-clockwise seen
// from above); head targets in micro-radians (joint_limits.h). Outcome of out-of-range values:
// sanitize_motion() clamps head targets into the ERS-7 limits and walk velocities into the walk
// envelope below and returns kClamped; a backend sends only sanitised commands and counts the
// clamped ones. Memory: 28 bytes per command.
#ifndef AIBO_HAL_MOTION_H
#define AIBO_HAL_MOTION_H

#include <cstdint>

#include "firmware/runtime/fatal.h"
#include "hal/joint_limits.h"
#include "hal/status.h"

namespace aibo::hal {

struct WalkRequest {
  std::int32_t forward_mm_s;
  std::int32_t left_mm_s;
  std::int32_t turn_mrad_s;
};

// The walk envelope this project asks of a locomotion module. A project choice (about what
// published ERS-7 walks reach), not a hardware fact; the walk engine may limit further.
inline constexpr std::int32_t kMaxForwardMmS = 300;
inline constexpr std::int32_t kMaxLeftMmS = 200;
inline constexpr std::int32_t kMaxTurnMradS = 2000;

enum MotionFlags : std::uint8_t { kHasHead = 1, kHasWalk = 2 };

struct MotionCommand {
  HeadAngles head;
  WalkRequest walk;
  std::uint8_t flags;  // MotionFlags: which parts are requested; the rest is left as it is
};
AIBO_ERS7_SIZE(MotionCommand, 28);

constexpr Status clamp_walk(const WalkRequest& in, WalkRequest* out) {
  if (out == nullptr) return Status::kNullArgument;
  out->forward_mm_s = detail::clamp_i32(in.forward_mm_s, -kMaxForwardMmS, kMaxForwardMmS);
  out->left_mm_s = detail::clamp_i32(in.left_mm_s, -kMaxLeftMmS, kMaxLeftMmS);
  out->turn_mrad_s = detail::clamp_i32(in.turn_mrad_s, -kMaxTurnMradS, kMaxTurnMradS);
  const bool same = out->forward_mm_s == in.forward_mm_s && out->left_mm_s == in.left_mm_s &&
                    out->turn_mrad_s == in.turn_mrad_s;
  return same ? Status::kOk : Status::kClamped;
}

// Parts not flagged are zeroed in `out`, so two commands that mean the same compare equal.
constexpr Status sanitize_motion(const MotionCommand& in, MotionCommand* out) {
  if (out == nullptr) return Status::kNullArgument;
  MotionCommand r{};
  r.flags = static_cast<std::uint8_t>(in.flags & (kHasHead | kHasWalk));
  bool clamped = false;
  if ((r.flags & kHasHead) != 0) clamped |= clamp_head_angles(in.head, &r.head) == Status::kClamped;
  if ((r.flags & kHasWalk) != 0) clamped |= clamp_walk(in.walk, &r.walk) == Status::kClamped;
  *out = r;
  return clamped ? Status::kClamped : Status::kOk;
}

class MotionOutput {
 public:
  MotionOutput(const MotionOutput&) = delete;
  MotionOutput& operator=(const MotionOutput&) = delete;
  // Sanitises and queues the command for the robot (or the simulator); kClamped if it had to
  // clamp. A queued command not yet sent on is replaced by the newer one.
  virtual Status send(const MotionCommand& command) = 0;

 protected:
  constexpr MotionOutput() = default;
  ~MotionOutput() = default;
};

}  // namespace aibo::hal

#endif
