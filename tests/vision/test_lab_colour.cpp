#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "firmware/vision/lab_colour.h"
#include "test_support/golden.h"

namespace aibo::vision {
using test::Digest;
using test::Golden;
namespace {

struct LabD {
  double l, a, b;
};

double srgb_lin(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }
double lab_f(double t) {
  const double d = 6.0 / 29.0;
  return t > d * d * d ? std::cbrt(t) : t / (3 * d * d) + 4.0 / 29.0;
}

// Double reference: BT.601 full range, RGB clamped but not rounded, sRGB, D65.
LabD reference(int y, int cb, int cr) {
  auto clamp = [](double v) { return std::min(255.0, std::max(0.0, v)); };
  const double r = clamp(y + 1.402 * (cr - 128));
  const double g = clamp(y - 0.344136 * (cb - 128) - 0.714136 * (cr - 128));
  const double b = clamp(y + 1.772 * (cb - 128));
  const double R = srgb_lin(r / 255), G = srgb_lin(g / 255), B = srgb_lin(b / 255);
  const double X = (0.4124564 * R + 0.3575761 * G + 0.1804375 * B) / 0.95047;
  const double Y = 0.2126729 * R + 0.7151522 * G + 0.0721750 * B;
  const double Z = (0.0193339 * R + 0.1191920 * G + 0.9503041 * B) / 1.08883;
  return {116 * lab_f(Y) - 16, 500 * (lab_f(X) - lab_f(Y)), 200 * (lab_f(Y) - lab_f(Z))};
}

TEST(LabColour, TablesMatchTheirDefinition) {
  for (int c = 0; c < 256; ++c)
    EXPECT_NEAR(srgb_to_linear_q16_table()[c], srgb_lin(c / 255.0) * 65536, 0.5) << c;
  for (int i = 0; i <= 1024; ++i)
    EXPECT_NEAR(lab_f_q16_table()[i], lab_f(i / 1024.0) * 65536, 0.5) << i;
}

TEST(LabColour, KnownColours) {
  const LabQ4 white = rgb_to_lab({255, 255, 255});
  EXPECT_EQ(white.l_q4, 1600);
  EXPECT_EQ(white.a_q4, 0);
  EXPECT_EQ(white.b_q4, 0);
  const LabQ4 black = rgb_to_lab({0, 0, 0});
  EXPECT_EQ(black.l_q4, 0);
  const Rgb8 grey = ycbcr_to_rgb(128, 128, 128);
  EXPECT_EQ(grey.r, 128);
  EXPECT_EQ(grey.g, 128);
  EXPECT_EQ(grey.b, 128);
  // Pure Cr raises red and lowers green; pure Cb raises blue.
  const Rgb8 cr = ycbcr_to_rgb(128, 128, 200);
  EXPECT_GT(cr.r, 200);
  EXPECT_LT(cr.g, 128);
  EXPECT_EQ(cr.b, 128);
  const Rgb8 cb = ycbcr_to_rgb(128, 200, 128);
  EXPECT_GT(cb.b, 200);
  EXPECT_EQ(cb.r, 128);
}

// The stated error bound (lab_colour.h): below 1.0 LAB unit in each of L, a, b. The full 2^24 sweep
// runs on the host; the targets check every 5th code per channel (a 52^3 grid).
TEST(LabColour, ErrorAgainstDoubleReference) {
#if defined(AIBO_TARGET_HOST)
  const int step = 1;
#else
  const int step = 5;
#endif
  double max_l = 0, max_a = 0, max_b = 0, sum = 0;
  long n = 0;
  for (int y = 0; y < 256; y += step)
    for (int cb = 0; cb < 256; cb += step)
      for (int cr = 0; cr < 256; cr += step) {
        const LabQ4 q = ycbcr_to_lab(static_cast<std::uint8_t>(y), static_cast<std::uint8_t>(cb),
                                     static_cast<std::uint8_t>(cr));
        const LabD d = reference(y, cb, cr);
        const double el = std::fabs(q.l_q4 / 16.0 - d.l), ea = std::fabs(q.a_q4 / 16.0 - d.a),
                     eb = std::fabs(q.b_q4 / 16.0 - d.b);
        max_l = std::max(max_l, el);
        max_a = std::max(max_a, ea);
        max_b = std::max(max_b, eb);
        sum += el + ea + eb;
        ++n;
      }
  std::printf("LAB error vs double: max |dL| %.3f |da| %.3f |db| %.3f, mean %.4f (%ld codes)\n",
              max_l, max_a, max_b, sum / (3.0 * n), n);
  EXPECT_LT(max_l, 1.0);
  EXPECT_LT(max_a, 1.0);
  EXPECT_LT(max_b, 1.0);
}

TEST(LabColour, BitExactOnEveryTarget) {
  Digest d;
  for (int y = 0; y < 256; y += 3)
    for (int cb = 0; cb < 256; cb += 3)
      for (int cr = 0; cr < 256; cr += 3) {
        const LabQ4 q = ycbcr_to_lab(static_cast<std::uint8_t>(y), static_cast<std::uint8_t>(cb),
                                     static_cast<std::uint8_t>(cr));
        d.add_i16(q.l_q4).add_i16(q.a_q4).add_i16(q.b_q4);
      }
  Golden g("vision_lab");
  EXPECT_TRUE(g.digest("lab_grid3", d));
}

}  // namespace
}  // namespace aibo::vision
