#include "firmware/vision/run_length.h"

namespace aibo::vision {

namespace run_detail {

void begin(RunList& out, std::int32_t rows) {
  out.count = 0;
  out.rows = static_cast<std::int16_t>(rows);
  out.rows_complete = 0;
  out.truncated = false;
}

void finish(RunList& out, std::int32_t rows_done) {
  out.rows_complete = static_cast<std::int16_t>(rows_done);
  out.truncated = rows_done < out.rows;
  for (std::int32_t y = rows_done; y <= out.rows; ++y) out.row_start[y] = out.count;
}

bool encode_row(const std::uint8_t* labels, std::int32_t width, std::int32_t row, LabelMask mask,
                RunList& out) {
  const std::uint32_t first = out.count;
  std::uint32_t n = first;
  std::int32_t x = 0;
  while (x < width) {
    const std::uint8_t l = labels[x];
    std::int32_t e = x + 1;
    while (e < width && labels[e] == l) ++e;
    if (l < kLabelCount && ((mask >> l) & 1u) != 0) {
      if (n >= static_cast<std::uint32_t>(kMaxRuns)) {
        out.count = static_cast<std::uint16_t>(first);
        return false;
      }
      Run& r = out.runs[n];
      r.parent = static_cast<std::uint16_t>(n);
      r.region = kNoRegion;
      r.x = static_cast<std::uint8_t>(x);
      r.y = static_cast<std::uint8_t>(row);
      r.length = static_cast<std::uint8_t>(e - x);
      r.label = l;
      ++n;
    }
    x = e;
  }
  out.row_start[row] = static_cast<std::uint16_t>(first);
  out.count = static_cast<std::uint16_t>(n);
  return true;
}

}  // namespace run_detail

void segment_and_encode(const YCbCrFrame& f, const DefaultCube& cube, LabelMask mask,
                        LabelImage& img, RunList& out) {
  run_detail::segment_and_encode_impl(f, cube, mask, img, out);
}

void encode_runs(const LabelImage& img, LabelMask mask, RunList& out) {
  run_detail::begin(out, img.height);
  std::int32_t done = 0;
  for (std::int32_t row = 0; row < img.height; ++row) {
    if (!run_detail::encode_row(img.px[row], img.width, row, mask, out)) break;
    done = row + 1;
  }
  run_detail::finish(out, done);
}

}  // namespace aibo::vision
