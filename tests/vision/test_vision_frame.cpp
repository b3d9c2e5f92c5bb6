#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <vector>

#include "firmware/vision/cube_training.h"
#include "firmware/vision/vision_frame.h"
#include "test_support/alloc_guard.h"
#include "test_support/golden.h"
#include "vision_host/vision_host.h"

namespace aibo::vision {
using test::Digest;
using test::Golden;
namespace {

constexpr CameraPose kPose{-174533, 0, 0, 0, 0};  // head tilted 10 degrees down: horizon ~ row 50

class VisionFrame : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    cube_ = new DefaultCube();
    host::SceneSpec train_spec;
    train_spec.seed = 100;
    std::vector<std::uint8_t> truth;
    const auto img = host::synthetic_scene(train_spec, &truth);
    const auto samples = host::samples_from_image(img, truth, 1);
    auto ws = std::make_unique<TrainingWorkspace>();
    ASSERT_EQ(train_grid(samples.data(), samples.size(), TrainingParams{}, *ws), TrainStatus::kOk);
    ASSERT_EQ(derive_cube(*ws, *cube_), TrainStatus::kOk);
  }
  static void TearDownTestSuite() { delete cube_; }
  static DefaultCube* cube_;
};
DefaultCube* VisionFrame::cube_ = nullptr;

TEST_F(VisionFrame, WholeFrameOnASyntheticScene) {
  std::printf("sizeof FrameResult %zu, VisionWorkspace %zu, DefaultCube %zu\n", sizeof(FrameResult),
              sizeof(VisionWorkspace), sizeof(DefaultCube));
  host::SceneSpec spec;
  spec.seed = 7;
  std::vector<std::uint8_t> truth;
  const auto img = host::synthetic_scene(spec, &truth);
  const auto bytes = host::to_openr_frame(img);
  auto ws = std::make_unique<VisionWorkspace>();
  auto out = std::make_unique<FrameResult>();
  const VisionParams params;
  FrameStatus st;
  AIBO_EXPECT_NO_ALLOC(st = process_frame(bytes.data(), bytes.size(), 24, 208, 160, kPose, *cube_,
                                          params, *ws, *out));
  ASSERT_EQ(st, FrameStatus::kOk);
  ASSERT_EQ(out->status, FrameStatus::kOk);
  EXPECT_EQ(out->flags, 0);
  // Segmentation against the scene's ground truth.
  std::size_t ok = 0, n = 0;
  for (int y = 0; y < 159; ++y)
    for (int x = 0; x < 208; ++x, ++n)
      ok += ws->labels.px[y][x] == truth[static_cast<std::size_t>(y * 208 + x)];
  std::printf("segmentation %.2f %%, runs %u, regions %u, objects %u, lines %u, intersections %u\n",
              100.0 * ok / n, out->run_count, out->region_count, out->objects.count,
              out->lines.line_count, out->lines.intersection_count);
  EXPECT_GT(static_cast<double>(ok) / n, 0.97);
  bool ball = false, beacon = false, goal = false;
  for (int i = 0; i < out->objects.count; ++i) {
    const VisionObject& o = out->objects.objects[i];
    if (o.type == ObjectType::kBall) {
      ball = true;
      EXPECT_NEAR(o.centroid_x_q4 / 16.0, 120, 1.5);
      EXPECT_NEAR(o.centroid_y_q4 / 16.0, 120, 1.5);
    }
    beacon |= o.type == ObjectType::kBeaconPinkOverYellow;
    goal |= o.type == ObjectType::kGoalBlue;
  }
  EXPECT_TRUE(ball);
  EXPECT_TRUE(beacon);
  EXPECT_TRUE(goal);
  EXPECT_GE(out->lines.line_count, 1);

  // Golden digests of every stage.
  Golden g("vision_frame");
  EXPECT_TRUE(g.blocks("labels", ws->labels.px, sizeof ws->labels.px, 208 * 16));
  Digest runs;
  for (int i = 0; i < ws->runs.count; ++i) {
    const auto& r = ws->runs.runs[i];
    runs.add_u8(r.x).add_u8(r.y).add_u8(r.length).add_u8(r.label).add_u16(r.region);
  }
  EXPECT_TRUE(g.digest("runs", runs));
  Digest regions;
  for (int i = 0; i < ws->regions.count; ++i) {
    const Region& r = ws->regions.regions[i];
    regions.add_u16(r.pixels)
        .add_u16(r.centroid_x_q4)
        .add_u16(r.centroid_y_q4)
        .add_u16(r.density_q8);
    regions.add_u8(r.x_min).add_u8(r.y_min).add_u8(r.x_max).add_u8(r.y_max).add_u8(r.label);
  }
  EXPECT_TRUE(g.digest("regions", regions));
  Digest horizon;
  horizon.add_bool(out->horizon.valid).add_i32(out->horizon.v_at_left_q4);
  horizon.add_i32(out->horizon.v_at_right_q4)
      .add_i32(out->horizon.up_x_q14)
      .add_i32(out->horizon.up_y_q14);
  EXPECT_TRUE(g.digest("horizon", horizon));
  Digest objects;
  for (int i = 0; i < out->objects.count; ++i) {
    const VisionObject& o = out->objects.objects[i];
    objects.add_u8(static_cast<std::uint8_t>(o.type)).add_u16(o.probability_q15);
    objects.add_u16(o.region[0]).add_u16(o.region[1]).add_i32(o.x_mm).add_i32(o.y_mm);
    objects.add_i32(o.distance_mm).add_i32(o.bearing_urad);
  }
  EXPECT_TRUE(g.digest("objects", objects));
  Digest lines;
  for (int i = 0; i < out->lines.edge_count; ++i)
    lines.add_i32(out->lines.edges[i].x_q4)
        .add_i32(out->lines.edges[i].y_q4)
        .add_u8(static_cast<std::uint8_t>(out->lines.edges[i].type));
  for (int i = 0; i < out->lines.line_count; ++i) {
    const FieldLine& l = out->lines.lines[i];
    lines.add_i32(l.dir_x_q14).add_i32(l.dir_y_q14).add_i32(l.mean_x_q4).add_i32(l.mean_y_q4);
    lines.add_i32(l.ground_x0_mm)
        .add_i32(l.ground_y0_mm)
        .add_i32(l.ground_x1_mm)
        .add_i32(l.ground_y1_mm);
  }
  for (int i = 0; i < out->lines.intersection_count; ++i) {
    const LineIntersection& x = out->lines.intersections[i];
    lines.add_i32(x.x_q4).add_i32(x.y_q4).add_i32(x.ground_x_mm).add_i32(x.ground_y_mm);
  }
  EXPECT_TRUE(g.digest("lines", lines));
}

TEST_F(VisionFrame, BadFramesAreRejectedWithAnEmptyResult) {
  std::vector<std::uint8_t> bytes(hal::openr::kFrameBytes, 128);
  auto ws = std::make_unique<VisionWorkspace>();
  auto out = std::make_unique<FrameResult>();
  const VisionParams params;
  auto run = [&](const std::uint8_t* d, std::size_t n, std::uint32_t type, int w, int h,
                 const VisionParams& p) {
    FrameStatus s;
    AIBO_EXPECT_NO_ALLOC(s = process_frame(d, n, type, w, h, kPose, *cube_, p, *ws, *out));
    EXPECT_EQ(out->status, s);
    if (s != FrameStatus::kOk) {
      EXPECT_EQ(out->objects.count, 0);
      EXPECT_EQ(out->lines.line_count, 0);
      EXPECT_EQ(out->run_count, 0);
    }
    return s;
  };
  EXPECT_EQ(run(bytes.data(), bytes.size() - 6, 24, 208, 160, params), FrameStatus::kWrongSize);
  EXPECT_EQ(run(bytes.data(), bytes.size(), 1, 208, 160, params), FrameStatus::kWrongType);
  EXPECT_EQ(run(nullptr, bytes.size(), 24, 208, 160, params), FrameStatus::kNullFrame);
  EXPECT_EQ(run(bytes.data(), bytes.size(), 24, 160, 208, params), FrameStatus::kWrongDimensions);
  VisionParams bad;
  bad.merge_gap_px = 99;
  EXPECT_EQ(run(bytes.data(), bytes.size(), 24, 208, 160, bad), FrameStatus::kBadParams);
  EXPECT_EQ(run(bytes.data(), bytes.size(), 24, 208, 160, params), FrameStatus::kOk);
  // The M layer (104x80) is accepted too.
  EXPECT_EQ(run(bytes.data(), 6u * 104 * 80, 24, 104, 80, params), FrameStatus::kOk);
}

TEST_F(VisionFrame, AWalkingRobotsFramesTakeTheWalkingLineParams) {
  // frame_line_params: the standing parameters as they are, or with walking_lines in place.
  VisionParams params;
  params.lines.wall_dip_px = 12;
  params.lines.further_reach_px = 0;
  params.walking_lines.wall_dip_px = 3;
  params.walking_lines.further_reach_px = 40;
  LineParams lp = frame_line_params(params);
  EXPECT_EQ(lp.wall_dip_px, 12);
  EXPECT_EQ(lp.further_reach_px, 0);
  params.walking = true;
  lp = frame_line_params(params);
  EXPECT_EQ(lp.wall_dip_px, 3);
  EXPECT_EQ(lp.further_reach_px, 40);
  EXPECT_EQ(lp.scan_spacing_px, params.lines.scan_spacing_px);  // the rest as it is
  // process_frame on a walking robot's frame: the lines of the standing path with those values.
  host::SceneSpec spec;
  spec.seed = 7;
  std::vector<std::uint8_t> truth;
  const auto bytes = host::to_openr_frame(host::synthetic_scene(spec, &truth));
  auto ws = std::make_unique<VisionWorkspace>();
  auto walk = std::make_unique<FrameResult>();
  auto stand = std::make_unique<FrameResult>();
  VisionParams walking;  // the defaults
  walking.walking = true;
  FrameStatus st;
  AIBO_EXPECT_NO_ALLOC(st = process_frame(bytes.data(), bytes.size(), 24, 208, 160, kPose, *cube_,
                                          walking, *ws, *walk));
  ASSERT_EQ(st, FrameStatus::kOk);
  VisionParams as_standing;
  as_standing.lines.wall_dip_px = as_standing.walking_lines.wall_dip_px;
  as_standing.lines.further_reach_px = as_standing.walking_lines.further_reach_px;
  ASSERT_EQ(process_frame(bytes.data(), bytes.size(), 24, 208, 160, kPose, *cube_, as_standing, *ws,
                          *stand),
            FrameStatus::kOk);
  ASSERT_EQ(walk->lines.edge_count, stand->lines.edge_count);
  ASSERT_EQ(walk->lines.line_count, stand->lines.line_count);
  for (int i = 0; i < walk->lines.edge_count; ++i) {
    EXPECT_EQ(walk->lines.edges[i].x_q4, stand->lines.edges[i].x_q4) << i;
    EXPECT_EQ(walk->lines.edges[i].y_q4, stand->lines.edges[i].y_q4) << i;
  }
  // The walking values are checked as the standing ones are, and only on a walking frame.
  walking.walking_lines.wall_dip_px = -1;
  EXPECT_EQ(process_frame(bytes.data(), bytes.size(), 24, 208, 160, kPose, *cube_, walking, *ws,
                          *walk),
            FrameStatus::kBadParams);
  walking.walking = false;
  EXPECT_EQ(process_frame(bytes.data(), bytes.size(), 24, 208, 160, kPose, *cube_, walking, *ws,
                          *walk),
            FrameStatus::kOk);
}

TEST_F(VisionFrame, OverflowingPoolsAreFlaggedAndTheResultStaysValid) {
  // Every pixel a different colour from its neighbours: a pathological frame.
  host::HostImage img;
  img.width = 208;
  img.height = 160;
  const std::uint8_t pal[2][3] = {{113, 118, 201}, {78, 151, 92}};  // pink, blue means
  for (int y = 0; y < 160; ++y)
    for (int x = 0; x < 208; ++x) {
      const auto& c = pal[(x + y) & 1];
      img.y.push_back(c[0]);
      img.cb.push_back(c[1]);
      img.cr.push_back(c[2]);
    }
  const auto bytes = host::to_openr_frame(img);
  auto ws = std::make_unique<VisionWorkspace>();
  auto out = std::make_unique<FrameResult>();
  ASSERT_EQ(process_frame(bytes.data(), bytes.size(), 24, 208, 160, kPose, *cube_, VisionParams{},
                          *ws, *out),
            FrameStatus::kOk);
  EXPECT_TRUE(out->flags & kRunsTruncated);
  EXPECT_TRUE(out->flags & kRegionsTruncated);
  EXPECT_EQ(out->objects.count, 0);
}

}  // namespace
}  // namespace aibo::vision

namespace aibo::vision {
namespace {

// The HAL's checked view gives the same result as the raw bytes, and an empty view is refused.
TEST_F(VisionFrame, HalFrameViewGivesTheSameResult) {
  host::SceneSpec spec;
  spec.seed = 9;
  const auto bytes = host::to_openr_frame(host::synthetic_scene(spec, nullptr));
  hal::FrameView view;
  ASSERT_EQ(
      hal::FrameView::make(bytes.data(), bytes.size(), hal::openr_high_layer_geometry(), &view),
      hal::Status::kOk);
  auto ws = std::make_unique<VisionWorkspace>();
  auto a = std::make_unique<FrameResult>();
  auto b = std::make_unique<FrameResult>();
  const VisionParams params;
  FrameStatus st;
  AIBO_EXPECT_NO_ALLOC(st = process_frame(view, kPose, *cube_, params, *ws, *a));
  ASSERT_EQ(st, FrameStatus::kOk);
  ASSERT_EQ(process_frame(bytes.data(), bytes.size(), 24, 208, 160, kPose, *cube_, params, *ws, *b),
            FrameStatus::kOk);
  EXPECT_EQ(a->objects.count, b->objects.count);
  EXPECT_EQ(a->run_count, b->run_count);
  EXPECT_EQ(a->lines.line_count, b->lines.line_count);
  for (int i = 0; i < a->objects.count; ++i)
    EXPECT_EQ(a->objects.objects[i].distance_mm, b->objects.objects[i].distance_mm);
  EXPECT_EQ(process_frame(hal::FrameView(), kPose, *cube_, params, *ws, *a),
            FrameStatus::kNullFrame);
  EXPECT_EQ(a->objects.count, 0);
}

}  // namespace
}  // namespace aibo::vision
