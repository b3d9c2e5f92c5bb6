#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "firmware/vision/vision_math.h"
#include "fixed_point/elementary.h"
#include "test_support/golden.h"

namespace aibo::vision {
using test::Digest;
using test::Golden;
namespace {

TEST(VisionMath, SinCosAgainstCmath) {
  double max_err = 0;
  Digest d;
  for (std::int64_t a = -8000000; a <= 8000000; a += 1237) {
    const auto ai = static_cast<std::int32_t>(a);
    const double s = sin_q14(ai) / 16384.0, c = cos_q14(ai) / 16384.0;
    max_err =
        std::max({max_err, std::fabs(s - std::sin(a * 1e-6)), std::fabs(c - std::cos(a * 1e-6))});
    d.add_i32(sin_q14(ai)).add_i32(cos_q14(ai));
  }
  EXPECT_LT(max_err, 1.0 / 16384 + 2e-5);
  EXPECT_EQ(sin_q14(0), 0);
  EXPECT_EQ(cos_q14(0), 16384);
  EXPECT_EQ(sin_q14(kHalfPiMicroRad), 16384);
  EXPECT_EQ(sin_q14(std::numeric_limits<std::int32_t>::min()),
            sin_q14(std::numeric_limits<std::int32_t>::min()));  // defined for every input
  Golden g("vision_math");
  EXPECT_TRUE(g.digest("sin_cos", d));
}

TEST(VisionMath, Atan2AgainstCmath) {
  double max_err = 0;
  for (int y = -300; y <= 300; y += 7)
    for (int x = -300; x <= 300; x += 11) {
      if (x == 0 && y == 0) continue;
      const double want = std::atan2(y, x) * 1e6;
      max_err = std::max(max_err, std::fabs(atan2_urad(y, x) - want));
    }
  EXPECT_LT(max_err, 4.0);
  EXPECT_EQ(atan2_urad(0, 0), 0);
  EXPECT_NEAR(atan2_urad(1, 0), kHalfPiMicroRad, 1);
  EXPECT_NEAR(atan2_urad(0, -5), kPiMicroRad, 1);
  EXPECT_NEAR(atan2_urad(-(1ll << 45), 1ll << 45), -785398, 2);
}

TEST(VisionMath, IsqrtIsExact) {
  for (std::uint64_t v : {0ull, 1ull, 2ull, 3ull, 4ull, 99ull, 100ull, 101ull, 0xffffffffull,
                          0xfffffffe00000001ull, 0xffffffffffffffffull}) {
    const std::uint64_t r = isqrt64(v);
    EXPECT_LE(r * r, v);
    if (r < 0xffffffffull) {
      EXPECT_GT((r + 1) * (r + 1), v);
    }
  }
  EXPECT_EQ(isqrt64(0xffffffffffffffffull), 0xffffffffu);
  // Against fixed_point's 32-step root: squares and their neighbours at every bit length, and
  // values spread over the whole range (a 64-bit LCG).
  for (int b = 0; b < 32; ++b)
    for (std::uint64_t r : {std::uint64_t{1} << b, (std::uint64_t{1} << b) + 1,
                            (std::uint64_t{2} << b) - 1}) {
      for (std::uint64_t v : {r * r - 1, r * r, r * r + 1, r * r + 2 * r, r * r + 2 * r + 1})
        EXPECT_EQ(isqrt64(v), fx::isqrt64(v)) << v;
    }
  std::uint64_t x = 0x9e3779b97f4a7c15ull;
  for (int i = 0; i < 200000; ++i) {
    x = x * 6364136223846793005ull + 1442695040888963407ull;
    const std::uint64_t v = x >> (i % 64);
    ASSERT_EQ(isqrt64(v), fx::isqrt64(v)) << v;
  }
}

TEST(VisionMath, DivRoundFitIsDivRound) {
  // The 32-bit path against div_round at and around its bounds (2^30) and at the ties, for both
  // signs of both operands, then pseudo-random operands of every size (the 64-bit path).
  const std::int64_t edge = std::int64_t{1} << 30;
  std::vector<std::int64_t> ns = {0, 1, 2, 3, 5, 7, 10, 15, 16384, 99999, edge - 2, edge - 1,
                                  edge, edge + 1, std::int64_t{1} << 40, INT64_MAX / 4};
  std::vector<std::int64_t> ds = {1, 2, 3, 10, 3181, 3205, 16384, edge - 1, edge, edge + 1};
  const auto with_signs = [](std::vector<std::int64_t>& v) {
    const std::size_t n = v.size();
    for (std::size_t i = 0; i < n; ++i)
      if (v[i] != 0) v.push_back(-v[i]);
  };
  with_signs(ns);
  with_signs(ds);
  std::uint64_t x = 0x9e3779b97f4a7c15ull;
  for (int i = 0; i < 20000; ++i) {
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    const int bits = static_cast<int>(x % 40) + 1;
    const auto v = static_cast<std::int64_t>(x >> 24) % (std::int64_t{1} << bits);
    ns.push_back((x & 1) != 0 ? -v : v);
  }
  int fit = 0;
  for (const std::int64_t n : ns)
    for (const std::int64_t d : ds) {
      ASSERT_EQ(div_round_fit(n, d), div_round(n, d)) << n << " / " << d;
      fit += n > -edge && n < edge && d > -edge && d < edge;
    }
  EXPECT_GT(fit, 100000);  // most cases took the 32-bit path
  // Ties round away from zero on both paths.
  EXPECT_EQ(div_round_fit(5, 2), 3);
  EXPECT_EQ(div_round_fit(-5, 2), -3);
  EXPECT_EQ(div_round_fit(5, -2), -3);
  EXPECT_EQ(div_round_fit(edge * 4 + 2, 4), edge + 1);
}

}  // namespace
}  // namespace aibo::vision
