// The simulator: owns the clock, steps the robot and the light script, and captures camera
// frames. Time advances only in step() (1 ms physics steps); sensor frames fall every 8 ms and
// camera frames every 33.333 ms (frame n at floor(n * 100000 / 3) us), as on the ERS-7. The same
// world, seed and motion requests give the same frames and ground truth on every target.
#ifndef AIBO_HOST_SIM_SIMULATOR_H
#define AIBO_HOST_SIM_SIMULATOR_H

#include <cstdint>
#include <vector>

#include "host_sim/renderer.h"
#include "host_sim/robot.h"
#include "host_sim/world.h"

namespace aibo::sim {

inline constexpr std::int64_t kPhysicsStepUs = 1000;
inline constexpr std::int64_t kSensorPeriodUs = 8000;

struct SimOptions {
  std::uint64_t seed = 1;
  double lux = 0;  // > 0: scale the lighting so the reference point sees this many lux
};

class Simulator {
 public:
  Simulator(const World& world, SimOptions options);
  std::int64_t now_us() const { return now_us_; }
  // Advances by one physics step with the given request.
  void step(const MotionRequest& req);
  // True when a camera frame falls in the step just taken; render it then.
  bool frame_due() const { return frame_due_; }
  bool sensor_due() const { return sensor_due_; }
  void render_frame(std::uint8_t* openr, GroundTruth* truth);
  // Lets a due frame pass unrendered (the frame counter still advances, as on a busy robot).
  void skip_frame() { ++frame_counter_; }
  const RobotState& robot() const { return robot_.state(); }
  RobotModel& robot_model() { return robot_; }
  const World& world() const { return world_; }
  Renderer& renderer() { return renderer_; }
  std::uint32_t frames() const { return frame_counter_; }

 private:
  World world_;
  SimOptions opt_;
  Renderer renderer_;
  RobotModel robot_;
  double light_gain_ = 1.0;
  std::int64_t now_us_ = 0;
  std::uint32_t frame_counter_ = 0;
  bool frame_due_ = false, sensor_due_ = false;
};

// The scripted motion `aibo-sim run` drives until the firmware drives the robot: walk forward
// while turning slowly, sweep the head left and right, look down now and then.
MotionRequest scripted_motion(double t_s);

}  // namespace aibo::sim

#endif
