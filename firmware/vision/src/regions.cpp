#include "firmware/vision/regions.h"

namespace aibo::vision {

namespace {

std::uint16_t find_root(Run* runs, std::uint16_t i) {
  while (runs[i].parent != i) {
    runs[i].parent = runs[runs[i].parent].parent;  // path halving
    i = runs[i].parent;
  }
  return i;
}

void unite(Run* runs, std::uint16_t a, std::uint16_t b) {
  const std::uint16_t ra = find_root(runs, a), rb = find_root(runs, b);
  if (ra == rb) return;
  if (ra < rb) {
    runs[rb].parent = ra;
  } else {
    runs[ra].parent = rb;
  }
}

}  // namespace

RegionStatus form_regions(RunList& list, std::int32_t gap, RegionList& out) {
  out.count = 0;
  out.truncated = false;
  if (gap < 0 || gap > kMaxMergeGapPx) return RegionStatus::kBadGap;
  Run* runs = list.runs;
  for (std::uint32_t i = 0; i < list.count; ++i) {
    runs[i].parent = static_cast<std::uint16_t>(i);
    runs[i].region = kNoRegion;
  }
  for (std::int32_t y = 0; y < list.rows_complete; ++y) {
    const std::uint32_t b0 = list.row_start[y], b1 = list.row_start[y + 1];
    // Same row: neighbours within the gap (runs of one row are sorted and disjoint).
    if (gap > 0) {
      for (std::uint32_t j = b0; j + 1 < b1; ++j) {
        const std::uint32_t k = j + 1;
        const std::int32_t end_j = runs[j].x + runs[j].length;  // one past
        // Any later run of the same label within the gap; runs between them are other labels.
        for (std::uint32_t m = k; m < b1 && runs[m].x - end_j <= gap; ++m) {
          if (runs[m].label == runs[j].label) {
            unite(runs, static_cast<std::uint16_t>(j), static_cast<std::uint16_t>(m));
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
    for (std::uint32_t j = b0; j < b1; ++j) {
      const std::int32_t b_lo = runs[j].x;
      const std::int32_t b_hi = runs[j].x + runs[j].length - 1;
      while (i0 < a1 && runs[i0].x + runs[i0].length - 1 + gap < b_lo) ++i0;
      for (std::uint32_t i = i0; i < a1 && runs[i].x - gap <= b_hi; ++i)
        if (runs[i].label == runs[j].label)
          unite(runs, static_cast<std::uint16_t>(i), static_cast<std::uint16_t>(j));
    }
  }
  // Resolve the sets and build the regions in one pass. A root is its set's lowest index, so it is
  // met before any other member.
  for (std::uint32_t i = 0; i < list.count; ++i) {
    const std::uint16_t root = find_root(runs, static_cast<std::uint16_t>(i));
    std::uint16_t ri = runs[root].region;
    if (root == i) {
      if (out.count >= kMaxRegions) {
        out.truncated = true;
        continue;
      }
      ri = out.count++;
      Region& r = out.regions[ri];
      r = Region{};
      r.first_run = static_cast<std::uint16_t>(i);
      r.label = runs[i].label;
      r.x_min = runs[i].x;
      r.x_max = runs[i].x;
      r.y_min = runs[i].y;
      r.y_max = runs[i].y;
    }
    if (ri == kNoRegion) continue;
    runs[i].region = ri;
    Region& r = out.regions[ri];
    const Run& run = runs[i];
    const std::uint32_t len = run.length;
    r.pixels = static_cast<std::uint16_t>(r.pixels + len);
    ++r.run_count;
    r.sum_x += len * run.x + (len * (len - 1u)) / 2u;
    r.sum_y += len * run.y;
    const std::uint8_t x_last = static_cast<std::uint8_t>(run.x + len - 1u);
    if (run.x < r.x_min) r.x_min = run.x;
    if (x_last > r.x_max) r.x_max = x_last;
    if (run.y > r.y_max) r.y_max = run.y;  // y_min is the first run's row
  }
  for (std::uint32_t k = 0; k < out.count; ++k) {
    Region& r = out.regions[k];
    const std::uint32_t p = r.pixels;
    r.centroid_x_q4 = static_cast<std::uint16_t>((r.sum_x * 16u + p / 2u) / p);
    r.centroid_y_q4 = static_cast<std::uint16_t>((r.sum_y * 16u + p / 2u) / p);
    const std::uint32_t area = (static_cast<std::uint32_t>(r.x_max - r.x_min) + 1u) *
                               (static_cast<std::uint32_t>(r.y_max - r.y_min) + 1u);
    r.density_q8 = static_cast<std::uint16_t>((p * 256u + area / 2u) / area);
  }
  return RegionStatus::kOk;
}

}  // namespace aibo::vision
