// The robot's walking model: driven by motion requests (walk velocity, head joint targets), it
// integrates the true pose with acceleration limits, odometry noise and occasional slippage,
// moves the head joints at their speed limit inside the joint limits (tilt/nod coupling, see
// camera.h), makes the body bob, pitch and roll with the gait, reports the accelerometer
// (gravity and bob in the body frame, with noise) and stops at walls and other solid objects
// (the footprint is a circle of World::robot_radius_mm).
// Units: mm, rad, s; accelerometer in m/s^2 (body frame, x forward, y left, z up).
#ifndef AIBO_HOST_SIM_ROBOT_H
#define AIBO_HOST_SIM_ROBOT_H

#include <cstdint>

#include "host_sim/camera.h"
#include "host_sim/rng.h"
#include "host_sim/world.h"

namespace aibo::sim {

struct MotionRequest {
  double vx_mm_s = 0, vy_mm_s = 0, omega_rad_s = 0;
  HeadAngles head_target;
};

struct WalkParams {
  double max_vx_mm_s = 300, max_vy_mm_s = 150, max_omega_rad_s = 1.5;
  double accel_mm_s2 = 800, accel_rad_s2 = 5;
  double head_speed_rad_s = 4.0;       // per joint
  double step_hz = 2.0;                // gait cycles per second while walking
  double bob_mm = 4.0, pitch_amp_rad = 0.02, roll_amp_rad = 0.03;
  double standing_pitch_rad = 0.0;
  double odometry_noise = 0.05;        // relative std of odometry increments
  double slip_rate_hz = 0.03;          // slip events per second of walking
  double slip_duration_s = 0.6;
  double slip_factor = 0.3;            // true motion / commanded while slipping
  double accel_noise_m_s2 = 0.05;
};

struct RobotState {
  BodyPose body;          // true pose (bob, pitch and roll included)
  HeadAngles head;        // true joint angles
  HeadAngles head_rate;   // rad/s over the last step
  double vx_mm_s = 0, vy_mm_s = 0, omega_rad_s = 0;  // current commanded-filtered velocity
  double odom_x_mm = 0, odom_y_mm = 0, odom_yaw_rad = 0;  // what the robot believes (dead reckoning)
  double accel_m_s2[3] = {0, 0, 9.81};
  double gait_phase = 0;  // cycles
  bool slipping = false;
  bool colliding = false;
  std::uint32_t collisions = 0, slips = 0;
};

class RobotModel {
 public:
  RobotModel(const World& world, std::uint64_t seed, WalkParams params = WalkParams());
  void reset(const BodyPose& start, const HeadAngles& head);
  void step(const MotionRequest& req, double dt_s);
  const RobotState& state() const { return s_; }

 private:
  bool blocked(double x_mm, double y_mm) const;
  const World& world_;
  WalkParams p_;
  Rng rng_;
  RobotState s_;
  double base_height_mm_ = 95;
  double slip_left_s_ = 0;
};

}  // namespace aibo::sim

#endif
