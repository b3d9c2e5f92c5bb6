#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "firmware/vision/run_length.h"
#include "label_images.h"
#include "test_support/alloc_guard.h"
#include "test_support/golden.h"

namespace aibo::vision {
using test::Digest;
using test::Golden;
namespace {

// Decoding the runs gives back exactly the masked pixels.
void expect_runs_reproduce(const LabelImage& img, LabelMask mask) {
  auto runs = std::make_unique<RunList>();
  AIBO_EXPECT_NO_ALLOC(encode_runs(img, mask, *runs));
  // Reference run counts per row decide how many whole rows fit the pool.
  int fit_rows = 0;
  long total = 0;
  for (int y = 0; y < img.height; ++y) {
    int n = 0;
    for (int x = 0; x < img.width; ++x)
      if (((mask >> img.px[y][x]) & 1) && (x == 0 || img.px[y][x - 1] != img.px[y][x])) ++n;
    if (total + n > kMaxRuns) break;
    total += n;
    ++fit_rows;
  }
  ASSERT_EQ(runs->rows_complete, fit_rows);
  ASSERT_EQ(runs->truncated, fit_rows < img.height);
  ASSERT_EQ(runs->count, total);
  std::vector<int> decoded(static_cast<std::size_t>(img.width * img.height), -1);
  for (int y = 0; y < img.height; ++y) {
    int last_end = -1;
    for (std::uint32_t i = runs->row_start[y]; i < runs->row_start[y + 1]; ++i) {
      const aibo::vision::Run& r = runs->runs[i];
      ASSERT_EQ(r.y, y);
      ASSERT_GE(r.length, 1);
      ASSERT_GE(static_cast<int>(r.x), last_end);  // sorted, disjoint
      last_end = r.x + r.length;
      for (int x = r.x; x < r.x + r.length; ++x)
        decoded[static_cast<std::size_t>(y * img.width + x)] = r.label;
    }
  }
  for (int y = 0; y < fit_rows; ++y)
    for (int x = 0; x < img.width; ++x) {
      const int l = img.px[y][x];
      const bool in = ((mask >> l) & 1) != 0;
      ASSERT_EQ(decoded[static_cast<std::size_t>(y * img.width + x)], in ? l : -1) << x << "," << y;
    }
  // Maximal: no two touching runs of one row share a label.
  for (std::uint32_t i = 0; i + 1 < runs->count; ++i) {
    const aibo::vision::Run& a = runs->runs[i];
    const aibo::vision::Run& b = runs->runs[i + 1];
    if (a.y == b.y && a.x + a.length == b.x) {
      ASSERT_NE(a.label, b.label);
    }
  }
}

TEST(RunLength, RandomAndAdversarialImages) {
  for (const auto& named : test_label_images()) {
    SCOPED_TRACE(named.name);
    expect_runs_reproduce(*named.img, kObjectLabels);
    expect_runs_reproduce(*named.img, kAllLabels);
  }
}

TEST(RunLength, PoolOverflowDropsWholeRowsAndSaysSo) {
  auto img = make_checkerboard(1);
  auto runs = std::make_unique<RunList>();
  encode_runs(*img, kAllLabels, *runs);
  EXPECT_TRUE(runs->truncated);
  EXPECT_EQ(runs->rows_complete, kMaxRuns / 208);  // 208 runs per row
  EXPECT_EQ(runs->count, runs->rows_complete * 208);
  EXPECT_EQ(runs->row_start[160], runs->count);
  for (int y = runs->rows_complete; y <= 160; ++y) EXPECT_EQ(runs->row_start[y], runs->count);
  // 4-pixel squares: 52 runs a row (8,320 in all) overflow, but the object colours alone (half of
  // them, the other half white) fit: the reason the encoder skips green and white.
  auto img2 = make_checkerboard(4, Label::kPink, Label::kWhite);
  encode_runs(*img2, kAllLabels, *runs);
  EXPECT_TRUE(runs->truncated);
  encode_runs(*img2, kObjectLabels, *runs);
  EXPECT_FALSE(runs->truncated);
  EXPECT_EQ(runs->count, 26 * 160);
}

TEST(RunLength, OutOfRangeLabelsAreNotEncoded) {
  auto img = make_uniform(Label::kPink);
  img->px[3][4] = 200;
  auto runs = std::make_unique<RunList>();
  encode_runs(*img, kAllLabels, *runs);
  EXPECT_EQ(runs->row_start[4] - runs->row_start[3], 2);
}

}  // namespace
}  // namespace aibo::vision
