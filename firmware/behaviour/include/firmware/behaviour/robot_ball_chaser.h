// The robot's default firmware entry (hal/ers7/default_frame_consumer.cpp): the BallChaser with
// its colour cube loaded from the robot's storage (the memory stick) through vision::CubeStore.
//
// The cube is loaded once, at the first camera frame (not during static initialisation, which
// must not touch another object file's statics; the storage is reached through a function given
// at construction). The file is CUBE<bank>.BIN (cube_store.h), fully verified before use. If the
// load fails, the reason stays in load_result() and the chaser runs without a map: every frame is
// refused, so it never sees a ball and keeps searching (the head sweeps, the body turns), which is
// visibly "no map" on the robot. The memory stick does not change while the robot runs, so there
// is no retry. Body height and object sizes are kSimLabConfig (robot_config.h).
// Memory: two cubes (active and staging, 2 x 128 KB for the default 32x64x64 cube), the file
// buffer (cube_file_capacity_bytes, 131,096 bytes) and the chaser (~168 KB): about 560 KB, so the
// object is file-static (bss), never on a stack. No heap.
#ifndef AIBO_FIRMWARE_BEHAVIOUR_ROBOT_BALL_CHASER_H
#define AIBO_FIRMWARE_BEHAVIOUR_ROBOT_BALL_CHASER_H

#include <cstdint>

#include "firmware/behaviour/ball_chaser.h"
#include "firmware/vision/cube_store.h"
#include "hal/frame_consumer.h"
#include "hal/storage.h"

namespace aibo::behaviour {

// Returns the storage to load from; called at the first frame only.
using StorageGetter = hal::Storage& (*)();

class RobotBallChaser final : public hal::FrameConsumer {
 public:
  explicit RobotBallChaser(StorageGetter storage, int cube_bank = 0,
                           const RobotFieldConfig& config = kSimLabConfig);

  hal::MotionCommand on_frame(const hal::FrameView& frame, const hal::FrameStamp& stamp,
                              const hal::SensorSnapshot& sensors) override;

  bool load_attempted() const { return load_attempted_; }
  bool cube_loaded() const { return load_attempted_ && load_.ok(); }
  // kBadSetup until the first frame (and when no storage getter was given).
  const vision::CubeStoreResult& load_result() const { return load_; }
  const BallChaser& chaser() const { return chaser_; }

 private:
  StorageGetter storage_;
  int bank_;
  bool load_attempted_;
  vision::CubeStoreResult load_;
  vision::DefaultCube cubes_[2];
  std::uint8_t buffer_[vision::cube_file_capacity_bytes<vision::DefaultCube>()];
  BallChaser chaser_;
};

}  // namespace aibo::behaviour

#endif
