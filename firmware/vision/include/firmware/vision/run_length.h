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
// for the line detector): runs are detected in the lookup loop itself. Produces exactly what
// segment_frame() + encode_runs() produce (tested, including pool overflow).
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

namespace run_detail {

// One row: look every pixel up, write its label and, while `encode` holds, detect the runs in the
// same loop (the previous label stays in a register; no second pass over the row). kOpenRWidth > 0
// means the bands sit at the OPEN-R offsets from the Y row (Cr at +w, Cb at +2w) with w known at
// compile time, so one pointer with constant displacements reads all three. Returns false when
// the run pool could not hold the row (its runs are then withdrawn, so rows stay whole).
// The per-pixel loop must be inlined into its caller so the non-template entry point below holds
// all of it (one function to profile; issue 5's stage map names functions).
#if defined(__GNUC__)
#define AIBO_VISION_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define AIBO_VISION_ALWAYS_INLINE inline
#endif

template <int kOpenRWidth, typename Cube>
AIBO_VISION_ALWAYS_INLINE bool segment_encode_row(const std::uint8_t* y, const std::uint8_t* cb,
                                                  const std::uint8_t* cr, std::int32_t width,
                                                  const Cube& cube, std::uint8_t* o,
                                                  std::int32_t row, LabelMask mask, bool encode,
                                                  RunList& out) {
  auto label_at = [&](std::int32_t x) {
    if constexpr (kOpenRWidth > 0) {
      return label_index(cube.lookup(y[x], y[x + 2 * kOpenRWidth], y[x + kOpenRWidth]));
    } else {
      return label_index(cube.lookup(y[x], cb[x], cr[x]));
    }
  };
  if (!encode) {
    for (std::int32_t x = 0; x < width; ++x) o[x] = label_at(x);
    return true;
  }
  const std::uint32_t first = out.count;
  std::uint32_t n = first;
  bool ok = true;
  auto emit = [&](std::uint8_t l, std::int32_t start, std::int32_t end) {
    if (l >= kLabelCount || ((mask >> l) & 1u) == 0) return;
    if (n >= static_cast<std::uint32_t>(kMaxRuns)) {
      ok = false;
      return;
    }
    Run& r = out.runs[n++];
    r.parent = static_cast<std::uint16_t>(n - 1);
    r.region = kNoRegion;
    r.x = static_cast<std::uint8_t>(start);
    r.y = static_cast<std::uint8_t>(row);
    r.length = static_cast<std::uint8_t>(end - start);
    r.label = l;
  };
  std::uint8_t prev = label_at(0);
  o[0] = prev;
  std::int32_t start = 0;
  for (std::int32_t x = 1; x < width; ++x) {
    const std::uint8_t l = label_at(x);
    o[x] = l;
    if (l != prev) {
      emit(prev, start, x);
      start = x;
      prev = l;
    }
  }
  emit(prev, start, width);
  if (!ok) {
    out.count = static_cast<std::uint16_t>(first);
    return false;
  }
  out.row_start[row] = static_cast<std::uint16_t>(first);
  out.count = static_cast<std::uint16_t>(n);
  return true;
}

template <typename Cube>
AIBO_VISION_ALWAYS_INLINE void segment_and_encode_impl(const YCbCrFrame& f, const Cube& cube,
                                                       LabelMask mask, LabelImage& img,
                                                       RunList& out) {
  img.width = static_cast<std::int16_t>(f.width);
  img.height = static_cast<std::int16_t>(f.height);
  run_detail::begin(out, f.height);
  std::int32_t done = 0;
  bool full = false;
  constexpr std::int32_t kW = hal::openr::kWidth;
  const bool openr_h = f.width == kW && f.cr == f.y + kW && f.cb == f.y + 2 * kW;
  for (std::int32_t row = 0; row < f.height; ++row) {
    const std::size_t off = static_cast<std::size_t>(row) * static_cast<std::size_t>(f.row_stride);
    const std::uint8_t* y = f.y + off;
    const std::uint8_t* cb = f.cb + off;
    const std::uint8_t* cr = f.cr + off;
    std::uint8_t* o = img.px[row];
    const bool tag = f.tag_row && row == f.height - 1;
    // The tag row is labelled first and encoded after its tag pixels are cleared.
    const bool encode_now = !full && !tag;
    const bool ok = openr_h ? run_detail::segment_encode_row<kW>(y, cb, cr, f.width, cube, o, row,
                                                                 mask, encode_now, out)
                            : run_detail::segment_encode_row<0>(y, cb, cr, f.width, cube, o, row,
                                                                mask, encode_now, out);
    if (tag) {
      const std::int32_t n = f.width < hal::openr::kTagPixels ? f.width : hal::openr::kTagPixels;
      for (std::int32_t x = 0; x < n; ++x) o[x] = label_index(Label::kUnknown);
    }
    if (full) continue;
    if (tag ? run_detail::encode_row(o, f.width, row, mask, out) : ok) {
      done = row + 1;
    } else {
      full = true;
    }
  }
  run_detail::finish(out, done);
}

}  // namespace run_detail

template <typename Cube>
void segment_and_encode(const YCbCrFrame& f, const Cube& cube, LabelMask mask, LabelImage& img,
                        RunList& out) {
  run_detail::segment_and_encode_impl(f, cube, mask, img, out);
}

// The default cube's pass, compiled once in run_length.cpp (what process_frame() calls).
void segment_and_encode(const YCbCrFrame& f, const DefaultCube& cube, LabelMask mask,
                        LabelImage& img, RunList& out);

}  // namespace aibo::vision

#endif
