#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "firmware/vision/camera_geometry.h"
#include "firmware/vision/objects.h"
#include "test_support/golden.h"

namespace aibo::vision {
using test::Digest;
using test::Golden;
namespace {

constexpr double kDeg = 3.14159265358979 / 180.0;
std::int32_t urad(double deg) { return static_cast<std::int32_t>(std::lround(deg * kDeg * 1e6)); }

TEST(CameraGeometry, LevelCameraHasItsHorizonAtTheCentreRow) {
  const CameraModel m;
  const CameraFrame cam = camera_frame(CameraPose{0, 0, 0, 0, 0}, m);
  const Horizon h = compute_horizon(cam, 208);
  ASSERT_TRUE(h.valid);
  EXPECT_NEAR(h.v_at_left_q4, m.cy_q4, 2);
  EXPECT_NEAR(h.v_at_right_q4, m.cy_q4, 2);
  EXPECT_EQ(h.up_x_q14, 0);
  EXPECT_EQ(h.up_y_q14, -16384);
  // Camera height: body 130 + neck base 19.5 + neck 80 + 14.6 = 244.1 mm.
  EXPECT_NEAR(cam.pos_dmm[2], 2441, 1);
  EXPECT_NEAR(cam.pos_dmm[0], 675 + 811, 1);
}

TEST(CameraGeometry, TiltMovesTheHorizonUpAndRollTiltsIt) {
  const CameraModel m;
  const CameraFrame down = camera_frame(CameraPose{urad(-10), 0, 0, 0, 0}, m);
  const Horizon h = compute_horizon(down, 208);
  // Pitched down by 10 degrees: the horizon is fy * tan(10 deg) above the centre row.
  EXPECT_NEAR(h.v_at_left_q4 / 16.0,
              m.cy_q4 / 16.0 - 200.333 * std::tan(10 * kDeg) - (0 - 102.689) * 0 /* no roll */,
              0.3);
  const CameraFrame rolled = camera_frame(CameraPose{0, 0, 0, 0, urad(10)}, m);
  const Horizon r = compute_horizon(rolled, 208);
  ASSERT_TRUE(r.valid);
  // Right side down (positive roll): the world tilts the other way in the image.
  const double slope = (r.v_at_right_q4 - r.v_at_left_q4) / (208.0 * 16.0);
  EXPECT_NEAR(std::fabs(slope), std::tan(10 * kDeg) * 200.333 / 198.807, 0.01);
  // The scan direction stays perpendicular to the horizon.
  EXPECT_NEAR(r.up_x_q14 * 208.0 * 16 + r.up_y_q14 * (r.v_at_right_q4 - r.v_at_left_q4), 0,
              16384.0 * 16 * 2);
  const CameraFrame straight_down =
      camera_frame(CameraPose{urad(-75), 0, urad(-15), urad(0), 0}, m);
  EXPECT_FALSE(compute_horizon(straight_down, 208).valid);  // 75 + 15 degrees: straight down
}

TEST(CameraGeometry, TheFastHorizonHeightIsHeightAboveHorizonBitForBit) {
  // The line scan's 32-bit horizon height against height_above_horizon_q4 (objects.h) for every
  // u_q4 of its range (the only rounding is in u; v enters linearly and is checked at its ends,
  // the middle, and where the result clamps), over horizons from real poses at many rolls and
  // tilts at the ERS-7's width and synthetic ones at the edges of the fast range at the smallest
  // and largest widths too (about a second under qemu).
  std::vector<std::pair<std::int32_t, Horizon>> horizons;
  for (int roll = -90; roll <= 90; roll += 10)
    for (const int tilt : {-60, -30, -10, 0, 15})
      horizons.emplace_back(208, compute_horizon(camera_frame(CameraPose{urad(tilt), urad(roll / 3),
                                                                         0, 0, urad(roll)},
                                                              CameraModel{}),
                                                 208));
  const std::int32_t edge_dv = (1 << 15) - 1, edge_v = (1 << 28) - 1;
  for (const std::int32_t width : {208, 1, 512})
    for (const auto& [l, r] : std::vector<std::pair<std::int32_t, std::int32_t>>{
             {0, edge_dv}, {0, -edge_dv}, {edge_v, edge_v - edge_dv}, {-edge_v, -edge_v + edge_dv},
             {-edge_v, -edge_v}, {1361, 1361}, {-5, 7}, {999000, 1001000}, {-1001000, -999000}})
      horizons.emplace_back(width, Horizon{true, l, r, 0, -16384});
  int fast = 0, clamped = 0;
  for (const auto& [width, h] : horizons) {
    const HorizonHeight hh = horizon_height(h, width);
    if (!hh.fast) continue;
    ++fast;
    for (std::int32_t u = 0; u <= kHorizonFastMaxQ4; ++u)
      for (const std::int32_t v : {0, 1361, kHorizonFastMaxQ4 - 1, kHorizonFastMaxQ4}) {
        const std::int32_t ref = height_above_horizon_q4(h, width, u, v);
        clamped += ref == 1000000 || ref == -1000000;
        ASSERT_EQ(horizon_height_fast_q4(hh, u, v), ref)
            << width << " " << h.v_at_left_q4 << " " << h.v_at_right_q4 << " " << u;
      }
  }
  EXPECT_GT(fast, 100);    // the poses' horizons are in the fast range
  EXPECT_GT(clamped, 1000);  // and the clamp is reached
  // Outside the fast range: not fast (the caller takes height_above_horizon_q4).
  EXPECT_FALSE(horizon_height(Horizon{true, 0, 1 << 15, 0, -16384}, 208).fast);
  EXPECT_FALSE(horizon_height(Horizon{true, 1 << 28, 1 << 28, 0, -16384}, 208).fast);
  EXPECT_FALSE(horizon_height(Horizon{true, 0, 0, 0, -16384}, 513).fast);
  EXPECT_FALSE(horizon_height(Horizon{true, 0, 0, 0, -16384}, 0).fast);
  EXPECT_FALSE(horizon_height(Horizon{false, 0, 0, 0, -16384}, 208).fast);
  EXPECT_FALSE(horizon_height(Horizon{true, INT32_MAX, INT32_MIN, 0, -16384}, 208).fast);
}

TEST(CameraGeometry, GroundProjectionAgainstDoubleReference) {
  const CameraModel m;
  const CameraPose pose{urad(-30), urad(20), urad(5), urad(3), urad(-2)};
  const CameraFrame cam = camera_frame(pose, m);
  // Double reference of the same chain.
  auto Rx = [](double a, double v[3]) {
    const double y = v[1] * std::cos(a) - v[2] * std::sin(a),
                 z = v[1] * std::sin(a) + v[2] * std::cos(a);
    v[1] = y;
    v[2] = z;
  };
  auto Ry = [](double a, double v[3]) {
    const double x = v[0] * std::cos(a) + v[2] * std::sin(a),
                 z = -v[0] * std::sin(a) + v[2] * std::cos(a);
    v[0] = x;
    v[2] = z;
  };
  auto Rz = [](double a, double v[3]) {
    const double x = v[0] * std::cos(a) - v[1] * std::sin(a),
                 y = v[0] * std::sin(a) + v[1] * std::cos(a);
    v[0] = x;
    v[1] = y;
  };
  const double tilt = -30 * kDeg, pan = 20 * kDeg, nod = 5 * kDeg, bt = 3 * kDeg, br = -2 * kDeg;
  double cam_pos[3] = {81.06, 0, 14.6};
  Ry(-nod, cam_pos);
  Rz(pan, cam_pos);
  cam_pos[2] += 80;
  Ry(-tilt, cam_pos);
  cam_pos[0] += 67.5;
  cam_pos[2] += 19.5;
  Ry(bt, cam_pos);
  Rx(br, cam_pos);
  cam_pos[2] += 130;
  EXPECT_NEAR(cam.pos_dmm[0] / 10.0, cam_pos[0], 0.3);
  EXPECT_NEAR(cam.pos_dmm[1] / 10.0, cam_pos[1], 0.3);
  EXPECT_NEAR(cam.pos_dmm[2] / 10.0, cam_pos[2], 0.3);
  Digest dig;
  for (int v = 90; v < 160; v += 10)
    for (int u = 0; u < 208; u += 20) {
      double d[3] = {1, -(u + 0.5 - 102.689) / 198.807, -(v + 0.5 - 85.04) / 200.333};
      d[0] = 1;
      Ry(-nod, d);
      Rz(pan, d);
      Ry(-tilt, d);
      Ry(bt, d);
      Rx(br, d);
      ASSERT_LT(d[2], 0);
      const double t = -cam_pos[2] / d[2];
      const double gx = cam_pos[0] + t * d[0], gy = cam_pos[1] + t * d[1];
      std::int32_t x = 0, y = 0;
      ASSERT_TRUE(pixel_to_ground(cam, u * 16 + 8, v * 16 + 8, 100000, &x, &y));
      const double range = std::hypot(gx, gy);
      // Q14 rotations and Q4 pixels: about 0.1 % of the range, plus rounding to mm.
      EXPECT_NEAR(x, gx, 2 + 0.004 * range) << u << "," << v;
      EXPECT_NEAR(y, gy, 2 + 0.004 * range) << u << "," << v;
      dig.add_i32(x).add_i32(y);
    }
  std::int32_t x, y;
  const CameraFrame level = camera_frame(CameraPose{0, 0, 0, 0, 0}, m);
  EXPECT_FALSE(pixel_to_ground(level, 104 * 16, 40 * 16, 100000, &x, &y));  // above the horizon
  EXPECT_TRUE(pixel_to_ground(level, 104 * 16, 120 * 16, 100000, &x, &y));
  Golden g("vision_camera");
  EXPECT_TRUE(g.digest("ground_grid", dig));
}

TEST(CameraGeometry, DistanceFromKnownSize) {
  const CameraModel m;
  const CameraFrame cam = camera_frame(CameraPose{0, 0, 0, 0, 0}, m);
  // A 200 mm object 40 px tall at the image centre is f * 200 / 40 = 1002 mm in front of the lens.
  std::int32_t x = 0, y = 0;
  position_from_size(cam, m.cx_q4, m.cy_q4, 200, 40 * 16, &x, &y);
  EXPECT_NEAR(x, 1002 + 148.6, 2);
  EXPECT_NEAR(y, 0, 1);
  EXPECT_NEAR(pixel_bearing_urad(cam, 0, m.cy_q4), std::atan(102.689 / 198.807) * 1e6, 300);
}

}  // namespace
}  // namespace aibo::vision
