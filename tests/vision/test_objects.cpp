#include <cstring>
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
  ObjectList recognise(std::int32_t tilt = kTilt10Down, std::int32_t nod = 0) {
    return recognise_pose(CameraPose{tilt, 0, nod, 0, 0});
  }
  ObjectList recognise_pose(const CameraPose& pose, const ObjectParams& params = ObjectParams{}) {
    encode_runs(*img, kObjectLabels, *runs);
    form_regions(*runs, 0, *regions);
    const CameraFrame cam = camera_frame(pose, CameraModel{});
    const Horizon hz = compute_horizon(cam, 208);
    ObjectList out{};
    AIBO_EXPECT_NO_ALLOC(
        recognise_objects(*regions, 208, 160, cam, hz, params, out, img.get()));
    return out;
  }
};

// The horizon's row at the image centre and the camera's height (mm) for a head tilt.
int horizon_row(std::int32_t tilt = kTilt10Down) {
  const Horizon hz = compute_horizon(camera_frame(CameraPose{tilt, 0, 0, 0, 0}, CameraModel{}), 208);
  return (hz.v_at_left_q4 + hz.v_at_right_q4) / 32;
}
double camera_height_mm(std::int32_t tilt = kTilt10Down) {
  return camera_frame(CameraPose{tilt, 0, 0, 0, 0}, CameraModel{}).pos_dmm[2] / 10.0;
}

int count(const ObjectList& l, ObjectType t) {
  int n = 0;
  for (int i = 0; i < l.count; ++i) n += l.objects[i].type == t ? 1 : 0;
  return n;
}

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

// A ball, a pink-over-yellow beacon, a blue goal and a red robot whose box ends at robot_bottom.
void ball_beacon_goal_and_robot(Scene& s, int robot_bottom) {
  s.disc(100, 120, 10, Label::kOrange);
  s.box(160, 10, 171, 21, Label::kPink);    // 12 x 12 above
  s.box(160, 22, 171, 33, Label::kYellow);  // 12 x 12 below: aspect 24/12 = 2.0
  s.box(20, 38, 69, 56, Label::kBlue);      // goal 50 x 19 across the horizon
  s.box(175, 70, 199, robot_bottom, Label::kRed);
}

TEST(Objects, BallBeaconGoalAndRobot) {
  Scene s;
  ball_beacon_goal_and_robot(s, 85);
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

TEST(Objects, OnlyTheTypesOfTheWorldModelAreReported) {
  // The scene of BallBeaconGoalAndRobot in a world without goals (ObjectParams::types, the
  // corridors of host_sim): the blue box is no goal there, and every other report is the same,
  // field for field.
  Scene s;
  ball_beacon_goal_and_robot(s, 85);
  const ObjectList all = s.recognise();
  ASSERT_NE(find(all, ObjectType::kGoalBlue), nullptr);
  ObjectParams no_goals;
  no_goals.types = kAllObjectTypes & ~kGoalTypes;
  const ObjectList l = s.recognise_pose(CameraPose{kTilt10Down, 0, 0, 0, 0}, no_goals);
  EXPECT_EQ(find(l, ObjectType::kGoalBlue), nullptr);
  EXPECT_EQ(l.count, all.count - 1);
  static_assert(sizeof(VisionObject) == 32, "no padding: memcmp compares the fields");
  int k = 0;
  for (int i = 0; i < all.count; ++i) {
    if (all.objects[i].type == ObjectType::kGoalBlue) continue;
    ASSERT_LT(k, l.count);
    EXPECT_EQ(std::memcmp(&l.objects[k], &all.objects[i], sizeof(VisionObject)), 0) << i;
    ++k;
  }
  // Only the ball: the bits above the nine types are ignored.
  ObjectParams ball;
  ball.types = static_cast<std::uint16_t>(object_type_bit(ObjectType::kBall) | 0xfe00u);
  const ObjectList b = s.recognise_pose(CameraPose{kTilt10Down, 0, 0, 0, 0}, ball);
  ASSERT_EQ(b.count, 1);
  EXPECT_EQ(b.objects[0].type, ObjectType::kBall);
  // None: nothing.
  ObjectParams none;
  none.types = 0;
  EXPECT_EQ(s.recognise_pose(CameraPose{kTilt10Down, 0, 0, 0, 0}, none).count, 0);
}

TEST(Objects, AspectConformityGivesTheProbability) {
  Scene s;
  s.box(160, 10, 175, 21, Label::kBlue);  // 16 wide, 12 high
  s.box(160, 22, 175, 33, Label::kPink);  // beacon 16 x 24: aspect 1.5
  const ObjectList l = s.recognise();
  const VisionObject* b = find(l, ObjectType::kBeaconBlueOverPink);
  ASSERT_NE(b, nullptr);
  // Each extent is uncertain by one pixel: the aspect nearest 2.0 that 16 x 24 allows is 25 / 15 =
  // 1.67 (426 in Q8) -> 0.83, not the paper's 0.75 for an exact 1.5.
  EXPECT_EQ(b->probability_q15, conformity_q15(25 * 256 / 15, 512));
  // A large beacon, where the pixel matters little: 60 x 90 -> 91 / 59 = 1.54 -> 0.77.
  Scene big;
  big.box(100, 10, 159, 54, Label::kBlue);
  big.box(100, 55, 159, 99, Label::kPink);
  const ObjectList bb_list = big.recognise();
  const VisionObject* bb = find(bb_list, ObjectType::kBeaconBlueOverPink);
  ASSERT_NE(bb, nullptr);
  EXPECT_EQ(bb->probability_q15, conformity_q15(91 * 256 / 59, 512));
}

TEST(Objects, SmallBeaconWithinAPixelOfItsShapeConforms) {
  // 4 x 12: aspect 3.0, but each extent may be a pixel off: the nearest aspect to 2.0 that the
  // box allows is 11 / 5 = 2.2 (563 in Q8). Density 1.
  Scene s;
  s.box(60, 20, 63, 25, Label::kPink);
  s.box(60, 26, 63, 31, Label::kYellow);
  const ObjectList b_list = s.recognise();
  const VisionObject* b = find(b_list, ObjectType::kBeaconPinkOverYellow);
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->probability_q15, conformity_q15(11 * 256 / 5, 512));
  // Band widths 4 and 6 differ by two measurement tolerances only: they conform fully (aspect
  // 12 / 6 = 2.0).
  Scene w;
  w.box(60, 20, 63, 25, Label::kPink);
  w.box(59, 26, 64, 31, Label::kYellow);
  const ObjectList bw_list = w.recognise();
  const VisionObject* bw = find(bw_list, ObjectType::kBeaconPinkOverYellow);
  ASSERT_NE(bw, nullptr);
  EXPECT_EQ(bw->probability_q15, 32768);
  // 4 and 8: 5 / 7 after the tolerance (the aspect 12 / 8 is within a pixel of 2.0: 13 / 7 ...).
  Scene w8;
  w8.box(60, 20, 63, 25, Label::kPink);
  w8.box(58, 26, 65, 31, Label::kYellow);
  const ObjectList b8_list = w8.recognise();
  const VisionObject* b8 = find(b8_list, ObjectType::kBeaconPinkOverYellow);
  ASSERT_NE(b8, nullptr);
  EXPECT_LT(b8->probability_q15, conformity_q15(5, 7) + 1);
}

TEST(Objects, ABandCutByTheBorderCanOnlyLookNarrower) {
  // The yellow band cut by the right border shows 8 of its 12 columns: a beacon.
  Scene cut;
  cut.box(192, 20, 203, 31, Label::kPink);
  cut.box(200, 32, 207, 43, Label::kYellow);
  EXPECT_NE(find(cut.recognise(), ObjectType::kBeaconPinkOverYellow), nullptr);
  // A 4-px pink speck on a yellow region cut by the border and 16 wide: the cut yellow is at
  // least that wide, four times the pink (5 / 15 after the tolerance): no beacon.
  Scene speck;
  speck.box(192, 20, 195, 23, Label::kPink);
  speck.box(192, 24, 207, 47, Label::kYellow);
  EXPECT_EQ(find(speck.recognise(), ObjectType::kBeaconPinkOverYellow), nullptr);
}

TEST(Objects, CurvedBoundaryOfAWideBandCutByTheBorder) {
  // The top band is cut by the image's top border to 8 rows; the bottom band's top curves up by
  // 6 rows in the middle (the boundary circle seen from below). Wide bands (40 px) allow 40 / 8 =
  // 5 rows of curvature on top of max(3, 8 / 3): 8 >= 6, accepted.
  auto paint = [](Scene& s, int x0, int w) {
    s.box(x0, 0, x0 + w - 1, 7, Label::kBlue);
    s.box(x0, 8, x0 + w - 1, 60, Label::kPink);
    s.box(x0 + w / 4, 2, x0 + w - 1 - w / 4, 7, Label::kPink);
  };
  Scene wide;
  paint(wide, 80, 40);
  EXPECT_NE(find(wide.recognise(), ObjectType::kBeaconBlueOverPink), nullptr);
  // Narrow bands (16 px): 3 + 2 = 5 < 6 rows: two unrelated regions.
  Scene narrow;
  paint(narrow, 80, 16);
  EXPECT_EQ(find(narrow.recognise(), ObjectType::kBeaconBlueOverPink), nullptr);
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

TEST(Objects, ABeaconBandHiddenByARobotIsNotMeasured) {
  // Pink over yellow, 12 + 12 rows; then a robot in front of the lower half of the yellow band.
  auto beacon = [](Scene& s) {
    s.box(160, 10, 171, 21, Label::kPink);
    s.box(160, 22, 171, 33, Label::kYellow);
  };
  Scene whole;
  beacon(whole);
  const ObjectList wl = whole.recognise();
  const VisionObject* w = find(wl, ObjectType::kBeaconPinkOverYellow);
  ASSERT_NE(w, nullptr);
  Scene hidden;
  beacon(hidden);
  hidden.box(150, 28, 185, 60, Label::kRed);
  const ObjectList hl = hidden.recognise();
  const VisionObject* h = find(hl, ObjectType::kBeaconPinkOverYellow);
  ASSERT_NE(h, nullptr);
  ASSERT_NE(find(hl, ObjectType::kRobotRed), nullptr);
  // 18 of 24 rows show: from their height the beacon would be 4/3 as far; from the whole pink
  // band (100 mm) it is where it was, within the centre's shift.
  EXPECT_NEAR(h->distance_mm, w->distance_mm, w->distance_mm / 40);
}

TEST(Objects, TheHorizonCrossesAGoalAtCameraHeightOverGoalHeight) {
  // Head level: camera ~250 mm high, goal 320 mm: about three quarters of a goal lies below the
  // horizon, whatever its distance. 60 px tall, the horizon's 8 px tolerance matters little.
  const int hz = horizon_row(0);
  const int below = static_cast<int>(60 * camera_height_mm(0) / 320.0 + 0.5);
  Scene right;
  right.box(40, hz - (60 - below), 159, hz + below - 1, Label::kBlue);  // 120 x 60
  const ObjectList rl = right.recognise(0);
  const VisionObject* g = find(rl, ObjectType::kGoalBlue);
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->probability_q15, 32768);
  // The same box ending at the horizon: on the floor, but all of it above the camera - a wall or
  // a box, not a goal.
  Scene wrong;
  wrong.box(40, hz - 60, 159, hz - 1, Label::kBlue);
  EXPECT_EQ(find(wrong.recognise(0), ObjectType::kGoalBlue), nullptr);
  // Cut by the image's top border, a goal may reach higher than seen: a larger share below than
  // expected conforms (looking down 20 degrees: 60 of 60 + hz rows below), a smaller does not.
  const int hz_down = horizon_row(-350000);
  ASSERT_GT(hz_down, 2);
  ASSERT_LT(hz_down, 15);
  Scene cut;
  cut.box(40, 0, 159, hz_down + 59, Label::kBlue);
  const ObjectList cl = cut.recognise(-350000);
  EXPECT_NE(find(cl, ObjectType::kGoalBlue), nullptr);
  Scene cut_high;
  cut_high.box(40, 0, 159, hz + 10, Label::kBlue);
  EXPECT_EQ(find(cut_high.recognise(0), ObjectType::kGoalBlue), nullptr);
}

TEST(Objects, AGoalColouredBandStackedWithPinkIsNoGoal) {
  const int hz = horizon_row();
  const int below = static_cast<int>(20 * camera_height_mm() / 320.0 + 0.5);
  auto blue = [&](Scene& s) { s.box(80, hz - (20 - below), 131, hz + below - 1, Label::kBlue); };
  Scene alone;
  blue(alone);
  const ObjectList al = alone.recognise();
  ASSERT_NE(find(al, ObjectType::kGoalBlue), nullptr);  // 52 x 20, split right: a goal's front
  // With a pink band half as wide on top: widths 26 / 52 and aspect 30 / 52 conform far too little
  // for a beacon, but pink is only on beacons: no goal either.
  Scene stacked;
  blue(stacked);
  stacked.box(93, hz - (20 - below) - 10, 118, hz - (20 - below) - 1, Label::kPink);
  const ObjectList sl = stacked.recognise();
  EXPECT_EQ(find(sl, ObjectType::kGoalBlue), nullptr);
  EXPECT_EQ(find(sl, ObjectType::kBeaconPinkOverBlue), nullptr);
}

TEST(Objects, AGoalColouredBandOnAWhitePoleIsNoGoal) {
  // A beacon's bottom band whose top band is out of view stands on the beacon's white pole; a
  // goal on the carpet, perhaps on a 25 mm line.
  const int hz = horizon_row();
  const int below = static_cast<int>(24 * camera_height_mm() / 320.0 + 0.5);
  const int y0 = hz - (24 - below), y1 = hz + below - 1;
  auto goal = [&](Scene& s) { s.box(40, y0, 99, y1, Label::kBlue); };
  Scene pole;
  goal(pole);
  pole.box(40, y1 + 1, 99, std::min(159, y1 + 48), Label::kWhite);
  EXPECT_EQ(find(pole.recognise(), ObjectType::kGoalBlue), nullptr);
  Scene carpet;
  goal(carpet);
  carpet.box(0, y1 + 1, 207, 159, Label::kGreen);
  carpet.box(0, y1 + 1, 207, y1 + 3, Label::kWhite);  // the goal line under its mouth
  EXPECT_NE(find(carpet.recognise(), ObjectType::kGoalBlue), nullptr);
}

TEST(Objects, AGoalBehindARobotIsAssembledFromItsPieces) {
  const int hz = horizon_row();
  Scene s;
  s.box(40, hz - 6, 99, hz + 17, Label::kBlue);    // goal 60 x 24
  s.box(60, hz - 10, 79, hz + 25, Label::kRed);     // a robot in front of its middle
  const ObjectList l = s.recognise();
  const VisionObject* g = find(l, ObjectType::kGoalBlue);
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->x_min, 40);
  EXPECT_EQ(g->x_max, 99);
  // The robot's 480 pixels inside the goal's box count as hidden goal: density 1.
  EXPECT_EQ(g->probability_q15, 32768);
  EXPECT_GT(g->distance_mm, 1000);
  EXPECT_NE(find(l, ObjectType::kRobotRed), nullptr);
  // Far away behind a nearer robot, only slivers on either side of it: 3 x 10 and 4 x 8 px,
  // each under min_goal_pixels (40), which the pieces together pass (seed 10 of the lab
  // scenario, frame 67).
  Scene far;
  far.box(40, hz - 4, 42, hz + 5, Label::kBlue);
  far.box(58, hz - 3, 61, hz + 4, Label::kBlue);
  far.box(43, hz - 8, 57, hz + 20, Label::kRed);
  const ObjectList fl = far.recognise();
  const VisionObject* fg = find(fl, ObjectType::kGoalBlue);
  ASSERT_NE(fg, nullptr);
  EXPECT_EQ(fg->x_min, 40);
  EXPECT_EQ(fg->x_max, 61);
  // One sliver alone is too small.
  Scene one;
  one.box(40, hz - 4, 42, hz + 5, Label::kBlue);
  one.box(43, hz - 8, 57, hz + 20, Label::kRed);
  EXPECT_EQ(find(one.recognise(), ObjectType::kGoalBlue), nullptr);
  // Without the robot the gap is empty floor: two separate pieces, the larger reported alone.
  Scene gap;
  gap.box(40, hz - 6, 99, hz + 17, Label::kBlue);
  gap.box(120, hz - 6, 149, hz + 17, Label::kBlue);
  const ObjectList gl = gap.recognise();
  const VisionObject* g2 = find(gl, ObjectType::kGoalBlue);
  ASSERT_NE(g2, nullptr);
  EXPECT_EQ(g2->x_max - g2->x_min, 59);
}

TEST(Objects, ACubeOfGoalColourIsNoGoalWhereTheFieldShowsAGoalsFront) {
  // A 300 mm cube (the corridors' boxes of goal material) 3 m away: 20 x 20 px, crossed by the
  // horizon where a goal would be. A goal that far away is seen from at most asin(2100 / 3000) =
  // 44 degrees off its axis, where it looks at least 840 cos + 320 sin = 824 mm wide: 2.6 times
  // its height, not 1.
  const int hz = horizon_row();
  const int below = static_cast<int>(20 * camera_height_mm() / 320.0 + 0.5);
  auto at = [&](Scene& s, int w) {
    s.box(80, hz - (20 - below), 80 + w - 1, hz + below - 1, Label::kYellow);
  };
  Scene cube;
  at(cube, 20);
  EXPECT_EQ(find(cube.recognise(), ObjectType::kGoalYellow), nullptr);
  Scene front;  // the goal's front, 840 / 320 times as wide as high
  at(front, 52);
  EXPECT_NE(find(front.recognise(), ObjectType::kGoalYellow), nullptr);
  // Without the field's limit on the view (the camera anywhere to the side) the cube is what a
  // goal seen from the side is.
  ObjectParams anywhere;
  anywhere.goal_view_offset_mm = 100000;
  EXPECT_NE(find(cube.recognise_pose(CameraPose{kTilt10Down, 0, 0, 0, 0}, anywhere),
                 ObjectType::kGoalYellow),
            nullptr);
  // Near, within 2.1 m, a goal can be seen from the side: a cube there (60 x 60 px, 1 m, head
  // level) is not told from one.
  const int hz0 = horizon_row(0);
  const int below0 = static_cast<int>(60 * camera_height_mm(0) / 320.0 + 0.5);
  Scene near;
  near.box(70, hz0 - (60 - below0), 129, hz0 + below0 - 1, Label::kYellow);
  EXPECT_NE(find(near.recognise(0), ObjectType::kGoalYellow), nullptr);
}

TEST(Objects, AGoalsWidthIsJudgedAlongTheHorizonUnderARoll) {
  // A goal's front 37 x 14 px (4.6 m) with the body rolled 15 degrees: its bounding box is about
  // 39 x 23, as tall for its width as a goal seen 70 degrees off its axis, which cannot be seen
  // from 2.5 m away; measured along the horizon it is the goal's front.
  const CameraPose pose{kTilt10Down, 0, 0, 0, 261799};
  const CameraFrame cam = camera_frame(pose, CameraModel{});
  const Horizon hz = compute_horizon(cam, 208);
  const double ux = hz.up_x_q14 / 16384.0, uy = hz.up_y_q14 / 16384.0;
  ASSERT_LT(uy, -0.9);
  ASSERT_GT(ux < 0 ? -ux : ux, 0.2);
  const double below = 14 * (cam.pos_dmm[2] / 10.0) / 320.0;
  const double hv = (hz.v_at_left_q4 + (hz.v_at_right_q4 - hz.v_at_left_q4) * 0.5) / 16.0;
  // The centre: on the horizon at u = 104, moved (7 - below) px up.
  const double cx = 104 + ux * (7 - below), cy = hv + uy * (7 - below);
  Scene s;
  for (int y = 0; y < 160; ++y)
    for (int x = 0; x < 208; ++x) {
      const double dx = x - cx, dy = y - cy;
      const double along = -uy * dx + ux * dy, up = ux * dx + uy * dy;
      if (along >= -18.5 && along < 18.5 && up >= -7 && up < 7)
        s.img->px[y][x] = label_index(Label::kBlue);
    }
  const ObjectList l = s.recognise_pose(pose);
  const VisionObject* g = find(l, ObjectType::kGoalBlue);
  ASSERT_NE(g, nullptr);
  EXPECT_GT(g->y_max - g->y_min + 1, 20);
}

TEST(Objects, AnOccluderBesideAGoalHidesItsSide) {
  // 20 x 24 px of goal with a robot just beside it: the rest of the goal may be behind the robot,
  // so its width is not judged. Alone, 20 x 24 px is narrower than a goal can look 2.5 m away.
  const int hz = horizon_row();
  Scene s;
  s.box(40, hz - 6, 59, hz + 17, Label::kBlue);
  s.box(61, hz - 10, 80, hz + 25, Label::kRed);  // a mixed pixel's column between them
  const ObjectList l = s.recognise();
  EXPECT_NE(find(l, ObjectType::kGoalBlue), nullptr);
  EXPECT_NE(find(l, ObjectType::kRobotRed), nullptr);
  Scene alone;
  alone.box(40, hz - 6, 59, hz + 17, Label::kBlue);
  EXPECT_EQ(find(alone.recognise(), ObjectType::kGoalBlue), nullptr);
}

TEST(Objects, ABandWhoseBottomTheBorderCutsIsNoGoalNarrowerThanAGoalUnderItsTop) {
  // Chin up 22 degrees, the horizon just below the image: all of the box lies above the camera. A
  // goal's top, 320 mm high, 25 px above the horizon puts the goal within about a metre (with
  // 10 px of slack under 1.3 m), where it is at least its 320 mm depth wide: over 45 px. A beacon's
  // top band cut by the bottom border (seed 7 of the lab scenario) is 8 px wide.
  const std::int32_t nod = 383972;
  const CameraFrame cam = camera_frame(CameraPose{0, 0, nod, 0, 0}, CameraModel{});
  const Horizon hz = compute_horizon(cam, 208);
  const int row = (hz.v_at_left_q4 + hz.v_at_right_q4) / 32;
  ASSERT_GT(row, 161);
  ASSERT_LT(row, 180);
  ASSERT_LT(cam.pos_dmm[2], 3000);  // below a goal's top
  // How little of a goal a box shows is another rule (TooLittleOfAGoalInView...): off here.
  ObjectParams any;
  any.goal_min_seen_q8 = 0;
  const CameraPose pose{0, 0, nod, 0, 0};
  Scene band;
  band.box(100, row - 25, 107, 159, Label::kBlue);
  EXPECT_EQ(find(band.recognise_pose(pose, any), ObjectType::kGoalBlue), nullptr);
  // A goal's front there, cut by the border the same way.
  Scene goal;
  goal.box(40, row - 25, 159, 159, Label::kBlue);
  EXPECT_NE(find(goal.recognise_pose(pose, any), ObjectType::kGoalBlue), nullptr);
  // Beside a robot the goal's width is not seen, and the band is not judged by it.
  Scene beside;
  beside.box(100, row - 25, 107, 159, Label::kBlue);
  beside.box(109, row - 40, 150, 159, Label::kRed);
  EXPECT_NE(find(beside.recognise_pose(pose, any), ObjectType::kGoalBlue), nullptr);
}

TEST(Objects, TooLittleOfAGoalInViewUnderItsTopIsNoGoal) {
  // Head level (camera about 250 mm high): a goal's top 30 px above the horizon puts it within
  // about 0.8 m even with 10 px of slack, where it covers at least 80 x 80 px. A beacon's band in
  // the top right corner with a robot below hiding its partner (seed 9 of the lab scenario): 14 x
  // 18 px, under a fifth of that.
  const int hz = horizon_row(0);
  ASSERT_LT(camera_height_mm(0), 300.0);
  auto corner = [&](Scene& s, int x0, int robot_top) {
    s.box(x0, hz - 30, 207, robot_top - 1, Label::kYellow);
    s.box(18, robot_top, 207, 159, Label::kRed);
    s.box(18, robot_top - 1, 100, robot_top - 1, Label::kRed);  // its head a row higher
  };
  Scene band;
  corner(band, 194, hz - 12);
  const ObjectList bl = band.recognise(0);
  EXPECT_EQ(find(bl, ObjectType::kGoalYellow), nullptr);
  EXPECT_NE(find(bl, ObjectType::kRobotRed), nullptr);
  // Without the rule it is a goal: nothing else tells it from a goal's corner.
  ObjectParams any;
  any.goal_min_seen_q8 = 0;
  EXPECT_NE(find(band.recognise_pose(CameraPose{0, 0, 0, 0, 0}, any), ObjectType::kGoalYellow),
            nullptr);
  // More of a goal over the robot: 88 x 40 px.
  Scene goal;
  corner(goal, 120, hz + 10);
  EXPECT_NE(find(goal.recognise(0), ObjectType::kGoalYellow), nullptr);
}

TEST(Objects, ABallShowsNoRobotColourInsideItsDisc) {
  // A robot's red that the light made partly orange: an orange disc with red in its middle.
  Scene patch;
  patch.disc(100, 120, 6, Label::kOrange);
  patch.box(99, 119, 100, 120, Label::kRed);
  EXPECT_EQ(find(patch.recognise(), ObjectType::kBall), nullptr);
  // A ball in front of a red robot: red all around, and in the corners of the ball's box, but
  // not inside its disc.
  Scene front;
  front.box(80, 100, 130, 150, Label::kRed);
  front.disc(100, 120, 6, Label::kOrange);
  const ObjectList fl = front.recognise();
  EXPECT_NE(find(fl, ObjectType::kBall), nullptr);
  EXPECT_NE(find(fl, ObjectType::kRobotRed), nullptr);
  // Another orange region, a real ball, is still found when the patch is rejected.
  Scene both;
  both.disc(100, 120, 6, Label::kOrange);
  both.box(99, 119, 100, 120, Label::kRed);
  both.disc(40, 130, 5, Label::kOrange);
  const ObjectList bl = both.recognise();
  const VisionObject* b = find(bl, ObjectType::kBall);
  ASSERT_NE(b, nullptr);
  EXPECT_LT(b->x_max, 60);
}

TEST(Objects, ARobotStandsOnTheFloorButMayReachAboveTheHorizon) {
  // Chin up 0.35 rad: the horizon near the image's bottom.
  const std::int32_t nod = 350000;
  Scene near;  // its feet below the image, its body above the horizon: a robot close by
  near.box(50, 60, 150, 159, Label::kRed);
  const ObjectList nl = near.recognise(0, nod);
  const VisionObject* r = find(nl, ObjectType::kRobotRed);
  ASSERT_NE(r, nullptr);
  EXPECT_GT(r->distance_mm, 0);
  EXPECT_LT(r->distance_mm, 3000);
  Scene floating;  // the same patch ending above the horizon: not standing on the floor
  floating.box(50, 60, 150, 110, Label::kRed);
  EXPECT_EQ(find(floating.recognise(0, nod), ObjectType::kRobotRed), nullptr);
}

TEST(Objects, ARobotsPiecesInsideItsBoxAreOneRobot) {
  Scene s;
  s.box(50, 80, 109, 119, Label::kRed);
  s.box(60, 90, 99, 109, Label::kUnknown);  // a hole
  s.box(70, 95, 75, 100, Label::kRed);      // a 36-pixel piece inside it
  const ObjectList l = s.recognise();
  EXPECT_EQ(count(l, ObjectType::kRobotRed), 1);
  // Beside it, the same piece is a second robot.
  Scene two;
  two.box(50, 80, 109, 119, Label::kRed);
  two.box(140, 95, 145, 100, Label::kRed);
  EXPECT_EQ(count(two.recognise(), ObjectType::kRobotRed), 2);
}

TEST(Objects, ABallCutByTheBorderIsPlacedAtItsDiscsCentre) {
  Scene s;
  s.disc(4, 120, 10, Label::kOrange);  // 15 of its 21 columns in view
  const ObjectList l = s.recognise();
  const VisionObject* b = find(l, ObjectType::kBall);
  ASSERT_NE(b, nullptr);
  // The disc is 21 px across (its uncut height), so its centre lies 10.5 px left of its right
  // edge (x 14.5, pixel centres at whole coordinates): u = 4 px, v = 120 px, where it was drawn.
  // That ray meets the plane 40 mm (the default ball's radius) above the floor at:
  const CameraFrame cam = camera_frame(CameraPose{kTilt10Down, 0, 0, 0, 0}, CameraModel{});
  std::int32_t d[3];
  pixel_ray(cam, 4 * 16, 120 * 16, d);
  const double t = (400.0 - cam.pos_dmm[2]) / d[2];
  const double x = (cam.pos_dmm[0] + t * d[0]) / 10.0, y = (cam.pos_dmm[1] + t * d[1]) / 10.0;
  EXPECT_NEAR(b->x_mm, x, 3);
  EXPECT_NEAR(b->y_mm, y, 3);
}

TEST(Objects, ABallCutByASideIsAtLeastAsTallAsItIsWide) {
  // Seen through the right edge, a disc shows a chord at least as long as its cap is wide: a
  // ball. A one-row orange strip there (a red robot's lower edge lit orange, lab seeds 43, 55,
  // 60) is not, nor a strip along the bottom edge that is taller than wide.
  Scene cap;
  cap.disc(212, 120, 10, Label::kOrange);  // 6 of its 21 columns in view, 17 rows
  EXPECT_NE(find(cap.recognise(), ObjectType::kBall), nullptr);
  Scene strip;
  strip.box(200, 120, 207, 120, Label::kOrange);
  EXPECT_EQ(find(strip.recognise(), ObjectType::kBall), nullptr);
  Scene left;
  left.box(0, 120, 7, 120, Label::kOrange);
  EXPECT_EQ(find(left.recognise(), ObjectType::kBall), nullptr);
  Scene bottom;  // cut by the bottom edge: as wide as tall at least
  bottom.box(100, 150, 101, 159, Label::kOrange);
  EXPECT_EQ(find(bottom.recognise(), ObjectType::kBall), nullptr);
  Scene bottom_cap;
  bottom_cap.disc(100, 163, 10, Label::kOrange);
  EXPECT_NE(find(bottom_cap.recognise(), ObjectType::kBall), nullptr);
  // In a corner, cut on two sides, any aspect.
  Scene corner;
  corner.box(200, 156, 207, 159, Label::kOrange);
  EXPECT_NE(find(corner.recognise(), ObjectType::kBall), nullptr);
}

TEST(Objects, OnlyTheLargestCandidatesOfAColourAreConsidered) {
  // kMaxCandidatesPerColour larger orange blobs above the horizon (rejected as balls) push a
  // smaller, real ball out of the orange bin; one fewer leaves room for it.
  auto scene = [](Scene& s, int decoys) {
    for (int i = 0; i < decoys; ++i) s.box(4 + 25 * i, 4, 4 + 25 * i + 12, 16, Label::kOrange);
    s.disc(100, 120, 5, Label::kOrange);
  };
  Scene full;
  scene(full, kMaxCandidatesPerColour);
  EXPECT_EQ(find(full.recognise(), ObjectType::kBall), nullptr);
  Scene room;
  scene(room, kMaxCandidatesPerColour - 1);
  EXPECT_NE(find(room.recognise(), ObjectType::kBall), nullptr);
}

TEST(Objects, DegenerateParametersAndFramesStayDefined) {
  // Zero sizes and minimums, a zero threshold: every rule's division is guarded.
  Scene s;
  ball_beacon_goal_and_robot(s, 159);
  ObjectParams p{};
  p.ball_diameter_mm = p.beacon_height_mm = p.beacon_diameter_mm = 0;
  p.goal_height_mm = p.robot_height_mm = p.robot_centre_behind_mm = 0;
  p.min_ball_pixels = p.min_beacon_part_pixels = p.min_goal_pixels = p.min_robot_pixels = 0;
  p.min_probability_q15 = 0;
  p.goal_width_mm = p.goal_depth_mm = 0;
  const ObjectList l = s.recognise_pose(CameraPose{kTilt10Down, 0, 0, 0, 0}, p);
  EXPECT_LE(l.count, kMaxObjects);
  // The largest sizes and a negative view offset: the goal-width test's products stay in range.
  ObjectParams big{};
  big.goal_height_mm = big.goal_width_mm = big.goal_depth_mm = 0x7fffffff;
  big.goal_view_offset_mm = -1;
  EXPECT_LE(s.recognise_pose(CameraPose{kTilt10Down, 0, 0, 0, 0}, big).count, kMaxObjects);
  big.goal_view_offset_mm = 0x7fffffff;
  EXPECT_LE(s.recognise_pose(CameraPose{kTilt10Down, 0, 0, 0, 0}, big).count, kMaxObjects);
  // A horizon that is no unit vector is not measured along.
  {
    const CameraFrame cam = camera_frame(CameraPose{kTilt10Down, 0, 0, 0, 0}, CameraModel{});
    Horizon hz = compute_horizon(cam, 208);
    hz.up_x_q14 = -0x7fffffff - 1;
    hz.up_y_q14 = -0x7fffffff - 1;
    ObjectList o{};
    recognise_objects(*s.regions, 208, 160, cam, hz, ObjectParams{}, o, s.img.get());
    EXPECT_LE(o.count, kMaxObjects);
  }
  // Looking straight down (no horizon) and a frame size the label image does not have.
  const ObjectList d = s.recognise_pose(CameraPose{-1570796, 0, 0, 0, 0});
  EXPECT_LE(d.count, kMaxObjects);
  ObjectList out{};
  const CameraFrame cam = camera_frame(CameraPose{kTilt10Down, 0, 0, 0, 0}, CameraModel{});
  recognise_objects(*s.regions, 0, 0, cam, compute_horizon(cam, 208), ObjectParams{}, out,
                    s.img.get());
  EXPECT_EQ(out.count, 0);
}

TEST(Objects, NoiseOnlyFramesGiveNothingAndWorkStaysBounded) {
  Scene s;
  *s.img = *make_checkerboard(1, Label::kOrange, Label::kPink);
  const ObjectList l = s.recognise();
  EXPECT_EQ(l.count, 0);
}

}  // namespace
}  // namespace aibo::vision
