// Off-board training of a colour cube from labelled pixels (paper III-A, the baseline calibration).
//
// 1. Every labelled sample (Y, Cb, Cr, label) marks a cell of a 64x64x64 training grid, either in
//    LAB (the paper's choice: L 0..100 in 64 bins of 1.5625, a and b -128..128 in bins of 4) or
//    directly in YCbCr (bins of 4 code values). A cell takes the label with most samples.
// 2. Generalisation by the paper's nearest-neighbour rule: every cell takes the weighted vote of
//    the labelled cells within a Manhattan distance; the radius is per colour. A labelled cell at
//    distance d votes with weight (radius + 1 - d) * min(samples, count_weight_cap); the label with
//    the largest vote wins, ties go to the lower label index; cells nobody reaches stay unknown.
// 3. The YCbCr cube is derived from the grid: each cube cell takes the grid label at its centre
//    code value (through the fixed-point LAB conversion for a LAB grid).
// Samples labelled kUnknown take part like a colour: they teach "no colour" where people marked it.
// Memory: the caller owns the 2.3 MB TrainingWorkspace (a host tool's; the robot never trains).
// Counts and votes saturate at 65535.
#ifndef AIBO_FIRMWARE_VISION_CUBE_TRAINING_H
#define AIBO_FIRMWARE_VISION_CUBE_TRAINING_H

#include <cstddef>
#include <cstdint>

#include "firmware/vision/colour_cube.h"
#include "firmware/vision/colour_label.h"
#include "firmware/vision/lab_colour.h"

namespace aibo::vision {

enum class TrainSpace : std::uint8_t { kLab = 0, kYCbCr = 1 };

struct LabelledSample {
  std::uint8_t y, cb, cr;
  Label label;
};

// 64 bins per axis: fine enough that the LAB bins (1.6 L, 4 a/b units) are below the spread of one
// ERS-7 colour patch (ers7-target.md), coarse enough that ~25 images label a useful share.
inline constexpr int kTrainGridBits = 6;
inline constexpr std::uint32_t kTrainGridSide = 1u << kTrainGridBits;
inline constexpr std::uint32_t kTrainGridCells = kTrainGridSide * kTrainGridSide * kTrainGridSide;
// Largest nearest-neighbour radius accepted (cells); larger would cost O(r^3) per labelled cell.
inline constexpr int kMaxTrainRadius = 8;

struct TrainingParams {
  TrainSpace space = TrainSpace::kLab;
  // Manhattan radius per label (index = label), in grid cells.
  std::uint8_t radius[kLabelCount] = {1, 2, 2, 2, 2, 2, 2, 2, 3};
  std::uint16_t count_weight_cap = 8;
};

enum class TrainStatus : std::uint8_t {
  kOk = 0,
  kNoSamples = 1,
  kBadLabel = 2,      // a sample's label is outside 0..8
  kBadRadius = 3,     // a radius above kMaxTrainRadius
  kCubeTooSmall = 4,  // the cube could not hold the derived map (two-level capacity)
};

struct TrainingWorkspace {
  std::uint8_t sample_label[kTrainGridCells];
  std::uint16_t sample_count[kTrainGridCells];
  std::uint16_t count[kTrainGridCells];
  std::uint16_t vote[kTrainGridCells];
  std::uint16_t best_vote[kTrainGridCells];
  std::uint8_t grid_label[kTrainGridCells];  // the result of train_grid()
  TrainSpace space;
  std::uint32_t labelled_cells;  // cells that held samples (the paper: about 3 % of the space)
};

// The grid cell of a pixel in the given space.
std::uint32_t train_grid_cell(TrainSpace space, std::uint8_t y, std::uint8_t cb, std::uint8_t cr);

// Steps 1 and 2: fills ws.grid_label.
TrainStatus train_grid(const LabelledSample* samples, std::size_t n, const TrainingParams& params,
                       TrainingWorkspace& ws);

// Step 3: derives any cube format from the trained grid.
template <typename Cube>
TrainStatus derive_cube(const TrainingWorkspace& ws, Cube& cube) {
  const CubeStatus s = cube.fill([&ws](std::uint32_t iy, std::uint32_t icb, std::uint32_t icr) {
    const auto y = static_cast<std::uint8_t>(cell_centre_value(iy, Cube::kYBits));
    const auto cb = static_cast<std::uint8_t>(cell_centre_value(icb, Cube::kCbBits));
    const auto cr = static_cast<std::uint8_t>(cell_centre_value(icr, Cube::kCrBits));
    return static_cast<Label>(ws.grid_label[train_grid_cell(ws.space, y, cb, cr)]);
  });
  return s == CubeStatus::kOk ? TrainStatus::kOk : TrainStatus::kCubeTooSmall;
}

// Majority label of a coarse cell over the fine cells of a 128^3 source it covers (ties go to the
// lower label index); a format as fine as the source copies it.
template <typename Cube>
CubeStatus downsample_majority(const Cube128Byte& src, Cube& dst) {
  static_assert(Cube::kYBits <= 7 && Cube::kCbBits <= 7 && Cube::kCrBits <= 7, "coarser only");
  return dst.fill([&src](std::uint32_t iy, std::uint32_t icb, std::uint32_t icr) {
    constexpr int sy = 7 - Cube::kYBits, scb = 7 - Cube::kCbBits, scr = 7 - Cube::kCrBits;
    std::uint32_t votes[kLabelCount] = {};
    for (std::uint32_t y = iy << sy; y < ((iy + 1) << sy); ++y)
      for (std::uint32_t cb = icb << scb; cb < ((icb + 1) << scb); ++cb)
        for (std::uint32_t cr = icr << scr; cr < ((icr + 1) << scr); ++cr)
          ++votes[label_index(src.cell(y, cb, cr))];
    std::uint32_t best = 0;
    for (std::uint32_t l = 1; l < kLabelCount; ++l)
      if (votes[l] > votes[best]) best = l;
    return label_from_index(best);
  });
}

}  // namespace aibo::vision

#endif
