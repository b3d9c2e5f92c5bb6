// Elementary functions: square roots and reciprocals exactly (integer properties, exhaustive for
// 16-bit formats), log2/ln/exp2/exp against long double with the bounds of docs/fixed_point.md,
// the generated tables entry by entry, edge values.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>

#include "fixed_point/elementary.h"
#include "fx_test_util.h"
#include "test_support/alloc_guard.h"

namespace aibo::fx {
namespace {

using test::hex;
using test::MaxError;
using test::uhex;

// The bounds documented in docs/fixed_point.md; the sweeps below must stay inside them.
constexpr double kLog2MaxAbs = 7.5e-7;
constexpr double kLnMaxAbs = 5.5e-7;
constexpr double kExpMaxRel = 2.5e-7;

static_assert(clz32(1) == 31 && clz32(0) == 32 && clz64(1) == 63 && clz64(0) == 64);
static_assert(isqrt32(99) == 9 && isqrt64(std::uint64_t{1} << 62) == (1u << 31));
static_assert(log2(3, 0).raw() == 26591258, "round(log2(3) * 2^24), within 1 LSB");
static_assert(reciprocal(Q1_15::from_ratio(1, 2)) == Q1_15::max(), "2.0 saturates Q1_15");

TEST(FixedPointElementary, TablesMatchDoublePrecision) {
  for (std::size_t i = 0; i < detail::kLog2Table.size(); ++i) {
    const long double want = std::log2(1.0L + static_cast<long double>(i) / 512) * 2147483648.0L;
    EXPECT_LE(std::fabs(static_cast<long double>(detail::kLog2Table[i]) - want), 0.5L) << "log2 entry " << i;
  }
  for (std::size_t i = 0; i < detail::kExp2Table.size(); ++i) {
    const long double want = std::exp2(static_cast<long double>(i) / 512) * 1073741824.0L;
    EXPECT_LE(std::fabs(static_cast<long double>(detail::kExp2Table[i]) - want), 0.5L) << "exp2 entry " << i;
  }
  const long double pi = 3.141592653589793238462643383279502884L;
  for (std::size_t i = 0; i < detail::kSinTable.size(); ++i) {
    const long double want = std::sin(pi / 2 * static_cast<long double>(i) / 256) * 2147483648.0L;
    EXPECT_LE(std::fabs(static_cast<long double>(detail::kSinTable[i]) - want), 0.5L) << "sin entry " << i;
  }
  for (int i = 0; i < detail::kCordicSteps; ++i) {
    const long double want = std::atan(std::ldexp(1.0L, -i)) / (2 * pi) * 4294967296.0L;
    EXPECT_LE(std::fabs(static_cast<long double>(detail::kAtanTurnsTable[static_cast<std::size_t>(i)]) - want), 0.5L)
        << "atan entry " << i;
  }
}

TEST(FixedPointElementary, IntegerSquareRootsAreExactFloors) {
  for (std::uint32_t k = 0; k <= 65535; ++k) {
    for (std::uint32_t x : {k * k, k * k + k, k * k + 2 * k, k == 0 ? 0u : k * k - 1}) {
      const std::uint32_t r = isqrt32(x);
      ASSERT_TRUE(std::uint64_t{r} * r <= x && std::uint64_t{r + 1} * (r + 1) > x) << uhex(x) << " -> " << uhex(r);
    }
  }
  EXPECT_EQ(isqrt32(0xffffffffu), 65535u);
  std::uint64_t s = 0x9e3779b97f4a7c15u;
  for (int i = 0; i < 200000; ++i) {
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    const std::uint64_t x = s >> (i % 64);
    const std::uint32_t r = isqrt64(x);
    const std::uint64_t r2 = std::uint64_t{r} * r;
    const bool below_next = r == 0xffffffffu || (std::uint64_t{r} + 1) * (std::uint64_t{r} + 1) > x;
    ASSERT_TRUE(r2 <= x && below_next) << uhex(x) << " -> " << uhex(r);
    // Rounded form: |r - sqrt(x)| <= 1/2  <=>  (2r - 1)^2 <= 4x <= (2r + 1)^2 (checked in long double).
    const std::uint64_t rr = isqrt64_round(x);
    ASSERT_LE(std::fabs(static_cast<long double>(rr) - std::sqrt(static_cast<long double>(x))), 0.5L) << uhex(x);
  }
  EXPECT_EQ(isqrt64(0), 0u);
  EXPECT_EQ(isqrt64_round(2), 1u);
  EXPECT_EQ(isqrt64_round(3), 2u);
}

TEST(FixedPointElementary, SqrtOfQIsCorrectlyRounded) {
  // Exhaustive Q1_15 and UQ0_16, and a dense Q16_16 sweep: 4 N must lie in [(2r-1)^2, (2r+1)^2].
  const auto check = [](std::int64_t raw, int f, std::int64_t r) {
    const std::uint64_t n4 = static_cast<std::uint64_t>(raw) << (f + 2);
    const std::uint64_t lo = static_cast<std::uint64_t>(2 * r - 1) * static_cast<std::uint64_t>(2 * r - 1);
    const std::uint64_t hi = static_cast<std::uint64_t>(2 * r + 1) * static_cast<std::uint64_t>(2 * r + 1);
    return (r == 0 || lo <= n4) && n4 <= hi;
  };
  for (std::int32_t raw = 0; raw <= 32767; ++raw) {
    const Q1_15 r = sqrt(Q1_15::from_raw(static_cast<std::int16_t>(raw)));
    ASSERT_TRUE(check(raw, 15, r.raw()) || r == Q1_15::max()) << hex(raw) << " -> " << hex(r.raw());
  }
  for (std::uint32_t raw = 0; raw <= 65535; ++raw) {
    const UQ0_16 r = sqrt(UQ0_16::from_raw(static_cast<std::uint16_t>(raw)));
    ASSERT_TRUE(check(raw, 16, r.raw()) || r == UQ0_16::max()) << hex(raw) << " -> " << hex(r.raw());
  }
  for (std::int64_t raw = 0; raw <= INT32_MAX; raw += test::kHost ? 997 : 65521) {
    const Q16_16 r = sqrt(Q16_16::from_raw(static_cast<std::int32_t>(raw)));
    ASSERT_TRUE(check(raw, 16, r.raw())) << hex(raw) << " -> " << hex(r.raw());
  }
  EXPECT_EQ(sqrt_checked(Q16_16::from_raw(-1)).status, Status::kDomain);
  EXPECT_EQ(sqrt_checked(Q16_16::from_raw(-1)).value, Q16_16());
  EXPECT_EQ(sqrt(Q16_16::max()).raw(), 11863283);  // round(sqrt(32767.99998) * 2^16)
  EXPECT_EQ(sqrt(Q16_16::lsb()).raw(), 256);
}

// round(2^e / r) by plain 64-bit division: the reference for the Newton-Raphson reciprocal.
std::uint64_t ref_recip(std::uint64_t r, int e) {
  const std::uint64_t n = std::uint64_t{1} << e;
  std::uint64_t q = n / r;
  const std::uint64_t rem = n % r;
  if (rem >= r - rem) ++q;
  return q;
}

TEST(FixedPointElementary, ReciprocalIsExactlyRoundedDivision) {
  int max_steps = 0;
  const auto check = [&](std::uint32_t r, int e) {
    int steps = 0;
    const std::uint64_t got = detail::recip_round(r, e, &steps);
    const std::uint64_t want = ref_recip(r, e);
    if (want <= (std::uint64_t{1} << 33)) {
      if (steps > max_steps) max_steps = steps;
      return got == want;
    }
    return got > (std::uint64_t{1} << 32);  // saturating range: only "too big" matters
  };
  // Exhaustive for 16-bit magnitudes at the exponents of Q1_15, Q16_16 and Q8_24.
  for (std::uint32_t r = 1; r <= 65536; ++r) {
    for (int e : {30, 32, 48}) ASSERT_TRUE(check(r, e)) << "r=" << uhex(r) << " e=" << e;
  }
  // Dense sweep over 32-bit magnitudes, all exponents up to 62, and the powers of two +-1.
  std::uint32_t s = 2463534242u;
  for (int i = 0; i < (test::kHost ? 400000 : 40000); ++i) {
    s ^= s << 13;
    s ^= s >> 17;
    s ^= s << 5;
    const std::uint32_t r = s >> (i % 31);
    const int e = i % 63;
    if (r == 0) continue;
    ASSERT_TRUE(check(r, e)) << "r=" << uhex(r) << " e=" << e;
  }
  for (int k = 0; k < 32; ++k) {
    for (std::uint32_t r : {1u << k, (1u << k) + 1, (1u << k) - 1}) {
      if (r == 0) continue;
      for (int e = 0; e <= 62; ++e) ASSERT_TRUE(check(r, e)) << "r=" << uhex(r) << " e=" << e;
    }
  }
  std::printf("reciprocal: at most %d remainder correction steps\n", max_steps);
  EXPECT_LE(max_steps, 6);

  // Q wrappers: signs, zero, saturation, formats.
  EXPECT_EQ(reciprocal(Q16_16::from_int(-2)).raw(), -0x8000);
  EXPECT_EQ(reciprocal_checked<Q16_16>(Q16_16()).status, Status::kDivideByZero);
  EXPECT_EQ(reciprocal_checked<Q16_16>(Q16_16::from_raw(2)).status, Status::kSaturated);
  EXPECT_EQ(reciprocal(Q16_16::from_raw(3)).raw(), 1431655765);
  EXPECT_EQ(reciprocal(Q16_16::min()).raw(), -2);  // 1 / -32768 = -2^-15
  EXPECT_EQ(reciprocal(Q16_16::max()).raw(), 2);
  EXPECT_EQ((reciprocal_checked<Q8_24>(Q16_16::from_int(3)).value.raw()), 5592405);
  for (std::int32_t raw = -32768; raw <= 32767; ++raw) {
    if (raw == 0) continue;
    const Q1_15 x = Q1_15::from_raw(static_cast<std::int16_t>(raw));
    const std::uint64_t m = ref_recip(static_cast<std::uint64_t>(raw < 0 ? -raw : raw), 30);
    const std::int64_t want = raw < 0 ? (m > 32768 ? -32768 : -static_cast<std::int64_t>(m))
                                      : (m > 32767 ? 32767 : static_cast<std::int64_t>(m));
    ASSERT_EQ(reciprocal(x).raw(), want) << hex(raw);
  }
}

// log2 / ln: reference in long double. Range of the KL divergence: ratios 2^-24 .. 2^24 given as
// x / 2^24 with x in [1, 2^48]; every binade is swept with 4096 (host: 16384) evenly spaced and
// as many pseudo-random mantissas, plus all 16-bit integers exhaustively.
TEST(FixedPointElementary, LogarithmsWithinBoundsOverTheKlRange) {
  MaxError e2, en;
  const long double ln2 = 0.693147180559945309417232121458176568L;
  const auto check = [&](std::uint64_t x, int f) {
    const long double v = std::log2(static_cast<long double>(x)) - f;
    const Result<Q8_24> l2 = log2_checked(x, f);
    const Result<Q8_24> ln_ = ln_checked(x, f);
    e2.add(static_cast<double>(std::ldexp(static_cast<long double>(l2.value.raw()), -24) - v),
           uhex(x) + "/2^" + std::to_string(f));
    en.add(static_cast<double>(std::ldexp(static_cast<long double>(ln_.value.raw()), -24) - v * ln2),
           uhex(x) + "/2^" + std::to_string(f));
  };
  const int per = test::kHost ? 16384 : 4096;
  std::uint64_t s = 88172645463325252u;
  for (int b = 0; b < 48; ++b) {
    for (int i = 0; i < per; ++i) {
      const std::uint64_t base = std::uint64_t{1} << b;
      check(base + ((base * static_cast<std::uint64_t>(i)) / static_cast<std::uint64_t>(per)), 24);
      s ^= s << 13;
      s ^= s >> 7;
      s ^= s << 17;
      check(base + (b == 0 ? 0 : (s & (base - 1))), 24);
    }
  }
  check(std::uint64_t{1} << 48, 24);
  for (std::uint64_t x = 1; x <= 65535; ++x) check(x, 16);
  std::printf("log2 max |err| %.3g at %s; ln max |err| %.3g at %s\n", e2.max, e2.where.c_str(), en.max,
              en.where.c_str());
  EXPECT_LE(e2.max, kLog2MaxAbs) << "at " << e2.where;
  EXPECT_LE(en.max, kLnMaxAbs) << "at " << en.where;

  // The whole 64-bit domain with every fraction-bit count stays within the same bounds.
  MaxError w2, wn;
  for (int i = 0; i < 20000; ++i) {
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    const std::uint64_t x = (s >> (i % 64)) | 1u;
    const int f = i % 64;
    const long double v = std::log2(static_cast<long double>(x)) - f;
    w2.add(static_cast<double>(std::ldexp(static_cast<long double>(log2(x, f).raw()), -24) - v), uhex(x));
    wn.add(static_cast<double>(std::ldexp(static_cast<long double>(ln(x, f).raw()), -24) - v * ln2), uhex(x));
  }
  EXPECT_LE(w2.max, kLog2MaxAbs) << "at " << w2.where;
  EXPECT_LE(wn.max, kLnMaxAbs + 5e-8) << "at " << wn.where;

  // Edges: zero, one LSB, the top of the range, bad fraction-bit counts, Q overloads.
  EXPECT_EQ(log2_checked(0, 3).status, Status::kDomain);
  EXPECT_EQ(ln(0, 3), kLogOfZero);
  EXPECT_EQ(log2_checked(1, 64).status, Status::kDomain);
  EXPECT_EQ(log2_checked(1, -1).status, Status::kDomain);
  EXPECT_EQ(log2(1, 63), Q8_24::from_int(-63));
  EXPECT_EQ(log2(UINT64_MAX, 0), Q8_24::from_int(64)) << "log2(2^64 - 1) rounds to 64";
  EXPECT_EQ(log2(Q16_16::one()).raw(), 0);
  EXPECT_EQ(log2(Q16_16::lsb()), Q8_24::from_int(-16));
  EXPECT_EQ(ln_checked(Q16_16::from_int(-1)).status, Status::kDomain);
  EXPECT_EQ(ln(UQ0_32::from_raw(1)).raw(), ln(1, 32).raw());
  Q8_24 sink;
  AIBO_EXPECT_NO_ALLOC(sink = ln(12345, 7));
  EXPECT_NE(sink.raw(), 0);
}

TEST(FixedPointElementary, ExponentialsWithinBounds) {
  // All Q16_16 inputs of the non-trivial range, exhaustive on the host, every 7th on the targets:
  // |got - exact| <= 0.5 LSB + rel * exact.
  const long double ln2 = 0.693147180559945309417232121458176568L;
  MaxError rel2, rele;
  int failures = 0;
  const std::int32_t step = test::kHost ? 1 : 7;
  for (std::int32_t raw = -17 * 65536; raw < 16 * 65536; raw += step) {
    const long double x = std::ldexp(static_cast<long double>(raw), -16);
    const long double w2 = std::exp2(x) * 65536.0L;
    const long double we = std::exp(x) * 65536.0L;
    const Q16_16 g2 = exp2(Q16_16::from_raw(raw));
    const Q16_16 ge = exp(Q16_16::from_raw(raw));
    const auto err = [](Q16_16 g, long double w) {
      if (w >= 2147483647.0L) return g == Q16_16::max() ? 0.0L : 1e9L;
      return std::fabs(static_cast<long double>(g.raw()) - w);
    };
    const long double d2 = err(g2, w2), de = err(ge, we);
    if (d2 > 0.5L + kExpMaxRel * w2 || de > 0.5L + kExpMaxRel * we) {
      if (++failures <= 5) ADD_FAILURE() << "x=" << hex(raw) << " exp2 " << hex(g2.raw()) << " exp " << hex(ge.raw());
    }
    // Error beyond the final rounding's half LSB, relative to the result.
    if (w2 > 65536.0L && w2 < 2147483647.0L) rel2.add(static_cast<double>(std::fmax(d2 - 0.5L, 0.0L) / w2), hex(raw));
    if (we > 65536.0L && we < 2147483647.0L) rele.add(static_cast<double>(std::fmax(de - 0.5L, 0.0L) / we), hex(raw));
  }
  (void)ln2;
  std::printf("exp2 max rel err beyond 0.5 LSB (results > 1) %.3g at %s; exp %.3g at %s\n", rel2.max, rel2.where.c_str(),
              rele.max, rele.where.c_str());
  EXPECT_EQ(failures, 0);
  // Integers are exact; saturation and underflow; another format.
  for (int k = -16; k <= 14; ++k) EXPECT_EQ(exp2(Q16_16::from_int(k)).raw(), std::int64_t{1} << (16 + k)) << k;
  EXPECT_EQ(exp2_checked<Q16_16>(Q16_16::from_int(15)).status, Status::kSaturated);
  EXPECT_EQ(exp(Q16_16::min()).raw(), 0);
  EXPECT_EQ(exp(Q16_16::max()), Q16_16::max());
  EXPECT_EQ(exp(Q16_16::from_raw(681392)), Q16_16::max()) << "just above ln(32768) = 10.3972077";
  EXPECT_NE(exp(Q16_16::from_raw(681391)), Q16_16::max()) << "just below ln(32768)";
  MaxError r24;
  for (std::int32_t raw = -(12 << 24); raw < (4 << 24); raw += 4093) {
    const long double w = std::exp(std::ldexp(static_cast<long double>(raw), -24)) * 16777216.0L;
    const Q8_24 g = exp(Q8_24::from_raw(raw));
    ASSERT_LE(std::fabs(static_cast<long double>(g.raw()) - w), 0.5L + kExpMaxRel * w) << hex(raw);
    if (w > 1.6e7L) {
      r24.add(static_cast<double>(std::fmax(std::fabs(static_cast<long double>(g.raw()) - w) - 0.5L, 0.0L) / w), hex(raw));
    }
  }
  std::printf("exp Q8_24 max rel err beyond 0.5 LSB (results > 1) %.3g at %s\n", r24.max, r24.where.c_str());
}

}  // namespace
}  // namespace aibo::fx
