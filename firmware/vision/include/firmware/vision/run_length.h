// Run-length encoding of the label image, row by row (paper III-A): (x, y, length, label) for every
// maximal strip of one label, for the labels in a mask (by default the object colours; the paper
// leaves green and white to the line detector). Measured on the real frames (docs/vision.md):
// encoding every label costs about the same here but doubles the region pass, and region results
// for the object colours are identical either way, so the object colours are the default.
//
// Capacity: kMaxRuns. The five real ERS-7 frames of ../shared (Tekkotsu, segmented through the
// imported 7general.tm) give 946..5,354 object-colour runs and at most 6,983 runs over all labels
// (bench/vision/vision_cube_report); 8,192 (64 KB) holds every one of them even with green and
// white encoded. A 208x160 checkerboard would need 33,280: when the pool fills, the row being
// encoded is dropped whole, `truncated` is set and `rows_complete` says how many rows are
// encoded, so every run present is correct and the list stays usable.
// Memory: RunList is 65,536 + 324 bytes + a few.
#ifndef AIBO_FIRMWARE_VISION_RUN_LENGTH_H
#define AIBO_FIRMWARE_VISION_RUN_LENGTH_H

#include <cstdint>

#include "firmware/vision/colour_cube.h"
#include "firmware/vision/frame_view.h"

namespace aibo::vision {

inline constexpr int kMaxRuns = 8192;
inline constexpr std::uint16_t kNoRegion = 0xffff;

struct Run {
  std::uint16_t parent;  // union-find parent (region formation); itself after encoding
  std::uint16_t region;  // region index after region formation, kNoRegion before or if dropped
  std::uint8_t x;        // first pixel
  std::uint8_t y;        // row
  std::uint8_t length;   // pixels, 1..208
  std::uint8_t label;    // Label
};

struct RunList {
  Run runs[kMaxRuns];
  std::uint16_t row_start[kMaxHeight + 1];  // runs of row y: [row_start[y], row_start[y+1])
  std::uint16_t count;
  std::int16_t rows;           // image height
  std::int16_t rows_complete;  // rows fully encoded (== rows unless truncated)
  bool truncated;
};

void encode_runs(const LabelImage& img, LabelMask mask, RunList& out);

// Segmentation and encoding fused in one pass over the frame (the label image is still written,
// for the line detector). Produces exactly what segment_frame() + encode_runs() produce.
template <typename Cube>
void segment_and_encode(const YCbCrFrame& f, const Cube& cube, LabelMask mask, LabelImage& img,
                        RunList& out);

namespace run_detail {
// Appends the runs of one labelled row; false when the pool cannot hold them (nothing appended).
bool encode_row(const std::uint8_t* labels, std::int32_t width, std::int32_t row, LabelMask mask,
                RunList& out);
void begin(RunList& out, std::int32_t rows);
void finish(RunList& out, std::int32_t rows_done);
}  // namespace run_detail

template <typename Cube>
void segment_and_encode(const YCbCrFrame& f, const Cube& cube, LabelMask mask, LabelImage& img,
                        RunList& out) {
  img.width = static_cast<std::int16_t>(f.width);
  img.height = static_cast<std::int16_t>(f.height);
  run_detail::begin(out, f.height);
  std::int32_t done = 0;
  bool full = false;
  for (std::int32_t row = 0; row < f.height; ++row) {
    const std::size_t off = static_cast<std::size_t>(row) * static_cast<std::size_t>(f.row_stride);
    const std::uint8_t* y = f.y + off;
    const std::uint8_t* cb = f.cb + off;
    const std::uint8_t* cr = f.cr + off;
    std::uint8_t* o = img.px[row];
    for (std::int32_t x = 0; x < f.width; ++x) o[x] = label_index(cube.lookup(y[x], cb[x], cr[x]));
    if (f.tag_row && row == f.height - 1) {
      const std::int32_t n = f.width < hal::openr::kTagPixels ? f.width : hal::openr::kTagPixels;
      for (std::int32_t x = 0; x < n; ++x) o[x] = label_index(Label::kUnknown);
    }
    if (!full) {
      if (run_detail::encode_row(o, f.width, row, mask, out)) {
        done = row + 1;
      } else {
        full = true;
      }
    }
  }
  run_detail::finish(out, done);
}

}  // namespace aibo::vision

#endif
