// The whole HAL as the firmware sees it: one reference per interface, filled by a backend
// (hal/ers7 on the robot, hal/sim in the simulator) from its file-static driver objects.
// Firmware takes a `const Hal&` and never learns which backend is behind it. Memory: six
// references.
#ifndef AIBO_HAL_HAL_H
#define AIBO_HAL_HAL_H

#include "hal/camera.h"
#include "hal/clock.h"
#include "hal/frame_consumer.h"
#include "hal/log_sink.h"
#include "hal/motion.h"
#include "hal/sensors.h"
#include "hal/storage.h"

namespace aibo::hal {

struct Hal {
  Camera& camera;
  SensorInput& sensors;
  MotionOutput& motion;
  Clock& clock;
  Storage& storage;
  LogSink& log;
};

}  // namespace aibo::hal

#endif
