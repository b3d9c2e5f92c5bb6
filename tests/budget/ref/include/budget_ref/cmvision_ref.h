// Plain CMVision-style reference pipeline: the yardstick the budget cost model is calibrated on.
//
// What it computes, in the way the CMVision pipeline Tekkotsu profiled on a real ERS-7 does
// (facts from ../shared/docs/ers7-target.md; written here from that description, no code taken):
//  1. segment():       one byte lookup per pixel in a 64 KB threshold table indexed
//                      [Y >> 4][Cb >> 2][Cr >> 2] (the CMVision "TMAP" 16x64x64 layout), reading
//                      the OPEN-R row-interleaved Y/Cr/Cb bands, writing one class byte a pixel;
//  2. encode_runs():   run-length encoding of every row (every class, background included);
//  3. connect_runs():  union-find over runs of the same non-background class that overlap in
//                      consecutive rows (4-connectivity), with path compression;
//     extract_regions(): per component its class, area (pixels), bounding box and centroid, and
//                      per class a list of its regions sorted by area, largest first.
// It is not the project's vision pipeline (firmware/vision); it exists so that the cost model
// can be checked against Tekkotsu's measured 1.98 / 0.72 / 1.31 ms (docs/budget.md).
//
// Units: pixels. Memory: everything lives in caller-owned fixed-size structs (no heap):
// RunList 12,288 x 12 bytes = 144 KB, RegionList 4096 x 24 bytes + 16 KB of sort scratch = 113 KB.
// Overflow: a frame with more runs than kMaxRuns stops encoding at the last complete row and
// reports Status::kRunsOverflow (the runs so far stay valid); more components than kMaxRegions
// keep the first kMaxRegions (in run order) and report Status::kRegionsOverflow. Sums of x and y
// over one region are at most 208 * 160 * 207 < 2^31.
#ifndef AIBO_BUDGET_REF_CMVISION_REF_H
#define AIBO_BUDGET_REF_CMVISION_REF_H

#include <cstdint>

namespace aibo::budget_ref {

enum class Status : std::uint8_t { kOk, kBadInput, kRunsOverflow, kRegionsOverflow };

// The TMAP table: 16 Y slices x 64 Cb x 64 Cr, one class byte each.
inline constexpr int kTableYBins = 16;
inline constexpr int kTableCBins = 64;
inline constexpr int kTableBytes = kTableYBins * kTableCBins * kTableCBins;  // 65,536
// Class ids are bytes; 7general.tm uses 0..6. Per-class lists are kept for all ids a byte can
// name, so no table can index outside them.
inline constexpr int kMaxClasses = 256;
// Largest image the kernels accept (the ERS-7 H layer is 208 x 160).
inline constexpr int kMaxWidth = 208;
inline constexpr int kMaxHeight = 160;
// About 37 % of the pixels: the five real Tekkotsu ERS-7 lab frames produce 4,400-7,000 runs
// with 7general.tm (noisy "unsaturated" speckle), a pure noise frame would need 33,280.
inline constexpr int kMaxRuns = 12288;
// Components: the same real frames have 1,500-3,000 (mostly one-pixel speckle); indices must
// fit the int16 list links.
inline constexpr int kMaxRegions = 4096;
static_assert(kMaxRegions <= 32767, "region indices are int16 links");

// One band-interleaved frame: pixel (x, y) of a band is at band + y * row_stride + x.
struct FrameBands {
  const std::uint8_t* y = nullptr;
  const std::uint8_t* cb = nullptr;
  const std::uint8_t* cr = nullptr;
  int width = 0;
  int height = 0;
  int row_stride = 0;  // bytes
};

// labels: width * height bytes, row-major, stride = width.
Status segment(const FrameBands& frame, const std::uint8_t* table, std::uint8_t* labels);

struct Run {
  std::uint16_t x;
  std::uint16_t y;
  std::uint16_t width;
  std::uint8_t label;
  std::uint8_t pad;
  std::int32_t parent;  // union-find parent (index into runs); a root points at itself
};

struct RunList {
  Run runs[kMaxRuns];
  std::int32_t count;
  std::int32_t width;
  std::int32_t height;
  std::int32_t rows_encoded;  // == height unless overflow
};

Status encode_runs(const std::uint8_t* labels, int width, int height, RunList& out);

// Joins runs of one class that touch vertically. Class 0 (unclassified) is never joined.
Status connect_runs(RunList& runs);

struct Region {
  std::int32_t area;
  std::int32_t sum_x;
  std::int32_t sum_y;
  std::uint16_t x_min, y_min, x_max, y_max;
  std::int16_t next;  // next region of the same class, by decreasing area; -1 ends the list
  std::uint8_t label;
  std::uint8_t pad;
};

struct RegionList {
  Region regions[kMaxRegions];
  std::int32_t count;
  std::int16_t first[kMaxClasses];  // largest region of each class, -1 if none
  std::int16_t order[kMaxRegions];  // sort scratch: region indices by area
  std::int16_t scratch[kMaxRegions];
};

// Needs connect_runs() first. Overwrites every classified run's parent with its region,
// encoded -(region + 2), or -1 when the region was dropped (overflow).
Status extract_regions(RunList& runs, RegionList& out);

}  // namespace aibo::budget_ref

#endif
