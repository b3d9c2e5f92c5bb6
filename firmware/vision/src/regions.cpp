#include "firmware/vision/regions.h"

namespace aibo::vision {

namespace {

// Path halving. Parents only ever point to lower indices (unions link the higher root under the
// lower one), so a set's root is its lowest run.
inline std::uint32_t find_root(Run* runs, std::uint32_t i) {
  std::uint32_t p = runs[i].parent;
  while (p != i) {
    const std::uint32_t gp = runs[p].parent;
    runs[i].parent = static_cast<std::uint16_t>(gp);
    i = gp;
    p = runs[i].parent;
  }
  return i;
}

// Unites run i's set with the set whose root is `root` (a root, kept in a register by the caller);
// returns the root of the union.
inline std::uint32_t unite_root(Run* runs, std::uint32_t i, std::uint32_t root) {
  const std::uint32_t ri = find_root(runs, i);
  if (ri == root) return root;
  if (ri < root) {
    runs[root].parent = static_cast<std::uint16_t>(ri);
    return ri;
  }
  runs[ri].parent = static_cast<std::uint16_t>(root);
  return root;
}

// Pass 1, row by row: reset the row's sets (a list may be formed again, with another gap), merge
// within the row (gap > 0), then with the previous row. kGap0: the pipeline's 4-connectivity,
// compiled on its own (no same-row pass; a run is still alone when its row merge starts, so its
// reset is folded into that loop).
template <bool kGap0>
void link_rows(RunList& list, std::int32_t gap) {
  Run* runs = list.runs;
  for (std::int32_t y = 0; y < list.rows_complete; ++y) {
    const std::uint32_t b0 = list.row_start[y], b1 = list.row_start[y + 1];
    if (!kGap0 || y == 0) {
      for (std::uint32_t j = b0; j < b1; ++j) runs[j].parent = static_cast<std::uint16_t>(j);
    }
    // Same row: neighbours within the gap (runs of one row are sorted and disjoint).
    if (!kGap0) {
      for (std::uint32_t j = b0; j + 1 < b1; ++j) {
        const std::uint32_t k = j + 1;
        const std::int32_t end_j = runs[j].x + runs[j].length;  // one past
        // Any later run of the same label within the gap; runs between them are other labels.
        for (std::uint32_t m = k; m < b1 && runs[m].x - end_j <= gap; ++m) {
          if (runs[m].label == runs[j].label) {
            unite_root(runs, j, find_root(runs, m));
            break;
          }
        }
      }
    }
    if (y == 0) continue;
    // Adjacent rows: the previous row's runs widened by the gap. Widened runs may overlap each
    // other, so each run of this row scans every previous run that can reach it; the scan start
    // only moves forward because both rows are sorted.
    std::uint32_t i0 = list.row_start[y - 1];
    const std::uint32_t a1 = b0;
    const std::int32_t g = kGap0 ? 0 : gap;
    for (std::uint32_t j = b0; j < b1; ++j) {
      if (kGap0) runs[j].parent = static_cast<std::uint16_t>(j);
      const std::int32_t b_lo = runs[j].x;
      const std::int32_t b_hi = b_lo + runs[j].length - 1;
      const std::uint32_t label = runs[j].label;
      while (i0 < a1 && runs[i0].x + runs[i0].length - 1 + g < b_lo) ++i0;
      std::uint32_t root = kGap0 ? j : find_root(runs, j);  // gap 0: j is still alone
      for (std::uint32_t i = i0; i < a1 && runs[i].x - g <= b_hi; ++i)
        if (runs[i].label == label) root = unite_root(runs, i, root);
    }
  }
}

}  // namespace

RegionStatus form_regions(RunList& list, std::int32_t gap, RegionList& out) {
  out.count = 0;
  out.truncated = false;
  if (gap < 0 || gap > kMaxMergeGapPx) return RegionStatus::kBadGap;
  Run* runs = list.runs;
  if (gap == 0) {
    link_rows<true>(list, 0);
  } else {
    link_rows<false>(list, gap);
  }
  // Pass 2: regions in the order of their first run. A root is its set's lowest run, and every
  // other run's parent is a lower run of its set, already given the set's region: no root search.
  // Run fields are read into registers first (a byte store to a region could alias them).
  Region* const regions = out.regions;
  const std::uint32_t n_runs = list.count;
  for (std::uint32_t i = 0; i < n_runs; ++i) {
    Run& run = runs[i];
    const std::uint32_t parent = run.parent;
    const std::uint32_t len = run.length;
    const std::uint32_t x = run.x;
    const std::uint32_t y = run.y;
    const std::uint32_t x_last = x + len - 1u;
    const std::uint32_t sx2 = len * (2u * x + len - 1u);  // twice the run's sum of x
    if (parent == i) {
      if (out.count >= kMaxRegions) {
        out.truncated = true;
        run.region = kNoRegion;
        continue;
      }
      const std::uint32_t ri = out.count++;
      run.region = static_cast<std::uint16_t>(ri);
      Region& r = regions[ri];
      r.sum_x = sx2;  // halved below
      r.sum_y = len * y;
      r.pixels = static_cast<std::uint16_t>(len);
      r.run_count = 1;
      r.first_run = static_cast<std::uint16_t>(i);
      r.label = run.label;
      r.reserved = 0;
      r.x_min = static_cast<std::uint8_t>(x);
      r.x_max = static_cast<std::uint8_t>(x_last);
      r.y_min = static_cast<std::uint8_t>(y);
      r.y_max = static_cast<std::uint8_t>(y);
      continue;
    }
    const std::uint32_t ri = runs[parent].region;
    run.region = static_cast<std::uint16_t>(ri);
    if (ri == kNoRegion) continue;
    Region& r = regions[ri];
    const std::uint32_t x_min = r.x_min, x_max = r.x_max;
    r.pixels = static_cast<std::uint16_t>(r.pixels + len);
    r.run_count = static_cast<std::uint16_t>(r.run_count + 1u);
    r.sum_x += sx2;
    r.sum_y += len * y;
    r.x_min = static_cast<std::uint8_t>(x < x_min ? x : x_min);
    r.x_max = static_cast<std::uint8_t>(x_last > x_max ? x_last : x_max);
    r.y_max = static_cast<std::uint8_t>(y);  // rows come in order: a later run is never higher
  }
  for (std::uint32_t k = 0; k < out.count; ++k) {
    Region& r = out.regions[k];
    const std::uint32_t p = r.pixels;
    r.sum_x >>= 1;
    const std::uint32_t area = (static_cast<std::uint32_t>(r.x_max - r.x_min) + 1u) *
                               (static_cast<std::uint32_t>(r.y_max - r.y_min) + 1u);
    const std::uint32_t nx = r.sum_x * 16u + p / 2u, ny = r.sum_y * 16u + p / 2u;
    const std::uint32_t nd = p * 256u + area / 2u;
    if (area <= region_detail::kReciprocalMax) {  // p <= area; nx, ny < 3313 * 64 < 2^23
      r.centroid_x_q4 = static_cast<std::uint16_t>(region_detail::divide_small(nx, p));
      r.centroid_y_q4 = static_cast<std::uint16_t>(region_detail::divide_small(ny, p));
      r.density_q8 = static_cast<std::uint16_t>(region_detail::divide_small(nd, area));
    } else {
      r.centroid_x_q4 = static_cast<std::uint16_t>(nx / p);
      r.centroid_y_q4 = static_cast<std::uint16_t>(ny / p);
      r.density_q8 = static_cast<std::uint16_t>(nd / area);
    }
  }
  return RegionStatus::kOk;
}

}  // namespace aibo::vision
