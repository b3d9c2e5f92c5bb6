// The firmware's entry point: what the OPEN-R binding (and host_sim) calls once per camera frame.
//
// The consumer gets the checked frame and the newest sensor snapshot and returns the motion it
// wants; the caller sanitises and sends it. The vision pipeline implements this later; a consumer
// must not keep the view beyond the call. Memory: none.
#ifndef AIBO_HAL_FRAME_CONSUMER_H
#define AIBO_HAL_FRAME_CONSUMER_H

#include "hal/camera.h"
#include "hal/frame_view.h"
#include "hal/motion.h"
#include "hal/sensors.h"

namespace aibo::hal {

class FrameConsumer {
 public:
  FrameConsumer(const FrameConsumer&) = delete;
  FrameConsumer& operator=(const FrameConsumer&) = delete;
  virtual MotionCommand on_frame(const FrameView& frame, const FrameStamp& stamp,
                                 const SensorSnapshot& sensors) = 0;

 protected:
  constexpr FrameConsumer() = default;
  ~FrameConsumer() = default;
};

}  // namespace aibo::hal

#endif
