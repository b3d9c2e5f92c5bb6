// A checked view of one camera frame's Y, Cb and Cr planes (OPEN-R layout), and the label image.
//
// The OPEN-R H layer interleaves the bands per row: Y at +0, Cr at +w, Cb at +2w, row stride 6w
// (hal/openr_image_layout.h). openr_frame_view() refuses a frame of the wrong data type, a size
// that does not match its dimensions, or dimensions larger than the 208x160 the pools are sized
// for. The first kTagPixels of the last row hold tag bytes and are labelled unknown.
// Memory: LabelImage is 33,284 bytes (one byte per pixel at 208x160).
#ifndef AIBO_FIRMWARE_VISION_FRAME_VIEW_H
#define AIBO_FIRMWARE_VISION_FRAME_VIEW_H

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "firmware/vision/colour_label.h"
#include "hal/frame_view.h"
#include "hal/openr_image_layout.h"

namespace aibo::vision {

// The largest frame: the ERS-7's 208x160 layer. Every pool below is sized for it.
inline constexpr int kMaxWidth = hal::openr::kWidth;
inline constexpr int kMaxHeight = hal::openr::kHeight;

enum class FrameStatus : std::uint8_t {
  kOk = 0,
  kNullFrame = 1,
  kWrongType = 2,        // not odataFBK_YCrCb_HPF
  kWrongSize = 3,        // byte count does not match 6 * width * height
  kWrongDimensions = 4,  // zero, or larger than 208x160
  kBadParams = 5,        // pipeline parameters out of range (vision_frame.h)
};

const char* frame_status_name(FrameStatus s);

struct YCbCrFrame {
  const std::uint8_t* y;
  const std::uint8_t* cb;
  const std::uint8_t* cr;
  std::int32_t width;
  std::int32_t height;
  std::int32_t row_stride;  // bytes from one row of a plane to the next
  bool tag_row;             // last row's first kTagPixels pixels are tag bytes, not image
};

FrameStatus openr_frame_view(const std::uint8_t* data, std::size_t bytes, std::uint32_t data_type,
                             std::int32_t width, std::int32_t height, YCbCrFrame* out);

// The same view from the HAL's checked frame (hal/frame_view.h: H layer only); kNullFrame for an
// empty HAL view.
FrameStatus frame_from_hal(const hal::FrameView& view, YCbCrFrame* out);

struct LabelImage {
  std::uint8_t px[kMaxHeight][kMaxWidth];  // Label values
  std::int16_t width;
  std::int16_t height;
  Label at(std::int32_t x, std::int32_t y) const { return static_cast<Label>(px[y][x]); }
};

}  // namespace aibo::vision

#endif
