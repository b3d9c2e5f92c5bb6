// Golden digests of sampled outputs of every fixed_point function (tests/golden/
// fixed_point_functions.golden), checked bit-exactly on host, ERS-7 and big-endian MIPS. Inputs
// come from a fixed xorshift32 sequence, spread over each function's whole input range.
// Re-record on purpose with tools/update-goldens (AIBO_UPDATE_GOLDENS=1).
#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <string>

#include "fixed_point/fixed_point.h"
#include "test_support/golden.h"

namespace aibo::fx {
namespace {

using aibo::test::Digest;

constexpr int kSamples = 2048;  // per function: enough to touch every table interval

// Digest of f over kSamples inputs drawn from a seeded generator.
Digest sweep(std::uint32_t seed, const std::function<void(Xorshift32&, Digest&)>& f) {
  Xorshift32 r(seed);
  Digest d;
  for (int i = 0; i < kSamples; ++i) f(r, d);
  return d;
}
std::int32_t i32(Xorshift32& r) { return static_cast<std::int32_t>(r.next()); }
// Raw values of every magnitude: a draw shifted right by 0..31. Every helper draws in a
// statement of its own: the order of evaluation of function arguments and of '|' operands is
// unspecified, and the targets' compilers do differ.
std::int32_t any_scale(Xorshift32& r) {
  const auto v = static_cast<std::int32_t>(r.next());
  return v >> (r.next() % 32);
}
std::uint64_t any_u64(Xorshift32& r) {
  const std::uint64_t hi = r.next();
  const std::uint64_t v = hi << 32 | r.next();
  return v >> (r.next() % 64);
}

TEST(FixedPointGolden, SampledOutputsOfEveryFunction) {
  aibo::test::Golden g("fixed_point_functions");
  const auto q16 = [](std::int32_t v) { return Q16_16::from_raw(v); };
  EXPECT_TRUE(g.digest("q16_add_sub", sweep(1, [&](Xorshift32& r, Digest& d) {
    const Q16_16 a = q16(any_scale(r)), b = q16(any_scale(r));
    d.add_i32((a + b).raw()).add_i32((a - b).raw()).add_i32((-a).raw());
  })));
  EXPECT_TRUE(g.digest("q16_mul_div", sweep(2, [&](Xorshift32& r, Digest& d) {
    const Q16_16 a = q16(any_scale(r)), b = q16(any_scale(r));
    d.add_i32((a * b).raw()).add_i32((a / b).raw());
  })));
  EXPECT_TRUE(g.digest("q15_mul_div_cast", sweep(3, [&](Xorshift32& r, Digest& d) {
    const Q1_15 a = Q1_15::from_raw(static_cast<std::int16_t>(r.next()));
    const Q1_15 b = Q1_15::from_raw(static_cast<std::int16_t>(r.next()));
    const Q16_16 c = q16(any_scale(r));
    d.add_i16((a * b).raw()).add_i16((a / b).raw()).add_i16(q_cast<Q1_15>(c).raw());
  })));
  EXPECT_TRUE(g.digest("mac", sweep(4, [&](Xorshift32& r, Digest& d) {
    bool sat = false;
    const std::int64_t acc = static_cast<std::int64_t>(r.next()) << 30;
    const std::int32_t a = i32(r);
    const std::int32_t b = i32(r);
    d.add_i64(mac_sat(acc, a, b, sat)).add_bool(sat);
  })));
  EXPECT_TRUE(g.digest("isqrt", sweep(5, [&](Xorshift32& r, Digest& d) {
    const std::uint64_t x = any_u64(r);
    const Q16_16 q = q16(any_scale(r));
    d.add_u32(isqrt32(static_cast<std::uint32_t>(x))).add_u32(isqrt64(x)).add_i32(sqrt(q).raw());
  })));
  EXPECT_TRUE(g.digest("reciprocal", sweep(6, [&](Xorshift32& r, Digest& d) {
    d.add_i32(reciprocal(q16(any_scale(r))).raw());
  })));
  EXPECT_TRUE(g.digest("log2_ln", sweep(7, [&](Xorshift32& r, Digest& d) {
    const std::uint64_t x = any_u64(r);
    const int f = static_cast<int>(r.next() % 64);
    d.add_i32(log2(x, f).raw()).add_i32(ln(x, f).raw());
  })));
  EXPECT_TRUE(g.digest("exp2_exp", sweep(8, [&](Xorshift32& r, Digest& d) {
    const Q16_16 x = q16(static_cast<std::int32_t>(r.next() % (28u << 16)) - (16 << 16));
    d.add_i32(exp2(x).raw()).add_i32(exp(x).raw());
  })));
  EXPECT_TRUE(g.digest("sin_cos", sweep(9, [&](Xorshift32& r, Digest& d) {
    const Q16_16 a = q16(any_scale(r));
    const Turns t = r.next();
    d.add_i32(sin(a).raw()).add_i32(cos(a).raw()).add_i32(sin_turns(t).raw());
  })));
  EXPECT_TRUE(g.digest("atan2", sweep(10, [&](Xorshift32& r, Digest& d) {
    const std::int32_t y = any_scale(r);
    const std::int32_t x = any_scale(r);
    d.add_i32(atan2(y, x).raw()).add_u32(atan2_turns(y, x));
  })));
  EXPECT_TRUE(g.digest("random", sweep(11, [&](Xorshift32& r, Digest& d) {
    const std::uint32_t v = r.next();
    const std::uint32_t bound = 1 + (v >> (r.next() % 32));
    d.add_u32(uniform_below(r, bound));
  })));
  GaussianSampler gs(12);
  Digest gd;
  for (int i = 0; i < kSamples; ++i) gd.add_i32(gs.next().raw());
  EXPECT_TRUE(g.digest("gaussian", gd));
  // Covariance, Cholesky, whitening and distances of patches of varying spread.
  Digest md;
  for (std::uint32_t seed = 1; seed <= 32; ++seed) {
    Xorshift32 r(seed);
    CovarianceAccumulator acc;
    const std::uint32_t spread = 1 + seed * 2;
    for (int i = 0; i < 500; ++i) {
      const std::uint32_t c = uniform_below(r, spread);
      const std::uint32_t noise_y = uniform_below(r, 4);
      const std::uint32_t cr = 100 + uniform_below(r, spread);
      acc.add(static_cast<std::uint8_t>(40 + c + noise_y), static_cast<std::uint8_t>(200 - c / 2),
              static_cast<std::uint8_t>(cr));
    }
    Vec3Q16 m{};
    Sym3Q16 s{};
    Lower3<Q16_16> l{};
    Lower3<Q8_24> w{};
    md.add_int(static_cast<int>(acc.mean(m))).add_int(static_cast<int>(acc.covariance(s)));
    md.add_int(static_cast<int>(cholesky(s, l))).add_int(static_cast<int>(whitening(s, w)));
    for (const Q16_16 v : {m.c[0], m.c[1], m.c[2], s.m00, s.m01, s.m02, s.m11, s.m12, s.m22, l.m00, l.m10, l.m11,
                           l.m20, l.m21, l.m22}) {
      md.add_i32(v.raw());
    }
    for (const Q8_24 v : {w.m00, w.m10, w.m11, w.m20, w.m21, w.m22}) md.add_i32(v.raw());
    for (int k = 0; k < 16; ++k) {
      const Vec3Q16 x{{Q16_16::from_int(r.next() % 256), Q16_16::from_int(r.next() % 256), Q16_16::from_int(r.next() % 256)}};
      md.add_i32(mahalanobis_sq(w, m, x).raw());
      const Vec3Q16 z{{q16(any_scale(r) >> 12), q16(any_scale(r) >> 12), q16(any_scale(r) >> 12)}};
      const Vec3Q16 c = correlate(l, m, z);
      md.add_i32(c.c[0].raw()).add_i32(c.c[1].raw()).add_i32(c.c[2].raw());
    }
  }
  EXPECT_TRUE(g.digest("sym3", md));
}

}  // namespace
}  // namespace aibo::fx
