// Colour segmentation: every pixel of a frame through the colour cube (paper III-A).
//
// One table lookup per pixel, row by row (the planes are read in order, so the frame streams
// through the cache once). The tag pixels of the last row become kUnknown. Memory: writes the
// caller's LabelImage; none of its own. Templated on the cube format (colour_cube.h).
#ifndef AIBO_FIRMWARE_VISION_SEGMENTATION_H
#define AIBO_FIRMWARE_VISION_SEGMENTATION_H

#include <cstdint>

#include "firmware/vision/colour_cube.h"
#include "firmware/vision/frame_view.h"

namespace aibo::vision {

// The frame must come from openr_frame_view() (or be as checked).
template <typename Cube>
void segment_frame(const YCbCrFrame& f, const Cube& cube, LabelImage& out) {
  out.width = static_cast<std::int16_t>(f.width);
  out.height = static_cast<std::int16_t>(f.height);
  for (std::int32_t row = 0; row < f.height; ++row) {
    const std::size_t off = static_cast<std::size_t>(row) * static_cast<std::size_t>(f.row_stride);
    const std::uint8_t* y = f.y + off;
    const std::uint8_t* cb = f.cb + off;
    const std::uint8_t* cr = f.cr + off;
    std::uint8_t* o = out.px[row];
    for (std::int32_t x = 0; x < f.width; ++x) o[x] = label_index(cube.lookup(y[x], cb[x], cr[x]));
  }
  if (f.tag_row) {
    const std::int32_t n = f.width < hal::openr::kTagPixels ? f.width : hal::openr::kTagPixels;
    for (std::int32_t x = 0; x < n; ++x) out.px[f.height - 1][x] = label_index(Label::kUnknown);
  }
}

}  // namespace aibo::vision

#endif
