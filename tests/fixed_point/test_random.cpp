// Random numbers: xorshift32 against an independent formulation, the bounded draw's exact
// uniformity, Box-Muller samples against double precision on the same draws and their moments.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "fixed_point/random.h"
#include "fx_test_util.h"
#include "test_support/alloc_guard.h"

namespace aibo::fx {
namespace {

using test::hex;
using test::MaxError;
using test::uhex;

static_assert(Xorshift32(1).next() == 270369u);
static_assert([] {
  Xorshift32 r(42);
  for (int i = 0; i < 100; ++i) r.next();
  return uniform_below(r, 1000) < 1000;
}());

TEST(FixedPointRandom, Xorshift32MatchesAnIndependentFormulation) {
  // The recurrence written on a 64-bit value masked to 32 bits.
  std::uint64_t ref = 2463534242u;
  Xorshift32 r;
  for (int i = 0; i < 100000; ++i) {
    ref ^= (ref << 13) & 0xffffffffu;
    ref ^= ref >> 17;
    ref ^= (ref << 5) & 0xffffffffu;
    ASSERT_EQ(r.next(), ref) << "step " << i;
  }
  EXPECT_EQ(Xorshift32(0).next(), Xorshift32(Xorshift32::kDefaultSeed).next());
}

TEST(FixedPointRandom, BoundedDrawIsUniform) {
  Xorshift32 r(99);
  EXPECT_EQ(uniform_below(r, 0), 0u);
  EXPECT_EQ(uniform_below(r, 1), 0u);
  EXPECT_EQ(r.state(), 99u) << "bound <= 1 draws nothing";
  // Chi-square over bounds that are far from and close to powers of two.
  for (std::uint32_t bound : {3u, 10u, 17u, 64u, 65u, 1000u}) {
    std::vector<int> hist(bound, 0);
    const int n = static_cast<int>(bound) * 400;
    for (int i = 0; i < n; ++i) {
      const std::uint32_t v = uniform_below(r, bound);
      ASSERT_LT(v, bound);
      ++hist[v];
    }
    double chi2 = 0;
    for (int h : hist) chi2 += (h - 400.0) * (h - 400.0) / 400.0;
    // 99.99th percentile of chi-square with k-1 dof, approximated (Wilson-Hilferty).
    const double k = bound - 1.0;
    const double z = 3.719;
    const double limit = k * std::pow(1 - 2 / (9 * k) + z * std::sqrt(2 / (9 * k)), 3);
    EXPECT_LT(chi2, limit) << "bound " << bound;
  }
  Xorshift32 big(5);
  for (int i = 0; i < 1000; ++i) ASSERT_LT(uniform_below(big, 0xfffffff0u), 0xfffffff0u);
}

TEST(FixedPointRandom, GaussianSamplesMatchDoubleBoxMullerAndMoments) {
  const double two_pi = 6.283185307179586476925286766559;
  GaussianSampler g(2024);
  Xorshift32 shadow(2024);
  MaxError e, e_big_r;
  double s1 = 0, s2 = 0, s3 = 0, s4 = 0, zmax = 0;
  const int pairs = test::kHost ? 200000 : 40000;
  for (int i = 0; i < pairs; ++i) {
    const double u1 = std::ldexp(static_cast<double>(shadow.next()), -32);
    const double u2 = std::ldexp(static_cast<double>(shadow.next()), -32);
    const double rr = std::sqrt(-2 * std::log(u1));
    const double want[2] = {rr * std::cos(two_pi * u2), rr * std::sin(two_pi * u2)};
    for (double w : want) {
      Q16_16 z;
      AIBO_EXPECT_NO_ALLOC(z = g.next());
      const double zd = test::to_double(z);
      const double err = zd - w;
      e.add(err, "pair " + std::to_string(i) + " got " + hex(z.raw()));
      if (rr > 1e-3) e_big_r.add(err, "pair " + std::to_string(i) + " got " + hex(z.raw()));
      s1 += zd;
      s2 += zd * zd;
      s3 += zd * zd * zd;
      s4 += zd * zd * zd * zd;
      zmax = std::max(zmax, std::fabs(zd));
    }
  }
  const double n = 2.0 * pairs;
  const double mean = s1 / n, var = s2 / n - mean * mean;
  std::printf("gaussian: max |err| %.3g (%s), with r > 1e-3 %.3g LSB; mean %.4f var %.4f skew %.4f kurt %.4f max|z| %.3f\n",
              e.max, e.where.c_str(), e_big_r.max * 65536, mean, var, s3 / n, s4 / n, zmax);
  EXPECT_LE(e_big_r.max, 2.0 / 65536) << e_big_r.where;
  EXPECT_LE(e.max, 8e-4) << e.where;
  // Moments of N(0,1) within about 5 standard errors.
  EXPECT_NEAR(mean, 0.0, 5 / std::sqrt(n));
  EXPECT_NEAR(var, 1.0, 5 * std::sqrt(2 / n));
  EXPECT_NEAR(s3 / n, 0.0, 5 * std::sqrt(15 / n));
  EXPECT_NEAR(s4 / n, 3.0, 5 * std::sqrt(96 / n));
  EXPECT_LE(zmax, 6.67);
}

}  // namespace
}  // namespace aibo::fx
