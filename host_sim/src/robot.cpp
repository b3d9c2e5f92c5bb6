#include "host_sim/robot.h"

namespace aibo::sim {
namespace {

double approach(double v, double target, double max_step) {
  if (target > v + max_step) return v + max_step;
  if (target < v - max_step) return v - max_step;
  return target;
}
double clampd(double v, double lim) { return v > lim ? lim : (v < -lim ? -lim : v); }

}  // namespace

RobotModel::RobotModel(const World& world, std::uint64_t seed, WalkParams params)
    : world_(world), p_(params), rng_(seed) {
  BodyPose start;
  start.x_mm = world.robot.x_mm;
  start.y_mm = world.robot.y_mm;
  start.yaw_rad = world.robot.yaw_rad;
  reset(start, HeadAngles{});
}

void RobotModel::reset(const BodyPose& start, const HeadAngles& head) {
  s_ = RobotState();
  s_.body = start;
  base_height_mm_ = start.height_mm;
  s_.head = clamp_head_angles(head);
  s_.odom_x_mm = start.x_mm;
  s_.odom_y_mm = start.y_mm;
  s_.odom_yaw_rad = start.yaw_rad;
  slip_left_s_ = 0;
}

bool RobotModel::blocked(double x, double y) const {
  const double r = world_.robot_radius_mm;
  for (const Primitive& p : world_.primitives) {
    if (p.z_mm > 250.0) continue;  // above the body
    const ObjectKind kind = world_.objects[static_cast<std::size_t>(p.object)].kind;
    if (kind == ObjectKind::kBall) continue;  // the ball is pushed through, not a wall
    if (p.shape == ShapeKind::kBox) {
      double s = 0, c = 0;
      dm::sincos(p.yaw_rad, &s, &c);
      const double dx = x - p.x_mm, dy = y - p.y_mm;
      double u = c * dx + s * dy, v = -s * dx + c * dy;
      const double hu = p.sx_mm * 0.5, hv = p.sy_mm * 0.5;
      const double cu = u > hu ? hu : (u < -hu ? -hu : u);
      const double cv = v > hv ? hv : (v < -hv ? -hv : v);
      u -= cu;
      v -= cv;
      if (u * u + v * v < r * r) return true;
    } else {
      const double dx = x - p.x_mm, dy = y - p.y_mm;
      const double rr = r + p.radius_mm;
      if (dx * dx + dy * dy < rr * rr) return true;
    }
  }
  return false;
}

void RobotModel::step(const MotionRequest& req, double dt) {
  // Head: clamp the target into the reachable set, then move at the joint speed limit.
  const HeadAngles target = clamp_head_angles(req.head_target);
  const double hs = p_.head_speed_rad_s * dt;
  HeadAngles h = s_.head;
  h.tilt_rad = approach(h.tilt_rad, target.tilt_rad, hs);
  h.pan_rad = approach(h.pan_rad, target.pan_rad, hs);
  h.nod_rad = approach(h.nod_rad, target.nod_rad, hs);
  h = clamp_head_angles(h);  // the coupling can bind on the way
  s_.head_rate = HeadAngles{(h.tilt_rad - s_.head.tilt_rad) / dt, (h.pan_rad - s_.head.pan_rad) / dt,
                            (h.nod_rad - s_.head.nod_rad) / dt};
  s_.head = h;

  // Walk velocity with acceleration limits.
  s_.vx_mm_s = approach(s_.vx_mm_s, clampd(req.vx_mm_s, p_.max_vx_mm_s), p_.accel_mm_s2 * dt);
  s_.vy_mm_s = approach(s_.vy_mm_s, clampd(req.vy_mm_s, p_.max_vy_mm_s), p_.accel_mm_s2 * dt);
  s_.omega_rad_s = approach(s_.omega_rad_s, clampd(req.omega_rad_s, p_.max_omega_rad_s),
                            p_.accel_rad_s2 * dt);
  const bool walking = s_.vx_mm_s != 0.0 || s_.vy_mm_s != 0.0 || s_.omega_rad_s != 0.0;

  // Slippage: a Poisson process while walking; during a slip the feet move less than commanded.
  if (walking && slip_left_s_ <= 0.0 && rng_.uniform() < p_.slip_rate_hz * dt) {
    slip_left_s_ = p_.slip_duration_s;
    ++s_.slips;
  }
  s_.slipping = slip_left_s_ > 0.0;
  if (s_.slipping) slip_left_s_ -= dt;
  const double f = s_.slipping ? p_.slip_factor : 1.0;

  // Body-frame increments -> world.
  const double dxb = s_.vx_mm_s * dt, dyb = s_.vy_mm_s * dt, dth = s_.omega_rad_s * dt;
  double sy = 0, cy = 0;
  dm::sincos(s_.body.yaw_rad, &sy, &cy);
  const double nx = s_.body.x_mm + f * (cy * dxb - sy * dyb);
  const double ny = s_.body.y_mm + f * (sy * dxb + cy * dyb);
  s_.colliding = false;
  if (walking && (dxb != 0.0 || dyb != 0.0)) {
    if (blocked(nx, ny)) {
      s_.colliding = true;
      ++s_.collisions;
    } else {
      s_.body.x_mm = nx;
      s_.body.y_mm = ny;
    }
  }
  s_.body.yaw_rad = dm::wrap_angle(s_.body.yaw_rad + f * dth);

  // Odometry believes the commanded motion, with noise, and knows nothing of slips or walls.
  if (walking) {
    double so = 0, co = 0;
    dm::sincos(s_.odom_yaw_rad, &so, &co);
    const double ex = 1.0 + p_.odometry_noise * rng_.normal();
    const double ey = 1.0 + p_.odometry_noise * rng_.normal();
    const double et = 1.0 + p_.odometry_noise * rng_.normal();
    s_.odom_x_mm += co * dxb * ex - so * dyb * ey;
    s_.odom_y_mm += so * dxb * ex + co * dyb * ey;
    s_.odom_yaw_rad = dm::wrap_angle(s_.odom_yaw_rad + dth * et);
  }

  // Gait: bob, pitch and roll oscillate while walking and settle when standing.
  double bob_acc = 0.0;
  if (walking) {
    s_.gait_phase += p_.step_hz * dt;
    s_.gait_phase -= dm::floor(s_.gait_phase);
    double s1 = 0, c1 = 0, s2 = 0, c2 = 0;
    dm::sincos(dm::kTwoPi * s_.gait_phase, &s1, &c1);
    dm::sincos(2.0 * dm::kTwoPi * s_.gait_phase, &s2, &c2);
    s_.body.height_mm = base_height_mm_ + p_.bob_mm * s2;
    s_.body.pitch_rad = p_.standing_pitch_rad + p_.pitch_amp_rad * c2;
    s_.body.roll_rad = p_.roll_amp_rad * s1;
    const double w = 2.0 * dm::kTwoPi * p_.step_hz;
    bob_acc = -p_.bob_mm * 1e-3 * w * w * s2;  // m/s^2
  } else {
    s_.body.height_mm = approach(s_.body.height_mm, base_height_mm_, 20.0 * dt);
    s_.body.pitch_rad = approach(s_.body.pitch_rad, p_.standing_pitch_rad, 0.2 * dt);
    s_.body.roll_rad = approach(s_.body.roll_rad, 0.0, 0.2 * dt);
  }
  // Accelerometer: specific force (gravity up plus the bob) seen in the body frame.
  const double g = 9.81 + bob_acc;
  double sp = 0, cp = 0, sr = 0, cr = 0;
  dm::sincos(s_.body.pitch_rad, &sp, &cp);
  dm::sincos(s_.body.roll_rad, &sr, &cr);
  // R_body = Rz(yaw) Ry(pitch) Rx(roll); up in body = Rx^T Ry^T (0,0,1).
  s_.accel_m_s2[0] = -g * sp + p_.accel_noise_m_s2 * rng_.normal();
  s_.accel_m_s2[1] = g * cp * sr + p_.accel_noise_m_s2 * rng_.normal();
  s_.accel_m_s2[2] = g * cp * cr + p_.accel_noise_m_s2 * rng_.normal();
}

}  // namespace aibo::sim
