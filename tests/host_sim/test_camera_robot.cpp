// Camera geometry and joint limits; the walking model (motion, odometry noise, slippage,
// collisions, accelerometer); the simulator clock.
#include <gtest/gtest.h>

#include <cmath>

#include "host_sim/camera.h"
#include "host_sim/det_math.h"
#include "host_sim/robot.h"
#include "host_sim/simulator.h"
#include "host_sim/world_file.h"
#include "test_support/golden.h"

namespace aibo::sim {
namespace {

double deg(double d) { return dm::deg_to_rad(d); }

TEST(Camera, DistortionRoundTrips) {
  const Intrinsics k;
  for (double u = 0; u < kImageWidth; u += 13) {
    for (double v = 0; v < kImageHeight; v += 11) {
      double xn = 0, yn = 0, u2 = 0, v2 = 0;
      undistort(k, u, v, &xn, &yn);
      distort(k, xn, yn, &u2, &v2);
      EXPECT_NEAR(u2, u, 1e-9);
      EXPECT_NEAR(v2, v, 1e-9);
    }
  }
}

TEST(Camera, HeadKinematicsFollowTheJoints) {
  BodyPose body;
  const CameraPose level = camera_pose(body, HeadAngles{});
  // Neutral head: camera 81 mm ahead of the nod axis, looking along +x.
  EXPECT_NEAR(level.pos_mm[0], 67.5 + 81.06, 1e-9);
  EXPECT_NEAR(level.pos_mm[2], 95 + 19.5 + 80 + 14.6, 1e-9);
  EXPECT_NEAR(level.axis[2][0], 1.0, 1e-12);
  // Pan left turns the optical axis to +y; nod up raises it; tilt down lowers it.
  EXPECT_GT(camera_pose(body, HeadAngles{0, deg(30), 0}).axis[2][1], 0.49);
  EXPECT_GT(camera_pose(body, HeadAngles{0, 0, deg(20)}).axis[2][2], 0.34);
  EXPECT_LT(camera_pose(body, HeadAngles{deg(-30), 0, 0}).axis[2][2], -0.49);
  // A point straight ahead projects to the principal point.
  const double p[3] = {level.pos_mm[0] + 1000, level.pos_mm[1], level.pos_mm[2]};
  double u = 0, v = 0;
  ASSERT_TRUE(project_point(Intrinsics(), level, p, &u, &v));
  EXPECT_NEAR(u, Intrinsics().cx, 1e-6);
  EXPECT_NEAR(v, Intrinsics().cy, 1e-6);
  const double behind[3] = {level.pos_mm[0] - 100, 0, level.pos_mm[2]};
  EXPECT_FALSE(project_point(Intrinsics(), level, behind, &u, &v));
}

TEST(Camera, JointLimitsAndCoupling) {
  EXPECT_EQ(check_head_angles(HeadAngles{deg(-20), deg(40), deg(10)}), "");
  EXPECT_NE(check_head_angles(HeadAngles{deg(5), 0, 0}).find("tilt"), std::string::npos);
  EXPECT_NE(check_head_angles(HeadAngles{0, deg(90), 0}).find("pan"), std::string::npos);
  EXPECT_NE(check_head_angles(HeadAngles{0, 0, deg(50)}).find("nod"), std::string::npos);
  EXPECT_NE(check_head_angles(HeadAngles{deg(-60), 0, deg(0)}).find("coupling"), std::string::npos);
  EXPECT_NE(check_head_angles(HeadAngles{deg(-10), 0, deg(-10)}).find("coupling"), std::string::npos);
  const HeadAngles c = clamp_head_angles(HeadAngles{deg(-80), deg(100), deg(-15)});
  EXPECT_NEAR(c.tilt_rad, deg(-75), 1e-12);
  EXPECT_NEAR(c.pan_rad, deg(88), 1e-12);
  EXPECT_NEAR(c.nod_rad, deg(5), 1e-12);
  EXPECT_EQ(check_head_angles(c), "");
}

World open_floor() {
  World w;
  const int g = add_material(&w, "g", Rgb{0.1, 0.4, 0.1}, Label::kGreen);
  w.floor.material = g;
  w.floor.outside_material = g;
  w.floor.length_mm = 6000;
  w.floor.width_mm = 4000;
  add_wall(&w, "wall", 1000, -2000, 1000, 2000, 300, 20, g);
  return w;
}

TEST(Robot, WalksStopsAtWallsAndDrifts) {
  const World w = open_floor();
  RobotModel r(w, 7);
  MotionRequest req;
  req.vx_mm_s = 200;
  for (int i = 0; i < 3000; ++i) r.step(req, 0.001);  // 3 s
  const RobotState& s = r.state();
  EXPECT_GT(s.body.x_mm, 300);
  EXPECT_LT(s.body.x_mm, 700);
  EXPECT_NEAR(s.body.y_mm, 0, 1e-9);
  // Odometry follows the command with noise, so it differs from the truth but not by much.
  EXPECT_NE(s.odom_x_mm, s.body.x_mm);
  EXPECT_NEAR(s.odom_x_mm, s.body.x_mm, 150);
  for (int i = 0; i < 5000; ++i) r.step(req, 0.001);  // into the wall at x = 1000
  EXPECT_LT(r.state().body.x_mm, 1000 - w.robot_radius_mm + 1);
  EXPECT_GT(r.state().collisions, 0u);
  EXPECT_GT(r.state().odom_x_mm, r.state().body.x_mm + 100);  // odometry does not know the wall
  // Walking bobs the body and the accelerometer sees gravity plus the bob.
  EXPECT_NE(r.state().body.height_mm, 95.0);
  EXPECT_NEAR(r.state().accel_m_s2[2], 9.81, 2.0);
}

TEST(Robot, SlipsHappenAndShortenTheWalk) {
  const World w = open_floor();
  WalkParams p;
  p.slip_rate_hz = 2.0;  // many slips
  RobotModel slippy(w, 3, p);
  RobotModel firm(w, 3);
  BodyPose start;
  start.x_mm = -2500;
  slippy.reset(start, HeadAngles{});
  firm.reset(start, HeadAngles{});
  MotionRequest req;
  req.vx_mm_s = 150;
  for (int i = 0; i < 4000; ++i) {
    slippy.step(req, 0.001);
    firm.step(req, 0.001);
  }
  EXPECT_GT(slippy.state().slips, 2u);
  EXPECT_LT(slippy.state().body.x_mm, firm.state().body.x_mm - 50);
}

TEST(Robot, HeadMovesAtItsSpeedInsideTheLimits) {
  const World w = open_floor();
  RobotModel r(w, 1);
  MotionRequest req;
  req.head_target = HeadAngles{deg(-70), deg(120), deg(-15)};
  r.step(req, 0.01);
  EXPECT_NEAR(r.state().head_rate.pan_rad, 4.0, 1e-9);
  for (int i = 0; i < 200; ++i) r.step(req, 0.01);
  EXPECT_EQ(check_head_angles(r.state().head), "");
  EXPECT_NEAR(r.state().head.pan_rad, deg(88), 1e-9);
  EXPECT_NEAR(r.state().head.nod_rad, deg(5), 1e-9);
}

TEST(Simulator, ClockAndDeterministicTrajectory) {
  World w;
  std::string err;
  ASSERT_TRUE(load_world_file(scenario_path(AIBO_SIM_SCENARIO_DIR, "lab"), &w, &err)) << err;
  SimOptions o;
  o.seed = 42;
  Simulator sim(w, o);
  int frames = 0, sensors = 0;
  test::Digest d;
  while (sim.now_us() < 2000000) {
    sim.step(scripted_motion(static_cast<double>(sim.now_us()) * 1e-6));
    if (sim.sensor_due()) ++sensors;
    if (sim.frame_due()) {
      ++frames;
      // Skip rendering here (the renderer has its own goldens); keep the clock moving.
      const RobotState& s = sim.robot();
      d.add_i64(dm::round_to_i64(s.body.x_mm * 1000)).add_i64(dm::round_to_i64(s.body.y_mm * 1000));
      d.add_i64(dm::round_to_i64(s.body.yaw_rad * 1e6)).add_i64(dm::round_to_i64(s.head.pan_rad * 1e6));
      d.add_i64(dm::round_to_i64(s.accel_m_s2[0] * 1e6)).add_i64(dm::round_to_i64(s.odom_x_mm * 1000));
      sim.skip_frame();
    }
  }
  EXPECT_EQ(sensors, 250);  // 8 ms
  EXPECT_EQ(frames, 60);    // 30 Hz
  test::Golden g("host_sim_robot");
  EXPECT_TRUE(g.digest("lab_scripted_2s", d));
}

}  // namespace
}  // namespace aibo::sim
