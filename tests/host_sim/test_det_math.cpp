// det_math against <cmath> (tolerances), and fixed bit patterns that every target must reproduce.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "host_sim/det_math.h"
#include "test_support/golden.h"

namespace aibo::sim {
namespace {

std::uint64_t bits(double d) {
  std::uint64_t u = 0;
  std::memcpy(&u, &d, sizeof u);
  return u;
}

TEST(DetMath, MatchesLibmClosely) {
  for (int i = -2000; i <= 2000; ++i) {
    const double x = i * 0.01;
    EXPECT_NEAR(dm::sin(x), std::sin(x), 1e-14) << x;
    EXPECT_NEAR(dm::cos(x), std::cos(x), 1e-14) << x;
    EXPECT_NEAR(dm::atan2(x, 1.3), std::atan2(x, 1.3), 1e-14) << x;
    EXPECT_NEAR(dm::atan2(-1.1, x), std::atan2(-1.1, x), 1e-14) << x;
    EXPECT_NEAR(dm::exp(x), std::exp(x), std::exp(x) * 1e-14) << x;
    const double p = 1e-6 + (i + 2000) * 0.01;
    EXPECT_NEAR(dm::log(p), std::log(p), 1e-14 * (1.0 + std::fabs(std::log(p)))) << p;
    EXPECT_NEAR(dm::pow(p, 1.0 / 2.2), std::pow(p, 1.0 / 2.2), 1e-13 * std::pow(p, 1.0 / 2.2)) << p;
  }
  EXPECT_EQ(dm::floor(-0.5), -1.0);
  EXPECT_EQ(dm::floor(2.0), 2.0);
  EXPECT_EQ(dm::round_to_i64(-2.5), -3);
  EXPECT_EQ(dm::round_to_i64(2.49), 2);
  EXPECT_NEAR(dm::wrap_angle(7.0), 7.0 - 2 * dm::kPi, 1e-15);
  EXPECT_EQ(dm::log(0.0), -1e300);
  EXPECT_EQ(dm::atan2(0.0, 0.0), 0.0);
}

TEST(DetMath, SameBitsOnEveryTarget) {
  test::Golden g("host_sim_det_math");
  test::Digest d;
  for (int i = -500; i <= 500; ++i) {
    const double x = i * 0.0173;
    d.add_u64(bits(dm::sin(x))).add_u64(bits(dm::cos(x))).add_u64(bits(dm::atan2(x, 0.7)));
    d.add_u64(bits(dm::exp(x * 0.1))).add_u64(bits(dm::log(1.0 + x * x)));
    d.add_u64(bits(dm::pow(1e-3 + x * x, 0.4545)));
  }
  EXPECT_TRUE(g.digest("functions", d));
}

}  // namespace
}  // namespace aibo::sim
