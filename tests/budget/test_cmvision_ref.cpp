// CMVision-style reference kernels (tests/budget/ref): correctness on hand-made images, overflow
// and bad-input outcomes, and goldens of the synthetic frames on every target.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "budget_frames.h"
#include "budget_ref/cmvision_ref.h"
#include "test_support/alloc_guard.h"
#include "test_support/digest.h"
#include "test_support/golden.h"

namespace aibo::budget_ref {
namespace {

namespace bt = aibo::budget_test;

struct Work {
  RunList runs;
  RegionList regions;
};

// Runs and regions of a label image given row by row as strings of digits.
Status label_pipeline(const std::vector<std::string>& rows, Work& w) {
  const int h = static_cast<int>(rows.size());
  const int wd = static_cast<int>(rows[0].size());
  std::vector<std::uint8_t> labels;
  for (const auto& r : rows) {
    for (char c : r) labels.push_back(static_cast<std::uint8_t>(c - '0'));
  }
  Status s = encode_runs(labels.data(), wd, h, w.runs);
  if (s == Status::kOk) s = connect_runs(w.runs);
  if (s == Status::kOk) s = extract_regions(w.runs, w.regions);
  return s;
}

TEST(CmvisionRef, SegmentIndexesTheTableYCbCr) {
  // Pixel i has Y = 16 * i, Cb = 4 * i, Cr = 4 * (63 - i): the table cell is unique per pixel.
  std::vector<std::uint8_t> table(kTableBytes, 0);
  std::vector<std::uint8_t> y(16), cb(16), cr(16), labels(16);
  for (int i = 0; i < 16; ++i) {
    y[i] = static_cast<std::uint8_t>(16 * i + 15);  // low bits must not matter
    cb[i] = static_cast<std::uint8_t>(4 * i + 3);
    cr[i] = static_cast<std::uint8_t>(4 * (63 - i));
    table[static_cast<std::size_t>((i << 12) | (i << 6) | (63 - i))] = static_cast<std::uint8_t>(i + 1);
  }
  const FrameBands f{y.data(), cb.data(), cr.data(), 16, 1, 16};
  AIBO_EXPECT_NO_ALLOC(EXPECT_EQ(segment(f, table.data(), labels.data()), Status::kOk));
  for (int i = 0; i < 16; ++i) EXPECT_EQ(labels[i], i + 1) << i;
}

TEST(CmvisionRef, PureCrStimulusLandsInTheCrIndex) {
  std::vector<std::uint8_t> table(kTableBytes, 0);
  table[63] = 9;       // Y 0, Cb 0, Cr 252..255
  table[63 << 6] = 7;  // Y 0, Cb 252..255, Cr 0
  std::uint8_t y = 0, cb = 0, cr = 255, label = 0;
  const FrameBands f{&y, &cb, &cr, 1, 1, 1};
  ASSERT_EQ(segment(f, table.data(), &label), Status::kOk);
  EXPECT_EQ(label, 9);
}

TEST(CmvisionRef, SegmentRejectsBadInput) {
  std::vector<std::uint8_t> table(kTableBytes, 0), px(300, 0), labels(300);
  FrameBands f{px.data(), px.data(), px.data(), 209, 1, 209};  // wider than the H layer
  EXPECT_EQ(segment(f, table.data(), labels.data()), Status::kBadInput);
  f.width = 10;
  f.row_stride = 9;  // stride shorter than a row
  EXPECT_EQ(segment(f, table.data(), labels.data()), Status::kBadInput);
  f.row_stride = 10;
  f.cb = nullptr;
  EXPECT_EQ(segment(f, table.data(), labels.data()), Status::kBadInput);
  f.cb = px.data();
  EXPECT_EQ(segment(f, nullptr, labels.data()), Status::kBadInput);
}

TEST(CmvisionRef, RunsCoverEveryRow) {
  auto w = std::make_unique<Work>();
  ASSERT_EQ(label_pipeline({"0011222", "2222222"}, *w), Status::kOk);
  ASSERT_EQ(w->runs.count, 4);
  EXPECT_EQ(w->runs.runs[0].width, 2);
  EXPECT_EQ(w->runs.runs[1].x, 2);
  EXPECT_EQ(w->runs.runs[1].label, 1);
  EXPECT_EQ(w->runs.runs[2].width, 3);
  EXPECT_EQ(w->runs.runs[3].y, 1);
  EXPECT_EQ(w->runs.runs[3].width, 7);
}

TEST(CmvisionRef, RegionsJoinVerticallyTouchingRunsOfOneClass) {
  auto w = std::make_unique<Work>();
  // A "U" of class 2 joins through its bottom row; class 3 touches it but stays separate;
  // diagonal contact (class 4) does not join (4-connectivity).
  ASSERT_EQ(label_pipeline({"2002004",
                            "2002040",
                            "2222000",
                            "0000330"},
                           *w),
            Status::kOk);
  ASSERT_EQ(w->regions.count, 4);
  const Region& u = w->regions.regions[w->regions.first[2]];
  EXPECT_EQ(u.area, 8);
  EXPECT_EQ(u.x_min, 0);
  EXPECT_EQ(u.x_max, 3);
  EXPECT_EQ(u.y_min, 0);
  EXPECT_EQ(u.y_max, 2);
  EXPECT_EQ(u.next, -1);
  EXPECT_EQ(u.sum_x, 0 + 3 + 0 + 3 + 0 + 1 + 2 + 3);
  EXPECT_EQ(u.sum_y, 0 + 0 + 1 + 1 + 2 * 4);
  const Region& b = w->regions.regions[w->regions.first[3]];
  EXPECT_EQ(b.area, 2);
  // Two class-4 pixels touching only at a corner: two regions of area 1.
  const Region& d1 = w->regions.regions[w->regions.first[4]];
  ASSERT_GE(d1.next, 0);
  EXPECT_EQ(d1.area, 1);
  EXPECT_EQ(w->regions.regions[d1.next].area, 1);
  EXPECT_EQ(w->regions.first[0], -1);  // background is never a region
}

TEST(CmvisionRef, ClassListsAreSortedByDecreasingArea) {
  auto w = std::make_unique<Work>();
  ASSERT_EQ(label_pipeline({"1011101111111", "0000000000000", "1111111101100"}, *w), Status::kOk);
  std::vector<int> areas;
  for (int r = w->regions.first[1]; r >= 0; r = w->regions.regions[r].next) {
    areas.push_back(w->regions.regions[r].area);
  }
  EXPECT_EQ(areas, (std::vector<int>{8, 7, 3, 2, 1}));
}

TEST(CmvisionRef, RunOverflowKeepsCompleteRows) {
  auto w = std::make_unique<Work>();
  // A checkerboard: every pixel is a run, 208 per row (160 rows would need 33,280), and no two
  // class-1 pixels touch except at corners, so each is a region.
  std::vector<std::uint8_t> labels(bt::kPlaneBytes);
  for (int y = 0; y < 160; ++y) {
    for (int x = 0; x < 208; ++x) labels[static_cast<std::size_t>(y * 208 + x)] = static_cast<std::uint8_t>((x + y) & 1);
  }
  EXPECT_EQ(encode_runs(labels.data(), 208, 160, w->runs), Status::kRunsOverflow);
  EXPECT_EQ(w->runs.rows_encoded, kMaxRuns / 208);
  EXPECT_EQ(w->runs.count, w->runs.rows_encoded * 208);
  // What was encoded still connects and extracts.
  EXPECT_EQ(connect_runs(w->runs), Status::kOk);
  EXPECT_EQ(extract_regions(w->runs, w->regions), Status::kRegionsOverflow);
  EXPECT_EQ(w->regions.count, kMaxRegions);
}

TEST(CmvisionRef, MalformedRunListsAreRejected) {
  auto w = std::make_unique<Work>();
  ASSERT_EQ(label_pipeline({"11", "11"}, *w), Status::kOk);
  EXPECT_EQ(connect_runs(w->runs), Status::kBadInput);  // already connected: parents not fresh
  w->runs.count = kMaxRuns + 1;
  EXPECT_EQ(connect_runs(w->runs), Status::kBadInput);
  EXPECT_EQ(extract_regions(w->runs, w->regions), Status::kBadInput);
  w->runs.count = 2;
  w->runs.runs[1].parent = 5;  // points forward
  EXPECT_EQ(extract_regions(w->runs, w->regions), Status::kBadInput);
  EXPECT_EQ(encode_runs(nullptr, 2, 2, w->runs), Status::kBadInput);
}

// The synthetic lab frames through the whole reference pipeline: bit-exact on every target.
TEST(CmvisionRef, SyntheticFramesGolden) {
  aibo::test::Golden g("budget_cmvision_ref");
  const std::vector<std::uint8_t> table = bt::synthetic_table();
  auto w = std::make_unique<Work>();
  std::vector<std::uint8_t> labels(bt::kPlaneBytes);
  for (int i = 0; i < 3; ++i) {
    const bt::PlanarFrame f = bt::synthetic_frame(i);
    const std::vector<std::uint8_t> camera = bt::to_openr(f);
    const FrameBands bands{camera.data(), camera.data() + 2 * 208, camera.data() + 208, 208, 160,
                           6 * 208};
    Status s = Status::kOk;
    AIBO_EXPECT_NO_ALLOC({
      s = segment(bands, table.data(), labels.data());
      if (s == Status::kOk) s = encode_runs(labels.data(), 208, 160, w->runs);
      if (s == Status::kOk) s = connect_runs(w->runs);
      if (s == Status::kOk) s = extract_regions(w->runs, w->regions);
    });
    ASSERT_EQ(s, Status::kOk);
    const std::string k = "frame" + std::to_string(i);
    EXPECT_TRUE(g.blocks(k + "_labels", labels.data(), labels.size(), 208 * 16));
    aibo::test::Digest d;
    for (int r = 0; r < w->regions.count; ++r) {
      const Region& q = w->regions.regions[r];
      d.add_i32(q.area).add_i32(q.sum_x).add_i32(q.sum_y).add_u16(q.x_min).add_u16(q.y_min);
      d.add_u16(q.x_max).add_u16(q.y_max).add_i16(q.next).add_u8(q.label);
    }
    EXPECT_TRUE(g.digest(k + "_regions", d));
    std::vector<std::int64_t> summary{w->runs.count, w->regions.count};
    for (int c = 0; c < 7; ++c) {
      summary.push_back(w->regions.first[c] >= 0 ? w->regions.regions[w->regions.first[c]].area
                                                 : -1);
    }
    EXPECT_TRUE(g.values(k + "_summary", summary));
  }
}

}  // namespace
}  // namespace aibo::budget_ref
