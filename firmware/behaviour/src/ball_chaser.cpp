#include "firmware/behaviour/ball_chaser.h"

namespace aibo::behaviour {
namespace {

using hal::HeadAngles;
using hal::MotionCommand;

// A quarter turn beyond +-pi cannot be a real bearing; clamping keeps the products below 2^31.
constexpr std::int32_t kPiUrad = 3141593;

std::int32_t clamp(std::int32_t v, std::int32_t lo, std::int32_t hi) {
  return v < lo ? lo : (v > hi ? hi : v);
}
std::int32_t abs32(std::int32_t v) { return v < 0 ? -v : v; }

}  // namespace

BallChaser::BallChaser(const vision::DefaultCube* cube, const RobotFieldConfig& config)
    : vision_(cube, config), ball_(), target_(), started_(false), ball_seen_(false),
      phase_(ChasePhase::kSearchHead), lost_frames_(kLostFrames), sweep_ends_(0), turn_frames_(0),
      sweep_dir_(1), frames_with_ball_(0) {}

MotionCommand BallChaser::on_frame(const hal::FrameView& frame, const hal::FrameStamp& stamp,
                                   const hal::SensorSnapshot& sensors) {
  if (!started_) {
    // Start from where the head is (zeros before the first sensor frame are valid angles too).
    static_cast<void>(hal::clamp_head_angles(sensors.head, &target_));
    started_ = true;
  }
  ball_seen_ = false;
  if (vision_.process(frame, stamp, sensors) == vision::FrameStatus::kOk) {
    const vision::FrameResult& r = vision_.result();
    std::uint16_t best = 0;
    for (int i = 0; i < r.objects.count && i < vision::kMaxObjects; ++i) {
      const vision::VisionObject& o = r.objects.objects[i];
      if (o.type == vision::ObjectType::kBall && o.probability_q15 > best) {
        best = o.probability_q15;
        ball_ = o;
        ball_seen_ = true;
      }
    }
  }

  MotionCommand c{};
  c.flags = static_cast<std::uint8_t>(hal::kHasHead | hal::kHasWalk);
  if (ball_seen_) {
    if (frames_with_ball_ != UINT32_MAX) ++frames_with_ball_;
    lost_frames_ = 0;
    if (phase_ == ChasePhase::kSearchHead || phase_ == ChasePhase::kSearchTurn) {
      phase_ = ChasePhase::kTrack;
    }
    track(&c);
  } else {
    if (lost_frames_ < kLostFrames) ++lost_frames_;
    if (lost_frames_ >= kLostFrames &&
        (phase_ == ChasePhase::kTrack || phase_ == ChasePhase::kAtBall)) {
      phase_ = ChasePhase::kSearchHead;
      sweep_ends_ = 0;
      // Sweep first towards where the ball was last seen.
      sweep_dir_ = ball_.bearing_urad >= 0 ? 1 : -1;
    }
    if (phase_ == ChasePhase::kTrack || phase_ == ChasePhase::kAtBall) {
      // Briefly lost: hold the head, stand.
      c.walk = hal::WalkRequest{0, 0, 0};
    } else {
      search(&c);
    }
  }
  c.head = target_;
  c.head.nod_urad = kNodUrad;
  static_cast<void>(hal::clamp_head_angles(c.head, &target_));
  c.head = target_;
  // The next frame is taken during this command: a walking robot's frame while it walks.
  vision_.set_walking(c.walk.forward_mm_s != 0 || c.walk.left_mm_s != 0 ||
                      c.walk.turn_mrad_s != 0);
  return c;
}

void BallChaser::track(MotionCommand* c) {
  // Pixel error from the principal point (Q4): right of centre needs a negative pan step (pan > 0
  // turns left), below centre a negative tilt step (tilt < 0 looks down).
  const std::int32_t ex_q4 =
      clamp(static_cast<std::int32_t>(ball_.centroid_x_q4) - vision_.params().camera.cx_q4, -4096, 4096);
  const std::int32_t ey_q4 =
      clamp(static_cast<std::int32_t>(ball_.centroid_y_q4) - vision_.params().camera.cy_q4, -4096, 4096);
  const std::int32_t pan_step =
      clamp(-(ex_q4 * kUradPerQ4PixelX) / 2, -kMaxHeadStepUrad, kMaxHeadStepUrad);
  const std::int32_t tilt_step =
      clamp(-(ey_q4 * kUradPerQ4PixelY) / 2, -kMaxHeadStepUrad, kMaxHeadStepUrad);
  target_.pan_urad += pan_step;
  target_.tilt_urad += tilt_step;

  const std::int32_t bearing = clamp(ball_.bearing_urad, -kPiUrad, kPiUrad);
  const std::int32_t distance = clamp(ball_.distance_mm, 0, 100000);
  if (phase_ == ChasePhase::kAtBall && distance > kStopDistanceMm + kStopHysteresisMm) {
    phase_ = ChasePhase::kTrack;
  } else if (phase_ == ChasePhase::kTrack && distance < kStopDistanceMm) {
    phase_ = ChasePhase::kAtBall;
  }
  std::int32_t turn = clamp(bearing / kTurnTimeMs, -kMaxTurnMradS, kMaxTurnMradS);
  std::int32_t forward = 0;
  if (phase_ == ChasePhase::kTrack && abs32(bearing) < kWalkBearingUrad) {
    forward = clamp(distance - kStopDistanceMm, 0, kMaxForwardMmS);
    // Slower while the ball is off to the side: (1 - |bearing| / kWalkBearingUrad), in 1/1024.
    const std::int32_t scale_q10 = 1024 - (abs32(bearing) / (kWalkBearingUrad / 1024));
    forward = forward * clamp(scale_q10, 0, 1024) / 1024;
  }
  if (phase_ == ChasePhase::kAtBall) turn = clamp(turn, -kMaxTurnMradS / 3, kMaxTurnMradS / 3);
  c->walk = hal::WalkRequest{forward, 0, turn};
}

void BallChaser::search(MotionCommand* c) {
  c->walk = hal::WalkRequest{0, 0, 0};
  if (phase_ == ChasePhase::kSearchTurn) {
    target_.pan_urad = 0;
    target_.tilt_urad = (kSweepTiltHighUrad + kSweepTiltLowUrad) / 2;
    c->walk.turn_mrad_s = sweep_dir_ * kSearchTurnMradS;
    if (++turn_frames_ >= kTurnFrames) {
      phase_ = ChasePhase::kSearchHead;
      sweep_ends_ = 0;
    }
    return;
  }
  if (target_.tilt_urad != kSweepTiltHighUrad && target_.tilt_urad != kSweepTiltLowUrad) {
    target_.tilt_urad = kSweepTiltHighUrad;
  }
  target_.pan_urad += sweep_dir_ * kSweepStepUrad;
  if (abs32(target_.pan_urad) >= kSweepPanUrad) {
    target_.pan_urad = sweep_dir_ * kSweepPanUrad;
    sweep_dir_ = -sweep_dir_;
    target_.tilt_urad =
        target_.tilt_urad == kSweepTiltHighUrad ? kSweepTiltLowUrad : kSweepTiltHighUrad;
    if (++sweep_ends_ >= kSweepEnds) {
      phase_ = ChasePhase::kSearchTurn;
      turn_frames_ = 0;
      // Turn towards the side the sweep ended on (the last unexplored direction).
      sweep_dir_ = -sweep_dir_;
    }
  }
}

}  // namespace aibo::behaviour
