// Q formats: exact results against independent integer references (exhaustive over 16-bit
// operands against a set of partners), saturation and rounding at the edges, checked statuses.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "fixed_point/q.h"
#include "fx_test_util.h"
#include "test_support/alloc_guard.h"

namespace aibo::fx {
namespace {

using test::hex;

// Compile-time goldens, evaluated by every target's compiler (the cross compilers too).
static_assert(sizeof(Q16_16) == 4 && sizeof(Q1_15) == 2 && sizeof(Q1_7) == 1);
static_assert(Q1_15::from_ratio(1, 2).raw() == 0x4000);
static_assert((Q1_15::from_ratio(1, 2) * Q1_15::from_ratio(1, 2)).raw() == 0x2000);
static_assert((Q1_15::min() * Q1_15::min()) == Q1_15::max(), "(-1)*(-1) saturates below 1");
static_assert((Q16_16::from_raw(1) * Q16_16::from_raw(0x8000)).raw() == 1, "0.5 LSB rounds away");
static_assert((Q16_16::from_raw(-1) * Q16_16::from_raw(0x8000)).raw() == -1, "-0.5 LSB rounds away");
static_assert((Q16_16::from_int(7) / Q16_16::from_int(2)).raw() == 0x38000);
static_assert(mul<Q8_24>(Q16_16::from_ratio(1, 4), Q1_15::from_ratio(1, 2)).raw() == (1 << 21));
static_assert(Q16_16::from_int(40000) == Q16_16::max() && Q16_16::from_int(-40000) == Q16_16::min());

// Round-half-away division of an int64 by a power of two, written differently from the library
// (truncating division and remainder).
std::int64_t ref_round_pow2(std::int64_t p, int s) {
  if (s == 0) return p;
  const std::int64_t d = std::int64_t{1} << s;
  std::int64_t q = p / d;
  const std::int64_t r = p % d;
  if (2 * (r < 0 ? -r : r) >= d) q += p < 0 ? -1 : 1;
  return q;
}
std::int64_t ref_div_round(std::int64_t n, std::int64_t d) {
  std::int64_t q = n / d;
  const std::int64_t r = n % d;
  const std::int64_t ar = r < 0 ? -r : r, ad = d < 0 ? -d : d;
  if (2 * ar >= ad) q += ((n < 0) != (d < 0)) ? -1 : 1;
  return q;
}
template <typename S>
std::int64_t clamp_to(std::int64_t v) {
  const std::int64_t lo = std::numeric_limits<S>::min(), hi = std::numeric_limits<S>::max();
  return v < lo ? lo : (v > hi ? hi : v);
}

// Partners for the exhaustive sweeps: the edges plus a fixed pseudo-random spread.
std::vector<std::int64_t> partners(std::int64_t lo, std::int64_t hi, int n_random) {
  std::vector<std::int64_t> v = {lo, lo + 1, -1, 0, 1, 2, 3, hi - 1, hi};
  std::uint32_t s = 12345;
  const auto span = static_cast<std::uint64_t>(hi - lo) + 1;
  for (int i = 0; i < n_random; ++i) {
    s ^= s << 13;
    s ^= s >> 17;
    s ^= s << 5;
    v.push_back(lo + static_cast<std::int64_t>(s % span));
  }
  return v;
}

TEST(FixedPointQ, Q1_15ArithmeticExhaustiveAgainstIntegerReference) {
  const auto bs = partners(-32768, 32767, test::kHost ? 120 : 24);
  int failures = 0;
  for (std::int32_t a = -32768; a <= 32767; ++a) {
    const Q1_15 qa = Q1_15::from_raw(static_cast<std::int16_t>(a));
    for (std::int64_t b : bs) {
      const Q1_15 qb = Q1_15::from_raw(static_cast<std::int16_t>(b));
      const std::int64_t mul_ref = clamp_to<std::int16_t>(ref_round_pow2(a * b, 15));
      const std::int64_t add_ref = clamp_to<std::int16_t>(a + b);
      const std::int64_t sub_ref = clamp_to<std::int16_t>(a - b);
      std::int64_t div_ref = 0;
      if (b != 0) {
        div_ref = clamp_to<std::int16_t>(ref_div_round(std::int64_t{a} * 32768, b));
      } else {
        div_ref = a == 0 ? 0 : (a < 0 ? -32768 : 32767);
      }
      const bool ok = (qa * qb).raw() == mul_ref && (qa + qb).raw() == add_ref &&
                      (qa - qb).raw() == sub_ref && (qa / qb).raw() == div_ref;
      if (!ok && ++failures <= 5) {
        ADD_FAILURE() << "a=" << hex(a) << " b=" << hex(b) << " mul " << hex((qa * qb).raw())
                      << " want " << hex(mul_ref) << ", add " << hex((qa + qb).raw()) << " want "
                      << hex(add_ref) << ", sub " << hex((qa - qb).raw()) << " want " << hex(sub_ref)
                      << ", div " << hex((qa / qb).raw()) << " want " << hex(div_ref);
      }
    }
  }
  EXPECT_EQ(failures, 0);
}

TEST(FixedPointQ, Q16_16ArithmeticAgainstIntegerReference) {
  const auto as = partners(INT32_MIN, INT32_MAX, test::kHost ? 3000 : 600);
  const auto bs = partners(INT32_MIN, INT32_MAX, 200);
  int failures = 0;
  for (std::int64_t a : as) {
    for (std::int64_t b : bs) {
      const Q16_16 qa = Q16_16::from_raw(static_cast<std::int32_t>(a));
      const Q16_16 qb = Q16_16::from_raw(static_cast<std::int32_t>(b));
      const std::int64_t mul_ref = clamp_to<std::int32_t>(ref_round_pow2(a * b, 16));
      const std::int64_t div_ref =
          b == 0 ? (a == 0 ? 0 : (a < 0 ? INT32_MIN : INT32_MAX))
                 : clamp_to<std::int32_t>(ref_div_round(a * 65536, b));
      const Result<Q16_16> m = mul_checked<Q16_16>(qa, qb);
      const Result<Q16_16> d = div_checked(qa, qb);
      const bool ok = m.value.raw() == mul_ref && d.value.raw() == div_ref &&
                      (qa + qb).raw() == clamp_to<std::int32_t>(a + b) &&
                      (qa - qb).raw() == clamp_to<std::int32_t>(a - b) &&
                      (m.status == Status::kSaturated) == (mul_ref != ref_round_pow2(a * b, 16));
      if (!ok && ++failures <= 5) {
        ADD_FAILURE() << "a=" << hex(a) << " b=" << hex(b) << " mul " << hex(m.value.raw()) << " want "
                      << hex(mul_ref) << " div " << hex(d.value.raw()) << " want " << hex(div_ref);
      }
    }
  }
  EXPECT_EQ(failures, 0);
}

TEST(FixedPointQ, UnsignedFormats) {
  const auto as = partners(0, UINT32_MAX, 400);
  int failures = 0, checked = 0;
  for (std::int64_t a : as) {
    for (std::int64_t b : as) {
      if (a < 0 || b < 0) continue;  // partners() adds -1 as an edge value
      ++checked;
      const UQ16_16 qa = UQ16_16::from_raw(static_cast<std::uint32_t>(a));
      const UQ16_16 qb = UQ16_16::from_raw(static_cast<std::uint32_t>(b));
      // a*b < 2^64 but not < 2^63: split by 2^16 exactly with unsigned arithmetic.
      const std::uint64_t p = static_cast<std::uint64_t>(a) * static_cast<std::uint64_t>(b);
      const std::uint64_t mref64 = (p >> 16) + ((p >> 15) & 1u);
      const std::int64_t mul_ref = mref64 > UINT32_MAX ? UINT32_MAX : static_cast<std::int64_t>(mref64);
      const std::int64_t sub_ref = a > b ? a - b : 0;
      const std::int64_t add_ref = a + b > UINT32_MAX ? UINT32_MAX : a + b;
      std::int64_t div_ref = UINT32_MAX;
      if (b != 0) {
        const std::uint64_t n = static_cast<std::uint64_t>(a) << 16, ub = static_cast<std::uint64_t>(b);
        std::uint64_t q = n / ub;
        if (2 * (n % ub) >= ub) ++q;
        div_ref = q > UINT32_MAX ? UINT32_MAX : static_cast<std::int64_t>(q);
      } else if (a == 0) {
        div_ref = 0;
      }
      const bool ok = static_cast<std::int64_t>((qa * qb).raw()) == mul_ref &&
                      static_cast<std::int64_t>((qa - qb).raw()) == sub_ref &&
                      static_cast<std::int64_t>((qa + qb).raw()) == add_ref &&
                      static_cast<std::int64_t>((qa / qb).raw()) == div_ref;
      if (!ok && ++failures <= 5) {
        ADD_FAILURE() << "a=" << hex(a) << " b=" << hex(b) << " mul " << hex((qa * qb).raw()) << " want "
                      << hex(mul_ref) << " div " << hex((qa / qb).raw()) << " want " << hex(div_ref);
      }
    }
  }
  EXPECT_EQ(failures, 0);
  EXPECT_EQ(checked, 408 * 408);
}

TEST(FixedPointQ, EdgeValuesAndStatuses) {
  EXPECT_EQ(add_checked(Q16_16::max(), Q16_16::lsb()).status, Status::kSaturated);
  EXPECT_EQ(add_checked(Q16_16::max(), Q16_16()).status, Status::kOk);
  EXPECT_EQ(sub_checked(Q16_16::min(), Q16_16::lsb()).value, Q16_16::min());
  EXPECT_EQ((-Q16_16::min()), Q16_16::max());
  EXPECT_EQ(abs(Q16_16::min()), Q16_16::max());
  EXPECT_EQ((-Q16_16::lsb()).raw(), -1);
  EXPECT_EQ(div_checked(Q16_16::from_int(-3), Q16_16()).value, Q16_16::min());
  EXPECT_EQ(div_checked(Q16_16(), Q16_16()).value, Q16_16());
  EXPECT_EQ(div_checked(Q16_16::min(), Q16_16::from_raw(-1)).status, Status::kSaturated);
  EXPECT_EQ(mul_checked<Q16_16>(Q16_16::min(), Q16_16::min()).status, Status::kSaturated);
  EXPECT_EQ((Q16_16::from_raw(-1) * Q16_16::from_raw(1)).raw(), 0) << "2^-32 rounds to 0";
  EXPECT_EQ((Q16_16::from_raw(-1) * Q16_16::from_raw(0x8000)).raw(), -1) << "-2^-17 is a tie: away";
  // Mixed formats and conversions.
  EXPECT_EQ(q_cast<Q1_15>(Q16_16::from_raw(1)).raw(), 1) << "0.5 LSB of Q1_15 rounds away";
  EXPECT_EQ(q_cast<Q1_15>(Q16_16::from_raw(-1)).raw(), -1);
  EXPECT_EQ(q_cast_checked<Q1_15>(Q16_16::from_int(1)).status, Status::kSaturated);
  EXPECT_EQ(q_cast<Q16_16>(Q1_15::min()).raw(), -65536);
  EXPECT_EQ(q_cast<UQ16_16>(Q16_16::from_int(-1)).raw(), 0u);
  EXPECT_EQ(q_cast<Q8_24>(Q16_16::from_int(200)), Q8_24::max());
  // from_ratio against llround (ties away) where double is exact.
  for (std::int64_t n : {-7, -3, -1, 0, 1, 2, 5, 1000, 65535}) {
    for (std::int64_t d : {1, 2, 3, 7, -9, 640, 65536}) {
      const std::int64_t want =
          clamp_to<std::int32_t>(std::llround(std::ldexp(static_cast<double>(n), 16) / static_cast<double>(d)));
      EXPECT_EQ(Q16_16::from_ratio(n, d).raw(), want) << hex(n) << "/" << hex(d);
    }
  }
  EXPECT_EQ(Q16_16::from_ratio(5, 0), Q16_16::max());
  EXPECT_EQ(Q16_16::from_ratio(INT64_MIN, 1), Q16_16::min());
  EXPECT_EQ(Q16_16::from_ratio(INT64_MAX, INT64_MIN).raw(), -65536);
  EXPECT_EQ(UQ0_32::from_ratio(1, 3).raw(), 1431655765u);
  EXPECT_EQ(UQ0_32::from_ratio(2, 3).raw(), 2863311531u);
  EXPECT_EQ(Q16_16::from_raw(0x7fff8000).to_int_round(), 32768);
  EXPECT_EQ(Q16_16::min().to_int_floor(), -32768);
  EXPECT_EQ(Q16_16::from_raw(-1).to_int_floor(), -1);
  EXPECT_EQ(Q16_16::from_raw(-0x8000).to_int_round(), -1);
  EXPECT_EQ(Q16_16::from_raw(-0x7fff).to_int_round(), 0);
}

TEST(FixedPointQ, MultiplyAccumulate) {
  bool sat = false;
  EXPECT_EQ(mac_sat(0, INT32_MIN, INT32_MIN, sat), std::int64_t{1} << 62);
  EXPECT_FALSE(sat);
  std::int64_t acc = mac_sat(0, INT32_MIN, INT32_MIN, sat);
  acc = mac_sat(acc, INT32_MIN, INT32_MIN - -1, sat);  // 2^63 - 2^31 still fits
  EXPECT_FALSE(sat);
  EXPECT_EQ(acc, INT64_MAX - INT32_MAX);
  acc = mac_sat(acc, INT32_MIN, INT32_MIN, sat);
  EXPECT_TRUE(sat);
  EXPECT_EQ(acc, INT64_MAX);
  sat = false;
  EXPECT_EQ(mac_sat(INT64_MIN + 5, INT32_MAX, -1, sat), INT64_MIN);
  EXPECT_TRUE(sat);

  MulAcc<Q16_16, Q1_15> m;
  m.add(Q16_16::from_int(3), Q1_15::from_ratio(1, 2));
  m.add(Q16_16::from_int(-1), Q1_15::from_ratio(1, 4));
  m.sub(Q16_16::from_int(1), Q1_15::from_ratio(1, 4));
  EXPECT_EQ(m.raw_sum(), std::int64_t{1} << 31);  // 1.0 with 31 fraction bits
  EXPECT_EQ(m.result<Q16_16>().value, Q16_16::one());
  EXPECT_EQ(m.result<Q1_15>().status, Status::kSaturated);
  MulAcc<Q16_16, Q16_16> big;
  for (int i = 0; i < 4; ++i) AIBO_EXPECT_NO_ALLOC(big.add(Q16_16::max(), Q16_16::max()));
  EXPECT_EQ(big.result<Q16_16>().value, Q16_16::max());
  EXPECT_EQ(big.result<Q16_16>().status, Status::kSaturated);
}

}  // namespace
}  // namespace aibo::fx
