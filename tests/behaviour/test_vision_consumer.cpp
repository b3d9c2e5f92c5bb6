// The per-frame vision consumer (firmware/behaviour/vision_consumer.h): the accelerometer's tilt
// and roll reach the camera pose and move the horizon as a double camera model says, bad sensor
// readings and bad frames have their defined outcomes, the whole call does not allocate, and a
// golden digest of its results holds on every target.
#include "firmware/behaviour/vision_consumer.h"

#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <cstdio>
#include <memory>

#include "behaviour_fixture.h"
#include "test_support/alloc_guard.h"
#include "test_support/golden.h"

namespace aibo::behaviour {
namespace {

using test_fixture::synthetic_cube;
using test_fixture::synthetic_frame;

constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9806650.0;

hal::SensorSnapshot snapshot(double tilt_rad, double roll_rad, hal::HeadAngles head = {}) {
  hal::SensorSnapshot s{};
  s.timestamp_us = 8000;
  s.frame_number = 1;
  s.head = head;
  s.body_accel = hal::Acceleration{
      static_cast<std::int32_t>(std::lround(-kG * std::cos(roll_rad) * std::sin(tilt_rad))),
      static_cast<std::int32_t>(std::lround(kG * std::sin(roll_rad))),
      static_cast<std::int32_t>(std::lround(kG * std::cos(roll_rad) * std::cos(tilt_rad)))};
  return s;
}

// Double reference of the horizon with the head joints at zero: the camera axes are the body's,
// rotated by Rx(roll) Ry(tilt); the horizon is where a pixel's ray has no up component:
// v = cy + fy (R20 - R21 (u - cx) / fx) / R22, with R's last row (-cr st, sr, cr ct).
double horizon_v_px(const vision::CameraModel& m, double tilt, double roll, double u_px) {
  const double fx = m.fx_q4 / 16.0, fy = m.fy_q4 / 16.0, cx = m.cx_q4 / 16.0, cy = m.cy_q4 / 16.0;
  const double r20 = -std::cos(roll) * std::sin(tilt), r21 = std::sin(roll),
               r22 = std::cos(roll) * std::cos(tilt);
  return cy + fy * (r20 - r21 * (u_px - cx) / fx) / r22;
}

constexpr hal::FrameStamp kStamp{33333, 1};

TEST(VisionConsumer, TiltedBodyMovesTheHorizonAsTheCameraModelSays) {
  const auto frame = synthetic_frame(7);
  auto c = std::make_unique<VisionConsumer>(&synthetic_cube());
  ASSERT_TRUE(c->config_ok());
  const vision::CameraModel& m = c->params().camera;
  double max_err_px = 0;
  double level_left = 0;
  for (double tilt_deg : {0.0, 5.0, -5.0, 12.0}) {
    for (double roll_deg : {0.0, 4.0, -8.0}) {
      const double t = tilt_deg * kPi / 180, r = roll_deg * kPi / 180;
      ASSERT_EQ(c->process(frame.view, kStamp, snapshot(t, r)), vision::FrameStatus::kOk);
      EXPECT_EQ(c->last_attitude_status(), AttitudeStatus::kOk);
      EXPECT_NEAR(c->pose().body_tilt_urad, t * 1e6, 2);
      EXPECT_NEAR(c->pose().body_roll_urad, r * 1e6, 2);
      const vision::Horizon& h = c->result().horizon;
      ASSERT_TRUE(h.valid);
      const double left = h.v_at_left_q4 / 16.0, right = h.v_at_right_q4 / 16.0;
      const double want_left = horizon_v_px(m, t, r, 0), want_right = horizon_v_px(m, t, r, 208);
      max_err_px = std::fmax(max_err_px, std::fabs(left - want_left));
      max_err_px = std::fmax(max_err_px, std::fabs(right - want_right));
      if (tilt_deg == 0 && roll_deg == 0) level_left = left;
      if (roll_deg == 0 && tilt_deg != 0) {
        // Nose down by t raises the horizon by about fy tan t (17.5 px at 5 deg).
        const double shift = level_left - left;
        std::printf("tilt %+5.1f deg: horizon %+6.2f px (model %+6.2f)\n", tilt_deg, -shift,
                    want_left - horizon_v_px(m, 0, 0, 0));
        EXPECT_GT(shift * tilt_deg, 0.0);
      }
      if (roll_deg != 0) {
        // Right side down: the horizon rises on the right of the image.
        EXPECT_GT((left - right) * roll_deg, 0.0);
      }
    }
  }
  std::printf("horizon: max error %.3f px against the double camera model\n", max_err_px);
  EXPECT_LT(max_err_px, 0.25);
}

TEST(VisionConsumer, HeadJointsStillCount) {
  const auto frame = synthetic_frame(7);
  auto c = std::make_unique<VisionConsumer>(&synthetic_cube());
  const hal::HeadAngles head{-174533, 100000, 50000};
  ASSERT_EQ(c->process(frame.view, kStamp, snapshot(0.02, -0.01, head)), vision::FrameStatus::kOk);
  EXPECT_EQ(c->pose().head_tilt_urad, head.tilt_urad);
  EXPECT_EQ(c->pose().head_pan_urad, head.pan_urad);
  EXPECT_EQ(c->pose().head_nod_urad, head.nod_urad);
  EXPECT_EQ(c->sensors().head.pan_urad, head.pan_urad);
  EXPECT_EQ(c->stamp().frame_number, kStamp.frame_number);
}

TEST(VisionConsumer, BadAccelerometerReadingsKeepTheLastGoodAttitude) {
  const auto frame = synthetic_frame(7);
  auto c = std::make_unique<VisionConsumer>(&synthetic_cube());
  // Before any good reading: the zero vector of a backend without sensor frames -> level.
  hal::SensorSnapshot zero{};
  ASSERT_EQ(c->process(frame.view, kStamp, zero), vision::FrameStatus::kOk);
  EXPECT_EQ(c->last_attitude_status(), AttitudeStatus::kNoGravity);
  EXPECT_EQ(c->pose().body_tilt_urad, 0);
  EXPECT_EQ(c->pose().body_roll_urad, 0);
  EXPECT_EQ(c->attitude_rejected(), 1u);
  const vision::Horizon level = c->result().horizon;
  // A good tilted reading.
  ASSERT_EQ(c->process(frame.view, kStamp, snapshot(0.1, 0.05)), vision::FrameStatus::kOk);
  const vision::CameraPose good = c->pose();
  const vision::Horizon tilted = c->result().horizon;
  EXPECT_NE(tilted.v_at_left_q4, level.v_at_left_q4);
  // Overflow-sized, too weak, fallen over: each is refused and the tilted pose stays.
  const hal::Acceleration bad[] = {{INT_MIN, INT_MIN, INT_MIN},
                                   {INT_MAX, 0, INT_MAX},
                                   {0, 0, 0},
                                   {1000, -2000, 3000},
                                   {0, 0, -kGravityUmS2}};
  const AttitudeStatus why[] = {AttitudeStatus::kTooStrong, AttitudeStatus::kTooStrong,
                                AttitudeStatus::kNoGravity, AttitudeStatus::kNoGravity,
                                AttitudeStatus::kNotStanding};
  for (int i = 0; i < 5; ++i) {
    hal::SensorSnapshot s = snapshot(0, 0);
    s.body_accel = bad[i];
    ASSERT_EQ(c->process(frame.view, kStamp, s), vision::FrameStatus::kOk);
    EXPECT_EQ(c->last_attitude_status(), why[i]) << i;
    EXPECT_EQ(c->pose().body_tilt_urad, good.body_tilt_urad) << i;
    EXPECT_EQ(c->pose().body_roll_urad, good.body_roll_urad) << i;
    EXPECT_EQ(c->result().horizon.v_at_left_q4, tilted.v_at_left_q4) << i;
    EXPECT_EQ(c->result().horizon.v_at_right_q4, tilted.v_at_right_q4) << i;
  }
  EXPECT_EQ(c->attitude_rejected(), 6u);
  EXPECT_EQ(c->frames(), 7u);
  EXPECT_EQ(c->frames_refused(), 0u);
}

TEST(VisionConsumer, BadFramesAndAMissingCubeAreRefused) {
  auto c = std::make_unique<VisionConsumer>(&synthetic_cube());
  EXPECT_EQ(c->process(hal::FrameView(), kStamp, snapshot(0, 0)), vision::FrameStatus::kNullFrame);
  EXPECT_EQ(c->result().status, vision::FrameStatus::kNullFrame);
  EXPECT_EQ(c->result().objects.count, 0);
  EXPECT_EQ(c->frames_refused(), 1u);
  const auto frame = synthetic_frame(7);
  auto none = std::make_unique<VisionConsumer>(nullptr);
  EXPECT_EQ(none->process(frame.view, kStamp, snapshot(0, 0)), vision::FrameStatus::kBadParams);
  EXPECT_EQ(none->result().status, vision::FrameStatus::kBadParams);
  EXPECT_EQ(none->result().objects.count, 0);
  EXPECT_EQ(none->frames_refused(), 1u);
}

TEST(VisionConsumer, ConfigurationReachesThePipeline) {
  auto c = std::make_unique<VisionConsumer>(&synthetic_cube());
  EXPECT_EQ(c->params().camera.body_height_dmm, kSimErs7BodyHeightMm * 10);
  EXPECT_EQ(c->params().objects.ball_diameter_mm, kLabBallDiameterMm);
  EXPECT_EQ(c->params().objects.beacon_height_mm, kLabBeaconColourHeightMm);
  EXPECT_EQ(c->params().objects.goal_height_mm, kLabGoalHeightMm);
  // The ball's distance is where the ray through its centre meets the height of the ball's centre
  // (vision/objects): a higher camera puts the same ball farther away, a bigger ball (centre
  // higher up) nearer.
  const auto frame = synthetic_frame(7);
  auto tall = std::make_unique<VisionConsumer>(
      &synthetic_cube(), RobotFieldConfig{2 * kSimErs7BodyHeightMm, kLabBallDiameterMm,
                                          kLabBeaconColourHeightMm, kLabGoalHeightMm});
  auto big = std::make_unique<VisionConsumer>(
      &synthetic_cube(), RobotFieldConfig{kSimErs7BodyHeightMm, 2 * kLabBallDiameterMm,
                                          kLabBeaconColourHeightMm, kLabGoalHeightMm});
  ASSERT_EQ(c->process(frame.view, kStamp, snapshot(0, 0)), vision::FrameStatus::kOk);
  ASSERT_EQ(tall->process(frame.view, kStamp, snapshot(0, 0)), vision::FrameStatus::kOk);
  ASSERT_EQ(big->process(frame.view, kStamp, snapshot(0, 0)), vision::FrameStatus::kOk);
  auto ball_distance = [](const vision::FrameResult& r) {
    for (int i = 0; i < r.objects.count; ++i)
      if (r.objects.objects[i].type == vision::ObjectType::kBall) return r.objects.objects[i].distance_mm;
    return -1;
  };
  ASSERT_GT(ball_distance(c->result()), 0);
  EXPECT_GT(ball_distance(tall->result()), ball_distance(c->result()) * 6 / 5);
  EXPECT_GT(ball_distance(big->result()), 0);
  EXPECT_LT(ball_distance(big->result()), ball_distance(c->result()));
  // Refused configurations leave the vision defaults.
  const RobotFieldConfig bad[] = {{0, 84, 200, 300}, {95, -1, 200, 300}, {2000, 84, 200, 300},
                                  {95, 84, 200, INT_MAX}};
  for (const RobotFieldConfig& b : bad) {
    auto v = std::make_unique<VisionConsumer>(&synthetic_cube(), b);
    EXPECT_FALSE(v->config_ok());
    EXPECT_EQ(v->params().camera.body_height_dmm, vision::CameraModel{}.body_height_dmm);
    EXPECT_EQ(v->params().objects.ball_diameter_mm, vision::ObjectParams{}.ball_diameter_mm);
  }
}

void add_result(test::Digest* d, const VisionConsumer& c) {
  const vision::FrameResult& r = c.result();
  const vision::CameraPose& p = c.pose();
  d->add_i32(p.head_tilt_urad).add_i32(p.head_pan_urad).add_i32(p.head_nod_urad);
  d->add_i32(p.body_tilt_urad).add_i32(p.body_roll_urad);
  d->add_u8(static_cast<std::uint8_t>(c.last_attitude_status()));
  d->add_u8(static_cast<std::uint8_t>(r.status)).add_u16(r.flags);
  d->add_u16(r.run_count).add_u16(r.region_count);
  d->add_bool(r.horizon.valid).add_i32(r.horizon.v_at_left_q4).add_i32(r.horizon.v_at_right_q4);
  d->add_u8(r.objects.count);
  for (int i = 0; i < r.objects.count; ++i) {
    const vision::VisionObject& o = r.objects.objects[i];
    d->add_u8(static_cast<std::uint8_t>(o.type)).add_u16(o.probability_q15);
    d->add_i32(o.x_mm).add_i32(o.y_mm).add_i32(o.distance_mm).add_i32(o.bearing_urad);
  }
  d->add_u16(r.lines.line_count).add_u16(r.lines.intersection_count);
}

TEST(VisionConsumer, WholeCallDoesNotAllocateAndMatchesTheGolden) {
  const auto frame = synthetic_frame(11);
  auto c = std::make_unique<VisionConsumer>(&synthetic_cube());
  // Integer readings (no libm in the golden's inputs): level, nose down ~5.7 deg and rolled
  // ~-2.9 deg while looking down, a walking sway, and a zero vector.
  const hal::Acceleration readings[] = {{0, 0, kGravityUmS2},
                                        {-976000, -490000, 9745000},
                                        {-150000, 290000, 11200000},
                                        {0, 0, 0}};
  const hal::HeadAngles heads[] = {{0, 0, 0}, {-174533, 0, 87266}, {-100000, -60000, 0}, {0, 0, 0}};
  test::Digest d;
  for (int i = 0; i < 4; ++i) {
    hal::SensorSnapshot s{};
    s.head = heads[i];
    s.body_accel = readings[i];
    vision::FrameStatus st = vision::FrameStatus::kNullFrame;
    AIBO_EXPECT_NO_ALLOC(st = c->process(frame.view, kStamp, s));
    ASSERT_EQ(st, vision::FrameStatus::kOk);
    add_result(&d, *c);
  }
  test::Golden g("behaviour_consumer");
  EXPECT_TRUE(g.digest("four_frames", d));
}

}  // namespace
}  // namespace aibo::behaviour
