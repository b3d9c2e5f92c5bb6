#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "firmware/vision/cube_training.h"
#include "test_support/alloc_guard.h"
#include "test_support/golden.h"
#include "vision_host/vision_host.h"

namespace aibo::vision {
using test::Digest;
using test::Golden;
namespace {

double accuracy(const Cube64Nibble& c, const std::vector<LabelledSample>& s) {
  std::size_t ok = 0;
  for (const auto& p : s) ok += c.lookup(p.y, p.cb, p.cr) == p.label;
  return static_cast<double>(ok) / static_cast<double>(s.size());
}

TEST(CubeTraining, CsvSamplesParseAndBadLinesAreNamed) {
  std::vector<LabelledSample> s;
  std::string err;
  ASSERT_TRUE(host::parse_samples_csv("Y,Cb,Cr,label\n53,123,100,green\n# c\n1,2,3,4\n", &s, &err))
      << err;
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].label, Label::kGreen);
  EXPECT_EQ(s[1].label, Label::kOrange);
  EXPECT_FALSE(host::parse_samples_csv("1,2,3,purple\n", &s, &err));
  EXPECT_NE(err.find("purple"), std::string::npos);
  EXPECT_FALSE(host::parse_samples_csv("1,2,300,green\n", &s, &err));
}

TEST(CubeTraining, RejectsBadInput) {
  auto ws = std::make_unique<TrainingWorkspace>();
  TrainingParams p;
  EXPECT_EQ(train_grid(nullptr, 0, p, *ws), TrainStatus::kNoSamples);
  LabelledSample bad{1, 2, 3, static_cast<Label>(12)};
  EXPECT_EQ(train_grid(&bad, 1, p, *ws), TrainStatus::kBadLabel);
  LabelledSample ok{1, 2, 3, Label::kGreen};
  p.radius[2] = kMaxTrainRadius + 1;
  EXPECT_EQ(train_grid(&ok, 1, p, *ws), TrainStatus::kBadRadius);
}

TEST(CubeTraining, NearestNeighbourFillsAroundALabelledCell) {
  auto ws = std::make_unique<TrainingWorkspace>();
  TrainingParams p;
  p.space = TrainSpace::kYCbCr;
  const LabelledSample s[] = {{100, 100, 100, Label::kPink}, {100, 100, 140, Label::kBlue}};
  ASSERT_EQ(train_grid(s, 2, p, *ws), TrainStatus::kOk);
  EXPECT_EQ(ws->labelled_cells, 2u);
  // Cells within radius 2 of the pink cell (25,25,25) are pink, farther ones unknown.
  EXPECT_EQ(ws->grid_label[train_grid_cell(TrainSpace::kYCbCr, 100, 100, 100)],
            label_index(Label::kPink));
  EXPECT_EQ(ws->grid_label[train_grid_cell(TrainSpace::kYCbCr, 104, 104, 100)],
            label_index(Label::kPink));
  EXPECT_EQ(ws->grid_label[train_grid_cell(TrainSpace::kYCbCr, 108, 104, 100)], 0);
  EXPECT_EQ(ws->grid_label[train_grid_cell(TrainSpace::kYCbCr, 100, 100, 136)],
            label_index(Label::kBlue));
}

// Synthetic pixels around the ERS-7 patch statistics: train on one draw, test on another.
TEST(CubeTraining, LabAndYCbCrTrainingOnPatchStatistics) {
  const auto train = host::synthetic_patch_samples(11, 3000);
  const auto test = host::synthetic_patch_samples(12, 2000);
  auto ws = std::make_unique<TrainingWorkspace>();
  auto cube_lab = std::make_unique<Cube64Nibble>();
  auto cube_yuv = std::make_unique<Cube64Nibble>();
  TrainingParams p;
  p.space = TrainSpace::kLab;
  TrainStatus st;
  AIBO_EXPECT_NO_ALLOC(st = train_grid(train.data(), train.size(), p, *ws));
  ASSERT_EQ(st, TrainStatus::kOk);
  const std::uint32_t lab_cells = ws->labelled_cells;
  ASSERT_EQ(derive_cube(*ws, *cube_lab), TrainStatus::kOk);
  p.space = TrainSpace::kYCbCr;
  ASSERT_EQ(train_grid(train.data(), train.size(), p, *ws), TrainStatus::kOk);
  ASSERT_EQ(derive_cube(*ws, *cube_yuv), TrainStatus::kOk);
  const double a_lab = accuracy(*cube_lab, test), a_yuv = accuracy(*cube_yuv, test);
  std::printf("synthetic patches: LAB-trained %.2f %%, YCbCr-trained %.2f %% (LAB cells %u)\n",
              100 * a_lab, 100 * a_yuv, lab_cells);
  EXPECT_GT(a_lab, 0.95);
  EXPECT_GT(a_yuv, 0.95);
  Digest d;
  d.add_bytes(cube_lab->dense_bytes(), Cube64Nibble::kBytes);
  Digest d2;
  d2.add_bytes(cube_yuv->dense_bytes(), Cube64Nibble::kBytes);
  Golden g("vision_training");
  EXPECT_TRUE(g.digest("lab_cube64_nibble", d));
  EXPECT_TRUE(g.digest("ycbcr_cube64_nibble", d2));
}

TEST(CubeTraining, DownsampleMajority) {
  auto src = std::make_unique<Cube128Byte>();
  src->fill([](std::uint32_t iy, std::uint32_t icb, std::uint32_t icr) {
    // In each 2x2x2 block: 5 pink, 3 blue.
    const std::uint32_t k = (iy & 1u) * 4 + (icb & 1u) * 2 + (icr & 1u);
    return k < 5 ? Label::kPink : Label::kBlue;
  });
  auto dst = std::make_unique<Cube64Nibble>();
  ASSERT_EQ(downsample_majority(*src, *dst), CubeStatus::kOk);
  EXPECT_EQ(dst->cell(3, 4, 5), Label::kPink);
}

}  // namespace
}  // namespace aibo::vision
