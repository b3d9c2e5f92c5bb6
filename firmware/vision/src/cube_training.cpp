#include "firmware/vision/cube_training.h"

namespace aibo::vision {

namespace {
constexpr std::uint16_t sat_add(std::uint16_t a, std::uint32_t b) {
  const std::uint32_t s = a + b;
  return static_cast<std::uint16_t>(s > 65535u ? 65535u : s);
}
constexpr std::uint32_t grid_index(std::uint32_t i0, std::uint32_t i1, std::uint32_t i2) {
  return (i0 << (2 * kTrainGridBits)) | (i1 << kTrainGridBits) | i2;
}
constexpr std::uint32_t clamp_bin(std::int32_t v) {
  return static_cast<std::uint32_t>(v < 0 ? 0
                                    : v >= static_cast<std::int32_t>(kTrainGridSide)
                                        ? static_cast<std::int32_t>(kTrainGridSide) - 1
                                        : v);
}
}  // namespace

std::uint32_t train_grid_cell(TrainSpace space, std::uint8_t y, std::uint8_t cb, std::uint8_t cr) {
  if (space == TrainSpace::kYCbCr) {
    constexpr int s = 8 - kTrainGridBits;
    return grid_index(static_cast<std::uint32_t>(y) >> s, static_cast<std::uint32_t>(cb) >> s,
                      static_cast<std::uint32_t>(cr) >> s);
  }
  const LabQ4 lab = ycbcr_to_lab(y, cb, cr);
  // L 0..100 (Q4 0..1600) over 64 bins; a and b -128..128 (Q4 -2048..2048) in bins of 4 units.
  const std::int32_t l_bin = (static_cast<std::int32_t>(lab.l_q4) * 64) / 1601;
  const std::int32_t a_bin = (static_cast<std::int32_t>(lab.a_q4) + 2048) / 64;
  const std::int32_t b_bin = (static_cast<std::int32_t>(lab.b_q4) + 2048) / 64;
  return grid_index(clamp_bin(l_bin), clamp_bin(a_bin), clamp_bin(b_bin));
}

TrainStatus train_grid(const LabelledSample* samples, std::size_t n, const TrainingParams& params,
                       TrainingWorkspace& ws) {
  if (samples == nullptr || n == 0) return TrainStatus::kNoSamples;
  for (std::size_t i = 0; i < n; ++i)
    if (!is_valid_label(label_index(samples[i].label))) return TrainStatus::kBadLabel;
  for (int l = 0; l < kLabelCount; ++l)
    if (params.radius[l] > kMaxTrainRadius) return TrainStatus::kBadRadius;

  ws.space = params.space;
  for (std::uint32_t c = 0; c < kTrainGridCells; ++c) {
    ws.sample_label[c] = 0;
    ws.sample_count[c] = 0;
    ws.best_vote[c] = 0;
    ws.grid_label[c] = 0;
  }
  // Step 1: majority label per cell, one label at a time so one count grid suffices.
  for (std::uint32_t l = 0; l < kLabelCount; ++l) {
    bool any = false;
    for (std::uint32_t c = 0; c < kTrainGridCells; ++c) ws.count[c] = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (label_index(samples[i].label) != l) continue;
      const std::uint32_t c =
          train_grid_cell(params.space, samples[i].y, samples[i].cb, samples[i].cr);
      ws.count[c] = sat_add(ws.count[c], 1);
      any = true;
    }
    if (!any) continue;
    for (std::uint32_t c = 0; c < kTrainGridCells; ++c) {
      if (ws.count[c] > ws.sample_count[c]) {
        ws.sample_count[c] = ws.count[c];
        ws.sample_label[c] = static_cast<std::uint8_t>(l);
      }
    }
  }
  ws.labelled_cells = 0;
  for (std::uint32_t c = 0; c < kTrainGridCells; ++c)
    if (ws.sample_count[c] > 0) ++ws.labelled_cells;

  // Step 2: nearest-neighbour vote, scattered from each labelled cell over its octahedron.
  constexpr std::int32_t side = static_cast<std::int32_t>(kTrainGridSide);
  for (std::uint32_t l = 0; l < kLabelCount; ++l) {
    const std::int32_t r = params.radius[l];
    bool any = false;
    for (std::uint32_t c = 0; c < kTrainGridCells; ++c) ws.vote[c] = 0;
    for (std::uint32_t c = 0; c < kTrainGridCells; ++c) {
      if (ws.sample_count[c] == 0 || ws.sample_label[c] != l) continue;
      any = true;
      const std::uint32_t w0 = ws.sample_count[c] < params.count_weight_cap
                                   ? ws.sample_count[c]
                                   : params.count_weight_cap;
      const std::int32_t c0 = static_cast<std::int32_t>(c >> (2 * kTrainGridBits));
      const std::int32_t c1 =
          static_cast<std::int32_t>((c >> kTrainGridBits) & (kTrainGridSide - 1));
      const std::int32_t c2 = static_cast<std::int32_t>(c & (kTrainGridSide - 1));
      for (std::int32_t d0 = -r; d0 <= r; ++d0) {
        const std::int32_t i0 = c0 + d0;
        if (i0 < 0 || i0 >= side) continue;
        const std::int32_t r1 = r - (d0 < 0 ? -d0 : d0);
        for (std::int32_t d1 = -r1; d1 <= r1; ++d1) {
          const std::int32_t i1 = c1 + d1;
          if (i1 < 0 || i1 >= side) continue;
          const std::int32_t r2 = r1 - (d1 < 0 ? -d1 : d1);
          for (std::int32_t d2 = -r2; d2 <= r2; ++d2) {
            const std::int32_t i2 = c2 + d2;
            if (i2 < 0 || i2 >= side) continue;
            const std::int32_t dist = r - r2 + (d2 < 0 ? -d2 : d2);
            const std::uint32_t w = static_cast<std::uint32_t>(r + 1 - dist) * w0;
            const std::uint32_t t =
                grid_index(static_cast<std::uint32_t>(i0), static_cast<std::uint32_t>(i1),
                           static_cast<std::uint32_t>(i2));
            ws.vote[t] = sat_add(ws.vote[t], w);
          }
        }
      }
    }
    if (!any) continue;
    for (std::uint32_t c = 0; c < kTrainGridCells; ++c) {
      if (ws.vote[c] > ws.best_vote[c]) {
        ws.best_vote[c] = ws.vote[c];
        ws.grid_label[c] = static_cast<std::uint8_t>(l);
      }
    }
  }
  return TrainStatus::kOk;
}

}  // namespace aibo::vision
