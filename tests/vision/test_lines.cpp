#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <memory>
#include <set>
#include <vector>

#if defined(AIBO_TARGET_HOST)
#include <Eigen/Dense>
#endif

#include "firmware/vision/lines.h"
#include "firmware/vision/vision_math.h"
#include "label_images.h"
#include "test_support/alloc_guard.h"
#include "test_support/golden.h"

namespace aibo::vision {
using test::Digest;
using test::Golden;
namespace {

constexpr double kPiD = 3.14159265358979323846;

struct RefFit {
  double angle, mx, my, rms;
};

// Orthogonal least squares: the eigenvector of the largest eigenvalue of the scatter matrix.
RefFit reference_fit(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= n;
  my /= n;
  double sxx = 0, syy = 0, sxy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
    sxy += (x[i] - mx) * (y[i] - my);
  }
#if defined(AIBO_TARGET_HOST)
  Eigen::Matrix2d c;
  c << sxx, sxy, sxy, syy;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(c);
  const Eigen::Vector2d dir = es.eigenvectors().col(1);
  return {std::atan2(dir.y(), dir.x()), mx, my, std::sqrt(std::max(0.0, es.eigenvalues()(0)) / n)};
#else
  const double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);
  const double lmin = 0.5 * ((sxx + syy) - std::sqrt((sxx - syy) * (sxx - syy) + 4 * sxy * sxy));
  return {angle, mx, my, std::sqrt(std::max(0.0, lmin) / n)};
#endif
}

double angle_diff(double a, double b) {
  double d = std::fmod(std::fabs(a - b), 3.14159265358979);
  return std::min(d, 3.14159265358979 - d);
}

TEST(Lines, LeastSquaresFitMatchesTheReference) {
  host::Rng rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 4 + trial % 40;
    const double ang = (trial * 0.37), x0 = 100, y0 = 80;
    std::vector<std::int32_t> xs, ys;
    std::vector<double> xd, yd;
    for (int i = 0; i < n; ++i) {
      const double t = (i - n / 2) * 3.0;
      const double noise = rng.normal(64 * (trial % 3)) / 64.0;  // 0..2 px
      const double x = x0 + t * std::cos(ang) - noise * std::sin(ang);
      const double y = y0 + t * std::sin(ang) + noise * std::cos(ang);
      xs.push_back(static_cast<std::int32_t>(std::lround(x * 16)));
      ys.push_back(static_cast<std::int32_t>(std::lround(y * 16)));
      xd.push_back(xs.back() / 16.0);
      yd.push_back(ys.back() / 16.0);
    }
    FieldLine fl{};
    ASSERT_TRUE(fit_line(xs.data(), ys.data(), n, &fl));
    const RefFit r = reference_fit(xd, yd);
    EXPECT_LT(angle_diff(std::atan2(fl.dir_y_q14, fl.dir_x_q14), r.angle), 0.002) << trial;
    EXPECT_NEAR(fl.mean_x_q4 / 16.0, r.mx, 0.04);
    EXPECT_NEAR(fl.mean_y_q4 / 16.0, r.my, 0.04);
    EXPECT_NEAR(fl.residual_q4 / 16.0, r.rms, 0.1) << trial;
  }
  std::int32_t one = 5;
  FieldLine fl{};
  EXPECT_FALSE(fit_line(&one, &one, 1, &fl));
  const std::int32_t same[3] = {7, 7, 7};
  EXPECT_FALSE(fit_line(same, same, 3, &fl));
}

std::unique_ptr<LabelImage> field_image(int horizon_row) {
  auto img = blank_image();
  for (int y = 0; y < 160; ++y)
    for (int x = 0; x < 208; ++x)
      img->px[y][x] = label_index(y >= horizon_row        ? Label::kGreen
                                  : y >= horizon_row - 12 ? Label::kWhite
                                                          : Label::kUnknown);
  return img;
}

TEST(Lines, FindsAFieldLineAndTheBorder) {
  // Camera pitched down 10 degrees: horizon near row 50.
  const CameraFrame cam = camera_frame(CameraPose{-174533, 0, 0, 0, 0}, CameraModel{});
  const Horizon hz = compute_horizon(cam, 208);
  auto img = field_image(52);
  // A field line 4 px thick from (0, 120) to (207, 100).
  for (int x = 0; x < 208; ++x) {
    const int yc = 120 - (x * 20) / 207;
    for (int t = 0; t < 4; ++t) img->px[yc + t][x] = label_index(Label::kWhite);
  }
  auto out = std::make_unique<LineResult>();
  LineStatus st;
  AIBO_EXPECT_NO_ALLOC(st = detect_lines(*img, cam, hz, LineParams{}, *out));
  ASSERT_EQ(st, LineStatus::kOk);
  // Every scan line stops at the field line (the first edge), so the border is not seen.
  ASSERT_GE(out->line_count, 1);
  const FieldLine& l = out->lines[0];
  EXPECT_EQ(l.type, LineType::kFieldLine);
  EXPECT_GE(l.points, 40);
  const double ang = std::atan2(l.dir_y_q14, l.dir_x_q14);
  EXPECT_LT(angle_diff(ang, std::atan2(-20.0, 207.0)), 0.02);
  EXPECT_TRUE(l.on_ground);
  EXPECT_GT(l.ground_x0_mm, 300);
  // Without the field line only the border remains, above it.
  auto img2 = field_image(52);
  ASSERT_EQ(detect_lines(*img2, cam, hz, LineParams{}, *out), LineStatus::kOk);
  ASSERT_GE(out->line_count, 1);
  EXPECT_EQ(out->lines[0].type, LineType::kBorder);
  EXPECT_NEAR(out->lines[0].mean_y_q4 / 16.0, 51.5, 1.0);
}

TEST(Lines, DisabledStageReportsNothingAndStillChecksItsInputs) {
  // A world without a painted field (the corridors): the same view with the stage left out.
  const CameraFrame cam = camera_frame(CameraPose{-174533, 0, 0, 0, 0}, CameraModel{});
  const Horizon hz = compute_horizon(cam, 208);
  auto img = field_image(52);
  for (int x = 0; x < 208; ++x)
    for (int t = 0; t < 4; ++t) img->px[110 + t][x] = label_index(Label::kWhite);
  auto out = std::make_unique<LineResult>();
  ASSERT_EQ(detect_lines(*img, cam, hz, LineParams{}, *out), LineStatus::kOk);
  ASSERT_GE(out->line_count, 1);  // enabled: the line is there
  LineParams off;
  off.enabled = false;
  ASSERT_EQ(detect_lines(*img, cam, hz, off, *out), LineStatus::kOk);
  EXPECT_EQ(out->edge_count, 0);
  EXPECT_EQ(out->scan_lines, 0);
  EXPECT_EQ(out->line_count, 0);
  EXPECT_EQ(out->intersection_count, 0);
  EXPECT_FALSE(out->chains_truncated || out->lines_truncated || out->edges_truncated);
  // Bad parameters and a bad frame are still refused.
  off.scan_spacing_px = 1;
  EXPECT_EQ(detect_lines(*img, cam, hz, off, *out), LineStatus::kBadParams);
  off.scan_spacing_px = 4;
  img->width = 0;
  EXPECT_EQ(detect_lines(*img, cam, hz, off, *out), LineStatus::kBadFrame);
}

// Paints white every pixel whose floor point lies within half_width_mm of the floor segment
// (ax, ay)-(bx, by) (mm, ground frame): a painted line as the camera sees it.
void paint_floor_segment(LabelImage* img, const CameraFrame& cam, double ax, double ay, double bx,
                         double by, double half_width_mm) {
  const double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
  for (int y = 0; y < 160; ++y)
    for (int x = 0; x < 208; ++x) {
      std::int32_t gx, gy;
      if (!pixel_to_ground(cam, x * 16 + 8, y * 16 + 8, 6000, &gx, &gy)) continue;
      const double t = std::clamp(((gx - ax) * dx + (gy - ay) * dy) / len2, 0.0, 1.0);
      if (std::hypot(gx - (ax + t * dx), gy - (ay + t * dy)) <= half_width_mm)
        img->px[y][x] = label_index(Label::kWhite);
    }
}

// Floor direction of a reported line, radians.
double ground_angle(const FieldLine& l) {
  return std::atan2(l.ground_y1_mm - l.ground_y0_mm, l.ground_x1_mm - l.ground_x0_mm);
}

TEST(Lines, IntersectionOfTwoLines) {
  const CameraFrame cam = camera_frame(CameraPose{-600000, 0, 0, 0, 0}, CameraModel{});
  const Horizon hz = compute_horizon(cam, 208);
  auto img = blank_image();
  std::memset(img->px, label_index(Label::kGreen), sizeof img->px);
  // An L on the floor, its corner 500 mm ahead and both arms coming towards the robot at 45
  // degrees to the view (a corner of the field seen from inside), 25 mm wide.
  paint_floor_segment(img.get(), cam, 500, 0, 300, 200, 12.5);
  paint_floor_segment(img.get(), cam, 500, 0, 300, -200, 12.5);
  std::int32_t corner_u = 0, corner_v = 0;  // the corner's pixel, by search
  for (int y = 0, best = 1 << 30; y < 160; ++y)
    for (int x = 0; x < 208; ++x) {
      std::int32_t gx, gy;
      if (!pixel_to_ground(cam, x * 16 + 8, y * 16 + 8, 6000, &gx, &gy)) continue;
      const int d = (gx - 500) * (gx - 500) + gy * gy;
      if (d < best) {
        best = d;
        corner_u = x;
        corner_v = y;
      }
    }
  auto out = std::make_unique<LineResult>();
  ASSERT_EQ(detect_lines(*img, cam, hz, LineParams{}, *out), LineStatus::kOk);
  ASSERT_GE(out->line_count, 2);
  ASSERT_EQ(out->intersection_count, 1);
  const LineIntersection& i = out->intersections[0];
  EXPECT_NEAR(i.x_q4 / 16.0, corner_u + 0.5, 3);
  EXPECT_NEAR(i.y_q4 / 16.0, corner_v + 0.5, 3);
  EXPECT_GT(i.angle_urad, 436332);
  ASSERT_TRUE(i.on_ground);
  EXPECT_NEAR(i.ground_x_mm, 500, 15);
  EXPECT_NEAR(i.ground_y_mm, 0, 15);
  for (int k = 0; k < 2; ++k) ASSERT_TRUE(out->lines[k].on_ground);
  EXPECT_NEAR(std::fabs(std::remainder(ground_angle(out->lines[0]) - ground_angle(out->lines[1]),
                                       kPiD)),
              kPiD / 2, 0.08);
  Digest d;
  for (int k = 0; k < out->line_count; ++k) {
    const FieldLine& l = out->lines[k];
    d.add_u8(static_cast<std::uint8_t>(l.type)).add_u8(l.points).add_i32(l.dir_x_q14);
    d.add_i32(l.dir_y_q14).add_i32(l.mean_x_q4).add_i32(l.mean_y_q4).add_i32(l.residual_q4);
    d.add_i32(l.ground_x0_mm)
        .add_i32(l.ground_y0_mm)
        .add_i32(l.ground_x1_mm)
        .add_i32(l.ground_y1_mm);
  }
  for (int k = 0; k < out->intersection_count; ++k) {
    const LineIntersection& x = out->intersections[k];
    d.add_i32(x.x_q4)
        .add_i32(x.y_q4)
        .add_i32(x.angle_urad)
        .add_i32(x.ground_x_mm)
        .add_i32(x.ground_y_mm);
  }
  Golden g("vision_lines");
  EXPECT_TRUE(g.digest("l_shape", d));
}

TEST(Lines, RolledCameraScansAlongTheRoll) {
  const CameraFrame cam = camera_frame(CameraPose{-174533, 0, 0, 0, 200000}, CameraModel{});
  const Horizon hz = compute_horizon(cam, 208);
  ASSERT_NE(hz.up_x_q14, 0);
  auto img = blank_image();
  std::memset(img->px, label_index(Label::kGreen), sizeof img->px);
  for (int x = 0; x < 208; ++x)
    for (int t = 0; t < 3; ++t) img->px[125 + t][x] = label_index(Label::kWhite);
  auto out = std::make_unique<LineResult>();
  ASSERT_EQ(detect_lines(*img, cam, hz, LineParams{}, *out), LineStatus::kOk);
  ASSERT_GE(out->line_count, 1);
  EXPECT_LT(angle_diff(std::atan2(out->lines[0].dir_y_q14, out->lines[0].dir_x_q14), 0), 0.02);
}

TEST(Lines, WideGreenWhiteGreenRunIsTheBorderAndBlurredLinesCount) {
  // Camera pitched down 10 degrees: row 90 is about a metre away, a pixel there covers about
  // 25 mm of floor, so a 12 px band is some 300 mm deep on the floor: no 25 mm painted line (the
  // base of a wall with carpet seen beyond it), while a 2 px band is.
  const CameraFrame cam = camera_frame(CameraPose{-174533, 0, 0, 0, 0}, CameraModel{});
  const Horizon hz = compute_horizon(cam, 208);
  auto out = std::make_unique<LineResult>();
  auto wall = field_image(0);
  for (int y = 84; y < 96; ++y)
    for (int x = 0; x < 208; ++x) wall->px[y][x] = label_index(Label::kWhite);
  ASSERT_EQ(detect_lines(*wall, cam, hz, LineParams{}, *out), LineStatus::kOk);
  ASSERT_GE(out->line_count, 1);
  for (int i = 0; i < out->line_count; ++i) EXPECT_EQ(out->lines[i].type, LineType::kBorder);
  // A thin line, one row white and one row blur-mixed (unknown): a field line.
  auto thin = field_image(0);
  for (int x = 0; x < 208; ++x) {
    thin->px[90][x] = label_index(Label::kUnknown);
    thin->px[91][x] = label_index(Label::kWhite);
  }
  ASSERT_EQ(detect_lines(*thin, cam, hz, LineParams{}, *out), LineStatus::kOk);
  ASSERT_GE(out->line_count, 1);
  EXPECT_EQ(out->lines[0].type, LineType::kFieldLine);
  EXPECT_NEAR(out->lines[0].mean_y_q4 / 16.0, 90.5, 1.0);
  // Unknown alone is no line unless min_line_white_px allows it.
  for (int x = 0; x < 208; ++x) thin->px[91][x] = label_index(Label::kUnknown);
  ASSERT_EQ(detect_lines(*thin, cam, hz, LineParams{}, *out), LineStatus::kOk);
  EXPECT_EQ(out->line_count, 0);
  LineParams any;
  any.min_line_white_px = 0;
  ASSERT_EQ(detect_lines(*thin, cam, hz, any, *out), LineStatus::kOk);
  ASSERT_GE(out->line_count, 1);
  EXPECT_EQ(out->lines[0].type, LineType::kFieldLine);
  LineParams bad;
  bad.line_width_mm = 0;
  EXPECT_EQ(detect_lines(*thin, cam, hz, bad, *out), LineStatus::kBadParams);
}

TEST(Lines, FloorWidthTestAgreesWithTheProjections) {
  // The detector decides the floor width from a per-frame ray table without divisions; the
  // reference here projects the run's ends and the pixel below it with pixel_to_ground and
  // applies the rule (at most 2 x 25 mm + one footprint at each end) in double. Bands 1..12 px,
  // 41 px long around the image centre (a 0.5 % lateral change of scale), at rows 56..157 with the camera pitched 10 and 30 degrees; cases within 2 mm of the limit
  // (rounding) are skipped.
  int checked = 0;
  for (std::int32_t pitch_urad : {-174533, -523599}) {
    const CameraFrame cam = camera_frame(CameraPose{pitch_urad, 0, 0, 0, 0}, CameraModel{});
    const Horizon hz = compute_horizon(cam, 208);
    auto out = std::make_unique<LineResult>();
    for (int top = 56; top < 150; top += 7)
      for (int width = 1; width <= 12; ++width) {
        const int bottom = top + width - 1;
        if (bottom > 157) continue;
        std::int32_t ax, ay, ex, ey, fx, fy;
        const int xc = 104;
        if (!pixel_to_ground(cam, xc * 16 + 8, bottom * 16 + 8, 6000, &ax, &ay) ||
            !pixel_to_ground(cam, xc * 16 + 8, top * 16 + 8, 6000, &ex, &ey) ||
            !pixel_to_ground(cam, xc * 16 + 8, (bottom + 1) * 16 + 8, 6000, &fx, &fy))
          continue;
        const double run = std::hypot(ex - ax, ey - ay), px = std::hypot(fx - ax, fy - ay);
        const double limit = 50 + 2 * px;
        if (std::fabs(run - limit) < 2) continue;
        const bool line = run <= limit;
        if (!line && width < 4) continue;  // neither a line nor a border
        auto img = field_image(0);
        for (int y = top; y <= bottom; ++y)
          for (int x = xc - 20; x <= xc + 20; ++x) img->px[y][x] = label_index(Label::kWhite);
        // The 41 px band is a blob across, which the second test (across the run) would judge
        // by both chords: walks across no longer than 16 px keep this test to the first.
        LineParams along;
        along.max_line_width_px = 16;
        ASSERT_EQ(detect_lines(*img, cam, hz, along, *out), LineStatus::kOk);
        ASSERT_EQ(out->line_count, 1) << top << " " << width;
        EXPECT_EQ(out->lines[0].type, line ? LineType::kFieldLine : LineType::kBorder)
            << pitch_urad << " rows " << top << ".." << bottom << " run " << run << " limit "
            << limit;
        ++checked;
      }
  }
  EXPECT_GT(checked, 100);
}

TEST(Lines, AThinLineLabelledGreenIsFoundByItsLuminance) {
  // A far line thinner than a pixel: the cube labels its pixels green, but they are much brighter
  // than the carpet. Only the Y band tells; the labels alone show carpet.
  const CameraFrame cam = camera_frame(CameraPose{-174533, 0, 0, 0, 0}, CameraModel{});
  const Horizon hz = compute_horizon(cam, 208);
  auto img = field_image(0);
  std::vector<std::uint8_t> luma(208 * 160, 50);
  for (int x = 0; x < 208; ++x) luma[90 * 208 + x] = 95;  // 90 % above the carpet's 50
  YCbCrFrame yuv{luma.data(), luma.data(), luma.data(), 208, 160, 208, false};
  auto out = std::make_unique<LineResult>();
  LineStatus st;
  AIBO_EXPECT_NO_ALLOC(st = detect_lines(*img, &yuv, cam, hz, LineParams{}, *out));
  ASSERT_EQ(st, LineStatus::kOk);
  ASSERT_GE(out->line_count, 1);
  EXPECT_EQ(out->lines[0].type, LineType::kFieldLine);
  EXPECT_NEAR(out->lines[0].mean_y_q4 / 16.0, 90.5, 0.5);
  EXPECT_GE(out->lines[0].points, 40);
  ASSERT_EQ(detect_lines(*img, nullptr, cam, hz, LineParams{}, *out), LineStatus::kOk);
  EXPECT_EQ(out->line_count, 0);
  // A bump of 30 % (below min_line_contrast_pct) or of 10 levels is carpet texture, not paint.
  for (int x = 0; x < 208; ++x) luma[90 * 208 + x] = 65;
  ASSERT_EQ(detect_lines(*img, &yuv, cam, hz, LineParams{}, *out), LineStatus::kOk);
  EXPECT_EQ(out->line_count, 0);
  std::fill(luma.begin(), luma.end(), std::uint8_t{20});
  for (int x = 0; x < 208; ++x) luma[90 * 208 + x] = 30;  // +50 %, but only 10 levels
  ASSERT_EQ(detect_lines(*img, &yuv, cam, hz, LineParams{}, *out), LineStatus::kOk);
  EXPECT_EQ(out->line_count, 0);
  // A Y band that does not match the labels is refused.
  YCbCrFrame small = yuv;
  small.width = 100;
  EXPECT_EQ(detect_lines(*img, &small, cam, hz, LineParams{}, *out), LineStatus::kBadFrame);
  LineParams bad;
  bad.min_line_contrast_y = 0;
  EXPECT_EQ(detect_lines(*img, &yuv, cam, hz, bad, *out), LineStatus::kBadParams);
}

TEST(Lines, AFarLineJustBeforeTheWallIsFoundAtTheLuminanceDip) {
  // A far line two rows below the wall's base (rows 83-84), the carpet between them (rows 81-82)
  // blurred brighter than the carpet, the base itself (row 80) brighter still: every pixel from
  // the line to the wall counts as paint, so the scan's run goes on into the wall and is the
  // border. Only the Y band's dip between the line and the wall tells them apart
  // (LineParams::wall_dip_px).
  const CameraFrame cam = camera_frame(CameraPose{-174533, 0, 0, 0, 0}, CameraModel{});
  const Horizon hz = compute_horizon(cam, 208);
  auto img = field_image(80);  // the wall on rows 68-79, carpet from row 80
  std::vector<std::uint8_t> luma(208 * 160, 48);
  const auto paint_rows = [&](std::initializer_list<std::pair<int, int>> rows) {
    std::fill(luma.begin(), luma.end(), std::uint8_t{48});
    for (int y = 0; y < 80; ++y)
      for (int x = 0; x < 208; ++x) luma[y * 208 + x] = 140;
    for (const auto& [y, v] : rows)
      for (int x = 0; x < 208; ++x) luma[y * 208 + x] = static_cast<std::uint8_t>(v);
  };
  YCbCrFrame yuv{luma.data(), luma.data(), luma.data(), 208, 160, 208, false};
  auto out = std::make_unique<LineResult>();
  const auto field_lines = [&]() {
    std::vector<const FieldLine*> v;
    for (int k = 0; k < out->line_count; ++k)
      if (out->lines[k].type == LineType::kFieldLine) v.push_back(&out->lines[k]);
    return v;
  };
  // Carpet 48; its brighter limit is 48 x 1.4 = 67: 68 and 70 count as paint. The line peaks at
  // 90, the gap falls to 68 (22 below), the base rises to 86 (18 above it).
  paint_rows({{80, 86}, {81, 70}, {82, 68}, {83, 88}, {84, 90}});
  // On by default (a standing robot's frames; VisionParams::walking turns it off).
  ASSERT_EQ(LineParams{}.wall_dip_px, 20);
  LineParams p;
  p.wall_dip_px = 0;
  ASSERT_EQ(detect_lines(*img, &yuv, cam, hz, p, *out), LineStatus::kOk);
  EXPECT_TRUE(field_lines().empty());
  ASSERT_GE(out->line_count, 1);  // the border, from the line's first row
  LineParams dip;
  dip.wall_dip_px = 20;
  LineStatus st;
  AIBO_EXPECT_NO_ALLOC(st = detect_lines(*img, &yuv, cam, hz, dip, *out));
  ASSERT_EQ(st, LineStatus::kOk);
  auto lines = field_lines();
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NEAR(lines[0]->mean_y_q4 / 16.0, 84.0, 0.5);  // the middle of rows 83-84
  EXPECT_GE(lines[0]->points, 40);
  // The wall beyond the line ends each scan line, as the border does: no border is found above
  // the line (its pixels were the line's run).
  for (int k = 0; k < out->line_count; ++k) EXPECT_EQ(out->lines[k].type, LineType::kFieldLine);
  // The wall's base alone rises without a fall: the border only.
  paint_rows({{80, 86}, {81, 70}});
  ASSERT_EQ(detect_lines(*img, &yuv, cam, hz, dip, *out), LineStatus::kOk);
  EXPECT_TRUE(field_lines().empty());
  EXPECT_GE(out->line_count, 1);
  // A fall of less than min_line_contrast_y (16) is no gap: the line's 90 over a gap of 78.
  paint_rows({{80, 86}, {81, 80}, {82, 78}, {83, 88}, {84, 90}});
  ASSERT_EQ(detect_lines(*img, &yuv, cam, hz, dip, *out), LineStatus::kOk);
  EXPECT_TRUE(field_lines().empty());
  // Nor is a fall with no rise after it within wall_dip_px: over 4 px (rows 84-81) the search
  // ends in the gap; over 5 it reaches the base.
  paint_rows({{80, 86}, {81, 70}, {82, 68}, {83, 88}, {84, 90}});
  p.wall_dip_px = 4;
  ASSERT_EQ(detect_lines(*img, &yuv, cam, hz, p, *out), LineStatus::kOk);
  EXPECT_TRUE(field_lines().empty());
  p.wall_dip_px = 5;
  ASSERT_EQ(detect_lines(*img, &yuv, cam, hz, p, *out), LineStatus::kOk);
  EXPECT_EQ(field_lines().size(), 1u);
  // Labels only: no Y band, no dip.
  paint_rows({{80, 86}, {81, 70}, {82, 68}, {83, 88}, {84, 90}});
  ASSERT_EQ(detect_lines(*img, nullptr, cam, hz, dip, *out), LineStatus::kOk);
  EXPECT_TRUE(field_lines().empty());
  for (const std::int32_t bad : {-1, kMaxWallDipPx + 1}) {
    p.wall_dip_px = bad;
    EXPECT_EQ(detect_lines(*img, &yuv, cam, hz, p, *out), LineStatus::kBadParams) << bad;
  }
}

TEST(Lines, AChainAroundACornerIsSplitIntoTwoLines) {
  // Two lines meeting at about 30 degrees: the scan lines' edge points chain around the corner
  // (the join tolerance allows it), the fit of the whole chain is poor, and the split at the
  // corner gives both lines and their intersection.
  const CameraFrame cam = camera_frame(CameraPose{-600000, 0, 0, 0, 0}, CameraModel{});
  const Horizon hz = compute_horizon(cam, 208);
  auto img = blank_image();
  std::memset(img->px, label_index(Label::kGreen), sizeof img->px);
  for (int x = 0; x < 208; ++x) {
    const int yc = x < 104 ? 135 - (x * 25) / 104 : 110 + ((x - 104) * 30) / 103;
    for (int t = 0; t < 3; ++t) img->px[yc + t][x] = label_index(Label::kWhite);
  }
  auto out = std::make_unique<LineResult>();
  // Drawn in the image, the two lines meet at some 30 degrees on the floor too: the floor-angle
  // test for intersections (tested below) is off here.
  LineParams any_angle;
  any_angle.min_ground_intersection_angle_urad = 0;
  ASSERT_EQ(detect_lines(*img, cam, hz, any_angle, *out), LineStatus::kOk);
  ASSERT_EQ(out->line_count, 2);
  EXPECT_LT(angle_diff(std::atan2(out->lines[0].dir_y_q14, out->lines[0].dir_x_q14),
                       std::atan2(-25.0, 104.0)), 0.03);
  EXPECT_LT(angle_diff(std::atan2(out->lines[1].dir_y_q14, out->lines[1].dir_x_q14),
                       std::atan2(30.0, 103.0)), 0.03);
  ASSERT_EQ(out->intersection_count, 1);
  EXPECT_NEAR(out->intersections[0].x_q4 / 16.0, 104, 3);
  EXPECT_NEAR(out->intersections[0].y_q4 / 16.0, 110.5, 3);
}

TEST(Lines, MoreEdgesPerScanSeeTheLineBehindAndStopAtTheBorder) {
  // Two field lines across the view and the border above them: the paper's rule (one edge) sees
  // only the nearer line, two edges see both, three add the border, and nothing goes past it.
  const CameraFrame cam = camera_frame(CameraPose{-174533, 0, 0, 0, 0}, CameraModel{});
  const Horizon hz = compute_horizon(cam, 208);
  auto img = field_image(52);
  for (int x = 0; x < 208; ++x) {
    for (int t = 0; t < 4; ++t) img->px[120 + t][x] = label_index(Label::kWhite);
    for (int t = 0; t < 2; ++t) img->px[80 + t][x] = label_index(Label::kWhite);
  }
  auto out = std::make_unique<LineResult>();
  const auto count = [&](LineType type) {
    int n = 0;
    for (int k = 0; k < out->line_count; ++k) n += out->lines[k].type == type;
    return n;
  };
  LineParams p;
  p.further_scan_every = 1;  // every scan line goes on
  for (std::int32_t edges = 1; edges <= kMaxEdgesPerScan; ++edges) {
    p.max_edges_per_scan = edges;
    LineStatus st;
    AIBO_EXPECT_NO_ALLOC(st = detect_lines(*img, cam, hz, p, *out));
    ASSERT_EQ(st, LineStatus::kOk);
    // Three edges on each of the 52 scan lines that meet the image are more than kMaxEdgePoints:
    // the last scan lines lose theirs, the lines are still found.
    EXPECT_EQ(out->edges_truncated, edges >= 3) << edges;
    EXPECT_LE(out->edge_count, out->scan_lines * (edges < 3 ? edges : 3)) << edges;
    if (edges >= 3) {
      EXPECT_EQ(out->edge_count, kMaxEdgePoints);
    }
    EXPECT_EQ(count(LineType::kFieldLine), edges == 1 ? 1 : 2) << edges;
    EXPECT_EQ(count(LineType::kBorder), edges >= 3 ? 1 : 0) << edges;
    // Scan order: the nearer line first, then the one behind it (edge points mid-run).
    ASSERT_GE(out->line_count, 1);
    EXPECT_NEAR(out->lines[0].mean_y_q4 / 16.0, 122, 1.0) << edges;
    if (edges >= 2) {
      ASSERT_GE(out->line_count, 2);
      EXPECT_NEAR(out->lines[1].mean_y_q4 / 16.0, 81, 1.0) << edges;
    }
    if (edges >= 3) {
      ASSERT_EQ(out->line_count, 3);
      EXPECT_NEAR(out->lines[2].mean_y_q4 / 16.0, 51.5, 1.0) << edges;
    }
  }
  // Every second scan line going on past the nearer line (further_after_behind off): the line
  // behind is found with about half the points.
  LineParams half;
  half.further_after_behind = false;
  ASSERT_EQ(detect_lines(*img, cam, hz, half, *out), LineStatus::kOk);
  ASSERT_EQ(count(LineType::kFieldLine), 2);
  EXPECT_EQ(count(LineType::kBorder), 0);
  EXPECT_NEAR(out->lines[1].mean_y_q4 / 16.0, 81, 1.0);
  EXPECT_NEAR(out->lines[1].points, (out->lines[0].points + 1) / 2, 1);
  // The default: a scan line after one that found the line behind goes on too, so from the
  // first scan line that looks, every one sees it (the first scan line may be an odd one). Those
  // following scan lines take up to max_edges_after_behind (3) edges: they also reach the
  // border, and only they (every second scan line).
  ASSERT_EQ(detect_lines(*img, cam, hz, LineParams{}, *out), LineStatus::kOk);
  ASSERT_EQ(count(LineType::kFieldLine), 2);
  EXPECT_EQ(count(LineType::kBorder), 1);
  EXPECT_NEAR(out->lines[1].mean_y_q4 / 16.0, 81, 1.0);
  EXPECT_GE(out->lines[1].points, out->lines[0].points - 1);
  for (int i = 0; i < out->edge_count; ++i) {
    if (out->edges[i].type == LineType::kBorder) {
      EXPECT_EQ(out->edges[i].scan % 2, 1) << i;
    }
  }
  LineParams two_after;
  two_after.max_edges_after_behind = 2;
  ASSERT_EQ(detect_lines(*img, cam, hz, two_after, *out), LineStatus::kOk);
  EXPECT_EQ(count(LineType::kFieldLine), 2);
  EXPECT_EQ(count(LineType::kBorder), 0);
  // A wall face (no carpet beyond) in front of the second line: the border ends every scan.
  for (int y = 95; y < 110; ++y)
    for (int x = 0; x < 208; ++x) img->px[y][x] = label_index(Label::kWhite);
  for (int y = 52; y < 95; ++y)
    for (int x = 0; x < 208; ++x) img->px[y][x] = label_index(Label::kUnknown);
  p.max_edges_per_scan = kMaxEdgesPerScan;
  ASSERT_EQ(detect_lines(*img, cam, hz, p, *out), LineStatus::kOk);
  EXPECT_EQ(count(LineType::kFieldLine), 1);
  EXPECT_EQ(count(LineType::kBorder), 1);
  for (std::int32_t bad_edges : {0, kMaxEdgesPerScan + 1}) {
    p.max_edges_per_scan = bad_edges;
    EXPECT_EQ(detect_lines(*img, cam, hz, p, *out), LineStatus::kBadParams) << bad_edges;
  }
  for (std::int32_t bad_after : {0, kMaxEdgesPerScan + 1}) {
    LineParams bad_after_behind;
    bad_after_behind.max_edges_after_behind = bad_after;
    EXPECT_EQ(detect_lines(*img, cam, hz, bad_after_behind, *out), LineStatus::kBadParams)
        << bad_after;
  }
  LineParams bad_every;
  bad_every.further_scan_every = 0;
  EXPECT_EQ(detect_lines(*img, cam, hz, bad_every, *out), LineStatus::kBadParams);
  LineParams bad_points;
  bad_points.min_intersection_points = -1;
  EXPECT_EQ(detect_lines(*img, cam, hz, bad_points, *out), LineStatus::kBadParams);
}

TEST(Lines, EdgePointOverflowIsFlaggedAndDropsTheExtra) {
  // Thin lines 6 rows apart across the lower image, scan lines 2 px apart and four edges each:
  // some 100 scan lines x 4 edge points, more than kMaxEdgePoints. The extra are dropped (the last scan
  // lines' edges), the flag is set and the lines of the kept points are still fitted.
  const CameraFrame cam = camera_frame(CameraPose{-600000, 0, 0, 0, 0}, CameraModel{});
  const Horizon hz = compute_horizon(cam, 208);
  auto img = blank_image();
  std::memset(img->px, label_index(Label::kGreen), sizeof img->px);
  for (int x = 0; x < 208; ++x)
    for (int row = 150; row > 110; row -= 6) img->px[row][x] = label_index(Label::kWhite);
  LineParams p;
  p.scan_spacing_px = kMinScanSpacingPx;
  p.max_edges_per_scan = kMaxEdgesPerScan;
  auto out = std::make_unique<LineResult>();
  LineStatus st;
  AIBO_EXPECT_NO_ALLOC(st = detect_lines(*img, cam, hz, p, *out));
  ASSERT_EQ(st, LineStatus::kOk);
  EXPECT_TRUE(out->edges_truncated);
  EXPECT_EQ(out->edge_count, kMaxEdgePoints);
  EXPECT_GE(out->line_count, 4);
  for (int k = 0; k < out->line_count; ++k) EXPECT_EQ(out->lines[k].type, LineType::kFieldLine);
  // Two edges a scan line (those that follow one which found a line behind too) fit at the
  // default spacing.
  p.scan_spacing_px = LineParams{}.scan_spacing_px;
  p.max_edges_per_scan = 2;
  p.max_edges_after_behind = 2;
  ASSERT_EQ(detect_lines(*img, cam, hz, p, *out), LineStatus::kOk);
  EXPECT_FALSE(out->edges_truncated);
  EXPECT_LE(out->edge_count, kMaxEdgePoints);
  EXPECT_EQ(out->line_count, 2);
}

TEST(Lines, EveryScanLineStaysInsideTheImageAtAnyRoll) {
  // Rolls beyond 45 degrees step along x; the analytic clipping must keep every visited pixel
  // inside the image (the address sanitizer build checks), and a line along the horizon is found.
  auto out = std::make_unique<LineResult>();
  for (std::int32_t roll_urad : {-1400000, -785398, -300000, 0, 300000, 785398, 1400000}) {
    const CameraFrame cam = camera_frame(CameraPose{-174533, 0, 0, 0, roll_urad}, CameraModel{});
    const Horizon hz = compute_horizon(cam, 208);
    auto img = make_random(static_cast<std::uint32_t>(roll_urad + 2000000), 200);
    ASSERT_EQ(detect_lines(*img, cam, hz, LineParams{}, *out), LineStatus::kOk) << roll_urad;
    // The scans up: at most two edges on every second of them (the defaults); the cross scans'
    // edges come after theirs. Every edge point lies inside the image.
    int up = 0;
    for (int i = 0; i < out->edge_count; ++i) {
      const EdgePoint& e = out->edges[i];
      up += e.origin != EdgeOrigin::kCross ? 1 : 0;
      if (i > 0) {
        // The cross scans' edges come last.
        EXPECT_TRUE(e.origin == EdgeOrigin::kCross || out->edges[i - 1].origin != EdgeOrigin::kCross);
      }
      EXPECT_TRUE(e.x_q4 >= 0 && e.x_q4 < 208 * 16 && e.y_q4 >= 0 && e.y_q4 < 160 * 16);
    }
    EXPECT_LE(2 * up, 3 * out->scan_lines);
    EXPECT_GT(out->scan_lines, 40);
  }
}

TEST(Lines, BadParamsAndNoiseAreHandled) {
  const CameraFrame cam = camera_frame(CameraPose{-174533, 0, 0, 0, 0}, CameraModel{});
  const Horizon hz = compute_horizon(cam, 208);
  auto out = std::make_unique<LineResult>();
  LineParams bad;
  bad.scan_spacing_px = 1;
  auto img = make_random(3, 200);
  EXPECT_EQ(detect_lines(*img, cam, hz, bad, *out), LineStatus::kBadParams);
  EXPECT_EQ(detect_lines(*img, cam, hz, LineParams{}, *out), LineStatus::kOk);
  EXPECT_LE(out->line_count, kMaxLines);
  auto cb = make_checkerboard(1, Label::kGreen, Label::kWhite);
  EXPECT_EQ(detect_lines(*cb, cam, hz, LineParams{}, *out), LineStatus::kOk);
  EXPECT_LE(out->edge_count, out->scan_lines);
}

}  // namespace
}  // namespace aibo::vision

namespace aibo::vision {
namespace {

TEST(Lines, ALineCrossedAtAGlancingAngleIsAFieldLineAndAWallIsNot) {
  // A painted line receding from the robot 12 degrees off the view axis: each vertical scan line
  // crosses it over 25 / sin(12 deg) = 120 mm of floor, more than two line widths, so the test
  // along the scan line alone calls it a border; measured across as well, it is 25 mm wide.
  const CameraFrame cam = camera_frame(CameraPose{-500000, 0, 0, 0, 0}, CameraModel{});
  const Horizon hz = compute_horizon(cam, 208);
  const double ang = 12.0 * kPiD / 180.0;
  auto img = field_image(0);
  paint_floor_segment(img.get(), cam, 250, -120, 250 + 1500 * std::cos(ang),
                      -120 + 1500 * std::sin(ang), 12.5);
  auto out = std::make_unique<LineResult>();
  LineStatus st;
  AIBO_EXPECT_NO_ALLOC(st = detect_lines(*img, cam, hz, LineParams{}, *out));
  ASSERT_EQ(st, LineStatus::kOk);
  ASSERT_EQ(out->line_count, 1);
  const FieldLine& l = out->lines[0];
  EXPECT_EQ(l.type, LineType::kFieldLine);
  EXPECT_GE(l.points, 6);
  ASSERT_TRUE(l.on_ground);
  EXPECT_NEAR(std::remainder(ground_angle(l) - ang, kPiD), 0, 0.05);
  // The same strip 300 mm wide (a white mat, a wall's base seen from above) is no painted line.
  auto wide = field_image(0);
  paint_floor_segment(wide.get(), cam, 250, -120, 250 + 1500 * std::cos(ang),
                      -120 + 1500 * std::sin(ang), 150);
  ASSERT_EQ(detect_lines(*wide, cam, hz, LineParams{}, *out), LineStatus::kOk);
  for (int k = 0; k < out->line_count; ++k) EXPECT_NE(out->lines[k].type, LineType::kFieldLine);
}

TEST(Lines, IntersectionsNeedARightAngleOnTheFloorAndOneSegmentThroughTheCrossing) {
  const CameraFrame cam = camera_frame(CameraPose{-600000, 0, 0, 0, 0}, CameraModel{});
  const Horizon hz = compute_horizon(cam, 208);
  auto out = std::make_unique<LineResult>();
  // A narrow V on the floor, its arms meeting at 50 degrees (chords of the centre circle meet at
  // such angles), though at far more than min_intersection_angle in the image: no intersection,
  // unless the floor angle test is relaxed.
  auto acute = blank_image();
  std::memset(acute->px, label_index(Label::kGreen), sizeof acute->px);
  const double half = 25.0 * kPiD / 180.0;
  paint_floor_segment(acute.get(), cam, 600, 0, 600 - 350 * std::cos(half), 350 * std::sin(half),
                      12.5);
  paint_floor_segment(acute.get(), cam, 600, 0, 600 - 350 * std::cos(half), -350 * std::sin(half),
                      12.5);
  ASSERT_EQ(detect_lines(*acute, cam, hz, LineParams{}, *out), LineStatus::kOk);
  ASSERT_EQ(out->line_count, 2);
  EXPECT_EQ(out->intersection_count, 0);
  LineParams relaxed;
  relaxed.min_ground_intersection_angle_urad = 0;
  // Near the apex the arms run into each other in the image; at the default 1.25 px point offset
  // their chains are split short of it, at 2 px (the earlier default) they reach it.
  relaxed.max_point_offset_q4 = 32;
  ASSERT_EQ(detect_lines(*acute, cam, hz, relaxed, *out), LineStatus::kOk);
  EXPECT_EQ(out->intersection_count, 1);
  // A right angle whose arms both stop 30 mm short of the corner: their extensions cross more
  // than intersection_on_px beyond both ends (two pieces of different lines), no intersection;
  // with intersection_on_px as large as the reach, one.
  auto gap = blank_image();
  std::memset(gap->px, label_index(Label::kGreen), sizeof gap->px);
  paint_floor_segment(gap.get(), cam, 500 - 30 * 0.7071, 30 * 0.7071, 300, 200, 12.5);
  paint_floor_segment(gap.get(), cam, 500 - 30 * 0.7071, -30 * 0.7071, 300, -200, 12.5);
  ASSERT_EQ(detect_lines(*gap, cam, hz, LineParams{}, *out), LineStatus::kOk);
  // The left arm's chain bends where its end blurs and is split there; its last four points,
  // the split's point kept (keep_short_corner), are a third, short line along the arm's end.
  ASSERT_EQ(out->line_count, 3);
  EXPECT_EQ(out->intersection_count, 0);
  LineParams far;
  far.intersection_on_px = far.intersection_reach_px;
  far.max_point_offset_q4 = 32;  // as for the V above: the arms' chains reach the corner
  // ... and the left arm's blurred end is not split off as at the default (bend_split): the
  // arm runs on to 87 px, within intersection_on_px of the crossing.
  far.bend_split = false;
  ASSERT_EQ(detect_lines(*gap, cam, hz, far, *out), LineStatus::kOk);
  EXPECT_EQ(out->intersection_count, 1);
  // The parameters are checked.
  for (int k = 0; k < 5; ++k) {
    LineParams bad;
    if (k == 0) bad.line_width_factor = 0;
    if (k == 1) bad.line_width_factor = kMaxLineWidthFactor + 1;
    if (k == 2) bad.min_ground_intersection_angle_urad = -1;
    if (k == 3) bad.min_ground_intersection_angle_urad = kHalfPiMicroRad + 1;
    if (k == 4) bad.intersection_on_px = bad.intersection_reach_px + 1;
    EXPECT_EQ(detect_lines(*gap, cam, hz, bad, *out), LineStatus::kBadParams) << k;
  }
}

TEST(Lines, ALineRunningOffTheBottomOfTheImageIsMeasuredAcross) {
  // A near line leaving the image at its bottom edge, steep in the image: most scan lines start
  // on its paint (no green before it inside the image). Measured across, the cut runs still give
  // points of its centre line.
  const CameraFrame cam = camera_frame(CameraPose{-500000, 0, 0, 0, 0}, CameraModel{});
  const Horizon hz = compute_horizon(cam, 208);
  const double ang = 25.0 * kPiD / 180.0;
  auto img = field_image(0);
  paint_floor_segment(img.get(), cam, 200, -100, 200 + 700 * std::cos(ang), -100 + 700 * std::sin(ang), 12.5);
  auto out = std::make_unique<LineResult>();
  LineStatus st;
  AIBO_EXPECT_NO_ALLOC(st = detect_lines(*img, cam, hz, LineParams{}, *out));
  ASSERT_EQ(st, LineStatus::kOk);
  // Scan lines 37.. start on the paint (rows 146-159 of the line): each still gives a point, and
  // it lies on the painted line's centre line on the floor.
  int cut = 0;
  for (int k = 0; k < out->edge_count; ++k) {
    const EdgePoint& e = out->edges[k];
    if (e.y_q4 < 146 * 16) continue;
    ++cut;
    std::int32_t gx, gy;
    ASSERT_TRUE(pixel_to_ground(cam, e.x_q4, e.y_q4, 6000, &gx, &gy));
    const double off = -(gx - 200) * std::sin(ang) + (gy + 100) * std::cos(ang);
    EXPECT_LT(std::fabs(off), 8.0) << e.scan;
  }
  EXPECT_GE(cut, 4);
  ASSERT_GE(out->line_count, 1);
  for (int k = 0; k < out->line_count; ++k) {
    EXPECT_EQ(out->lines[k].type, LineType::kFieldLine);
    EXPECT_NEAR(std::remainder(ground_angle(out->lines[k]) - ang, kPiD), 0, 0.05);
  }
}

// A synthetic field view for the scan's golden: noisy carpet, painted lines at many angles (white
// with blur-mixed unknown pixels at their sides), far lines thinner than a pixel (carpet-labelled,
// Y brighter than the carpet), faint carpet streaks (brighter by less than the contrast), blobs of
// other colours, a wall at the top, speckle, and the tag row (unknown labels over random tag
// bytes). Y sits in 1248-byte rows as in the ERS-7 band layout, the other bands random. Integer
// geometry only, so that the scene is the same on every target.
struct ScanScene {
  std::unique_ptr<LabelImage> img;
  std::vector<std::uint8_t> bands;
  YCbCrFrame yuv;
};

ScanScene scan_scene(std::uint32_t seed) {
  constexpr int kW = 208, kH = 160, kStride = 6 * kW;
  host::Rng rng(seed);
  ScanScene s;
  s.img = blank_image();
  s.bands.resize(static_cast<std::size_t>(kH) * kStride);
  for (auto& b : s.bands) b = static_cast<std::uint8_t>(rng.next() >> 24);
  const auto set = [&](int x, int y, Label l, int luma) {
    s.img->px[y][x] = label_index(l);
    s.bands[static_cast<std::size_t>(y) * kStride + x] =
        static_cast<std::uint8_t>(std::min(255, std::max(0, luma)));
  };
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) set(x, y, Label::kGreen, 48 + (x + y) / 40 + rng.uniform(-5, 5));
  // Bands: integer normals (nx, ny) (|n| about 16), |n . p - c| < half width x 16.
  const auto band = [&](int kind) {
    // One draw a statement: the order of evaluation within an expression is unspecified.
    const int nx = rng.uniform(-16, 16);
    const int ny_abs = rng.uniform(8, 16);
    const int ny = rng.uniform(0, 1) ? ny_abs : -ny_abs;
    const int px = rng.uniform(0, kW - 1);
    const int c = nx * px + ny * rng.uniform(20, kH - 1);
    const int half = kind == 0 ? rng.uniform(8, 48) : 8;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        const int d = nx * x + ny * y - c;
        if (d <= -half - 16 || d >= half + 16) continue;
        const bool core = d > -half && d < half;
        if (kind == 0) {  // painted line, its edges blur-mixed
          if (core) set(x, y, Label::kWhite, 140 + rng.uniform(0, 20));
          else if (rng.uniform(0, 1)) set(x, y, Label::kUnknown, 90 + rng.uniform(0, 20));
        } else if (core) {  // far line (1) or faint streak (2), labelled carpet
          const int luma = kind == 1 ? 75 + rng.uniform(0, 35) : 60 + rng.uniform(0, 8);
          s.bands[static_cast<std::size_t>(y) * kStride + x] = static_cast<std::uint8_t>(luma);
        }
      }
  };
  for (int k = 0; k < 10; ++k) band(0);
  for (int k = 0; k < 8; ++k) band(1);
  for (int k = 0; k < 6; ++k) band(2);
  const Label others[] = {Label::kOrange, Label::kPink, Label::kYellow, Label::kBlue, Label::kRed};
  for (int b = 0; b < 8; ++b) {
    const Label l = others[rng.uniform(0, 4)];
    const int cx = rng.uniform(0, kW - 1), cy = rng.uniform(0, kH - 1), r = rng.uniform(2, 12);
    for (int y = std::max(0, cy - r); y <= std::min(kH - 1, cy + r); ++y)
      for (int x = std::max(0, cx - r); x <= std::min(kW - 1, cx + r); ++x)
        if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r) set(x, y, l, 100);
  }
  const int wall = rng.uniform(10, 40);
  for (int y = 0; y < wall; ++y)
    for (int x = 0; x < kW; ++x)
      set(x, y, y < wall / 2 ? Label::kUnknown : Label::kWhite, 170 + rng.uniform(-10, 10));
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      if (rng.uniform(0, 999) < 15) {
        const Label l = label_from_index(static_cast<std::uint32_t>(rng.uniform(0, 8)));
        set(x, y, l, rng.uniform(0, 255));
      }
  for (int x = 0; x < hal::openr::kTagPixels; ++x)
    set(x, kH - 1, Label::kUnknown, static_cast<int>(rng.next() >> 24));
  s.yuv = YCbCrFrame{s.bands.data(), s.bands.data() + 2 * kW, s.bands.data() + kW, kW, kH,
                     kStride, true};
  return s;
}

TEST(Lines, CopiesOfOneCutChordAndOneMorePointAreNoLine) {
  // A wide band of paint running off the image's bottom: every scan line that starts in it
  // measures the same chord across and gives the same edge point; with one point of a blob
  // further up that chain holds two distinct points, which fix no line (before, the copies' step
  // of length 0 let any point join, and the chain was fitted as a line of 9 points).
  const CameraFrame cam = camera_frame(CameraPose{-600000, 0, 0, 0, 0}, CameraModel{});
  const Horizon hz = compute_horizon(cam, 208);
  auto img = blank_image();
  std::memset(img->px, label_index(Label::kGreen), sizeof img->px);
  for (int y = 150; y < 160; ++y)
    for (int x = 96; x < 128; ++x) img->px[y][x] = label_index(Label::kWhite);
  for (int y = 120; y < 122; ++y)
    for (int x = 128; x < 140; ++x) img->px[y][x] = label_index(Label::kWhite);
  auto out = std::make_unique<LineResult>();
  LineParams p;
  p.cross_scan_spacing_px = 0;
  ASSERT_EQ(detect_lines(*img, cam, hz, p, *out), LineStatus::kOk);
  int copies = 0, blob = 0;
  for (int i = 0; i < out->edge_count; ++i) {
    const EdgePoint& e = out->edges[i];
    copies += e.y_q4 > 150 * 16 ? 1 : 0;
    blob += e.y_q4 < 125 * 16 ? 1 : 0;
  }
  EXPECT_GE(copies, 4);
  EXPECT_GE(blob, 1);
  EXPECT_EQ(out->line_count, 0);
}

TEST(Lines, AShortLineBehindTheNearestNeedsFewerPoints) {
  // A near line across the view and, behind it, a short piece of another: only every second scan
  // line looks past the near one, so the piece yields three edge points, all behind a field line.
  const CameraFrame cam = camera_frame(CameraPose{-174533, 0, 0, 0, 0}, CameraModel{});
  const Horizon hz = compute_horizon(cam, 208);
  auto img = field_image(52);
  for (int x = 0; x < 208; ++x)
    for (int t = 0; t < 4; ++t) img->px[120 + t][x] = label_index(Label::kWhite);
  for (int x = 40; x < 62; ++x)
    for (int t = 0; t < 2; ++t) img->px[80 + t][x] = label_index(Label::kWhite);
  auto out = std::make_unique<LineResult>();
  const auto behind_lines = [&] {
    int n = 0;
    for (int k = 0; k < out->line_count; ++k)
      n += std::fabs(out->lines[k].mean_y_q4 / 16.0 - 81) < 1.5 ? 1 : 0;
    return n;
  };
  // Field-line edges behind (the scan lines that follow one which found the piece take a third
  // edge, max_edges_after_behind, and some reach the border).
  const auto behind_edges = [&] {
    int n = 0;
    for (int i = 0; i < out->edge_count; ++i)
      n += out->edges[i].origin == EdgeOrigin::kBehind &&
                   out->edges[i].type == LineType::kFieldLine
               ? 1
               : 0;
    return n;
  };
  LineParams p;
  p.further_after_behind = false;  // only every second scan line looks past the near line
  ASSERT_EQ(detect_lines(*img, cam, hz, p, *out), LineStatus::kOk);
  EXPECT_EQ(behind_edges(), 3);
  EXPECT_EQ(behind_lines(), 1);
  LineParams four = p;
  four.min_behind_line_points = 4;
  ASSERT_EQ(detect_lines(*img, cam, hz, four, *out), LineStatus::kOk);
  EXPECT_EQ(behind_lines(), 0);
  // By default the scan line after each of those three looks as well: the piece gives five
  // points, enough even at min_behind_line_points 4.
  ASSERT_EQ(detect_lines(*img, cam, hz, LineParams{}, *out), LineStatus::kOk);
  EXPECT_EQ(behind_edges(), 5);
  EXPECT_EQ(behind_lines(), 1);
  four.further_after_behind = true;
  ASSERT_EQ(detect_lines(*img, cam, hz, four, *out), LineStatus::kOk);
  EXPECT_EQ(behind_lines(), 1);
  four.min_behind_line_points = 1;
  EXPECT_EQ(detect_lines(*img, cam, hz, four, *out), LineStatus::kBadParams);
  // The same piece as a wall's base behind the near line (white with no carpet beyond: a border)
  // is no line from three points: fewer points are for field lines, short and far behind nearer
  // ones; a border is the field's long edge, and three points of one were a wall's corner or a
  // beacon's foot.
  for (int y = 53; y < 80; ++y)
    for (int x = 40; x < 62; ++x) img->px[y][x] = label_index(y < 76 ? Label::kUnknown : Label::kWhite);
  ASSERT_EQ(detect_lines(*img, cam, hz, p, *out), LineStatus::kOk);
  int behind_borders = 0;
  for (int i = 0; i < out->edge_count; ++i)
    behind_borders += out->edges[i].origin == EdgeOrigin::kBehind &&
                      out->edges[i].type == LineType::kBorder && out->edges[i].y_q4 > 70 * 16;
  EXPECT_EQ(behind_borders, 3);
  int borders = 0;
  for (int k = 0; k < out->line_count; ++k)
    borders += out->lines[k].type == LineType::kBorder && out->lines[k].mean_y_q4 > 70 * 16;
  EXPECT_EQ(borders, 0);
}

TEST(Lines, AChainOfFewerPointsMustFitWithinHalfAPixel) {
  // The scene of AShortLineBehindTheNearestNeedsFewerPoints, the piece behind the near line
  // broken into three steps (rows 80, 81, 79): its three points behind fit a line at
  // about 0.7 px RMS, within max_residual_q4 (1 px) but not max_short_residual_q4 (0.5 px).
  const CameraFrame cam = camera_frame(CameraPose{-174533, 0, 0, 0, 0}, CameraModel{});
  const Horizon hz = compute_horizon(cam, 208);
  auto img = field_image(52);
  for (int x = 0; x < 208; ++x)
    for (int t = 0; t < 4; ++t) img->px[120 + t][x] = label_index(Label::kWhite);
  for (int x = 40; x < 62; ++x) {
    const int top = x < 47 ? 80 : x < 55 ? 81 : 79;
    for (int t = 0; t < 2; ++t) img->px[top + t][x] = label_index(Label::kWhite);
  }
  auto out = std::make_unique<LineResult>();
  const auto behind_lines = [&] {
    int n = 0;
    for (int k = 0; k < out->line_count; ++k)
      n += std::fabs(out->lines[k].mean_y_q4 / 16.0 - 81.5) < 2 ? 1 : 0;
    return n;
  };
  LineParams p;
  p.further_after_behind = false;  // only every second scan line looks past the near line
  ASSERT_EQ(detect_lines(*img, cam, hz, p, *out), LineStatus::kOk);
  std::vector<std::int32_t> xs, ys;
  for (int i = 0; i < out->edge_count; ++i)
    if (out->edges[i].origin == EdgeOrigin::kBehind && out->edges[i].type == LineType::kFieldLine &&
        out->edges[i].y_q4 > 70 * 16 && out->edges[i].y_q4 < 100 * 16) {
      xs.push_back(out->edges[i].x_q4);
      ys.push_back(out->edges[i].y_q4);
    }
  ASSERT_EQ(xs.size(), 3u);
  FieldLine fit{};
  ASSERT_TRUE(fit_line(xs.data(), ys.data(), 3, &fit));
  EXPECT_GT(fit.residual_q4, p.max_short_residual_q4);
  EXPECT_LE(fit.residual_q4, p.max_residual_q4);
  EXPECT_EQ(behind_lines(), 0);
  LineParams loose = p;
  loose.max_short_residual_q4 = p.max_residual_q4;
  ASSERT_EQ(detect_lines(*img, cam, hz, loose, *out), LineStatus::kOk);
  EXPECT_EQ(behind_lines(), 1);
  loose.max_short_residual_q4 = -1;
  EXPECT_EQ(detect_lines(*img, cam, hz, loose, *out), LineStatus::kBadParams);
}

TEST(Lines, AScanLineLooksBehindAfterOneThatFoundALineThere) {
  // A near line across the view; behind it line A (rows 100-101) on the left half and line B
  // (rows 60-61, farther) on the right half; a wall face above B on the far right. Every second
  // scan line looks past the near line; the one after it looks as well when it found a field
  // line there, and only as far as that line lay plus kFollowReachMarginPx (16 px): the first odd
  // scan line over B follows A's distance and does not reach B.
  const CameraFrame cam = camera_frame(CameraPose{-174533, 0, 0, 0, 0}, CameraModel{});
  const Horizon hz = compute_horizon(cam, 208);
  auto img = field_image(52);
  for (int x = 0; x < 208; ++x) {
    for (int t = 0; t < 4; ++t) img->px[120 + t][x] = label_index(Label::kWhite);
    const int row = x < 100 ? 100 : 60;
    for (int t = 0; t < 2; ++t) img->px[row + t][x] = label_index(Label::kWhite);
  }
  auto out = std::make_unique<LineResult>();
  ASSERT_EQ(detect_lines(*img, cam, hz, LineParams{}, *out), LineStatus::kOk);
  // Per scan line: its x and the row of its edge behind the near line (a 2-row line's edge point
  // is the middle of its run: 101 for A, 61 for B), -1 for none.
  std::array<int, kMaxScanLines> x_of{}, behind_row{};
  behind_row.fill(-1);
  x_of.fill(-1);
  for (int i = 0; i < out->edge_count; ++i) {
    const EdgePoint& e = out->edges[i];
    if (e.y_q4 > 110 * 16) x_of[static_cast<std::size_t>(e.scan)] = e.x_q4 / 16;
    // The first edge behind (a scan line after one that found a line behind takes a third edge,
    // the wall's base above B on the far right).
    if (e.origin == EdgeOrigin::kBehind && behind_row[static_cast<std::size_t>(e.scan)] < 0)
      behind_row[static_cast<std::size_t>(e.scan)] = e.y_q4 / 16;
  }
  int first_odd_over_b = -1, odd_over_a = 0, odd_over_b = 0;
  for (int k = 1; k < out->scan_lines; ++k) {
    const auto ks = static_cast<std::size_t>(k);
    if (x_of[ks] < 0 || x_of[ks] > 200) continue;  // no near edge: off the image
    if (k % 2 == 0) {
      // Scheduled: always sees the line behind it.
      EXPECT_EQ(behind_row[ks], x_of[ks] < 100 ? 101 : 61) << k;
      continue;
    }
    if (x_of[ks] < 100) {
      odd_over_a += behind_row[ks] == 101 ? 1 : 0;
    } else if (first_odd_over_b < 0) {
      first_odd_over_b = k;
      EXPECT_EQ(behind_row[ks], -1) << "reach from A's distance";
    } else {
      odd_over_b += behind_row[ks] == 61 ? 1 : 0;
    }
  }
  ASSERT_GT(first_odd_over_b, 0);
  EXPECT_GE(odd_over_a, 10);
  EXPECT_GE(odd_over_b, 10);
  // Off: the odd scan lines see nothing behind.
  LineParams off;
  off.further_after_behind = false;
  ASSERT_EQ(detect_lines(*img, cam, hz, off, *out), LineStatus::kOk);
  for (int i = 0; i < out->edge_count; ++i) {
    if (out->edges[i].origin == EdgeOrigin::kBehind) {
      EXPECT_EQ(out->edges[i].scan % 2, 0);
    }
  }
}

TEST(Lines, ABorderBehindAFieldLineDoesNotMakeTheNextScanLineLook) {
  // A near line, then a wall face (white with no carpet beyond) behind it: the scheduled scan
  // lines find the line and the border; the others stop at the line.
  const CameraFrame cam = camera_frame(CameraPose{-174533, 0, 0, 0, 0}, CameraModel{});
  const Horizon hz = compute_horizon(cam, 208);
  auto img = field_image(52);
  for (int x = 0; x < 208; ++x) {
    for (int t = 0; t < 4; ++t) img->px[120 + t][x] = label_index(Label::kWhite);
    for (int y = 70; y < 90; ++y) img->px[y][x] = label_index(Label::kWhite);
    for (int y = 52; y < 70; ++y) img->px[y][x] = label_index(Label::kUnknown);
  }
  auto out = std::make_unique<LineResult>();
  ASSERT_EQ(detect_lines(*img, cam, hz, LineParams{}, *out), LineStatus::kOk);
  int borders = 0;
  for (int i = 0; i < out->edge_count; ++i) {
    const EdgePoint& e = out->edges[i];
    if (e.type != LineType::kBorder) continue;
    ++borders;
    EXPECT_EQ(e.scan % 2, 0) << e.scan;
  }
  EXPECT_GE(borders, 20);
}

TEST(Lines, ALineWhoseEndBendsOntoAnotherIsCutAtTheBend) {
  // A line across the view (rows 99-101, edge points at row 100) that runs on for its last two
  // scan lines onto another line at a small angle: half a pixel off at the first of them (rows
  // 99-102), a pixel at the second (rows 100-102). Within the offset limit, so no corner split;
  // the end bend cuts the two points off, and the line ends where it turned.
  const CameraFrame cam = camera_frame(CameraPose{-174533, 0, 0, 0, 0}, CameraModel{});
  const Horizon hz = compute_horizon(cam, 208);
  auto img = field_image(52);
  auto out = std::make_unique<LineResult>();
  LineParams p;
  p.cross_scan_spacing_px = 0;
  // The scan lines meet the image at x = 3, 7, 11, ... (4 px apart): the line spans x 20-119, the
  // bend the scan lines at x 123 and 127.
  for (int x = 20; x < 130; ++x) {
    const int top = x < 121 ? 99 : 99 + (x >= 125 ? 1 : 0);
    const int bottom = x < 121 ? 101 : 102;
    for (int y = top; y <= bottom; ++y) img->px[y][x] = label_index(Label::kWhite);
  }
  const auto the_line = [&]() -> const FieldLine* {
    for (int k = 0; k < out->line_count; ++k)
      if (std::fabs(out->lines[k].mean_y_q4 / 16.0 - 100) < 1.5) return &out->lines[k];
    return nullptr;
  };
  p.end_bend_q4 = 0;
  ASSERT_EQ(detect_lines(*img, cam, hz, p, *out), LineStatus::kOk);
  const FieldLine* off = the_line();
  ASSERT_NE(off, nullptr);
  const int off_points = off->points;
  EXPECT_GE(std::max(off->x0_q4, off->x1_q4) / 16.0, 126.0);
  p.end_bend_q4 = LineParams{}.end_bend_q4;
  ASSERT_EQ(detect_lines(*img, cam, hz, p, *out), LineStatus::kOk);
  const FieldLine* on = the_line();
  ASSERT_NE(on, nullptr);
  EXPECT_EQ(on->points, off_points - 2);
  EXPECT_LE(std::max(on->x0_q4, on->x1_q4) / 16.0, 120.0);
  EXPECT_LE(std::abs(on->dir_y_q14), 16);  // straight across again
  // A straight line keeps its ends.
  auto straight = field_image(52);
  for (int x = 20; x < 130; ++x)
    for (int y = 99; y <= 101; ++y) straight->px[y][x] = label_index(Label::kWhite);
  ASSERT_EQ(detect_lines(*straight, cam, hz, p, *out), LineStatus::kOk);
  const FieldLine* s = the_line();
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->points, off_points);
  p.end_bend_q4 = -1;
  EXPECT_EQ(detect_lines(*img, cam, hz, p, *out), LineStatus::kBadParams);
}

TEST(Lines, WhenBothEndsBendTheOneThatBendsMoreIsCut) {
  // A line falling a pixel and a half over nine scan lines that turns onto another rising two
  // pixels over the next four: a shallow V, within the offset limits, so no corner split by the
  // offsets. Fitted through both arms, the line leaves both ends on the same side, and each
  // passes the end bend's test (the first two points 0.7 and 0.2 px off, the last two 1.1 and
  // 0.6 px). Both arms are long enough for a line (min_line_points 4): the chain is split at its
  // corner (bend_split). Without that, the end beyond the turn bends more, and it is the one
  // cut: the line keeps its start and ends at the turn.
  const CameraFrame cam = camera_frame(CameraPose{-174533, 0, 0, 0, 0}, CameraModel{});
  const Horizon hz = compute_horizon(cam, 208);
  auto img = field_image(52);
  // The run's middle at the scan lines x = 23, 27, ... (4 px apart), in half rows: three rows
  // round a whole row, four round a half.
  const int mid2[] = {240, 239, 239, 239, 239, 238, 237, 237, 237, 238, 239, 240, 241};
  for (int i = 0; i < 13; ++i) {
    const int y0 = mid2[i] % 2 ? (mid2[i] - 3) / 2 : mid2[i] / 2 - 1;
    const int y1 = mid2[i] % 2 ? y0 + 3 : y0 + 2;
    for (int x = 22 + 4 * i; x < 26 + 4 * i; ++x)
      for (int y = y0; y <= y1; ++y) img->px[y][x] = label_index(Label::kWhite);
  }
  auto out = std::make_unique<LineResult>();
  LineParams p;
  p.cross_scan_spacing_px = 0;
  const auto the_line = [&]() -> const FieldLine* {
    for (int k = 0; k < out->line_count; ++k)
      if (out->lines[k].mean_y_q4 > 100 * 16) return &out->lines[k];
    return nullptr;
  };
  ASSERT_EQ(detect_lines(*img, cam, hz, p, *out), LineStatus::kOk);
  // Split at the corner (x = 55.5, the farthest point from the chord, left out of both): the
  // first arm 23.5-51.5 with 8 points, the second 59.5-71.5 with 4.
  {
    const FieldLine* first = nullptr;
    const FieldLine* second = nullptr;
    for (int k = 0; k < out->line_count; ++k) {
      const FieldLine& f = out->lines[k];
      if (f.mean_y_q4 <= 100 * 16) continue;
      (std::min(f.x0_q4, f.x1_q4) < 40 * 16 ? first : second) = &f;
    }
    ASSERT_NE(first, nullptr);
    ASSERT_NE(second, nullptr);
    EXPECT_EQ(first->points, 8);
    EXPECT_NEAR(std::min(first->x0_q4, first->x1_q4) / 16.0, 23.5, 0.5);
    EXPECT_NEAR(std::max(first->x0_q4, first->x1_q4) / 16.0, 51.5, 0.5);
    EXPECT_EQ(second->points, 4);
    EXPECT_NEAR(std::min(second->x0_q4, second->x1_q4) / 16.0, 59.5, 0.5);
    EXPECT_NEAR(std::max(second->x0_q4, second->x1_q4) / 16.0, 71.5, 0.5);
  }
  p.bend_split = false;
  ASSERT_EQ(detect_lines(*img, cam, hz, p, *out), LineStatus::kOk);
  const FieldLine* l = the_line();
  ASSERT_NE(l, nullptr);
  // Cut at the start instead (end 0 tested first, until session 7), the line lost its first arm
  // two points at a time and ran on along the second: (47.6, 118.6)-(71.5, 120.8), 7 points.
  EXPECT_EQ(l->points, 9);
  EXPECT_NEAR(std::min(l->x0_q4, l->x1_q4) / 16.0, 23.5, 0.5);
  EXPECT_NEAR(std::max(l->x0_q4, l->x1_q4) / 16.0, 55.5, 0.5);
  // With the end bend off and the corner test off (corner_residual_q4: the V's residual is above
  // it and falls to a third or less in each arm), the line is fitted through both arms.
  p.end_bend_q4 = 0;
  p.corner_residual_q4 = 0;
  ASSERT_EQ(detect_lines(*img, cam, hz, p, *out), LineStatus::kOk);
  l = the_line();
  ASSERT_NE(l, nullptr);
  EXPECT_EQ(l->points, 13);
}

TEST(Lines, AShallowCornerIsSplitWhenBothArmsFitBetter) {
  // A line across the view for seven scan lines that turns onto another rising half a pixel a
  // scan line (7 degrees) for six: within the offset limits, so the chain is fitted whole, with a
  // residual of 7/16 px. Split at its corner, each arm fits exactly (LineParams::
  // corner_residual_q4). The end bend (which would split this V too) is off, to test the corner
  // test alone.
  const CameraFrame cam = camera_frame(CameraPose{-174533, 0, 0, 0, 0}, CameraModel{});
  const Horizon hz = compute_horizon(cam, 208);
  const auto draw = [](const std::vector<int>& mid2) {
    auto img = field_image(52);
    // Run middles in half rows at the scan lines x = 23, 27, ...: three rows round a whole row,
    // four round a half.
    for (std::size_t i = 0; i < mid2.size(); ++i) {
      const int y0 = mid2[i] % 2 ? (mid2[i] - 3) / 2 : mid2[i] / 2 - 1;
      const int y1 = mid2[i] % 2 ? y0 + 3 : y0 + 2;
      const int x0 = 22 + 4 * static_cast<int>(i);
      for (int x = x0; x < x0 + 4; ++x)
        for (int y = y0; y <= y1; ++y) img->px[y][x] = label_index(Label::kWhite);
    }
    return img;
  };
  auto out = std::make_unique<LineResult>();
  LineParams p;
  p.cross_scan_spacing_px = 0;
  p.end_bend_q4 = 0;
  const auto lines_below = [&]() {
    std::vector<const FieldLine*> v;
    for (int k = 0; k < out->line_count; ++k)
      if (out->lines[k].mean_y_q4 > 100 * 16) v.push_back(&out->lines[k]);
    return v;
  };
  auto v = draw({240, 240, 240, 240, 240, 240, 240, 241, 242, 243, 244, 245, 246});
  ASSERT_EQ(detect_lines(*v, cam, hz, p, *out), LineStatus::kOk);
  auto lines = lines_below();
  ASSERT_EQ(lines.size(), 2u);
  // The corner point (x = 47.5) is left out of both arms.
  EXPECT_EQ(lines[0]->points, 6);
  EXPECT_NEAR(std::max(lines[0]->x0_q4, lines[0]->x1_q4) / 16.0, 43.5, 0.5);
  EXPECT_EQ(lines[0]->residual_q4, 0);
  EXPECT_EQ(lines[1]->points, 6);
  EXPECT_NEAR(std::min(lines[1]->x0_q4, lines[1]->x1_q4) / 16.0, 51.5, 0.5);
  EXPECT_EQ(lines[1]->residual_q4, 0);
  LineParams whole = p;
  whole.corner_residual_q4 = 0;
  ASSERT_EQ(detect_lines(*v, cam, hz, whole, *out), LineStatus::kOk);
  lines = lines_below();
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0]->points, 13);
  EXPECT_GE(lines[0]->residual_q4, p.corner_residual_q4);
  // A turn of 3.6 degrees (a quarter pixel a scan line) is below corner_min_sin_q14 (5 degrees):
  // its residual (4/16 px) reaches the limit, but the chain stays one line. So does a straight one.
  for (const auto& mid2 : {std::vector<int>{240, 240, 240, 240, 240, 240, 240, 240, 241, 241, 242,
                                            242, 243, 243, 243},
                           std::vector<int>(13, 240)}) {
    auto img = draw(mid2);
    ASSERT_EQ(detect_lines(*img, cam, hz, p, *out), LineStatus::kOk);
    lines = lines_below();
    ASSERT_EQ(lines.size(), 1u);
    EXPECT_EQ(lines[0]->points, static_cast<int>(mid2.size()));
  }
  for (int k = 0; k < 3; ++k) {
    LineParams bad = p;
    if (k == 0) bad.corner_residual_q4 = -1;
    if (k == 1) bad.corner_min_sin_q14 = -1;
    if (k == 2) bad.corner_min_sin_q14 = 16385;
    EXPECT_EQ(detect_lines(*v, cam, hz, bad, *out), LineStatus::kBadParams) << k;
  }
}

TEST(Lines, AChainEndAcrossASkippedScanLineIsLeftOut) {
  // A line across the view (rows 99-101) over x 20-112, then nothing on the scan line at x 115
  // and a short piece on its extension at x 118-120 (the bar of a T seen beyond the junction).
  // The chain bridges the gap; by default its point beyond the gap is not fitted, and the line
  // ends at the last scan line that saw it.
  const CameraFrame cam = camera_frame(CameraPose{-174533, 0, 0, 0, 0}, CameraModel{});
  const Horizon hz = compute_horizon(cam, 208);
  auto img = field_image(52);
  for (int x = 20; x < 121; ++x) {
    if (x > 112 && x < 118) continue;
    for (int y = 99; y <= 101; ++y) img->px[y][x] = label_index(Label::kWhite);
  }
  auto out = std::make_unique<LineResult>();
  LineParams p;
  p.cross_scan_spacing_px = 0;
  const auto far_end = [&]() {
    for (int k = 0; k < out->line_count; ++k)
      if (std::fabs(out->lines[k].mean_y_q4 / 16.0 - 100) < 1.5)
        return std::max(out->lines[k].x0_q4, out->lines[k].x1_q4) / 16.0;
    return -1.0;
  };
  p.drop_gap_ends = false;
  ASSERT_EQ(detect_lines(*img, cam, hz, p, *out), LineStatus::kOk);
  EXPECT_GE(far_end(), 118.0);
  p.drop_gap_ends = true;
  ASSERT_EQ(detect_lines(*img, cam, hz, p, *out), LineStatus::kOk);
  EXPECT_GT(far_end(), 100.0);
  EXPECT_LE(far_end(), 112.0);
  // Without the gap the line keeps its end.
  for (int x = 113; x < 118; ++x)
    for (int y = 99; y <= 101; ++y) img->px[y][x] = label_index(Label::kWhite);
  ASSERT_EQ(detect_lines(*img, cam, hz, p, *out), LineStatus::kOk);
  EXPECT_GE(far_end(), 118.0);
}

// The columns of the scan lines up (head tilted 10 degrees down, no roll: vertical scan lines),
// from the edge points of a line across the whole view.
std::vector<int> scan_columns(const CameraFrame& cam, const Horizon& hz) {
  auto img = field_image(52);
  for (int x = 0; x < 208; ++x)
    for (int y = 119; y <= 122; ++y) img->px[y][x] = label_index(Label::kWhite);
  auto out = std::make_unique<LineResult>();
  LineParams p;
  p.cross_scan_spacing_px = 0;
  EXPECT_EQ(detect_lines(*img, cam, hz, p, *out), LineStatus::kOk);
  std::vector<int> cols(kMaxScanLines, -1);
  for (int i = 0; i < out->edge_count; ++i)
    cols[static_cast<std::size_t>(out->edges[i].scan)] = out->edges[i].x_q4 / 16;
  return cols;
}

TEST(Lines, AChainWhoseGapsANearerLineHidIsFittedFromFewerPoints) {
  // A short piece of a far line (rows 79-80) that five scan lines cross, and a nearer line (rows
  // 89-92) seen only where the second and fourth of them run: those stop at it (off the
  // every-second schedule, and the scan line before found the piece as its first edge, not behind
  // another), so the piece yields three points, one scan line apart - what a line behind gives.
  const CameraFrame cam = camera_frame(CameraPose{-174533, 0, 0, 0, 0}, CameraModel{});
  const Horizon hz = compute_horizon(cam, 208);
  const std::vector<int> cols = scan_columns(cam, hz);
  int first = -1;  // an even scan line (on the schedule) with four more after it
  for (int k = 20; k < 40 && first < 0; k += 2)
    if (cols[static_cast<std::size_t>(k)] > 0 && cols[static_cast<std::size_t>(k + 4)] > 0)
      first = k;
  ASSERT_GE(first, 0);
  const int x0 = cols[static_cast<std::size_t>(first)], x4 = cols[static_cast<std::size_t>(first + 4)];
  auto img = field_image(52);
  for (int x = x0 - 1; x <= x4 + 1; ++x)
    for (int y = 79; y <= 80; ++y) img->px[y][x] = label_index(Label::kWhite);
  for (int k : {first + 1, first + 3})
    for (int x = cols[static_cast<std::size_t>(k)] - 1; x <= cols[static_cast<std::size_t>(k)] + 1; ++x)
      for (int y = 89; y <= 92; ++y) img->px[y][x] = label_index(Label::kWhite);
  auto out = std::make_unique<LineResult>();
  const auto piece_lines = [&] {
    int n = 0;
    for (int k = 0; k < out->line_count; ++k)
      n += std::fabs(out->lines[k].mean_y_q4 / 16.0 - 80) < 1.5 ? 1 : 0;
    return n;
  };
  LineParams p;
  p.cross_scan_spacing_px = 0;
  ASSERT_EQ(detect_lines(*img, cam, hz, p, *out), LineStatus::kOk);
  int far = 0, near = 0;
  for (int i = 0; i < out->edge_count; ++i) {
    const double y = out->edges[i].y_q4 / 16.0;
    far += std::fabs(y - 80) < 1.5 ? 1 : 0;
    near += std::fabs(y - 91) < 1.5 ? 1 : 0;
  }
  EXPECT_EQ(far, 3);
  EXPECT_EQ(near, 2);
  EXPECT_EQ(piece_lines(), 1);
  // The same three points with scan lines between that saw nothing nearer (the nearer line's
  // pieces moved above the far line: those scan lines stop at them, farther than the piece) are
  // no evidence of a hidden line: too few.
  {
    auto moved = field_image(52);
    for (int x = x0 - 1; x <= x4 + 1; ++x)
      for (int y = 79; y <= 80; ++y) moved->px[y][x] = label_index(Label::kWhite);
    for (int k : {first + 1, first + 3})
      for (int x = cols[static_cast<std::size_t>(k)] - 1; x <= cols[static_cast<std::size_t>(k)] + 1; ++x)
        for (int y = 69; y <= 70; ++y) moved->px[y][x] = label_index(Label::kWhite);
    for (int k : {first + 1, first + 3})
      for (int x = cols[static_cast<std::size_t>(k)] - 1; x <= cols[static_cast<std::size_t>(k)] + 1; ++x)
        for (int y = 79; y <= 80; ++y) moved->px[y][x] = label_index(Label::kGreen);
    ASSERT_EQ(detect_lines(*moved, cam, hz, p, *out), LineStatus::kOk);
    EXPECT_EQ(piece_lines(), 0);
  }
  // Off, three points are too few for a chain that is not all behind a line.
  LineParams off = p;
  off.hidden_gap_chains = false;
  ASSERT_EQ(detect_lines(*img, cam, hz, off, *out), LineStatus::kOk);
  EXPECT_EQ(piece_lines(), 0);
  // A first step as steep as 3 scan spacings (the old limit) joins the piece's first point to the
  // nearer line's point 10 px lower on the next scan line, and neither line has a chain left.
  LineParams steep = p;
  steep.chain_start_slope = 3;
  ASSERT_EQ(detect_lines(*img, cam, hz, steep, *out), LineStatus::kOk);
  EXPECT_EQ(piece_lines(), 0);
  steep.chain_start_slope = 9;  // beyond kMaxChainStartSlope
  EXPECT_EQ(detect_lines(*img, cam, hz, steep, *out), LineStatus::kBadParams);
}

TEST(Lines, ACornerPointStaysWithAPartTooShortWithoutIt) {
  // A line over four scan lines meeting a long one at 35 degrees at its fourth: the chain runs
  // round the corner, fits badly, and is split at the corner point. Left out of both parts, it
  // leaves the short line three points, too few; kept with that part, the short line fits.
  const CameraFrame cam = camera_frame(CameraPose{-174533, 0, 0, 0, 0}, CameraModel{});
  const Horizon hz = compute_horizon(cam, 208);
  const std::vector<int> cols = scan_columns(cam, hz);
  const int k0 = 10;
  const int xa = cols[static_cast<std::size_t>(k0)], xc = cols[static_cast<std::size_t>(k0 + 3)];
  ASSERT_GT(xa, 0);
  ASSERT_GT(xc, xa);
  auto img = field_image(52);
  for (int x = xa - 1; x < 208; ++x) {
    const double yc = x <= xc ? 110 - 0.3 * (x - xc) : 110 + 0.4 * (x - xc);
    const int y = static_cast<int>(std::lround(yc));
    if (y + 1 >= 160) break;
    for (int t = 0; t < 2; ++t) img->px[y + t][x] = label_index(Label::kWhite);
  }
  auto out = std::make_unique<LineResult>();
  const auto short_lines = [&] {
    int n = 0;
    for (int k = 0; k < out->line_count; ++k) {
      const FieldLine& l = out->lines[k];
      n += std::max(l.x0_q4, l.x1_q4) / 16.0 <= xc + 2 &&
                   std::fabs(std::atan2(l.dir_y_q14, l.dir_x_q14)) > 0.2
               ? 1
               : 0;
    }
    return n;
  };
  LineParams p;
  p.cross_scan_spacing_px = 0;
  ASSERT_EQ(detect_lines(*img, cam, hz, p, *out), LineStatus::kOk);
  EXPECT_EQ(short_lines(), 1);
  LineParams off = p;
  off.keep_short_corner = false;
  ASSERT_EQ(detect_lines(*img, cam, hz, off, *out), LineStatus::kOk);
  EXPECT_EQ(short_lines(), 0);
}

TEST(Lines, ANearLineAlongTheBottomEdgeIsMeasuredAlongTheScan) {
  // Looking down 34 degrees: a 25 mm line across the view on the floor, its centre on row 156
  // (some 1.4 mm a pixel there: 18 px wide), its lower half partly out of view. Every scan line
  // over it starts on its paint, and the chord along the horizon runs along the line to the
  // image's edge, no carpet: no point. Along the scan line the run is part of the line's width,
  // and its centre lies half a line width before its far edge.
  const CameraFrame cam = camera_frame(CameraPose{-600000, 0, 0, 0, 0}, CameraModel{});
  const Horizon hz = compute_horizon(cam, 208);
  std::int32_t gx156 = 0, gx159 = 0, gy = 0;
  ASSERT_TRUE(pixel_to_ground(cam, 104 * 16 + 8, 156 * 16 + 8, 6000, &gx156, &gy));
  ASSERT_TRUE(pixel_to_ground(cam, 104 * 16 + 8, 159 * 16 + 8, 6000, &gx159, &gy));
  const auto across = [&](double x_mm) {
    auto img = blank_image();
    std::memset(img->px, label_index(Label::kGreen), sizeof img->px);
    paint_floor_segment(img.get(), cam, x_mm, -400, x_mm, 400, 12.5);
    return img;
  };
  auto out = std::make_unique<LineResult>();
  const auto bottom_lines = [&](double* mean_y) {
    int n = 0;
    for (int k = 0; k < out->line_count; ++k) {
      const FieldLine& l = out->lines[k];
      if (l.type != LineType::kFieldLine || l.mean_y_q4 / 16.0 < 140) continue;
      ++n;
      *mean_y = l.mean_y_q4 / 16.0;
      EXPECT_LT(std::fabs(l.dir_y_q14 / 16384.0), 0.05);  // along the bottom edge
    }
    return n;
  };
  auto img = across(gx156);
  LineParams p;
  double y = 0;
  ASSERT_EQ(detect_lines(*img, cam, hz, p, *out), LineStatus::kOk);
  ASSERT_EQ(bottom_lines(&y), 1);
  EXPECT_NEAR(y, 156.5, 1.5);
  // Its points are marked as measured along the scan (EdgeOrigin::kCutAlong), and only they.
  const auto cut_along = [&] {
    int n = 0;
    for (int k = 0; k < out->edge_count; ++k)
      n += out->edges[k].origin == EdgeOrigin::kCutAlong ? 1 : 0;
    return n;
  };
  EXPECT_GE(cut_along(), 10);
  for (int k = 0; k < out->edge_count; ++k)
    if (out->edges[k].origin == EdgeOrigin::kCutAlong) {
      EXPECT_GE(out->edges[k].y_q4, 150 * 16);
    }
  LineParams off = p;
  off.cut_along_scan = false;
  ASSERT_EQ(detect_lines(*img, cam, hz, off, *out), LineStatus::kOk);
  EXPECT_EQ(bottom_lines(&y), 0);
  EXPECT_EQ(cut_along(), 0);
  // Its centre a few pixels below the image (its far half in view): within two pixels of the
  // image's edge or beyond it, it is not measured.
  auto half_out = across(gx159 - 5);
  ASSERT_EQ(detect_lines(*half_out, cam, hz, p, *out), LineStatus::kOk);
  EXPECT_EQ(bottom_lines(&y), 0);
  // A speck of carpet beyond the run is not carpet: paint along the bottom with one carpet row
  // above it and unknown beyond (a wall's base seen below the backdrop) is no line; with carpet
  // beyond it is one.
  auto speck = blank_image();
  std::memset(speck->px, label_index(Label::kUnknown), sizeof speck->px);
  for (int x = 0; x < 208; ++x) {
    speck->px[147][x] = label_index(Label::kGreen);
    for (int yy = 148; yy < 160; ++yy) speck->px[yy][x] = label_index(Label::kWhite);
  }
  ASSERT_EQ(detect_lines(*speck, cam, hz, p, *out), LineStatus::kOk);
  EXPECT_EQ(bottom_lines(&y), 0);
  for (int x = 0; x < 208; ++x)
    for (int yy = 100; yy < 147; ++yy) speck->px[yy][x] = label_index(Label::kGreen);
  ASSERT_EQ(detect_lines(*speck, cam, hz, p, *out), LineStatus::kOk);
  EXPECT_EQ(bottom_lines(&y), 1);
}

TEST(Lines, PointsOfOneCutRunWithinAScanSpacingAreNoLine) {
  // Paint at the image's bottom, a column of rows deep whose top steps down a row every 4 px: the
  // scan lines that start in it measure their chords across on different rows, and give distinct
  // points all within a pixel or two of each other (rounding of one cut run, not a line's
  // length). A line fitted through them is shorter than one scan spacing: no line.
  const CameraFrame cam = camera_frame(CameraPose{-600000, 0, 0, 0, 0}, CameraModel{});
  const Horizon hz = compute_horizon(cam, 208);
  auto img = blank_image();
  std::memset(img->px, label_index(Label::kGreen), sizeof img->px);
  for (int x = 100; x < 124; ++x)
    for (int y = 150 + (x - 100) / 4; y < 160; ++y) img->px[y][x] = label_index(Label::kWhite);
  auto out = std::make_unique<LineResult>();
  LineParams p;
  p.cross_scan_spacing_px = 0;
  ASSERT_EQ(detect_lines(*img, cam, hz, p, *out), LineStatus::kOk);
  std::vector<std::int32_t> xs, ys;
  std::set<int> scans;
  for (int k = 0; k < out->edge_count; ++k) {
    const EdgePoint& e = out->edges[k];
    if (e.y_q4 < 140 * 16) continue;
    if (xs.empty() || e.x_q4 != xs.back() || e.y_q4 != ys.back()) {
      xs.push_back(e.x_q4);
      ys.push_back(e.y_q4);
    }
    scans.insert(e.scan);
  }
  ASSERT_GE(xs.size(), 3u);  // distinct points ...
  ASSERT_GE(scans.size(), 3u);  // ... on neighbouring scan lines, enough for a chain
  FieldLine fit{};
  ASSERT_TRUE(fit_line(xs.data(), ys.data(), static_cast<std::int32_t>(xs.size()), &fit));
  EXPECT_LT(std::hypot(fit.x1_q4 - fit.x0_q4, fit.y1_q4 - fit.y0_q4), 4.0 * 16);
  EXPECT_EQ(out->line_count, 0);
}

TEST(Lines, CrossScansFindALineAlongTheScanLinesOnceAndOnlyOnce) {
  // A painted line straight ahead of the robot runs along the scan lines up in the image: one
  // or two of them run inside it, so they give one edge point or none. The cross scans (along
  // the horizon) cross it square and find it; a diagonal line, which both families find, is
  // reported once.
  const CameraFrame cam = camera_frame(CameraPose{-600000, 0, 0, 0, 0}, CameraModel{});
  const Horizon hz = compute_horizon(cam, 208);
  auto img = blank_image();
  std::memset(img->px, label_index(Label::kGreen), sizeof img->px);
  paint_floor_segment(img.get(), cam, 250, 10, 1200, 10, 12.5);
  paint_floor_segment(img.get(), cam, 350, -40, 900, -260, 12.5);
  // Reported lines lying along the floor segment (ax, ay)-(bx, by): both floor ends within
  // 60 mm of its supporting line.
  const auto along = [](const LineResult& r, double ax, double ay, double bx, double by) {
    int n = 0;
    const double dx = bx - ax, dy = by - ay, len = std::hypot(dx, dy);
    for (int i = 0; i < r.line_count; ++i) {
      const FieldLine& l = r.lines[i];
      if (!l.on_ground || l.type != LineType::kFieldLine) continue;
      const double d0 = std::fabs((l.ground_x0_mm - ax) * dy - (l.ground_y0_mm - ay) * dx) / len;
      const double d1 = std::fabs((l.ground_x1_mm - ax) * dy - (l.ground_y1_mm - ay) * dx) / len;
      if (d0 < 60 && d1 < 60) ++n;
    }
    return n;
  };
  auto out = std::make_unique<LineResult>();
  LineParams up_only;
  up_only.cross_scan_spacing_px = 0;
  ASSERT_EQ(detect_lines(*img, cam, hz, up_only, *out), LineStatus::kOk);
  EXPECT_EQ(along(*out, 250, 10, 1200, 10), 0);
  const int diagonal_up = along(*out, 350, -40, 900, -260);
  EXPECT_GE(diagonal_up, 1);
  LineParams with_cross;
  with_cross.cross_scan_spacing_px = 8;
  LineStatus st;
  AIBO_EXPECT_NO_ALLOC(st = detect_lines(*img, cam, hz, with_cross, *out));
  ASSERT_EQ(st, LineStatus::kOk);
  EXPECT_EQ(along(*out, 250, 10, 1200, 10), 1);
  EXPECT_EQ(along(*out, 350, -40, 900, -260), diagonal_up);  // no second copy from the cross scans
  int cross = 0;
  for (int i = 0; i < out->edge_count; ++i) cross += out->edges[i].origin == EdgeOrigin::kCross;
  EXPECT_GE(cross, 8);
  // The line straight ahead: steep in the image, along x on the floor.
  for (int i = 0; i < out->line_count; ++i) {
    const FieldLine& l = out->lines[i];
    if (std::abs(l.ground_y0_mm - 10) > 30 || std::abs(l.ground_y1_mm - 10) > 30) continue;
    EXPECT_GT(std::abs(l.dir_y_q14), 4 * std::abs(l.dir_x_q14));
    EXPECT_GE(l.points, 8);
    EXPECT_GT(std::abs(l.ground_x1_mm - l.ground_x0_mm), 500);
  }
  // Off, and out of range, spacings.
  LineParams bad;
  bad.cross_scan_spacing_px = 1;
  EXPECT_EQ(detect_lines(*img, cam, hz, bad, *out), LineStatus::kBadParams);
  bad.cross_scan_spacing_px = kMaxScanSpacingPx + 1;
  EXPECT_EQ(detect_lines(*img, cam, hz, bad, *out), LineStatus::kBadParams);
}

TEST(Lines, CrossScanPointsBeyondTheFloorsEdgeAreNoPaint) {
  // Looking down 30 degrees at the field's edge on row 100 (a wall's white base above it, the
  // dark room beyond), with a pole standing behind the wall: white, two pixels wide, carpet-
  // labelled specks either side (a beacon's white foot against green-tinged shadow). The cross
  // scans find green-white-green runs on it, steep: a line of their points, but beyond the border
  // the scans up found, so no paint on the floor.
  const CameraFrame cam = camera_frame(CameraPose{-523599, 0, 0, 0, 0}, CameraModel{});
  const Horizon hz = compute_horizon(cam, 208);
  auto img = field_image(100);
  for (int y = 40; y < 88; ++y)
    for (int x = 97; x < 103; ++x)
      img->px[y][x] = label_index(x == 99 || x == 100 ? Label::kWhite : Label::kGreen);
  auto out = std::make_unique<LineResult>();
  const auto pole_lines = [&] {
    int n = 0;
    for (int k = 0; k < out->line_count; ++k) {
      const FieldLine& l = out->lines[k];
      n += l.type == LineType::kFieldLine && l.mean_y_q4 < 88 * 16 &&
                   std::abs(l.mean_x_q4 - 100 * 16) < 3 * 16
               ? 1
               : 0;
    }
    return n;
  };
  const auto borders = [&] {
    int n = 0;
    for (int k = 0; k < out->line_count; ++k) n += out->lines[k].type == LineType::kBorder;
    return n;
  };
  LineParams p;
  ASSERT_EQ(detect_lines(*img, cam, hz, p, *out), LineStatus::kOk);
  EXPECT_GE(borders(), 1);
  EXPECT_EQ(pole_lines(), 0);
  LineParams keep = p;
  keep.cross_beyond_border_q4 = 0;
  ASSERT_EQ(detect_lines(*img, cam, hz, keep, *out), LineStatus::kOk);
  EXPECT_EQ(pole_lines(), 1);
  // The same pole standing on the floor (carpet around it down to the image's bottom, no border
  // below it) is a line of the cross scans either way.
  auto floor = field_image(20);
  for (int y = 40; y < 88; ++y)
    for (int x = 99; x < 101; ++x) floor->px[y][x] = label_index(Label::kWhite);
  ASSERT_EQ(detect_lines(*floor, cam, hz, p, *out), LineStatus::kOk);
  EXPECT_EQ(pole_lines(), 1);
  keep.cross_beyond_border_q4 = -1;
  EXPECT_EQ(detect_lines(*img, cam, hz, keep, *out), LineStatus::kBadParams);
  keep.cross_beyond_border_q4 = (1 << 13) + 1;  // past any distance inside the image
  EXPECT_EQ(detect_lines(*img, cam, hz, keep, *out), LineStatus::kBadParams);
  keep.cross_beyond_border_q4 = 1 << 13;
  EXPECT_EQ(detect_lines(*img, cam, hz, keep, *out), LineStatus::kOk);
}

TEST(Lines, ScanIsBitExactAtEveryRoll) {
  // The carpet and run walks have a row-stepping path for scan lines that move one row a step
  // (rolls below 45 degrees, with the Y band) and the general one (steeper rolls, labels only).
  // This golden was recorded with the general loops alone (lines.cpp before the row walks), so
  // it pins the row walks to them bit for bit (the cross scans' row walk too: re-recorded with
  // cross_run replaced by the general loops when the cross scans came): both signs of roll, unrolled (step_x 0), exactly
  // 45 degrees (|step_x| = |step_y|), upside down (scanning down the image), every edge per scan
  // setting, the labels-only scan and the tag row. The digest covers the scan's output (edge
  // points, scan lines, flags), not the chaining and fitting after it.
  const ScanScene scenes[2] = {scan_scene(11), scan_scene(12)};
  std::vector<std::int32_t> rolls_urad;
  for (int k = -12; k <= 12; ++k) rolls_urad.push_back(k * 250000);
  for (std::int32_t r : {785398, -785398, 1570796, 40000, -40000}) rolls_urad.push_back(r);
  struct Setting {
    const char* key;
    bool luma;
    std::int32_t edges, min_green, contrast_y, contrast_pct, wall_dip;
  };
  // The first four as recorded with the general loops, before the wall dip (its search reads
  // the Y band along the scan line by the same steps whatever the walk; the fifth pins it on
  // every target).
  const Setting settings[] = {{"scan_default", true, 1, 2, 16, 40, 0},
                              {"scan_edges4", true, 4, 2, 16, 40, 0},
                              {"scan_loose", true, 2, 1, 1, 0, 0},
                              {"scan_labels_only", false, 2, 2, 16, 40, 0},
                              {"scan_wall_dip", true, 2, 2, 16, 40, 20}};
  auto out = std::make_unique<LineResult>();
  Golden g("vision_lines_scan");
  std::int32_t field_edges = 0, border_edges = 0, cross_edges = 0;
  for (const Setting& st : settings) {
    LineParams p;
    p.cross_scan_spacing_px = 8;  // the cross scans' walk is pinned too, whatever the default
    p.max_edges_per_scan = st.edges;
    // As recorded: the scan lines that follow one which found a line behind take no more edges
    // than the others (max_edges_after_behind only sets a count; the walks are the same).
    p.max_edges_after_behind = st.edges;
    p.min_green_px = st.min_green;
    p.min_line_contrast_y = st.contrast_y;
    p.min_line_contrast_pct = st.contrast_pct;
    p.wall_dip_px = st.wall_dip;
    // As recorded: the search past a field line reaches 64 px (the walking robot's reach; the
    // standing default, to the horizon, walks the same loops further).
    p.further_reach_px = 64;
    Digest d;
    for (const std::int32_t tilt_urad : {-300000, -120000}) {
      for (const std::int32_t roll_urad : rolls_urad) {
        const CameraFrame cam =
            camera_frame(CameraPose{tilt_urad, 0, 0, 0, roll_urad}, CameraModel{});
        const Horizon hz = compute_horizon(cam, 208);
        for (const ScanScene& sc : scenes) {
          LineStatus status;
          AIBO_EXPECT_NO_ALLOC(status = detect_lines(*sc.img, st.luma ? &sc.yuv : nullptr, cam,
                                                     hz, p, *out));
          ASSERT_EQ(status, LineStatus::kOk) << st.key << " " << roll_urad;
          d.add_u16(out->edge_count).add_u8(out->scan_lines).add_bool(out->edges_truncated);
          for (int i = 0; i < out->edge_count; ++i) {
            const EdgePoint& e = out->edges[i];
            d.add_i32(e.x_q4).add_i32(e.y_q4).add_i16(e.scan);
            d.add_u8(static_cast<std::uint8_t>(e.type)).add_u8(static_cast<std::uint8_t>(e.origin));
            (e.type == LineType::kFieldLine ? field_edges : border_edges) += 1;
            cross_edges += e.origin == EdgeOrigin::kCross ? 1 : 0;
          }
        }
      }
    }
    EXPECT_TRUE(g.digest(st.key, d)) << st.key;
  }
  // The scenes give both kinds of edge in numbers (else the digest would pin little).
  EXPECT_GT(field_edges, 1000);
  EXPECT_GT(border_edges, 1000);
  std::printf("scan golden: %d field, %d border, %d cross edges\n", field_edges, border_edges,
              cross_edges);
}

}  // namespace
}  // namespace aibo::vision
