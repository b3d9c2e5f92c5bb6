// The ball chaser (firmware/behaviour/ball_chaser.h) on its own, without the simulator: it tracks
// a ball it sees (head steps towards it, body turns and walks), searches when it sees none (head
// sweep, then a body turn), keeps every command inside the HAL's limits and does not allocate.
// The closed loop through the OPEN-R binding is tests/host_sim/test_closed_loop.cpp.
#include "firmware/behaviour/ball_chaser.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>

#include "behaviour_fixture.h"
#include "hal/joint_limits.h"
#include "hal/motion.h"
#include "test_support/alloc_guard.h"

namespace aibo::behaviour {
namespace {

hal::SensorSnapshot standing() {
  hal::SensorSnapshot s{};
  s.body_accel = hal::Acceleration{0, 0, kGravityUmS2};
  return s;
}

void expect_within_limits(const hal::MotionCommand& c) {
  EXPECT_EQ(c.flags, hal::kHasHead | hal::kHasWalk);
  EXPECT_EQ(hal::check_head_angles(c.head), hal::Status::kOk);
  hal::WalkRequest w{};
  EXPECT_EQ(hal::clamp_walk(c.walk, &w), hal::Status::kOk);
}

TEST(BallChaser, TracksTheBallItSees) {
  const auto frame = test_fixture::synthetic_frame(7);  // ball at (120, 120): right of and below centre
  auto chaser = std::make_unique<BallChaser>(&test_fixture::synthetic_cube());
  hal::MotionCommand c{};
  AIBO_EXPECT_NO_ALLOC(c = chaser->on_frame(frame.view, hal::FrameStamp{0, 0}, standing()));
  ASSERT_TRUE(chaser->ball_seen());
  EXPECT_EQ(chaser->phase(), ChasePhase::kTrack);
  expect_within_limits(c);
  // Half the pixel error: (120 * 16 - cx) * 314 / 2 to the right, (120 * 16 - cy) * 312 / 2 down.
  const std::int32_t cx = chaser->params().camera.cx_q4, cy = chaser->params().camera.cy_q4;
  const std::int32_t ex = chaser->ball().centroid_x_q4 - cx, ey = chaser->ball().centroid_y_q4 - cy;
  EXPECT_GT(ex, 0);
  EXPECT_GT(ey, 0);
  EXPECT_EQ(c.head.pan_urad, -(ex * kUradPerQ4PixelX) / 2);
  EXPECT_EQ(c.head.tilt_urad, -(ey * kUradPerQ4PixelY) / 2);
  EXPECT_EQ(c.head.nod_urad, kNodUrad);
  // The ball is to the right: the body turns right.
  EXPECT_LT(chaser->ball().bearing_urad, 0);
  EXPECT_LT(c.walk.turn_mrad_s, 0);
  EXPECT_EQ(chaser->frames_with_ball(), 1u);
  EXPECT_EQ(chaser->vision().attitude_rejected(), 0u);
  // It walks (turns) now: the next frame is a walking robot's (VisionParams::walking).
  EXPECT_TRUE(chaser->vision().walking());
}

TEST(BallChaser, SearchesWhenItSeesNoBall) {
  // No cube: every frame is refused, so the chaser never sees the ball.
  auto chaser = std::make_unique<BallChaser>(nullptr);
  const auto frame = test_fixture::synthetic_frame(7);
  hal::MotionCommand c{};
  std::int32_t last_pan = 0;
  bool turned = false, swept_back = false;
  for (int i = 0; i < 400; ++i) {
    // The command of a frame follows the phase the frame started in.
    const ChasePhase phase = chaser->phase();
    AIBO_EXPECT_NO_ALLOC(c = chaser->on_frame(frame.view, hal::FrameStamp{0, 0}, standing()));
    expect_within_limits(c);
    EXPECT_FALSE(chaser->ball_seen());
    if (phase == ChasePhase::kSearchTurn) {
      turned = true;
      EXPECT_EQ(std::abs(c.walk.turn_mrad_s), kSearchTurnMradS);
      EXPECT_EQ(c.walk.forward_mm_s, 0);
      EXPECT_TRUE(chaser->vision().walking());
    } else {
      ASSERT_EQ(phase, ChasePhase::kSearchHead);
      EXPECT_EQ(c.walk.turn_mrad_s, 0);
      // Standing while the head sweeps: the next frame is a standing robot's.
      EXPECT_EQ(chaser->vision().walking(), c.walk.forward_mm_s != 0 || c.walk.left_mm_s != 0);
      EXPECT_LE(std::abs(c.head.pan_urad - last_pan), kSweepStepUrad + 1);
      swept_back |= c.head.pan_urad < last_pan;
    }
    last_pan = c.head.pan_urad;
  }
  EXPECT_TRUE(turned);
  EXPECT_TRUE(swept_back);
  EXPECT_EQ(chaser->frames(), 400u);
  EXPECT_EQ(chaser->frames_refused(), 400u);
  EXPECT_EQ(chaser->frames_with_ball(), 0u);
}

}  // namespace
}  // namespace aibo::behaviour
