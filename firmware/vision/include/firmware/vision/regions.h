// Region formation (paper III-A): union-find over the runs, merging runs of the same label that
// touch (overlap in adjacent rows: 4-connectivity) or lie within merge_gap_px of each other
// (horizontally, in the same or an adjacent row). The pass that resolves the sets also builds each
// region's bounding box, pixel count, centroid and density.
//
// Determinism: a set's root is always its lowest run index, and regions are numbered in the order
// of their first run (top-to-bottom, left-to-right), so results do not depend on merge order.
// Capacity: kMaxRegions. The noisiest real ERS-7 frame (easytrain_test2 through 7general.tm) has
// 1,767 object-colour regions, only 75 of them of 10 pixels or more; the other frames 439..1,080.
// 2,048 regions (64 KB) hold them all. When the pool fills, runs of further regions keep
// region = kNoRegion, `truncated` is set, and every region present is complete and correct.
// Scaling: centroids in Q4 pixels (1/16 px), density in Q8 (256 = the bounding box is full).
#ifndef AIBO_FIRMWARE_VISION_REGIONS_H
#define AIBO_FIRMWARE_VISION_REGIONS_H

#include <cstdint>

#include "firmware/vision/run_length.h"

namespace aibo::vision {

inline constexpr int kMaxRegions = 2048;
// Gaps above this would merge unrelated blobs across the image; it also bounds the search.
inline constexpr int kMaxMergeGapPx = 8;

// 32 bytes, aligned to the RM7000's 32-byte cache line: each region is one line (a 28-byte record
// straddled two for most regions), and a region's address is one shift of its index.
struct alignas(32) Region {
  std::uint32_t sum_x;   // sum of pixel x over the region
  std::uint32_t sum_y;   // sum of pixel y
  std::uint16_t pixels;  // pixel count (at most 208*160 = 33,280)
  std::uint16_t run_count;
  std::uint16_t first_run;  // index of the region's first run
  std::uint16_t centroid_x_q4;
  std::uint16_t centroid_y_q4;
  std::uint16_t density_q8;                 // pixels * 256 / bounding-box area
  std::uint8_t x_min, y_min, x_max, y_max;  // inclusive bounding box
  std::uint8_t label;
  std::uint8_t reserved;  // 0
};
static_assert(sizeof(Region) == 32, "one cache line a region");

namespace region_detail {
// Region statistics divide by the pixel count and the box area, three divisions a region, and
// most regions are 1-9 pixel speckle (ers7-target.md: DIV 36 cycles, MULT 5). Divisors up to
// kReciprocalMax multiply by m = kReciprocal[d] = ceil(2^31 / d) instead: with n = q*d + r and
// e = m*d - 2^31 (0 <= e < d), (2n * m) / 2^32 = q + (r + n*e / 2^31) / d, whose floor is q when
// n*e < 2^31; n < 2^23 and e < 64 give n*e < 2^29 (tested against `/` over that whole range).
// A region whose box area is at most kReciprocalMax has pixels <= area and every numerator below
// 2^18, so one test picks the multiplications for all three; larger regions divide. 260 bytes of
// constant data.
inline constexpr std::uint32_t kReciprocalMax = 64;
struct ReciprocalTable {
  std::uint32_t m[kReciprocalMax + 1];
};
constexpr ReciprocalTable make_reciprocals() {
  ReciprocalTable t{};
  for (std::uint32_t d = 1; d <= kReciprocalMax; ++d) t.m[d] = ((1u << 31) + d - 1u) / d;
  return t;
}
inline constexpr ReciprocalTable kReciprocal = make_reciprocals();

// n / d rounded down, for 1 <= d <= kReciprocalMax and n < 2^23.
inline std::uint32_t divide_small(std::uint32_t n, std::uint32_t d) {
  return static_cast<std::uint32_t>((static_cast<std::uint64_t>(n << 1) * kReciprocal.m[d]) >> 32);
}
}  // namespace region_detail

struct RegionList {
  Region regions[kMaxRegions];
  std::uint16_t count;
  bool truncated;
};

enum class RegionStatus : std::uint8_t { kOk = 0, kBadGap = 1 };

// Merges in place (sets runs[].parent and runs[].region) and fills out.
RegionStatus form_regions(RunList& runs, std::int32_t merge_gap_px, RegionList& out);

}  // namespace aibo::vision

#endif
