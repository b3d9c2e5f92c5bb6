// BallChaser: a hal::FrameConsumer that runs the per-frame vision consumer (vision_consumer.h:
// camera pose from the head joints and the accelerometer's body tilt and roll, then the vision
// pipeline) on every camera frame and does the paper's find-and-walk-to-ball task: find the orange
// ball (sweep the head, then turn the body), keep it centred with the head, turn the body towards
// it and walk up to it. It only uses the HAL and firmware/vision, so it runs unchanged behind the
// OPEN-R binding on the robot and in host_sim's closed loop (docs/behaviour.md).
//
// Control, per frame (33 ms): the ball is the most probable kBall object of the frame.
//  - Tracking: pan and tilt step towards the ball's centroid, half the pixel error converted to an
//    angle (1 Q4 pixel ~ 314 urad at fx 198.8), at most kMaxHeadStepUrad per frame; nod stays at
//    kNodUrad (valid at every tilt, so the tilt/nod coupling never binds). The body turns at
//    bearing / kTurnTimeMs (mrad/s, clamped), walks forward at (distance - kStopDistanceMm) mm/s
//    up to kMaxForwardMmS, scaled down as the bearing grows and zero beyond kWalkBearingUrad.
//  - At the ball (distance < kStopDistanceMm): stand, keep tracking; walk again beyond
//    kStopDistanceMm + kStopHysteresisMm.
//  - Lost for kLostFrames frames: search. The head sweeps the pan between +-kSweepPanUrad at
//    kSweepStepUrad per frame, switching between two tilts at each end; after kSweepEnds ends
//    without a sighting the body turns in place (towards where the ball was last seen) for
//    kTurnFrames frames, then the head sweeps again.
// Units: angles micro-radians, distances mm, velocities mm/s and mrad/s, pixels Q4.
// Overflow: every product is below 2^31 (pixel errors < 2^12 Q4, gains < 2^9; bearings are
// clamped to +-pi before scaling). Memory: the vision consumer (~168 KB) is a member: the object
// is a file-static or host-owned instance, never on a stack.
#ifndef AIBO_FIRMWARE_BEHAVIOUR_BALL_CHASER_H
#define AIBO_FIRMWARE_BEHAVIOUR_BALL_CHASER_H

#include <cstdint>

#include "firmware/behaviour/vision_consumer.h"
#include "firmware/vision/vision_frame.h"
#include "hal/frame_consumer.h"

namespace aibo::behaviour {

enum class ChasePhase : std::uint8_t { kSearchHead = 0, kSearchTurn = 1, kTrack = 2, kAtBall = 3 };

// Horizontal / vertical angle of one Q4 pixel near the image centre: 1e6 / (16 * 198.807) and
// 1e6 / (16 * 200.333) urad (ers7-target.md intrinsics).
inline constexpr std::int32_t kUradPerQ4PixelX = 314;
inline constexpr std::int32_t kUradPerQ4PixelY = 312;
// ~6.9 deg per frame (206 deg/s): below the 4 rad/s the head joints manage.
inline constexpr std::int32_t kMaxHeadStepUrad = 120000;
inline constexpr std::int32_t kNodUrad = 87266;  // 5 deg
// 0.5 s without the ball before searching: a few frames of missed detections are normal.
inline constexpr int kLostFrames = 15;
inline constexpr std::int32_t kSweepPanUrad = 1396263;  // 80 deg, inside the 88 deg limit
inline constexpr std::int32_t kSweepStepUrad = 52360;   // 3 deg per frame (90 deg/s)
inline constexpr std::int32_t kSweepTiltHighUrad = -174533;  // -10 deg: far field
inline constexpr std::int32_t kSweepTiltLowUrad = -698132;   // -40 deg: near field
inline constexpr int kSweepEnds = 3;    // a whole left-right-left sweep at both tilts
inline constexpr int kTurnFrames = 45;  // 1.5 s at kSearchTurnMradS: ~86 deg, less than the
                                        // ~230 deg a sweep covers, so nothing is skipped
inline constexpr std::int32_t kSearchTurnMradS = 1000;
inline constexpr std::int32_t kTurnTimeMs = 500;          // turn rate = bearing / 0.5 s
inline constexpr std::int32_t kMaxTurnMradS = 1500;       // the simulated walk's limit
inline constexpr std::int32_t kMaxForwardMmS = 250;
inline constexpr std::int32_t kWalkBearingUrad = 600000;  // ~34 deg: turn first
inline constexpr std::int32_t kStopDistanceMm = 250;      // body origin to ball centre
inline constexpr std::int32_t kStopHysteresisMm = 100;

class BallChaser final : public hal::FrameConsumer {
 public:
  // `cube` must outlive the chaser (the robot loads it from the memory stick; the simulator
  // trains it from ground truth); body height and object sizes come from `config`.
  explicit BallChaser(const vision::DefaultCube* cube,
                      const RobotFieldConfig& config = kSimLabConfig);

  hal::MotionCommand on_frame(const hal::FrameView& frame, const hal::FrameStamp& stamp,
                              const hal::SensorSnapshot& sensors) override;

  void set_cube(const vision::DefaultCube* cube) { vision_.set_cube(cube); }

  ChasePhase phase() const { return phase_; }
  bool ball_seen() const { return ball_seen_; }
  const vision::VisionObject& ball() const { return ball_; }  // of the last sighting
  std::uint32_t frames() const { return vision_.frames(); }
  std::uint32_t frames_with_ball() const { return frames_with_ball_; }
  std::uint32_t frames_refused() const { return vision_.frames_refused(); }
  const vision::FrameResult& result() const { return vision_.result(); }
  const VisionConsumer& vision() const { return vision_; }
  vision::VisionParams& params() { return vision_.params(); }

 private:
  void track(hal::MotionCommand* c);
  void search(hal::MotionCommand* c);

  VisionConsumer vision_;
  vision::VisionObject ball_;
  hal::HeadAngles target_;
  bool started_;
  bool ball_seen_;
  ChasePhase phase_;
  int lost_frames_;
  int sweep_ends_;
  int turn_frames_;
  std::int32_t sweep_dir_;  // +1 left, -1 right
  std::uint32_t frames_with_ball_;
};

}  // namespace aibo::behaviour

#endif
