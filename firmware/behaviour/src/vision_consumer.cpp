#include "firmware/behaviour/vision_consumer.h"

namespace aibo::behaviour {
namespace {

// Saturating: the counters of a robot running for days must not wrap back to small numbers.
void count(std::uint32_t* c) {
  if (*c != UINT32_MAX) ++*c;
}

}  // namespace

VisionConsumer::VisionConsumer(const vision::DefaultCube* cube, const RobotFieldConfig& config)
    : cube_(cube), params_(), ws_(), result_(), pose_(), stamp_(), sensors_(), body_tilt_urad_(0),
      body_roll_urad_(0), last_attitude_status_(AttitudeStatus::kNoGravity),
      config_ok_(apply_config(config, &params_)), frames_(0), frames_refused_(0),
      attitude_rejected_(0) {}

vision::FrameStatus VisionConsumer::process(const hal::FrameView& frame,
                                            const hal::FrameStamp& stamp,
                                            const hal::SensorSnapshot& sensors) {
  count(&frames_);
  stamp_ = stamp;
  sensors_ = sensors;
  const BodyAttitude a = attitude_from_accel(sensors.body_accel);
  last_attitude_status_ = a.status;
  if (a.status == AttitudeStatus::kOk) {
    body_tilt_urad_ = a.tilt_urad;
    body_roll_urad_ = a.roll_urad;
  } else {
    count(&attitude_rejected_);
  }
  pose_ = vision::CameraPose{sensors.head.tilt_urad, sensors.head.pan_urad, sensors.head.nod_urad,
                             body_tilt_urad_, body_roll_urad_};
  vision::FrameStatus s = vision::FrameStatus::kBadParams;
  if (cube_ != nullptr) {
    s = vision::process_frame(frame, pose_, *cube_, params_, ws_, result_);
  } else {
    result_ = vision::FrameResult{};
    result_.status = s;
  }
  if (s != vision::FrameStatus::kOk) count(&frames_refused_);
  return s;
}

}  // namespace aibo::behaviour
