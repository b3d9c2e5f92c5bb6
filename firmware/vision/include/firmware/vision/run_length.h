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
#define AIBO_VISION_LAMBDA_INLINE __attribute__((always_inline))
#else
#define AIBO_VISION_ALWAYS_INLINE inline
#define AIBO_VISION_LAMBDA_INLINE
#endif

// Appends the run [start, end) of label l on `row` when l is one of the mask's labels; false when
// the pool is full (the run is dropped). Shared by the byte and the word paths of the lookup loop,
// and only reached at a label change, so it costs nothing per pixel.
AIBO_VISION_ALWAYS_INLINE bool append_run(RunList& out, std::uint32_t& n, LabelMask mask,
                                          std::uint32_t l, std::int32_t start, std::int32_t end,
                                          std::int32_t row) {
  if (l >= kLabelCount || ((mask >> l) & 1u) == 0) return true;
  if (n >= static_cast<std::uint32_t>(kMaxRuns)) return false;
  Run& r = out.runs[n++];
  r.parent = static_cast<std::uint16_t>(n - 1);
  r.region = kNoRegion;
  r.x = static_cast<std::uint8_t>(start);
  r.y = static_cast<std::uint8_t>(row);
  r.length = static_cast<std::uint8_t>(end - start);
  r.label = static_cast<std::uint8_t>(l);
  return true;
}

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
    if (!append_run(out, n, mask, l, start, end, row)) ok = false;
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

// The word path: the OPEN-R layout (Y, Cr, Cb bands of one row at +0, +w, +2w, rows 6w apart)
// with 4-aligned rows and a dense cube whose Cb and Cr cells fit 16 bits. It reads four pixels of
// each band with one word load and builds the cube indices of two pixels at once in one register
// (their Cb|Cr fields 16 bits apart), so a pixel costs about 12 instructions instead of 20
// (docs/budget.md, "Where the time goes"). Byte lane j of a word is pixel j on a little-endian
// CPU and pixel 3 - j on a big-endian one; both give the same indices (tested on both).
#if defined(__BYTE_ORDER__) && defined(__ORDER_BIG_ENDIAN__) && \
    __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
inline constexpr bool kBigEndian = true;
#else
inline constexpr bool kBigEndian = false;
#endif

template <int S>
constexpr std::uint32_t shift_by(std::uint32_t v) {
  if constexpr (S >= 0) {
    return v << S;
  } else {
    return v >> (-S);
  }
}

template <typename Cube>
inline constexpr bool kWordPathFits = Cube::kPacking != CubePacking::kTwoLevel &&
                                      Cube::kCbBits + Cube::kCrBits <= 16;

template <typename Cube>
struct WordIndex {
  static constexpr int kY = Cube::kYBits, kCb = Cube::kCbBits, kCr = Cube::kCrBits;
  static constexpr std::uint32_t cell_mask(int bits) { return (0xffu << (8 - bits)) & 0xffu; }
  static constexpr std::uint32_t kYEven = cell_mask(kY) * 0x00010001u;
  static constexpr std::uint32_t kCrEven = cell_mask(kCr) * 0x00010001u;
  static constexpr std::uint32_t kCbEven = cell_mask(kCb) * 0x00010001u;
  // A whole index fits 16 bits (e.g. 16 x 64 x 64): the pair registers carry Y too, so a lane is
  // one extract (the Y of two pixels costs 2-3 instructions instead of 6). Otherwise (the 17-bit
  // 32 x 64 x 64) the pair holds Cb|Cr and each lane adds its Y.
  static constexpr bool kPacked = kY + kCb + kCr <= 16;
  static constexpr std::uint32_t kField = (1u << (kPacked ? kY + kCb + kCr : kCb + kCr)) - 1u;
  // Cube index of the pixel in byte lane J (bits 8J..8J+7) of the three band words, given the
  // packed fields of lanes 0 and 2 (`even`) or 1 and 3 (`odd`).
  template <int J>
  static AIBO_VISION_ALWAYS_INLINE std::uint32_t lane(std::uint32_t yw, std::uint32_t even,
                                                      std::uint32_t odd) {
    const std::uint32_t pair = (J & 1) ? odd : even;
    const std::uint32_t field = (J & 2) ? pair >> 16 : pair & kField;
    if constexpr (kPacked) {
      (void)yw;
      return field;
    } else {
      return shift_by<kCb + kCr - (8 - kY) - 8 * J>(yw & (cell_mask(kY) << (8 * J))) | field;
    }
  }
  static AIBO_VISION_ALWAYS_INLINE std::uint32_t even(std::uint32_t yw, std::uint32_t cbw,
                                                      std::uint32_t crw) {
    const std::uint32_t cbcr =
        shift_by<-(8 - kCr)>(crw & kCrEven) | shift_by<kCb + kCr - 8>(cbw & kCbEven);
    if constexpr (kPacked) {
      return cbcr | shift_by<kCb + kCr - (8 - kY)>(yw & kYEven);
    } else {
      (void)yw;
      return cbcr;
    }
  }
  static AIBO_VISION_ALWAYS_INLINE std::uint32_t odd(std::uint32_t yw, std::uint32_t cbw,
                                                     std::uint32_t crw) {
    const std::uint32_t cbcr = shift_by<-(16 - kCr)>(crw & (kCrEven << 8)) |
                               shift_by<kCb + kCr - 16>(cbw & (kCbEven << 8));
    if constexpr (kPacked) {
      return cbcr | shift_by<kCb + kCr - (8 - kY) - 8>(yw & (kYEven << 8));
    } else {
      (void)yw;
      return cbcr;
    }
  }
};

// Where the word path's `pref`s go (docs/budget.md, "Software prefetch"). The RM7000's D-cache has
// two miss slots, and the model holds one for 188 instructions a fill (about 16 pixels of this
// loop), so the next row's lines must be requested at most two per 188 instructions. The loop
// steps 32 pixels (eight quads): each band crosses exactly one line boundary per 32 pixels
// whatever the frame's alignment, and quad `quad` of the step issues that band's `pref` for the
// next row at pixel x + `x` (x = the step's first pixel), on the pointer the band loads use.
// With 16-pixel steps and the three `pref`s together, a row's three first lines (one a band)
// fell in the row's first step and one of them stalled, once a row; spread over 32 pixels none
// does, and half as many `pref`s execute. Chosen with the model's slot rule for every 4-byte
// frame alignment (no stall; at most one line a row left to a demand miss when the row starts
// 20..28 bytes into a line; none at the workloads' 8).
struct WordPrefetch {
  int quad;  // 0..7: the quad of the 32-pixel step that issues it
  int x;     // pixels ahead of the step's first pixel (0..31)
};
inline constexpr WordPrefetch kPrefetchY{0, 0};
inline constexpr WordPrefetch kPrefetchCb{2, 8};
inline constexpr WordPrefetch kPrefetchCr{5, 24};

// One OPEN-R row by the word path, runs detected as in segment_encode_row. `y` and `o` are
// 4-aligned; kW is an odd multiple of 16 (208 = 6 x 32 + 16): the loop runs 32-pixel steps and
// leaves from the middle of the seventh, so the half step needs no code of its own. The `pref`s
// (WordPrefetch) fetch the next row's three bands (one row, ~2,500 cycles, ahead), addressed from
// the pointer the band loads use; so the caller never sends the frame's last row here (its next
// row is past the buffer).
template <int kW, typename Cube>
AIBO_VISION_ALWAYS_INLINE bool segment_encode_row_words(const std::uint8_t* y, const Cube& cube,
                                                        std::uint8_t* o, std::int32_t row,
                                                        LabelMask mask, RunList& out) {
  static_assert(kW % 32 == 16, "32-pixel steps and a last half step");
  using Ix = WordIndex<Cube>;
  constexpr std::int32_t kStride = 6 * kW;
  // `n` once a run did not fit: every later append fails too (n >= kMaxRuns), and one register
  // says both the count and whether the row failed.
  constexpr std::uint32_t kRowFailed = static_cast<std::uint32_t>(kMaxRuns) + 1u;
  const std::uint32_t first = out.count;
  std::uint32_t n = first;
  std::int32_t start = 0;
  auto emit = [&](std::uint32_t l, std::int32_t end) AIBO_VISION_LAMBDA_INLINE {
    if (!append_run(out, n, mask, l, start, end, row)) n = kRowFailed;
  };
  const std::uint8_t* p = y;
  std::uint8_t* q = o;
  // The row's first label, as segment_encode_row starts; `run4` = it in all four bytes: a quad
  // whose four labels equal the running label is one compare.
  std::uint32_t prev = label_index(cube.lookup(y[0], y[2 * kW], y[kW]));
  std::uint32_t run4 = prev * 0x01010101u;
  // Quad K of the step at p / q: four pixels from one word of each band, labels stored as one
  // word, label changes end runs; first the `pref`s quad K issues.
  auto quad = [&](auto k) AIBO_VISION_LAMBDA_INLINE {
    constexpr int K = decltype(k)::value;
    const std::uint8_t* a = static_cast<const std::uint8_t*>(__builtin_assume_aligned(p, 4));
    std::uint8_t* w = static_cast<std::uint8_t*>(__builtin_assume_aligned(q, 4)) + 4 * K;
    if constexpr (K == kPrefetchY.quad) __builtin_prefetch(a + kStride + kPrefetchY.x, 0, 1);
    if constexpr (K == kPrefetchCr.quad) {
      __builtin_prefetch(a + kStride + kW + kPrefetchCr.x, 0, 1);
    }
    if constexpr (K == kPrefetchCb.quad) {
      __builtin_prefetch(a + kStride + 2 * kW + kPrefetchCb.x, 0, 1);
    }
    a += 4 * K;
    std::uint32_t yw, crw, cbw;
    std::memcpy(&yw, a, 4);
    std::memcpy(&crw, a + kW, 4);
    std::memcpy(&cbw, a + 2 * kW, 4);
    const std::uint32_t ev = Ix::even(yw, cbw, crw), od = Ix::odd(yw, cbw, crw);
    // Lane j of the words and of the label word is pixel j (little-endian) or 3 - j (big-endian).
    const std::uint32_t m0 = label_index(cube.at_index(Ix::template lane<0>(yw, ev, od)));
    const std::uint32_t m1 = label_index(cube.at_index(Ix::template lane<1>(yw, ev, od)));
    const std::uint32_t m2 = label_index(cube.at_index(Ix::template lane<2>(yw, ev, od)));
    const std::uint32_t m3 = label_index(cube.at_index(Ix::template lane<3>(yw, ev, od)));
    const std::uint32_t labels4 = m0 | (m1 << 8) | (m2 << 16) | (m3 << 24);
    std::memcpy(w, &labels4, 4);
    if (__builtin_expect(labels4 == run4, 1)) return;
    const std::int32_t x0 = static_cast<std::int32_t>(a - y);
    const std::uint32_t l0 = kBigEndian ? m3 : m0, l1 = kBigEndian ? m2 : m1;
    const std::uint32_t l2 = kBigEndian ? m1 : m2, l3 = kBigEndian ? m0 : m3;
    if (l0 != prev) {
      emit(prev, x0);
      start = x0;
    }
    if (l1 != l0) {
      emit(l0, x0 + 1);
      start = x0 + 1;
    }
    if (l2 != l1) {
      emit(l1, x0 + 2);
      start = x0 + 2;
    }
    if (l3 != l2) {
      emit(l2, x0 + 3);
      start = x0 + 3;
    }
    prev = l3;
    run4 = l3 * 0x01010101u;
  };
  const std::uint8_t* const last_half = y + (kW - 16);
  for (;;) {
    quad(std::integral_constant<int, 0>{});
    quad(std::integral_constant<int, 1>{});
    quad(std::integral_constant<int, 2>{});
    quad(std::integral_constant<int, 3>{});
    if (p == last_half) break;
    quad(std::integral_constant<int, 4>{});
    quad(std::integral_constant<int, 5>{});
    quad(std::integral_constant<int, 6>{});
    quad(std::integral_constant<int, 7>{});
    p += 32;
    q += 32;
  }
  emit(prev, kW);
  if (n > static_cast<std::uint32_t>(kMaxRuns)) {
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
  bool words = false;
  if constexpr (kWordPathFits<Cube>) {
    words = openr_h && f.row_stride == 6 * kW && reinterpret_cast<std::uintptr_t>(f.y) % 4u == 0 &&
            reinterpret_cast<std::uintptr_t>(&img.px[0][0]) % 4u == 0;
  }
  std::int32_t row = 0;
  if constexpr (kWordPathFits<Cube>) {
    // Every row but the last (its prefetch would point past the buffer; it may be the tag row) in
    // a loop of its own, so the byte path's state does not crowd its registers.
    if (words) {
      for (; row + 1 < f.height; ++row) {
        const std::uint8_t* y = f.y + static_cast<std::size_t>(row) * (6u * kW);
        if (!run_detail::segment_encode_row_words<kW>(y, cube, img.px[row], row, mask, out)) {
          full = true;  // this row is labelled but not encoded; the rest are labelled only
          ++row;
          break;
        }
        done = row + 1;
      }
    }
  }
  for (; row < f.height; ++row) {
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
