// Camera frame input: the newest camera frame as a checked, zero-copy FrameView.
//
// The robot pushes frames (the OPEN-R image observer), the simulator hands over buffers it
// rendered; both backends keep only the newest frame and give it to the firmware once.
// Timestamps are microseconds of the HAL clock at arrival; frame_number is the producer's count
// (OFbkImageInfo::frameNumber on the robot). The view stays valid until the backend receives the
// next frame (robot: until the image notification returns). Memory: no buffers of its own.
#ifndef AIBO_HAL_CAMERA_H
#define AIBO_HAL_CAMERA_H

#include <cstdint>

#include "firmware/runtime/fatal.h"
#include "hal/frame_view.h"
#include "hal/status.h"

namespace aibo::hal {

struct FrameStamp {
  std::uint64_t timestamp_us;
  std::uint32_t frame_number;
};
AIBO_ERS7_SIZE(FrameStamp, 16);

class Camera {
 public:
  Camera(const Camera&) = delete;
  Camera& operator=(const Camera&) = delete;
  // The newest frame not yet read: kOk with a valid view, or kNotReady (view left empty).
  virtual Status read_frame(FrameView* view, FrameStamp* stamp) = 0;

 protected:
  constexpr Camera() = default;
  ~Camera() = default;
};

}  // namespace aibo::hal

#endif
