#include "hal/demo/brightness_seeker.h"

namespace aibo::hal::demo {

MotionCommand BrightnessSeeker::on_frame(const FrameView& frame, const FrameStamp&,
                                         const SensorSnapshot& sensors) {
  MotionCommand cmd{};
  if (!frame.valid()) return cmd;
  const int w = frame.width();
  const int half = w / 2;
  std::uint32_t sum[2] = {0, 0};
  std::uint32_t count[2] = {0, 0};
  for (int y = 0; y < frame.height(); ++y) {
    const std::uint8_t* row = frame.y_row(y);
    for (int x = 0; x < w; ++x) {
      if (!FrameView::is_image_pixel(x, y)) continue;
      const int side = x < half ? 0 : 1;
      sum[side] += row[x];
      ++count[side];
    }
  }
  mean_left_y_ = static_cast<std::int32_t>(sum[0] / count[0]);
  mean_right_y_ = static_cast<std::int32_t>(sum[1] / count[1]);
  mean_y_ = static_cast<std::int32_t>((sum[0] + sum[1]) / (count[0] + count[1]));
  std::int32_t step = (mean_left_y_ - mean_right_y_) * kPanGainUradPerLevel;
  step = detail::clamp_i32(step, -kMaxPanStepUrad, kMaxPanStepUrad);
  cmd.flags = kHasHead;
  cmd.head = sensors.head;
  // Pan is within +-1.6e6 and the step within +-5e4: no overflow; the HAL clamps to the limit.
  cmd.head.pan_urad = sensors.head.pan_urad + step;
  return cmd;
}

}  // namespace aibo::hal::demo
