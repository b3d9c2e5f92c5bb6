// The closed loop: host_sim plays the robot's OPEN-R system and drives the OPEN-R binding
// (hal/ers7 AiboVision) through the shim; the firmware behind it (the ball chaser running the
// vision pipeline, or the brightness seeker) moves the simulated robot. Checks behaviour (the
// head turns towards the ball, the robot approaches it), joint and walk limits, the frame
// counter, a golden digest of the command stream and final pose (every target) and determinism.
#include "host_sim/firmware_link.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <utility>
#include <vector>

#include "firmware/behaviour/ball_chaser.h"
#include "hal/demo/brightness_seeker.h"
#include "hal/joint_limits.h"
#include "hal/motion.h"
#include "hal/openr_image_layout.h"
#include "host_sim/det_math.h"
#include "host_sim/firmware_cube.h"
#include "host_sim/world_file.h"
#include "test_support/digest.h"
#include "test_support/golden.h"

namespace aibo::sim {
namespace {

namespace openr = aibo::hal::openr;

const World& lab() {
  static const World w = [] {
    World x;
    std::string err;
    EXPECT_TRUE(load_world_file(scenario_path(AIBO_SIM_SCENARIO_DIR, "lab"), &x, &err)) << err;
    return x;
  }();
  return w;
}

// Trained once per process: rendering the views and training cost more than a short run.
const vision::DefaultCube& lab_cube() {
  static const std::unique_ptr<vision::DefaultCube> cube = [] {
    auto c = std::make_unique<vision::DefaultCube>();
    CubeTrainingReport rep;
    EXPECT_EQ(train_cube_for_world(lab(), 1, 0.0, c.get(), &rep), vision::TrainStatus::kOk);
    EXPECT_GE(rep.views, 10);
    EXPECT_GT(rep.labelled_cells, 100u);
    return c;
  }();
  return *cube;
}

const Object& ball_of(const World& w) {
  for (const Object& o : w.objects) {
    if (o.kind == ObjectKind::kBall) return o;
  }
  ADD_FAILURE() << "no ball";
  return w.objects.front();
}

[[maybe_unused]] double ball_distance_mm(const FirmwareLink& link) {
  const BodyPose& b = link.simulator().robot().body;
  const Object& ball = ball_of(link.simulator().world());
  return dm::sqrt((ball.x_mm - b.x_mm) * (ball.x_mm - b.x_mm) +
                  (ball.y_mm - b.y_mm) * (ball.y_mm - b.y_mm));
}

// Angle between where the head points (body yaw + pan) and the direction of the ball, degrees.
[[maybe_unused]] double gaze_error_deg(const FirmwareLink& link) {
  const RobotState& r = link.simulator().robot();
  const Object& ball = ball_of(link.simulator().world());
  const double to_ball = dm::atan2(ball.y_mm - r.body.y_mm, ball.x_mm - r.body.x_mm);
  double e = to_ball - r.body.yaw_rad - r.head.pan_rad;
  while (e > dm::kPi) e -= 2 * dm::kPi;
  while (e < -dm::kPi) e += 2 * dm::kPi;
  return dm::rad_to_deg(e);
}

LinkOptions ball_options(std::uint64_t seed = 1) {
  LinkOptions o;
  o.consumer = ConsumerKind::kBall;
  o.seed = seed;
  o.cube = &lab_cube();
  return o;
}

void expect_commands_within_limits(const FirmwareLink& link) {
  int head = 0, walk = 0;
  for (const AppliedCommand& c : link.commands()) {
    if (c.kind == CommandKind::kHeadFrame) {
      ++head;
      const hal::HeadAngles h{c.value[0], c.value[1], c.value[2]};
      EXPECT_EQ(hal::check_head_angles(h), hal::Status::kOk)
          << "t " << c.time_us << " us: " << h.tilt_urad << " " << h.pan_urad << " " << h.nod_urad;
    } else {
      ++walk;
      EXPECT_LE(std::abs(c.value[0]), hal::kMaxForwardMmS);
      EXPECT_LE(std::abs(c.value[1]), hal::kMaxLeftMmS);
      EXPECT_LE(std::abs(c.value[2]), hal::kMaxTurnMradS);
    }
  }
  const LinkStats s = link.stats();
  EXPECT_EQ(s.head_frames_clamped, 0u);
  EXPECT_EQ(s.walk_clamped, 0u);
  EXPECT_EQ(s.bad_vectors, 0u);
  EXPECT_EQ(static_cast<std::uint32_t>(head), s.head_frames_applied);
  EXPECT_EQ(static_cast<std::uint32_t>(walk), s.walk_requests);
  // The true joints stay inside the simulated limits as well.
  EXPECT_EQ(check_head_angles(link.simulator().robot().head), "");
}

TEST(ClosedLoop, BootsFromConnectCfgAndRunsTheBindingEveryFrame) {
  FirmwareLink link(lab(), ball_options());
  ASSERT_TRUE(link.ok()) << link.error();
  link.run_until(200000);
  const LinkStats s = link.stats();
  // 0.2 s: camera frames at 0, 33.3, ... 166.7 ms (6), sensor frames every 8 ms (25), buffers of 4.
  EXPECT_EQ(s.frames_rendered, 6u);
  EXPECT_EQ(link.simulator().frames(), 6u);
  EXPECT_EQ(s.binding_images, s.images_published);
  EXPECT_EQ(s.binding_images_rejected, 0u);
  EXPECT_EQ(s.sensor_frames, 25u);
  EXPECT_EQ(s.sensor_buffers, 6u);
  EXPECT_EQ(s.binding_sensor_frames, 24u);
  EXPECT_EQ(s.binding_sensor_rejected, 0u);
  // One head command per image (4 frames each), one walk request per image.
  EXPECT_EQ(s.binding_head_commands, s.head_vectors);
  EXPECT_EQ(s.head_vectors, 6u);
  EXPECT_EQ(s.binding_walk_requests, s.walk_requests);
  EXPECT_EQ(s.walk_requests, 6u);
  ASSERT_NE(link.ball_chaser(), nullptr);
  EXPECT_EQ(link.ball_chaser()->frames(), 6u);
  EXPECT_EQ(link.ball_chaser()->frames_refused(), 0u);
  // The frame counter the firmware reads from the tag row increments with every frame.
  const std::uint8_t* tag = link.last_frame() + openr::kTagRow * openr::kRowStride;
  EXPECT_EQ(tag[0] | (tag[1] << 8), 5);
  EXPECT_EQ(link.last_truth().frame_counter, 5u);
}

// Host only: 6 s of closed loop (180 frames) take minutes under qemu; the golden below runs the
// same code on the MIPS targets.
#if defined(AIBO_TARGET_HOST)
TEST(ClosedLoop, HeadFindsTheBallAndTheRobotWalksToIt) {
  // The ball (600, 300) is 56 deg to the left, out of the camera's 55 deg field of view: the
  // head has to sweep to find it, then the body turns and walks.
  LinkOptions o = ball_options();
  o.has_start = true;
  o.start.x_mm = 0;
  o.start.y_mm = -600;
  o.start.yaw_rad = 0;
  FirmwareLink link(lab(), o);
  ASSERT_TRUE(link.ok()) << link.error();
  const double d0 = ball_distance_mm(link);
  const double e0 = gaze_error_deg(link);
  EXPECT_GT(e0, 50.0);
  link.run_until(1000000);
  const double e1 = gaze_error_deg(link);
  const double pan1 = dm::rad_to_deg(link.simulator().robot().head.pan_rad);
  const std::int64_t end_us = 6000000;
  link.run_until(end_us);
  const double d1 = ball_distance_mm(link);
  const double e2 = gaze_error_deg(link);
  const behaviour::BallChaser& fw = *link.ball_chaser();
  std::printf("closed loop: distance %.0f -> %.0f mm in %.1f s; gaze error %.1f -> %.1f (1 s, pan %.1f)"
              " -> %.1f deg; ball in %u of %u frames; phase %d\n",
              d0, d1, static_cast<double>(end_us) * 1e-6, e0, e1, pan1, e2,
              fw.frames_with_ball(), fw.frames(), static_cast<int>(fw.phase()));
  // Within a second the head has found the ball and points at it.
  EXPECT_LT(std::fabs(e1), 10.0);
  EXPECT_GT(pan1, 20.0);
  EXPECT_LT(std::fabs(e2), 10.0);
  EXPECT_GT(fw.frames_with_ball(), fw.frames() * 2 / 3);
  // The robot walks towards it.
  EXPECT_LT(d1, 450.0);
  expect_commands_within_limits(link);
}
// The accelerometer end to end: the simulated body sways with the gait (pitch 0.02 rad at 4 Hz,
// roll 0.03 rad at 2 Hz), the link publishes its specific force as odataACCELERATION, the binding
// decodes it into the sensor snapshot and the firmware's consumer turns it into the body tilt and
// roll of the camera pose. Compared per frame with the true attitude at the snapshot's sensor
// frame (in camera_geometry's Rx(roll) Ry(tilt) order); the error is the accelerometer's noise
// (0.05 m/s^2, ~5 mrad). Host only, like the walk above (4 s).
TEST(ClosedLoop, AccelerometerGivesTheFirmwareTheBodyAttitude) {
  LinkOptions o = ball_options();
  o.has_start = true;
  o.start.x_mm = 0;
  o.start.y_mm = -600;
  FirmwareLink link(lab(), o);
  ASSERT_TRUE(link.ok()) << link.error();
  std::vector<std::pair<double, double>> truth;  // by sensor frame number
  std::uint32_t sensor_frames = 0;
  double sum_err2 = 0, sum_truth2 = 0;
  int frames = 0, walking_frames = 0;
  while (link.simulator().now_us() < 4000000) {
    link.step();
    const LinkStats s = link.stats();
    if (s.sensor_frames != sensor_frames) {
      sensor_frames = s.sensor_frames;
      const std::size_t n = static_cast<std::size_t>(link.simulator().now_us() / kSensorPeriodUs);
      const BodyPose& b = link.simulator().robot().body;
      const double sp = std::sin(b.pitch_rad), cp = std::cos(b.pitch_rad);
      const double sr = std::sin(b.roll_rad), cr = std::cos(b.roll_rad);
      if (truth.size() <= n) truth.resize(n + 1, {0.0, 0.0});
      truth[n] = {std::atan2(sp, cp * cr), std::asin(cp * sr)};
    }
    if (!link.frame_rendered()) continue;
    const behaviour::VisionConsumer& v = link.ball_chaser()->vision();
    const std::size_t n = v.sensors().frame_number;
    if (v.sensors().timestamp_us == 0 || n >= truth.size()) continue;  // no sensor frame yet
    ASSERT_EQ(v.last_attitude_status(), behaviour::AttitudeStatus::kOk) << n;
    const double et = v.pose().body_tilt_urad * 1e-6 - truth[n].first;
    const double er = v.pose().body_roll_urad * 1e-6 - truth[n].second;
    sum_err2 += et * et + er * er;
    sum_truth2 += truth[n].first * truth[n].first + truth[n].second * truth[n].second;
    ++frames;
    walking_frames += link.request().vx_mm_s != 0.0 || link.request().omega_rad_s != 0.0;
  }
  const double rms_err = std::sqrt(sum_err2 / (2.0 * frames));
  const double rms_truth = std::sqrt(sum_truth2 / (2.0 * frames));
  std::printf("attitude end to end: %d frames (%d walking), rms error %.2f mrad, rms attitude %.2f "
              "mrad (the error of assuming a level body)\n",
              frames, walking_frames, rms_err * 1e3, rms_truth * 1e3);
  EXPECT_GT(frames, 100);
  EXPECT_GT(walking_frames, 30);
  EXPECT_GT(rms_truth, 0.008);  // the body does sway: the comparison means something
  EXPECT_LT(rms_err, 0.008);
  EXPECT_LT(rms_err, 0.5 * rms_truth);
  // Only the first camera frame (t = 0), which comes before the first sensor buffer (32 ms): its
  // snapshot is all zeros (kNoGravity) and the pose is level.
  EXPECT_EQ(link.ball_chaser()->vision().attitude_rejected(), 1u);
}
#endif

TEST(ClosedLoop, BrightnessSeekerRunsThroughTheSamePath) {
  LinkOptions o;
  o.consumer = ConsumerKind::kBrightness;
  FirmwareLink link(lab(), o);
  ASSERT_TRUE(link.ok()) << link.error();
  link.run_until(100000);
  const LinkStats s = link.stats();
  ASSERT_NE(link.brightness_seeker(), nullptr);
  EXPECT_EQ(link.ball_chaser(), nullptr);
  EXPECT_EQ(s.binding_images, 3u);
  EXPECT_EQ(s.head_vectors, 3u);
  EXPECT_EQ(s.walk_requests, 0u);  // the seeker never walks
  EXPECT_GT(link.brightness_seeker()->mean_y(), 0);
  expect_commands_within_limits(link);
}

TEST(ClosedLoop, RefusesASecondLink) {
  FirmwareLink a(lab(), ball_options());
  ASSERT_TRUE(a.ok()) << a.error();
  FirmwareLink b(lab(), ball_options());
  EXPECT_FALSE(b.ok());
  EXPECT_NE(b.error().find("another firmware link"), std::string::npos) << b.error();
  b.run_until(100000);  // a link that is not ok does nothing
  EXPECT_EQ(b.simulator().now_us(), 0);
  a.run_until(40000);
  EXPECT_EQ(a.stats().binding_images, 2u);
}

TEST(ClosedLoop, RefusesAMissingCubeAndAnUnreadableConnectCfg) {
  LinkOptions o;
  o.consumer = ConsumerKind::kBall;
  FirmwareLink a(lab(), o);
  EXPECT_FALSE(a.ok());
  EXPECT_NE(a.error().find("cube"), std::string::npos) << a.error();
  LinkOptions p = ball_options();
  p.openr_dir = "/nonexistent";
  FirmwareLink b(lab(), p);
  EXPECT_FALSE(b.ok());
  EXPECT_NE(b.error().find("connect.cfg: cannot open"), std::string::npos) << b.error();
  // After failed links, a good one still boots.
  FirmwareLink c(lab(), ball_options());
  EXPECT_TRUE(c.ok()) << c.error();
}

struct RunSummary {
  std::uint64_t digest = 0;
  std::vector<std::int64_t> values;
};

// The golden run: the lab from its start pose, 1 s (30 frames: a few seconds under qemu).
RunSummary golden_run(std::uint64_t seed) {
  FirmwareLink link(lab(), ball_options(seed));
  EXPECT_TRUE(link.ok()) << link.error();
  link.run_until(1000000);
  test::Digest d;
  for (const AppliedCommand& c : link.commands()) {
    d.add_i64(c.time_us).add_u8(static_cast<std::uint8_t>(c.kind));
    d.add_i32(c.value[0]).add_i32(c.value[1]).add_i32(c.value[2]);
  }
  const RobotState& r = link.simulator().robot();
  const LinkStats s = link.stats();
  RunSummary out;
  out.digest = d.value();
  EXPECT_EQ(link.command_digest(), d.value());  // the tool's digest is the same stream
  out.values = {dm::round_to_i64(r.body.x_mm),
                dm::round_to_i64(r.body.y_mm),
                dm::round_to_i64(r.body.yaw_rad * 1e6),
                dm::round_to_i64(r.head.tilt_rad * 1e6),
                dm::round_to_i64(r.head.pan_rad * 1e6),
                dm::round_to_i64(r.head.nod_rad * 1e6),
                static_cast<std::int64_t>(s.frames_rendered),
                static_cast<std::int64_t>(s.head_frames_applied),
                static_cast<std::int64_t>(s.walk_requests),
                static_cast<std::int64_t>(link.ball_chaser()->frames_with_ball()),
                static_cast<std::int64_t>(link.ball_chaser()->phase())};
  expect_commands_within_limits(link);
  return out;
}

TEST(ClosedLoop, GoldenCommandStreamAndFinalPose) {
  const RunSummary a = golden_run(1);
  test::Golden g("host_sim_closed_loop");
  test::Digest d;
  d.add_u64(a.digest);
  EXPECT_TRUE(g.digest("commands", d));
  EXPECT_TRUE(g.values("final_pose_and_counts", a.values));
}

// Same seed, same everything: a second run in the same process repeats the first exactly (the
// golden above already holds across targets; this one is host only to keep qemu runs short).
#if defined(AIBO_TARGET_HOST)
TEST(ClosedLoop, SameSeedSameRun) {
  const RunSummary a = golden_run(1);
  const RunSummary b = golden_run(1);
  EXPECT_EQ(a.digest, b.digest);
  EXPECT_EQ(a.values, b.values);
}
#endif

}  // namespace
}  // namespace aibo::sim
