// Zero-copy, bounds-checked view of one OPEN-R camera frame (the 208x160 H layer): Y, Cb, Cr.
//
// The camera's buffer stays where OPEN-R (or the simulator) put it; the view holds a pointer and
// the geometry it checked once in make(). Layout (openr_image_layout.h): rows of 6*w bytes, Y at
// +0, Cr at +w, Cb at +2w. Accessors are named in this project's channel order Y, Cb, Cr, so the
// "Cr comes before Cb in memory" fact lives only here (the chroma-order trap).
// A frame whose data type, layer, width/height or stride differ from the H layer, or whose buffer
// is shorter than stride*height, is rejected with a status and the output view stays empty; an
// empty view returns null rows and kOutOfRange pixels, so nothing reads outside the buffer.
// The last row's first kTagPixels pixels carry tag bytes (frame counter, CDT frequencies), not
// image data; frame_counter() and cdt_frequency() read them.
// Memory: a pointer and two integers; no ownership (the view is valid while the buffer is).
#ifndef AIBO_HAL_FRAME_VIEW_H
#define AIBO_HAL_FRAME_VIEW_H

#include <cstddef>
#include <cstdint>

#include "hal/openr_image_layout.h"
#include "hal/status.h"

namespace aibo::hal {

// What the producer says about a buffer (OFbkImageInfo on the robot, the renderer in simulation).
struct FrameGeometry {
  std::uint32_t data_type;
  openr::Layer layer;
  std::int32_t width;
  std::int32_t height;
  std::int32_t row_stride_bytes;
};

constexpr FrameGeometry openr_high_layer_geometry() {
  return FrameGeometry{openr::kDataTypeYCrCbHpf, openr::Layer::kHigh, openr::kWidth,
                       openr::kHeight, openr::kRowStride};
}

struct YCbCr {
  std::uint8_t y;
  std::uint8_t cb;
  std::uint8_t cr;
};

class FrameView {
 public:
  constexpr FrameView() = default;

  // Checks in the order type, layer, size, stride, buffer length; the first failure is returned.
  static Status make(const std::uint8_t* data, std::size_t bytes, const FrameGeometry& g,
                     FrameView* out) {
    if (out == nullptr) return Status::kNullArgument;
    *out = FrameView();
    if (data == nullptr) return Status::kNullArgument;
    if (g.data_type != openr::kDataTypeYCrCbHpf) return Status::kBadType;
    if (g.layer != openr::Layer::kHigh) return Status::kBadLayer;
    if (g.width != openr::kWidth || g.height != openr::kHeight) return Status::kBadSize;
    if (g.row_stride_bytes != openr::kRowStride) return Status::kBadStride;
    if (bytes < static_cast<std::size_t>(openr::kFrameBytes)) return Status::kBufferTooSmall;
    out->data_ = data;
    return Status::kOk;
  }

  constexpr bool valid() const { return data_ != nullptr; }
  constexpr int width() const { return valid() ? openr::kWidth : 0; }
  constexpr int height() const { return valid() ? openr::kHeight : 0; }
  // Raw buffer start (for a digest or a copy of the whole layer); null when empty.
  constexpr const std::uint8_t* data() const { return data_; }

  // One band's row, width() bytes; null for an empty view or a row outside 0..height()-1.
  const std::uint8_t* y_row(int row) const { return band_row(row, openr::kYOffset); }
  const std::uint8_t* cb_row(int row) const { return band_row(row, openr::kCbOffset); }
  const std::uint8_t* cr_row(int row) const { return band_row(row, openr::kCrOffset); }

  Status pixel(int x, int y, YCbCr* out) const {
    if (out == nullptr) return Status::kNullArgument;
    if (!valid() || x < 0 || y < 0 || x >= openr::kWidth || y >= openr::kHeight) {
      return Status::kOutOfRange;
    }
    const std::uint8_t* row = data_ + static_cast<std::ptrdiff_t>(y) * openr::kRowStride;
    out->y = row[openr::kYOffset + x];
    out->cb = row[openr::kCbOffset + x];
    out->cr = row[openr::kCrOffset + x];
    return Status::kOk;
  }

  // True where the pixel is image data (false in the tag bytes of the last row, and outside).
  static constexpr bool is_image_pixel(int x, int y) {
    if (x < 0 || y < 0 || x >= openr::kWidth || y >= openr::kHeight) return false;
    return !(y == openr::kTagRow && x < openr::kTagPixels);
  }

  // Camera frame counter from the tag row (16 bits, little-endian, wraps); 0 for an empty view.
  std::uint16_t frame_counter() const {
    const std::uint8_t* tag = tag_row();
    if (tag == nullptr) return 0;
    return static_cast<std::uint16_t>(tag[openr::kFrameCounterByte] |
                                      (tag[openr::kFrameCounterByte + 1] << 8));
  }

  static constexpr int kCdtChannels = 8;  // bytes 4-11 of the tag row, one per CDT channel
  // Pixel count the colour-detection hardware reported for a channel; 0 when out of range.
  std::uint8_t cdt_frequency(int channel) const {
    const std::uint8_t* tag = tag_row();
    if (tag == nullptr || channel < 0 || channel >= kCdtChannels) return 0;
    return tag[openr::kCdtFrequencyByte + channel];
  }

 private:
  const std::uint8_t* band_row(int row, int band_offset) const {
    if (!valid() || row < 0 || row >= openr::kHeight) return nullptr;
    return data_ + static_cast<std::ptrdiff_t>(row) * openr::kRowStride + band_offset;
  }
  const std::uint8_t* tag_row() const { return y_row(openr::kTagRow); }

  const std::uint8_t* data_ = nullptr;
};

}  // namespace aibo::hal

#endif
