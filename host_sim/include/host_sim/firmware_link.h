// The firmware link: the simulator plays the robot's OPEN-R system for the firmware, so the code
// that runs is the one the robot runs: OPEN-R binding (hal/ers7 AiboVision, through the shim's
// kernel and OVirtualRobotComm) -> HAL -> FrameConsumer (firmware) -> motion commands back.
//
// Boot: the shim is reset, OVirtualRobotComm and AiboVision are installed, the project's
// connect.cfg lines are connected (plus one line from the binding's Walk subject to the link's
// locomotion observer, which connect.cfg does not have yet), the objects are started.
// Each 1 ms physics step (Simulator::step; the simulator owns the clock and the shim's clock is
// advanced with it, so OPENR::GetTime is simulated time):
//  - every 8 ms: the effector plays the next queued head command frame (the robot's head target
//    for the next 8 ms), and one sensor frame is sampled from the simulated robot (head joints in
//    micro-radians, accelerometer in 10^-6 m/s^2, frame number = time / 8 ms); every fourth frame
//    the buffer of 4 is published on OVirtualRobotComm.Sensor, as OPEN-R does every 32 ms;
//  - at each camera frame (33.333 ms): the simulator renders straight into an image vector (the
//    OPEN-R H layer inside an OFbkImageVectorData, frame number = the tag counter) and publishes
//    it on OVirtualRobotComm.FbkImageSensor; the binding runs the firmware and answers;
//  - joint command vectors arriving at the effector are decoded (4 frames of 3 joints each),
//    checked against the joint limits (clamped and counted if ever outside: the binding sanitises,
//    so the count should stay 0) and queued; walk requests arriving at the locomotion observer
//    are checked against the HAL's walk envelope and become the robot's walk velocity.
// Every applied head frame and walk request is logged with its time; command_digest() is an
// FNV-1a over that log, serialised little-endian, so it is the same on every target.
// One link at a time: the shim, the binding object and the HAL backend are process-wide.
#ifndef AIBO_HOST_SIM_FIRMWARE_LINK_H
#define AIBO_HOST_SIM_FIRMWARE_LINK_H

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "firmware/vision/colour_cube.h"
#include "host_sim/renderer.h"
#include "host_sim/simulator.h"
#include "host_sim/world.h"

namespace aibo::hal::demo {
class BrightnessSeeker;
}
namespace aibo::behaviour {
class BallChaser;
}

namespace aibo::sim {

enum class ConsumerKind : std::uint8_t {
  kBall = 0,        // behaviour::BallChaser: vision pipeline + find and walk to the ball
  kBrightness = 1,  // hal::demo::BrightnessSeeker: pan towards light
};
bool parse_consumer(const std::string& name, ConsumerKind* out);
const char* consumer_name(ConsumerKind k);

struct LinkOptions {
  ConsumerKind consumer = ConsumerKind::kBall;
  std::uint64_t seed = 1;
  double lux = 0;  // > 0: as SimOptions::lux
  bool has_start = false;  // else the world's start pose, head at 0, 0, 0
  BodyPose start;
  HeadAngles start_head;
  const vision::DefaultCube* cube = nullptr;  // required by kBall; must outlive the link
  std::string openr_dir = AIBO_HAL_OPENR_DIR;  // where connect.cfg is
};

enum class CommandKind : std::uint8_t { kHeadFrame = 0, kWalk = 1 };

struct AppliedCommand {
  std::int64_t time_us;
  CommandKind kind;
  std::int32_t value[3];  // head: tilt, pan, nod (urad); walk: forward, left (mm/s), turn (mrad/s)
};

struct LinkStats {
  std::uint32_t frames_rendered = 0;
  std::uint32_t images_published = 0;
  std::uint32_t sensor_buffers = 0;
  std::uint32_t sensor_frames = 0;
  std::uint32_t head_vectors = 0;         // command vectors the effector received
  std::uint32_t head_frames_applied = 0;
  std::uint32_t head_frames_clamped = 0;  // outside the joint limits on arrival
  std::uint32_t head_frames_dropped = 0;  // the effector's queue was full
  std::uint32_t bad_vectors = 0;          // a command vector the link could not read
  std::uint32_t walk_requests = 0;
  std::uint32_t walk_clamped = 0;         // outside the walk envelope on arrival
  // The binding's own counters (AiboVision::Stats).
  std::uint32_t binding_images = 0;
  std::uint32_t binding_images_rejected = 0;
  std::uint32_t binding_sensor_frames = 0;
  std::uint32_t binding_sensor_rejected = 0;
  std::uint32_t binding_head_commands = 0;
  std::uint32_t binding_head_busy = 0;
  std::uint32_t binding_walk_requests = 0;
};

class FirmwareLink {
 public:
  FirmwareLink(const World& world, const LinkOptions& options);
  ~FirmwareLink();
  FirmwareLink(const FirmwareLink&) = delete;
  FirmwareLink& operator=(const FirmwareLink&) = delete;

  // False when booting failed (connect.cfg unreadable, a service unresolved, no cube for kBall,
  // another link alive); error() says why in one line. A link that is not ok does nothing.
  bool ok() const;
  const std::string& error() const;

  // One 1 ms physics step of the closed loop.
  void step();
  // Steps until the simulated time reaches end_us.
  void run_until(std::int64_t end_us);

  const Simulator& simulator() const;
  // The newest rendered frame (OPEN-R H layer) and its ground truth; frame_rendered() tells
  // whether the last step rendered one.
  const std::uint8_t* last_frame() const;
  const GroundTruth& last_truth() const;
  bool frame_rendered() const;

  LinkStats stats() const;
  const std::vector<AppliedCommand>& commands() const;
  std::uint64_t command_digest() const;
  // The current head target and walk velocity the robot is given.
  const MotionRequest& request() const;

  // The consumer behind the binding (null unless it is that kind).
  const behaviour::BallChaser* ball_chaser() const;
  const hal::demo::BrightnessSeeker* brightness_seeker() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace aibo::sim

#endif
