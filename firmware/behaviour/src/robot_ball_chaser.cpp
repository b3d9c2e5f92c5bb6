#include "firmware/behaviour/robot_ball_chaser.h"

namespace aibo::behaviour {

RobotBallChaser::RobotBallChaser(StorageGetter storage, int cube_bank,
                                 const RobotFieldConfig& config)
    : storage_(storage), bank_(cube_bank), load_attempted_(false),
      load_(vision::cube_store_detail::make_result(vision::CubeStoreStatus::kBadSetup,
                                                   hal::Status::kOk, vision::CubeIoStatus::kOk, 0)),
      cubes_(), buffer_(), chaser_(nullptr, config) {}

hal::MotionCommand RobotBallChaser::on_frame(const hal::FrameView& frame,
                                             const hal::FrameStamp& stamp,
                                             const hal::SensorSnapshot& sensors) {
  if (!load_attempted_) {
    load_attempted_ = true;
    if (storage_ != nullptr) {
      vision::CubeStore<vision::DefaultCube> store(storage_(), cubes_[0], cubes_[1], buffer_,
                                                   sizeof(buffer_));
      load_ = store.load_bank(bank_);
      if (load_.ok()) chaser_.set_cube(&store.active());
    }
  }
  return chaser_.on_frame(frame, stamp, sensors);
}

}  // namespace aibo::behaviour
