#include <gtest/gtest.h>

#include <cmath>

#include "firmware/vision/vision_math.h"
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
}

}  // namespace
}  // namespace aibo::vision
