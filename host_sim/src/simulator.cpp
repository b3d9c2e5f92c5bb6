#include "host_sim/simulator.h"

#include "host_sim/det_math.h"
#include "host_sim/lighting.h"

namespace aibo::sim {

namespace {
std::int64_t frame_time_us(std::uint32_t n) { return static_cast<std::int64_t>(n) * 100000 / 3; }
}  // namespace

Simulator::Simulator(const World& world, SimOptions options)
    : world_(world), opt_(options), renderer_(world_), robot_(world_, options.seed ^ 0x5151ULL) {
  if (opt_.lux > 0.0) light_gain_ = renderer_.light_gain_for_lux(opt_.lux);
}

void Simulator::step(const MotionRequest& req) {
  const std::int64_t next = now_us_ + kPhysicsStepUs;
  robot_.step(req, static_cast<double>(kPhysicsStepUs) * 1e-6);
  frame_due_ = frame_time_us(frame_counter_) < next && frame_time_us(frame_counter_) >= now_us_;
  sensor_due_ = next % kSensorPeriodUs == 0;
  now_us_ = next;
}

void Simulator::render_frame(std::uint8_t* openr, GroundTruth* truth) {
  const RobotState& s = robot_.state();
  RenderInput in;
  in.body = s.body;
  in.head = s.head;
  in.head_rate = s.head_rate;
  in.body_yaw_rate = s.omega_rad_s;
  in.camera = world_.camera;
  in.light_scales = light_scales_at(world_.lighting, static_cast<double>(now_us_) * 1e-3);
  in.light_gain = light_gain_;
  in.seed = opt_.seed;
  in.frame_counter = frame_counter_;
  in.time_us = frame_time_us(frame_counter_);
  renderer_.render(in, openr, truth);
  ++frame_counter_;
}

MotionRequest scripted_motion(double t) {
  MotionRequest r;
  r.vx_mm_s = 180.0;
  r.omega_rad_s = 0.25 * dm::sin(0.2 * t);
  r.head_target.pan_rad = dm::deg_to_rad(60.0) * dm::sin(0.9 * t);
  r.head_target.tilt_rad = dm::deg_to_rad(-20.0 - 15.0 * (0.5 + 0.5 * dm::sin(0.37 * t)));
  r.head_target.nod_rad = dm::deg_to_rad(10.0);
  // Every 12 s stand for 2 s and look at the ground in front.
  const double cyc = t - 12.0 * dm::floor(t / 12.0);
  if (cyc > 10.0) {
    r.vx_mm_s = 0.0;
    r.omega_rad_s = 0.0;
    r.head_target.tilt_rad = dm::deg_to_rad(-60.0);
    r.head_target.nod_rad = dm::deg_to_rad(20.0);
  }
  return r;
}

}  // namespace aibo::sim
