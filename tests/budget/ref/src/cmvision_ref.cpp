#include "budget_ref/cmvision_ref.h"

namespace aibo::budget_ref {
namespace {

bool frame_ok(const FrameBands& f) {
  return f.y != nullptr && f.cb != nullptr && f.cr != nullptr && f.width > 0 &&
         f.width <= kMaxWidth && f.height > 0 && f.height <= kMaxHeight && f.row_stride >= f.width;
}

std::int32_t find_root(Run* runs, std::int32_t i) {
  std::int32_t root = i;
  while (runs[root].parent != root) root = runs[root].parent;
  // Path compression keeps later finds short; iterative, so no recursion depth to bound.
  while (runs[i].parent != root) {
    const std::int32_t next = runs[i].parent;
    runs[i].parent = root;
    i = next;
  }
  return root;
}

void unite(Run* runs, std::int32_t a, std::int32_t b) {
  const std::int32_t ra = find_root(runs, a);
  const std::int32_t rb = find_root(runs, b);
  // The lower index stays root, so roots are the first run of their component in scan order.
  if (ra < rb) {
    runs[rb].parent = ra;
  } else if (rb < ra) {
    runs[ra].parent = rb;
  }
}

}  // namespace

Status segment(const FrameBands& f, const std::uint8_t* table, std::uint8_t* labels) {
  if (!frame_ok(f) || table == nullptr || labels == nullptr) return Status::kBadInput;
  // Locals: the label stores are bytes and could alias the view, so without them the compiler
  // reloads the view every pixel.
  const int width = f.width;
  const int height = f.height;
  const int stride = f.row_stride;
  const std::uint8_t* py = f.y;
  const std::uint8_t* pu = f.cb;
  const std::uint8_t* pv = f.cr;
  std::uint8_t* out = labels;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const unsigned index = (static_cast<unsigned>(py[x] >> 4) << 12) |
                             (static_cast<unsigned>(pu[x] >> 2) << 6) |
                             static_cast<unsigned>(pv[x] >> 2);
      out[x] = table[index];
    }
    py += stride;
    pu += stride;
    pv += stride;
    out += width;
  }
  return Status::kOk;
}

Status encode_runs(const std::uint8_t* labels, int width, int height, RunList& out) {
  out.count = 0;
  out.width = 0;
  out.height = 0;
  out.rows_encoded = 0;
  if (labels == nullptr || width <= 0 || width > kMaxWidth || height <= 0 ||
      height > kMaxHeight) {
    return Status::kBadInput;
  }
  out.width = width;
  out.height = height;
  std::int32_t n = 0;
  for (int y = 0; y < height; ++y) {
    // A row adds at most `width` runs; stop before a row that might not fit, so every encoded
    // row is complete.
    if (n + width > kMaxRuns) {
      out.count = n;
      return Status::kRunsOverflow;
    }
    const std::uint8_t* row = labels + y * width;
    int x = 0;
    while (x < width) {
      const std::uint8_t label = row[x];
      int end = x + 1;
      while (end < width && row[end] == label) ++end;
      Run& r = out.runs[n];
      r.x = static_cast<std::uint16_t>(x);
      r.y = static_cast<std::uint16_t>(y);
      r.width = static_cast<std::uint16_t>(end - x);
      r.label = label;
      r.pad = 0;
      r.parent = n;
      ++n;
      x = end;
    }
    out.rows_encoded = y + 1;
  }
  out.count = n;
  return Status::kOk;
}

Status connect_runs(RunList& list) {
  if (list.count < 0 || list.count > kMaxRuns) return Status::kBadInput;
  Run* runs = list.runs;
  // Only freshly encoded runs (every run its own root) are accepted: parents stay in range.
  for (std::int32_t k = 0; k < list.count; ++k) {
    if (runs[k].parent != k) return Status::kBadInput;
  }
  // Runs come row by row in x order; two cursors walk the row above and the current row.
  std::int32_t above_begin = 0;
  std::int32_t above_end = 0;
  std::int32_t i = 0;
  while (i < list.count) {
    const int row = runs[i].y;
    std::int32_t row_end = i;
    while (row_end < list.count && runs[row_end].y == row) ++row_end;
    if (above_end > above_begin && runs[above_begin].y + 1 == row) {
      std::int32_t a = above_begin;
      std::int32_t b = i;
      while (a < above_end && b < row_end) {
        const int a_end = runs[a].x + runs[a].width;
        const int b_end = runs[b].x + runs[b].width;
        if (runs[a].label == runs[b].label && runs[a].label != 0 && runs[a].x < b_end &&
            runs[b].x < a_end) {
          unite(runs, a, b);
        }
        // Advance whichever run ends first; on a tie both end together.
        if (a_end <= b_end) ++a;
        if (b_end <= a_end) ++b;
      }
    }
    above_begin = i;
    above_end = row_end;
    i = row_end;
  }
  return Status::kOk;
}

Status extract_regions(RunList& list, RegionList& out) {
  out.count = 0;
  for (int c = 0; c < kMaxClasses; ++c) out.first[c] = -1;
  if (list.count < 0 || list.count > kMaxRuns) return Status::kBadInput;
  Run* runs = list.runs;
  const std::int32_t n = list.count;
  Status status = Status::kOk;
  // Scan order visits a component's root (its lowest run) first, and connect_runs() only links
  // a run to a lower one; so every run's parent has been visited already, and once visited a
  // run's parent field holds -(region + 2) (or -1 when its region was dropped). One load per
  // run finds its region, with no root search.
  for (std::int32_t i = 0; i < n; ++i) {
    Run& run = runs[i];
    if (run.label == 0) continue;
    const std::int32_t p = run.parent;
    std::int32_t region;
    if (p == i) {
      if (out.count == kMaxRegions) {
        run.parent = -1;
        status = Status::kRegionsOverflow;
        continue;
      }
      region = out.count++;
      Region& g = out.regions[region];
      g.area = 0;
      g.sum_x = 0;
      g.sum_y = 0;
      g.x_min = run.x;
      g.y_min = run.y;
      g.x_max = run.x;
      g.y_max = run.y;
      g.next = -1;
      g.label = run.label;
      g.pad = 0;
    } else {
      // Anything but a visited lower run is not connect_runs() output.
      if (p < 0 || p > i || runs[p].parent >= 0) return Status::kBadInput;
      if (runs[p].parent == -1) {
        run.parent = -1;
        continue;
      }
      region = -runs[p].parent - 2;
    }
    run.parent = -(region + 2);
    Region& g = out.regions[region];
    const int w = run.width;
    const int x0 = run.x;
    const int x1 = x0 + w - 1;
    g.area += w;
    // Sum of x over the run: w * (x0 + x1) / 2, exact because w * (x0 + x1) is even.
    g.sum_x += (w * (x0 + x1)) / 2;
    g.sum_y += w * run.y;
    if (x0 < g.x_min) g.x_min = static_cast<std::uint16_t>(x0);
    if (x1 > g.x_max) g.x_max = static_cast<std::uint16_t>(x1);
    if (run.y > g.y_max) g.y_max = run.y;
  }
  // Per-class lists by decreasing area: a two-pass LSD radix sort of the region indices on the
  // 16-bit area (areas are at most 208 * 160 = 33,280 < 2^16), then each class's list is built
  // by walking the sorted order from the largest area down. Linear in the regions; ties keep
  // scan order.
  std::int32_t bucket[257];
  std::int16_t* src = out.order;
  std::int16_t* dst = out.scratch;
  for (std::int32_t r = 0; r < out.count; ++r) src[r] = static_cast<std::int16_t>(r);
  for (int shift = 0; shift < 16; shift += 8) {
    for (int b = 0; b < 257; ++b) bucket[b] = 0;
    for (std::int32_t r = 0; r < out.count; ++r) {
      ++bucket[((out.regions[src[r]].area >> shift) & 0xff) + 1];
    }
    for (int b = 0; b < 256; ++b) bucket[b + 1] += bucket[b];
    for (std::int32_t r = 0; r < out.count; ++r) {
      dst[bucket[(out.regions[src[r]].area >> shift) & 0xff]++] = src[r];
    }
    std::int16_t* t = src;
    src = dst;
    dst = t;
  }
  // src is ascending by area (stable); prepending from the front leaves each list descending,
  // with equal areas in reverse scan order.
  for (std::int32_t k = 0; k < out.count; ++k) {
    const std::int16_t r = src[k];
    Region& g = out.regions[r];
    g.next = out.first[g.label];
    out.first[g.label] = r;
  }
  return status;
}

}  // namespace aibo::budget_ref
