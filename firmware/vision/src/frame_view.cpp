#include "firmware/vision/frame_view.h"

namespace aibo::vision {

const char* frame_status_name(FrameStatus s) {
  switch (s) {
    case FrameStatus::kOk:
      return "ok";
    case FrameStatus::kNullFrame:
      return "null frame";
    case FrameStatus::kWrongType:
      return "wrong data type (not YCrCb_HPF)";
    case FrameStatus::kWrongSize:
      return "byte count does not match the dimensions";
    case FrameStatus::kWrongDimensions:
      return "dimensions zero or above 208x160";
    case FrameStatus::kBadParams:
      return "pipeline parameters out of range";
  }
  return "unknown status";
}

FrameStatus openr_frame_view(const std::uint8_t* data, std::size_t bytes, std::uint32_t data_type,
                             std::int32_t width, std::int32_t height, YCbCrFrame* out) {
  if (data == nullptr || out == nullptr) return FrameStatus::kNullFrame;
  if (data_type != hal::openr::kDataTypeYCrCbHpf) return FrameStatus::kWrongType;
  if (width <= 0 || height <= 0 || width > kMaxWidth || height > kMaxHeight)
    return FrameStatus::kWrongDimensions;
  const std::size_t stride =
      static_cast<std::size_t>(hal::openr::kBandsPerRow) * static_cast<std::size_t>(width);
  if (bytes != stride * static_cast<std::size_t>(height)) return FrameStatus::kWrongSize;
  out->y = data + static_cast<std::size_t>(static_cast<int>(hal::openr::Band::kY)) * width;
  out->cr = data + static_cast<std::size_t>(static_cast<int>(hal::openr::Band::kCr)) * width;
  out->cb = data + static_cast<std::size_t>(static_cast<int>(hal::openr::Band::kCb)) * width;
  out->width = width;
  out->height = height;
  out->row_stride = static_cast<std::int32_t>(stride);
  out->tag_row = true;
  return FrameStatus::kOk;
}

FrameStatus frame_from_hal(const hal::FrameView& view, YCbCrFrame* out) {
  if (out == nullptr || !view.valid()) return FrameStatus::kNullFrame;
  out->y = view.y_row(0);
  out->cb = view.cb_row(0);
  out->cr = view.cr_row(0);
  out->width = view.width();
  out->height = view.height();
  out->row_stride = hal::openr::kRowStride;
  out->tag_row = true;
  return FrameStatus::kOk;
}

}  // namespace aibo::vision
