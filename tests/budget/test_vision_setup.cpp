// The budget's firmware-pipeline workload set-up (workload/vision_setup.h): the colour cube built
// through firmware/vision's .tm import agrees with the CMVision table cell by cell, a broken
// class file is refused, and the budget frames through process_frame() give the same runs,
// regions, objects and lines on every target (golden), so the counts the budget gates are taken
// on come from a pipeline that did its job.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <vector>

#include "budget_frames.h"
#include "firmware/vision/vision_frame.h"
#include "hal/openr_image_layout.h"
#include "test_support/alloc_guard.h"
#include "test_support/digest.h"
#include "test_support/golden.h"
#include "vision_setup.h"

namespace aibo::budget_test {
namespace {

using vision::Label;

// default.col class index -> our label (kTekkotsuMapping), by hand.
Label expected_label(std::uint8_t cls) {
  switch (cls) {
    case 1: return Label::kWhite;
    case 2: return Label::kGreen;
    case 3: return Label::kYellow;
    case 4: return Label::kOrange;
    case 5: return Label::kPink;
    case 6: return Label::kBlue;
    default: return Label::kUnknown;
  }
}

void expect_cube_matches(const std::vector<std::uint8_t>& cells, const vision::DefaultCube& cube) {
  using C = vision::DefaultCube;
  int mismatches = 0;
  for (std::uint32_t iy = 0; iy < (1u << C::kYBits); ++iy)
    for (std::uint32_t icb = 0; icb < (1u << C::kCbBits); ++icb)
      for (std::uint32_t icr = 0; icr < (1u << C::kCrBits); ++icr) {
        const std::uint32_t y = vision::cell_centre_value(iy, C::kYBits);
        const std::uint32_t cb = vision::cell_centre_value(icb, C::kCbBits);
        const std::uint32_t cr = vision::cell_centre_value(icr, C::kCrBits);
        const std::uint8_t cls = cells[((y >> 4) << 12) | ((cb >> 2) << 6) | (cr >> 2)];
        mismatches += cube.cell(iy, icb, icr) != expected_label(cls);
      }
  EXPECT_EQ(mismatches, 0);
}

TEST(BudgetVisionSetup, SyntheticTableImportsCellByCell) {
  const std::vector<std::uint8_t> cells = synthetic_table();
  auto cube = std::make_unique<vision::DefaultCube>();
  ASSERT_EQ(import_cube(tmap_file_from_cells(cells), kTekkotsuCol, *cube), vision::TmapStatus::kOk);
  expect_cube_matches(cells, *cube);
}

TEST(BudgetVisionSetup, RealTableImportsCellByCell) {
  const std::string dir = test::shared_real_data_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/data/real absent";
  const std::string tm_path = dir + "/tekkotsu_ers7/thresholds/7general.tm";
  std::vector<std::uint8_t> tm;
  std::FILE* f = std::fopen(tm_path.c_str(), "rb");
  ASSERT_NE(f, nullptr);
  int c;
  while ((c = std::fgetc(f)) != EOF) tm.push_back(static_cast<std::uint8_t>(c));
  std::fclose(f);
  auto cube = std::make_unique<vision::DefaultCube>();
  // Our copy of default.col's classes must import the real table (the workload uses the file).
  ASSERT_EQ(import_cube(tm, kTekkotsuCol, *cube), vision::TmapStatus::kOk);
  expect_cube_matches(load_tmap(tm_path), *cube);
}

TEST(BudgetVisionSetup, BrokenClassFileIsRefused) {
  auto cube = std::make_unique<vision::DefaultCube>();
  EXPECT_EQ(import_cube(tmap_file_from_cells(synthetic_table()), "0 (1 2) \"x\"\n", *cube),
            vision::TmapStatus::kBadColFile);
  // Classes 1..6 of the table undeclared.
  EXPECT_EQ(import_cube(tmap_file_from_cells(synthetic_table()), "0 (1 2 3) \"unclassified\"\n",
                        *cube),
            vision::TmapStatus::kBadMapping);
  std::vector<std::uint8_t> truncated = tmap_file_from_cells(synthetic_table());
  truncated.pop_back();
  EXPECT_EQ(import_cube(truncated, kTekkotsuCol, *cube), vision::TmapStatus::kTruncated);
}

// The five synthetic budget frames through the whole-frame call, as the workload runs them.
TEST(BudgetVisionSetup, SyntheticFramesThroughProcessFrame) {
  auto cube = std::make_unique<vision::DefaultCube>();
  ASSERT_EQ(import_cube(tmap_file_from_cells(synthetic_table()), kTekkotsuCol, *cube),
            vision::TmapStatus::kOk);
  auto ws = std::make_unique<vision::VisionWorkspace>();
  auto out = std::make_unique<vision::FrameResult>();
  const vision::VisionParams params{};
  std::vector<std::int64_t> counts;
  test::Digest d;
  for (int i = 0; i < 5; ++i) {
    const std::vector<std::uint8_t> cam = to_openr(synthetic_frame(i));
    vision::FrameStatus s;
    AIBO_EXPECT_NO_ALLOC(s = vision::process_frame(cam.data(), cam.size(),
                                                   hal::openr::kDataTypeYCrCbHpf, 208, 160,
                                                   kBudgetPose, *cube, params, *ws, *out));
    ASSERT_EQ(s, vision::FrameStatus::kOk) << i;
    // The scene has a ball, pyramids and tape: the run and region stages must have work.
    EXPECT_GT(out->run_count, 100) << i;
    EXPECT_GT(out->region_count, 3) << i;
    EXPECT_EQ(out->flags & (vision::kRunsTruncated | vision::kRegionsTruncated), 0) << i;
    counts.insert(counts.end(), {out->run_count, out->region_count, out->objects.count,
                                 out->lines.line_count, out->flags});
    d.add_bytes(ws->labels.px, sizeof ws->labels.px);
    for (int r = 0; r < ws->regions.count; ++r) {
      const vision::Region& g = ws->regions.regions[r];
      d.add_u16(g.pixels).add_u16(g.centroid_x_q4).add_u16(g.centroid_y_q4).add_u8(g.label);
    }
  }
  test::Golden g("budget_vision");
  EXPECT_TRUE(g.values("synthetic_frames_runs_regions_objects_lines_flags", counts));
  EXPECT_TRUE(g.digest("synthetic_frames_labels_regions", d));
}

}  // namespace
}  // namespace aibo::budget_test
