// Angles: sin/cos of binary angles and of Q16_16 radians, atan2, against long double with the
// bounds of docs/fixed_point.md; exact symmetries and the values at the axes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>

#include "fixed_point/trig.h"
#include "fx_test_util.h"
#include "test_support/alloc_guard.h"

namespace aibo::fx {
namespace {

using test::hex;
using test::MaxError;
using test::uhex;

constexpr double kSinMaxAbs = 3e-9;            // Q2_30 sin/cos, absolute
constexpr double kAtanMaxTurnsUnits = 24;      // atan2_turns, units of 2^-32 turn
constexpr double kAtanQ16MaxLsb = 0.5 + 2.3e-3;  // atan2 in Q16_16: the final rounding + 3.5e-8 rad

const long double kPi = 3.141592653589793238462643383279502884L;

static_assert(cos_turns(0).raw() == (1 << 30));
static_assert(sin_turns(3 * kQuarterTurn).raw() == -(1 << 30));
static_assert(atan2(-5, -5).raw() == -154416, "-3 pi / 4");

TEST(FixedPointTrig, SinCosOfBinaryAnglesWithinBound) {
  MaxError es, ec;
  const auto check = [&](Turns p) {
    const long double a = 2 * kPi * static_cast<long double>(p) / 4294967296.0L;
    es.add(static_cast<double>(std::ldexp(static_cast<long double>(sin_turns(p).raw()), -30) - std::sin(a)), uhex(p));
    ec.add(static_cast<double>(std::ldexp(static_cast<long double>(cos_turns(p).raw()), -30) - std::cos(a)), uhex(p));
  };
  const std::uint32_t n = test::kHost ? (1u << 20) : (1u << 16);
  for (std::uint32_t i = 0; i < n; ++i) check(static_cast<Turns>(i * (0x100000000ull / n)));
  std::uint32_t s = 2463534242u;
  for (std::uint32_t i = 0; i < n; ++i) {
    s ^= s << 13;
    s ^= s >> 17;
    s ^= s << 5;
    check(s);
  }
  std::printf("sin_turns max |err| %.3g at %s; cos_turns %.3g at %s\n", es.max, es.where.c_str(), ec.max,
              ec.where.c_str());
  EXPECT_LE(es.max, kSinMaxAbs) << "at " << es.where;
  EXPECT_LE(ec.max, kSinMaxAbs) << "at " << ec.where;
  // Exact symmetry: sin(-a) = -sin(a), and the quadrant points.
  for (std::uint32_t i = 0; i < 4096; ++i) {
    const Turns p = i * 1048573u;
    ASSERT_EQ(sin_turns(0u - p).raw(), -sin_turns(p).raw()) << uhex(p);
    ASSERT_EQ(sin_turns(kHalfTurn - p).raw(), sin_turns(p).raw()) << uhex(p);
  }
  EXPECT_EQ(sin_turns(kQuarterTurn).raw(), 1 << 30);
  EXPECT_EQ(cos_turns(kQuarterTurn).raw(), 0);
  EXPECT_EQ(sin_turns(1).raw(), 2) << "2 pi 2^-32 rad = 1.57 LSB";
}

TEST(FixedPointTrig, SinCosOfRadiansWithinBound) {
  MaxError es, ec;
  const auto check = [&](std::int32_t raw) {
    const long double a = std::ldexp(static_cast<long double>(raw), -16);
    const Q16_16 x = Q16_16::from_raw(raw);
    es.add(static_cast<double>(std::ldexp(static_cast<long double>(sin(x).raw()), -30) - std::sin(a)), hex(raw));
    ec.add(static_cast<double>(std::ldexp(static_cast<long double>(cos(x).raw()), -30) - std::cos(a)), hex(raw));
  };
  // Every input in [-8, 8) rad on the host (every 5th on the targets), then the whole range.
  const std::int32_t step = test::kHost ? 1 : 5;
  for (std::int32_t raw = -(8 << 16); raw < (8 << 16); raw += step) check(raw);
  std::uint32_t s = 88675123u;
  for (int i = 0; i < 100000; ++i) {
    s ^= s << 13;
    s ^= s >> 17;
    s ^= s << 5;
    check(static_cast<std::int32_t>(s));
  }
  check(INT32_MIN);
  check(INT32_MAX);
  std::printf("sin max |err| %.3g at %s; cos %.3g at %s\n", es.max, es.where.c_str(), ec.max, ec.where.c_str());
  EXPECT_LE(es.max, kSinMaxAbs) << "at " << es.where;
  EXPECT_LE(ec.max, kSinMaxAbs) << "at " << ec.where;
  EXPECT_EQ(sin(Q16_16()).raw(), 0);
  EXPECT_EQ(cos(Q16_16()).raw(), 1 << 30);
  Q2_30 sink;
  AIBO_EXPECT_NO_ALLOC(sink = sin(Q16_16::from_int(1)));
  EXPECT_EQ(sink.raw(), 903522590);  // round(sin(1) * 2^30)
}

TEST(FixedPointTrig, Atan2WithinBoundAndSymmetric) {
  MaxError et, eq;
  const auto check = [&](std::int32_t y, std::int32_t x) {
    const long double want = std::atan2(static_cast<long double>(y), static_cast<long double>(x));
    const std::string where = "y=" + hex(y) + " x=" + hex(x);
    const Turns t = atan2_turns(y, x);
    // Signed turns difference, wrapped into one turn.
    long double wt = want / (2 * kPi) * 4294967296.0L;
    long double dt = static_cast<long double>(static_cast<std::int64_t>(t)) - wt;
    while (dt > 2147483648.0L) dt -= 4294967296.0L;
    while (dt < -2147483648.0L) dt += 4294967296.0L;
    et.add(static_cast<double>(dt), where);
    eq.add(static_cast<double>(static_cast<long double>(atan2(y, x).raw()) - want * 65536.0L), where);
  };
  const int lim = test::kHost ? 600 : 160;
  for (int y = -lim; y <= lim; y += 3) {
    for (int x = -lim; x <= lim; x += 3) {
      if (x != 0 || y != 0) check(y, x);
    }
  }
  std::uint32_t s = 521288629u;
  for (int i = 0; i < 100000; ++i) {
    s ^= s << 13;
    s ^= s >> 17;
    s ^= s << 5;
    const std::uint32_t s2 = s * 2654435761u;
    check(static_cast<std::int32_t>(s) >> (i % 31), static_cast<std::int32_t>(s2) >> ((i / 31) % 31));
  }
  for (std::int32_t a : {INT32_MIN, INT32_MIN + 1, INT32_MAX, -1, 1}) {
    for (std::int32_t b : {INT32_MIN, INT32_MAX, -1, 1, 0}) check(a, b);
  }
  std::printf("atan2_turns max |err| %.3g units at %s; atan2 Q16 %.6g LSB at %s\n", et.max, et.where.c_str(),
              eq.max, eq.where.c_str());
  EXPECT_LE(et.max, kAtanMaxTurnsUnits) << "at " << et.where;
  EXPECT_LE(eq.max, kAtanQ16MaxLsb) << "at " << eq.where;
  // Exact values and symmetries.
  EXPECT_EQ(atan2(0, 5).raw(), 0);
  EXPECT_EQ(atan2(0, -5), kPiQ16);
  EXPECT_EQ(atan2(7, 0).raw(), 102944);
  EXPECT_EQ(atan2(-7, 0).raw(), -102944);
  EXPECT_EQ(atan2(3, 3).raw(), 51472);  // round(pi/4 * 2^16)
  EXPECT_EQ(atan2_checked(0, 0).status, Status::kDomain);
  for (int i = 1; i < 2000; ++i) {
    const std::int32_t y = i * 7919, x = 1000003 - i * 311;
    ASSERT_EQ(atan2_turns(-y, x), 0u - atan2_turns(y, x)) << hex(y) << "," << hex(x);
    ASSERT_EQ(atan2_turns(y, -x), kHalfTurn - atan2_turns(y, x)) << hex(y) << "," << hex(x);
  }
  EXPECT_EQ(atan2(Q16_16::from_int(1), Q16_16::from_int(-1)).raw(), 154416);
}

TEST(FixedPointTrig, AngleConversions) {
  EXPECT_EQ(turns_from_rad(Q16_16()), 0u);
  EXPECT_EQ(rad_from_turns(static_cast<std::int32_t>(kQuarterTurn)).raw(), 102944);
  EXPECT_EQ(rad_from_turns(INT32_MIN).raw(), -205887);
  // turns_from_rad is exact to 0.75 units for every input: compare with long double.
  std::uint32_t s = 362436069u;
  for (int i = 0; i < 100000; ++i) {
    s ^= s << 13;
    s ^= s >> 17;
    s ^= s << 5;
    const auto raw = static_cast<std::int32_t>(s);
    const long double turns = std::ldexp(static_cast<long double>(raw), -16) / (2 * kPi);
    long double units = (turns - std::floor(turns)) * 4294967296.0L;
    long double d = static_cast<long double>(turns_from_rad(Q16_16::from_raw(raw))) - units;
    if (d > 2147483648.0L) d -= 4294967296.0L;
    if (d < -2147483648.0L) d += 4294967296.0L;
    ASSERT_LE(std::fabs(d), 0.75L) << hex(raw);
  }
}

}  // namespace
}  // namespace aibo::fx
