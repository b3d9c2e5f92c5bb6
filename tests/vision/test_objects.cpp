#include <gtest/gtest.h>

#include <memory>

#include "firmware/vision/objects.h"
#include "label_images.h"
#include "test_support/alloc_guard.h"
#include "test_support/golden.h"

namespace aibo::vision {
using test::Digest;
using test::Golden;
namespace {

constexpr std::int32_t kTilt10Down = -174533;  // 10 degrees: horizon near row 50

struct Scene {
  std::unique_ptr<LabelImage> img = blank_image();
  std::unique_ptr<RunList> runs = std::make_unique<RunList>();
  std::unique_ptr<RegionList> regions = std::make_unique<RegionList>();
  void box(int x0, int y0, int x1, int y1, Label l) {
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) img->px[y][x] = label_index(l);
  }
  void disc(int cx, int cy, int r, Label l) {
    for (int y = cy - r; y <= cy + r; ++y)
      for (int x = cx - r; x <= cx + r; ++x)
        if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r && x >= 0 && y >= 0 && x < 208 &&
            y < 160)
          img->px[y][x] = label_index(l);
  }
  ObjectList recognise(std::int32_t tilt = kTilt10Down) {
    encode_runs(*img, kObjectLabels, *runs);
    form_regions(*runs, 0, *regions);
    const CameraFrame cam = camera_frame(CameraPose{tilt, 0, 0, 0, 0}, CameraModel{});
    const Horizon hz = compute_horizon(cam, 208);
    ObjectList out{};
    AIBO_EXPECT_NO_ALLOC(recognise_objects(*regions, 208, 160, cam, hz, ObjectParams{}, out));
    return out;
  }
};

const VisionObject* find(const ObjectList& l, ObjectType t) {
  for (int i = 0; i < l.count; ++i)
    if (l.objects[i].type == t) return &l.objects[i];
  return nullptr;
}

TEST(Objects, ConformityIsTheRatio) {
  EXPECT_EQ(conformity_q15(384, 512), 24576);  // the paper: expected 2.0, observed 1.5 -> 0.75
  EXPECT_EQ(conformity_q15(512, 384), 24576);
  EXPECT_EQ(conformity_q15(7, 7), 32768);
  EXPECT_EQ(conformity_q15(0, 7), 0);
}

TEST(Objects, BallBeaconGoalAndRobot) {
  Scene s;
  s.disc(100, 120, 10, Label::kOrange);
  s.box(160, 10, 171, 21, Label::kPink);    // 12 x 12 above
  s.box(160, 22, 171, 33, Label::kYellow);  // 12 x 12 below: aspect 24/12 = 2.0
  s.box(20, 38, 69, 56, Label::kBlue);      // goal 50 x 19 across the horizon
  s.box(175, 70, 199, 85, Label::kRed);
  const ObjectList l = s.recognise();
  const VisionObject* ball = find(l, ObjectType::kBall);
  ASSERT_NE(ball, nullptr);
  EXPECT_GT(ball->probability_q15, 29000);
  EXPECT_GT(ball->x_mm, 200);
  // Left of centre in the image = positive bearing.
  EXPECT_GT(ball->bearing_urad, 0);
  const VisionObject* beacon = find(l, ObjectType::kBeaconPinkOverYellow);
  ASSERT_NE(beacon, nullptr);
  EXPECT_EQ(beacon->probability_q15, 32768);
  EXPECT_LT(beacon->bearing_urad, 0);
  // Depth f * 200 mm / 24 px = 1,669 mm along the optical axis; the beacon's centre (166, 22) lies
  // 32 px right of and 63 px above the image centre, and the camera is 164 mm ahead of the body
  // origin: by hand, x 1,899 mm, y -532 mm, distance 1,972 mm.
  EXPECT_NEAR(beacon->distance_mm, 1972, 20);
  EXPECT_EQ(find(l, ObjectType::kBeaconYellowOverPink), nullptr);
  const VisionObject* goal = find(l, ObjectType::kGoalBlue);
  ASSERT_NE(goal, nullptr);
  EXPECT_EQ(find(l, ObjectType::kGoalYellow), nullptr);  // the beacon's yellow is not a goal
  ASSERT_NE(find(l, ObjectType::kRobotRed), nullptr);
  Digest d;
  for (int i = 0; i < l.count; ++i) {
    const VisionObject& o = l.objects[i];
    d.add_u8(static_cast<std::uint8_t>(o.type)).add_u16(o.probability_q15).add_i32(o.x_mm);
    d.add_i32(o.y_mm).add_i32(o.distance_mm).add_i32(o.bearing_urad);
  }
  Golden g("vision_objects");
  EXPECT_TRUE(g.digest("scene", d));
}

TEST(Objects, AspectConformityGivesTheProbability) {
  Scene s;
  s.box(160, 10, 175, 21, Label::kBlue);  // 16 wide, 12 high
  s.box(160, 22, 175, 33, Label::kPink);  // beacon 16 x 24: aspect 1.5
  const ObjectList l = s.recognise();
  const VisionObject* b = find(l, ObjectType::kBeaconBlueOverPink);
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->probability_q15, 24576);  // 0.75
}

TEST(Objects, HorizonAndShapeConstraintsRejectSpuriousRegions) {
  Scene s;
  s.disc(100, 15, 8, Label::kOrange);         // "ball" far above the horizon: a person's shirt
  s.box(10, 100, 60, 101, Label::kPink);      // a thin pink strip, no partner
  s.box(120, 120, 121, 150, Label::kYellow);  // a thin yellow stick: too sparse for a goal? aspect
  const ObjectList l = s.recognise();
  EXPECT_EQ(find(l, ObjectType::kBall), nullptr);
  EXPECT_EQ(find(l, ObjectType::kBeaconPinkOverYellow), nullptr);
  EXPECT_EQ(find(l, ObjectType::kGoalYellow), nullptr);
  // Looking down steeply, the same ball is below the horizon and accepted.
  Scene s2;
  s2.disc(100, 15, 8, Label::kOrange);
  EXPECT_NE(find(s2.recognise(-700000), ObjectType::kBall), nullptr);
}

TEST(Objects, NoiseOnlyFramesGiveNothingAndWorkStaysBounded) {
  Scene s;
  *s.img = *make_checkerboard(1, Label::kOrange, Label::kPink);
  const ObjectList l = s.recognise();
  EXPECT_EQ(l.count, 0);
}

}  // namespace
}  // namespace aibo::vision
