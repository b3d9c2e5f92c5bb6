// The per-frame vision consumer: from what the HAL hands the firmware for one camera frame
// (hal::FrameView, FrameStamp, SensorSnapshot) to the frame's vision result (paper III).
//
// Per frame: body tilt and roll from the snapshot's accelerometer (body_attitude.h), the camera
// pose from them and the head's tilt, pan and nod joints (vision::CameraPose, camera_geometry.h),
// then vision::process_frame() with the parameters of a RobotFieldConfig (robot_config.h).
// Outcomes: a refused frame (empty view, wrong size or type, no cube) leaves an empty result with
// the reason in its status and counts in frames_refused(). A bad accelerometer reading (see
// AttitudeStatus) is not used: the pose keeps the last good attitude (level before the first
// one), attitude_rejected() counts it and last_attitude_status() says why. The head angles are
// used as the snapshot gives them (the HAL has clamped them into the joint limits already).
// Memory: the vision workspace and result (~168 KB) are members, so the object must live in static
// storage or the host's heap, never on a stack. No heap of its own; no floating point.
#ifndef AIBO_FIRMWARE_BEHAVIOUR_VISION_CONSUMER_H
#define AIBO_FIRMWARE_BEHAVIOUR_VISION_CONSUMER_H

#include <cstdint>

#include "firmware/behaviour/body_attitude.h"
#include "firmware/behaviour/robot_config.h"
#include "firmware/vision/vision_frame.h"
#include "hal/camera.h"
#include "hal/frame_view.h"
#include "hal/sensors.h"

namespace aibo::behaviour {

class VisionConsumer {
 public:
  // `cube` must outlive the consumer (the robot loads it from the memory stick; the simulator
  // trains it from ground truth); a null cube refuses every frame with kBadParams. A config that
  // apply_config() refuses leaves the vision defaults and is reported by config_ok().
  explicit VisionConsumer(const vision::DefaultCube* cube,
                          const RobotFieldConfig& config = kSimLabConfig);
  VisionConsumer(const VisionConsumer&) = delete;
  VisionConsumer& operator=(const VisionConsumer&) = delete;

  // A map loaded later (the robot reads it from the memory stick at its first frame).
  void set_cube(const vision::DefaultCube* cube) { cube_ = cube; }
  // Whether the frames that follow are taken while the robot walks (VisionParams::walking: the
  // line detector's walking rules): the behaviour sets it from the motion it commands.
  void set_walking(bool walking) { params_.walking = walking; }
  bool walking() const { return params_.walking; }

  vision::FrameStatus process(const hal::FrameView& frame, const hal::FrameStamp& stamp,
                              const hal::SensorSnapshot& sensors);

  const vision::FrameResult& result() const { return result_; }
  const vision::CameraPose& pose() const { return pose_; }  // of the last frame
  const hal::FrameStamp& stamp() const { return stamp_; }  // of the last frame
  const hal::SensorSnapshot& sensors() const { return sensors_; }  // of the last frame
  AttitudeStatus last_attitude_status() const { return last_attitude_status_; }
  bool config_ok() const { return config_ok_; }
  std::uint32_t frames() const { return frames_; }
  std::uint32_t frames_refused() const { return frames_refused_; }
  std::uint32_t attitude_rejected() const { return attitude_rejected_; }
  const vision::VisionParams& params() const { return params_; }
  vision::VisionParams& params() { return params_; }

 private:
  const vision::DefaultCube* cube_;
  vision::VisionParams params_;
  vision::VisionWorkspace ws_;
  vision::FrameResult result_;
  vision::CameraPose pose_;
  hal::FrameStamp stamp_;
  hal::SensorSnapshot sensors_;
  std::int32_t body_tilt_urad_;  // last good attitude
  std::int32_t body_roll_urad_;
  AttitudeStatus last_attitude_status_;
  bool config_ok_;
  std::uint32_t frames_;
  std::uint32_t frames_refused_;
  std::uint32_t attitude_rejected_;
};

}  // namespace aibo::behaviour

#endif
