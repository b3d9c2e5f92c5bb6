#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <memory>
#include <tuple>
#include <vector>

#include "firmware/vision/regions.h"
#include "label_images.h"
#include "test_support/alloc_guard.h"
#include "test_support/golden.h"

namespace aibo::vision {
using test::Digest;
using test::Golden;
namespace {

struct RefRegion {
  int label, pixels, x0, y0, x1, y1;
  long sx, sy;
  bool operator<(const RefRegion& o) const {
    return std::tie(y0, x0, label, pixels) < std::tie(o.y0, o.x0, o.label, o.pixels);
  }
};

// Reference for gap 0: 4-connected flood fill over the masked pixels.
std::vector<RefRegion> flood_fill(const LabelImage& img, LabelMask mask) {
  const int w = img.width, h = img.height;
  std::vector<int> seen(static_cast<std::size_t>(w * h), 0);
  std::vector<RefRegion> out;
  std::vector<std::pair<int, int>> stack;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int l = img.px[y][x];
      if (seen[static_cast<std::size_t>(y * w + x)] || !((mask >> l) & 1)) continue;
      RefRegion r{l, 0, x, y, x, y, 0, 0};
      stack.push_back({x, y});
      seen[static_cast<std::size_t>(y * w + x)] = 1;
      while (!stack.empty()) {
        auto [px, py] = stack.back();
        stack.pop_back();
        ++r.pixels;
        r.sx += px;
        r.sy += py;
        r.x0 = std::min(r.x0, px);
        r.x1 = std::max(r.x1, px);
        r.y0 = std::min(r.y0, py);
        r.y1 = std::max(r.y1, py);
        const int nb[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
        for (auto& d : nb) {
          const int qx = px + d[0], qy = py + d[1];
          if (qx < 0 || qy < 0 || qx >= w || qy >= h) continue;
          if (seen[static_cast<std::size_t>(qy * w + qx)] || img.px[qy][qx] != l) continue;
          seen[static_cast<std::size_t>(qy * w + qx)] = 1;
          stack.push_back({qx, qy});
        }
      }
      out.push_back(r);
    }
  std::sort(out.begin(), out.end());
  return out;
}

// Reference for gap > 0: connected components of the run graph, edges by a naive all-pairs test.
std::vector<RefRegion> run_graph(const RunList& runs, int gap) {
  const int n = runs.count;
  std::vector<int> comp(static_cast<std::size_t>(n), -1);
  std::vector<RefRegion> out;
  auto linked = [&](const aibo::vision::Run& a, const aibo::vision::Run& b) {
    if (a.label != b.label) return false;
    const int dy = a.y > b.y ? a.y - b.y : b.y - a.y;
    const int a0 = a.x, a1 = a.x + a.length - 1, b0 = b.x, b1 = b.x + b.length - 1;
    if (dy == 1) return a0 - gap <= b1 && b0 <= a1 + gap;
    if (dy == 0) return (b0 > a1 && b0 - a1 - 1 <= gap) || (a0 > b1 && a0 - b1 - 1 <= gap);
    return false;
  };
  for (int s = 0; s < n; ++s) {
    if (comp[static_cast<std::size_t>(s)] >= 0) continue;
    const aibo::vision::Run& first = runs.runs[s];
    RefRegion r{first.label, 0, first.x, first.y, first.x, first.y, 0, 0};
    std::vector<int> stack{s};
    comp[static_cast<std::size_t>(s)] = s;
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      const aibo::vision::Run& a = runs.runs[i];
      r.pixels += a.length;
      for (int x = a.x; x < a.x + a.length; ++x) {
        r.sx += x;
        r.sy += a.y;
      }
      r.x0 = std::min(r.x0, int(a.x));
      r.x1 = std::max(r.x1, a.x + a.length - 1);
      r.y0 = std::min(r.y0, int(a.y));
      r.y1 = std::max(r.y1, int(a.y));
      for (int j = 0; j < n; ++j)
        if (comp[static_cast<std::size_t>(j)] < 0 && linked(a, runs.runs[j])) {
          comp[static_cast<std::size_t>(j)] = s;
          stack.push_back(j);
        }
    }
    out.push_back(r);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<RefRegion> as_ref(const RegionList& rl) {
  std::vector<RefRegion> out;
  for (int i = 0; i < rl.count; ++i) {
    const Region& r = rl.regions[i];
    out.push_back({r.label, r.pixels, r.x_min, r.y_min, r.x_max, r.y_max,
                   static_cast<long>(r.sum_x), static_cast<long>(r.sum_y)});
  }
  std::sort(out.begin(), out.end());
  return out;
}

void expect_same(const std::vector<RefRegion>& want, const std::vector<RefRegion>& got) {
  ASSERT_EQ(want.size(), got.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    const auto& a = want[i];
    const auto& b = got[i];
    ASSERT_EQ(std::tie(a.label, a.pixels, a.x0, a.y0, a.x1, a.y1, a.sx, a.sy),
              std::tie(b.label, b.pixels, b.x0, b.y0, b.x1, b.y1, b.sx, b.sy))
        << "region " << i;
  }
}

TEST(Regions, MatchFloodFillOnRandomAndAdversarialImages) {
  auto runs = std::make_unique<RunList>();
  auto regions = std::make_unique<RegionList>();
  for (const auto& named : test_label_images()) {
    SCOPED_TRACE(named.name);
    encode_runs(*named.img, kObjectLabels, *runs);
    // A truncated run list holds whole rows only: compare with the image cut to those rows.
    auto cut = std::make_unique<LabelImage>(*named.img);
    cut->height = runs->rows_complete;
    RegionStatus s;
    AIBO_EXPECT_NO_ALLOC(s = form_regions(*runs, 0, *regions));
    ASSERT_EQ(s, RegionStatus::kOk);
    if (regions->truncated) {
      // More regions than the pool (checkerboards): the count says so; the kept ones are checked
      // in PoolOverflowIsReportedAndKeptRegionsStayRight.
      EXPECT_GT(flood_fill(*cut, kObjectLabels).size(), static_cast<std::size_t>(kMaxRegions));
      EXPECT_EQ(regions->count, kMaxRegions);
      continue;
    }
    expect_same(flood_fill(*cut, kObjectLabels), as_ref(*regions));
    // Every run points at a region of its own label, and the region's stats are consistent.
    for (int i = 0; i < runs->count; ++i) {
      const aibo::vision::Run& r = runs->runs[i];
      ASSERT_NE(r.region, kNoRegion);
      ASSERT_EQ(regions->regions[r.region].label, r.label);
    }
  }
}

TEST(Regions, GapMergingMatchesTheRunGraph) {
  auto runs = std::make_unique<RunList>();
  auto regions = std::make_unique<RegionList>();
  for (std::uint32_t seed : {21u, 22u}) {
    auto img = make_random(seed, 60, 90, 60);
    encode_runs(*img, kObjectLabels, *runs);
    for (int gap : {1, 2, 5}) {
      SCOPED_TRACE(gap);
      ASSERT_EQ(form_regions(*runs, gap, *regions), RegionStatus::kOk);
      ASSERT_FALSE(regions->truncated);
      expect_same(run_graph(*runs, gap), as_ref(*regions));
    }
  }
  EXPECT_EQ(form_regions(*runs, -1, *regions), RegionStatus::kBadGap);
  EXPECT_EQ(form_regions(*runs, kMaxMergeGapPx + 1, *regions), RegionStatus::kBadGap);
}

TEST(Regions, CentroidAndDensity) {
  auto img = blank_image();
  for (int y = 10; y < 20; ++y)
    for (int x = 30; x < 50; ++x) img->px[y][x] = label_index(Label::kOrange);
  img->px[10][30] = 0;  // one hole: 199 of 200 pixels
  auto runs = std::make_unique<RunList>();
  auto regions = std::make_unique<RegionList>();
  encode_runs(*img, kObjectLabels, *runs);
  ASSERT_EQ(form_regions(*runs, 0, *regions), RegionStatus::kOk);
  ASSERT_EQ(regions->count, 1);
  const Region& r = regions->regions[0];
  EXPECT_EQ(r.pixels, 199);
  EXPECT_EQ(r.density_q8, (199 * 256 + 100) / 200);
  EXPECT_EQ(r.x_min, 30);
  EXPECT_EQ(r.y_max, 19);
  // Centroid x = (10 * (30 + ... + 49) - 30) / 199 = 7870 / 199 = 39.55 -> Q4 633.
  EXPECT_EQ(r.centroid_x_q4, 633);
  EXPECT_EQ(r.centroid_y_q4,
            ((10 * 19 + 20 * (11 + 12 + 13 + 14 + 15 + 16 + 17 + 18 + 19)) * 16 + 99) / 199);
}

TEST(Regions, PoolOverflowIsReportedAndKeptRegionsStayRight) {
  // 2x2 squares of two object colours on white: 5,200 one-square regions, 8,320 runs.
  auto img = make_checkerboard(2, Label::kPink, Label::kWhite);
  for (int y = 0; y < 160; ++y)
    for (int x = 0; x < 208; ++x)
      if (img->px[y][x] == label_index(Label::kPink) && ((x / 2) % 4) == 2)
        img->px[y][x] = label_index(Label::kYellow);
  img->height = 150;  // 7,800 runs: they fit, the 3,900 regions do not
  auto runs = std::make_unique<RunList>();
  auto regions = std::make_unique<RegionList>();
  encode_runs(*img, kObjectLabels, *runs);
  ASSERT_EQ(form_regions(*runs, 0, *regions), RegionStatus::kOk);
  EXPECT_TRUE(regions->truncated);
  EXPECT_EQ(regions->count, kMaxRegions);
  ASSERT_FALSE(runs->truncated);
  for (int i = 0; i < regions->count; ++i) ASSERT_EQ(regions->regions[i].pixels, 4);
  int unassigned = 0;
  for (int i = 0; i < runs->count; ++i) unassigned += runs->runs[i].region == kNoRegion;
  EXPECT_EQ(unassigned, runs->count - 2 * kMaxRegions);  // two runs per square
}

// The reciprocal division equals `/` on its whole domain (d <= kReciprocalMax, n < 2^23): every
// n below 4096, remainders 0, 1 and d-1 of ~4,000 quotients spread up to 2^23 (the error term
// grows with n, so the last 2,000 quotients are all included), and n = 2^23 - 1.
TEST(Regions, ReciprocalDivisionIsExact) {
  using region_detail::divide_small;
  using region_detail::kReciprocalMax;
  long checked = 0;
  for (std::uint32_t d = 1; d <= kReciprocalMax; ++d) {
    for (std::uint32_t n = 0; n < 4096; ++n) ASSERT_EQ(divide_small(n, d), n / d) << n << "/" << d;
    const std::uint32_t q_max = ((1u << 23) - 1u) / d;
    const std::uint32_t step = q_max / 2000 + 1;
    for (std::uint32_t q = 1; q <= q_max; q += (q + 2000 > q_max) ? 1 : step) {
      const std::uint32_t n = q * d;
      ASSERT_EQ(divide_small(n - 1, d), q - 1) << n - 1 << "/" << d;
      ASSERT_EQ(divide_small(n, d), q) << n << "/" << d;
      if (n + d - 1 < (1u << 23)) {
        ASSERT_EQ(divide_small(n + d - 1, d), q) << n << "+/" << d;
      }
      checked += 3;
    }
    ASSERT_EQ(divide_small((1u << 23) - 1u, d), ((1u << 23) - 1u) / d) << d;
  }
  EXPECT_GT(checked, 500000);
}

TEST(Regions, GoldenDigestOnEveryTarget) {
  auto runs = std::make_unique<RunList>();
  auto regions = std::make_unique<RegionList>();
  Digest d;
  for (const auto& named : test_label_images()) {
    encode_runs(*named.img, kObjectLabels, *runs);
    form_regions(*runs, 1, *regions);
    d.add_u16(runs->count).add_bool(runs->truncated).add_u16(regions->count);
    for (int i = 0; i < regions->count; ++i) {
      const Region& r = regions->regions[i];
      d.add_u32(r.sum_x).add_u32(r.sum_y).add_u16(r.pixels).add_u16(r.run_count);
      d.add_u16(r.centroid_x_q4).add_u16(r.centroid_y_q4).add_u16(r.density_q8);
      d.add_u8(r.x_min).add_u8(r.y_min).add_u8(r.x_max).add_u8(r.y_max).add_u8(r.label);
    }
  }
  Golden g("vision_regions");
  EXPECT_TRUE(g.digest("all_test_images_gap1", d));
}

}  // namespace
}  // namespace aibo::vision
