// A small real FrameConsumer: turns the head towards the brighter half of the image.
//
// Per frame it sums Y over the image pixels (the tag bytes of the last row excluded) of the left
// and the right half, and pans by kPanGainUradPerLevel micro-radians per grey level of difference
// between the two halves' means, at most kMaxPanStepUrad per frame; tilt and nod stay where the
// sensors say they are. Image left is the robot's left, and positive pan turns the head left
// (counter-clockwise seen from above), so a brighter left half gives a positive step.
// It exists to drive the OPEN-R binding and the simulator backend end to end until the vision
// pipeline (issue 4) implements FrameConsumer. Scaling: sums fit 32 bits (208*160*255 < 2^24);
// means are truncated. Memory: 12 bytes of state.
#ifndef AIBO_HAL_DEMO_BRIGHTNESS_SEEKER_H
#define AIBO_HAL_DEMO_BRIGHTNESS_SEEKER_H

#include <cstdint>

#include "hal/frame_consumer.h"

namespace aibo::hal::demo {

inline constexpr std::int32_t kPanGainUradPerLevel = 2000;  // 1 level ~ 0.11 deg
inline constexpr std::int32_t kMaxPanStepUrad = 50000;      // ~2.9 deg per frame, ~86 deg/s

class BrightnessSeeker final : public FrameConsumer {
 public:
  constexpr BrightnessSeeker() = default;
  MotionCommand on_frame(const FrameView& frame, const FrameStamp& stamp,
                         const SensorSnapshot& sensors) override;
  // Of the last frame: mean Y of all image pixels, of the left and of the right half.
  std::int32_t mean_y() const { return mean_y_; }
  std::int32_t mean_left_y() const { return mean_left_y_; }
  std::int32_t mean_right_y() const { return mean_right_y_; }

 private:
  std::int32_t mean_y_ = 0;
  std::int32_t mean_left_y_ = 0;
  std::int32_t mean_right_y_ = 0;
};

}  // namespace aibo::hal::demo

#endif
