// Angle functions for camera geometry: sin, cos, atan2 and the angle conversions.
//
// Formats: angles in radians are Q16_16 (`*_q16_rad` in the firmware: range +-32768 rad, LSB
// 1.5e-5 rad, about 1/300 of one 208x160 pixel's 4.8 mrad); sines and cosines are Q2_30 (1.0 is
// exactly 2^30). Internally every angle is a binary angle, an unsigned 32-bit count of 2^-32
// turns, whose wrap-around is the 2 pi periodicity for free (unsigned overflow is defined).
// Memory: the 257-entry quarter-wave sine table and 31-entry CORDIC table of detail/tables.h.
// Costs: sin/cos are one table pair and 7 multiplies; atan2 is 31 shift-and-add CORDIC steps
// (no multiply, no divide).
#ifndef AIBO_FIXED_POINT_TRIG_H
#define AIBO_FIXED_POINT_TRIG_H

#include <cstdint>

#include "fixed_point/detail/tables.h"
#include "fixed_point/elementary.h"
#include "fixed_point/q.h"

namespace aibo::fx {

// Binary angle: 2^32 units per turn; 0x40000000 is pi/2, 0x80000000 is pi.
using Turns = std::uint32_t;
inline constexpr Turns kQuarterTurn = 0x40000000u;
inline constexpr Turns kHalfTurn = 0x80000000u;
// pi in Q16_16 (round(pi * 2^16)).
inline constexpr Q16_16 kPiQ16 = Q16_16::from_raw(205887);

// Radians to turns, reduced modulo one turn: round(raw * 2^16 / (2 pi)) mod 2^32. Exact to
// 0.75 units (0.25 from the constant 2^48 / (2 pi) rounded, 0.5 from rounding) for every input,
// so reduction adds no error even at +-32768 rad. Only bits 32..63 of the 64-bit product are
// kept; unsigned wrap-around makes that the remainder modulo 2^64 without overflow.
constexpr Turns turns_from_rad(Q16_16 angle_q16_rad) {
  constexpr std::uint64_t kTurnsPerRadQ48 = 44798133900177u;  // 2^48 / (2 pi)
  const auto raw = static_cast<std::uint64_t>(static_cast<std::int64_t>(angle_q16_rad.raw()));
  return static_cast<Turns>((raw * kTurnsPerRadQ48 + (std::uint64_t{1} << 31)) >> 32);
}

// Signed turns in [-1/2, 1/2) of a turn to radians in Q16_16, rounded (ties away). |error| <=
// 0.5 LSB + 2e-10.
constexpr Q16_16 rad_from_turns(std::int32_t turns) {
  constexpr std::uint64_t kRadPerTurnQ29 = 3373259426u;  // 2 pi * 2^29
  const detail::Mag m = detail::to_mag(turns);
  // |turns| <= 2^31: the product is below 2^63.
  const auto r = static_cast<std::int32_t>(detail::round_shift(m.mag * kRadPerTurnQ29, 45));
  return Q16_16::from_raw(m.neg ? -r : r);
}

// sin of a binary angle, Q2_30. Quarter-wave table S at 256 intervals and the angle sum
// sin(a + d) = S(a) cos d + C(a) sin d with cos d = 1 - d^2/2, sin d = d - d^3/6 (d < pi/512:
// truncation 6e-11). |error| <= 3e-9 (3 LSB of Q2_30), measured. sin(0) = 0, sin(quarter) = 1,
// sin(-a) = -sin(a) and sin(half - a) = sin(a) exactly.
constexpr Q2_30 sin_turns(Turns phase) {
  constexpr std::uint64_t kHalfPiQ30 = 1686629713u;  // pi/2 * 2^30
  constexpr std::uint64_t kSixthQ32 = 715827883u;    // 2^32 / 6
  const std::uint32_t quadrant = phase >> 30;
  // Odd quadrants are mirrored (sin(pi/2 + x) = sin(pi/2 - x)), so the first-quadrant formula
  // serves all four and the symmetries hold bit for bit. p is in [0, quarter].
  const std::uint32_t q_off = phase & (kQuarterTurn - 1);
  const std::uint32_t p = (quadrant & 1u) == 0 ? q_off : kQuarterTurn - q_off;
  const std::uint32_t idx = p >> 22;  // 256 intervals per quarter; 256 only at p = quarter
  const std::uint32_t r = p & ((std::uint32_t{1} << 22) - 1);
  // d in radians at 30 fraction bits: r units of 2^-32 turn are r * (pi/2) / 2^30 rad.
  const std::uint64_t d = (r * kHalfPiQ30 + (std::uint64_t{1} << 29)) >> 30;  // < 6.6e6
  const std::uint64_t d2 = (d * d + (std::uint64_t{1} << 29)) >> 30;
  const std::uint64_t d3 = (d2 * d + (std::uint64_t{1} << 29)) >> 30;
  const std::uint64_t cos_d = (std::uint64_t{1} << 30) - ((d2 + 1) >> 1);
  const std::uint64_t sin_d = d - ((d3 * kSixthQ32 + (std::uint64_t{1} << 31)) >> 32);
  const std::uint64_t s = detail::kSinTable[idx];        // sin a, Q31
  const std::uint64_t c = detail::kSinTable[256 - idx];  // cos a, Q31
  // Q31 * Q30 = Q61 products, each <= 2^61, sum < 2^62.
  const std::uint64_t v = s * cos_d + c * sin_d;
  const auto mag = static_cast<std::int32_t>(detail::round_shift(v, 31));
  return Q2_30::from_raw((quadrant & 2u) == 0 ? mag : -mag);
}
constexpr Q2_30 cos_turns(Turns phase) { return sin_turns(phase + kQuarterTurn); }

// sin and cos of an angle in Q16_16 radians, Q2_30. |error| <= 3e-9 against the exact sine of the
// input's value, for every input.
constexpr Q2_30 sin(Q16_16 angle_q16_rad) { return sin_turns(turns_from_rad(angle_q16_rad)); }
constexpr Q2_30 cos(Q16_16 angle_q16_rad) { return cos_turns(turns_from_rad(angle_q16_rad)); }

namespace detail {

// atan(y / x) for 0 < y, 0 < x (both < 2^32) as a binary angle in [0, quarter turn]. CORDIC
// vectoring after normalising max(x, y) to [2^28, 2^29) (headroom for the 1.647 gain), so the
// precision does not depend on the inputs' scale.
constexpr std::uint32_t atan_first_quadrant(std::int64_t y, std::int64_t x) {
  const int msb = 63 - clz64(static_cast<std::uint64_t>(x > y ? x : y));  // <= 31
  if (msb < 28) {
    x <<= 28 - msb;  // non-negative values: shifts are exact and defined
    y <<= 28 - msb;
  } else {
    x >>= msb - 28;
    y >>= msb - 28;
  }
  auto cx = static_cast<std::int32_t>(x);
  auto cy = static_cast<std::int32_t>(y);
  std::int64_t a = 0;
  for (int i = 0; i < kCordicSteps; ++i) {
    // cy changes sign during the iterations; >> of a negative int is arithmetic in GCC (the
    // only compiler this project uses) and well defined from C++20 on.
    const std::int32_t dx = cy >> i;
    const std::int32_t dy = cx >> i;
    // Rotate towards y = 0 without a data-dependent branch: neg is 0 (y > 0) or -1, and
    // (v ^ neg) - neg is v or -v (|v| < 2^31, so the negation never overflows).
    const std::int32_t neg = -static_cast<std::int32_t>(cy <= 0);
    const std::int64_t neg64 = neg;
    cx += (dx ^ neg) - neg;
    cy -= (dy ^ neg) - neg;
    const std::int64_t step = kAtanTurnsTable[static_cast<std::size_t>(i)];
    a += (step ^ neg64) - neg64;
  }
  // The residual of the last steps can step a few units past either end.
  return static_cast<std::uint32_t>(a < 0 ? 0 : (a > kQuarterTurn ? kQuarterTurn : a));
}

}  // namespace detail

// atan2(y, x) as a binary angle: the direction of the vector (x, y), any common scale. Built from
// the first-quadrant angle by symmetry, so atan2(-y, x) = -atan2(y, x) and atan2(y, -x) =
// pi - atan2(y, x) hold exactly, and the axes and diagonals are exact. |error| <= 24 units
// (3.5e-8 rad; truncation in the 31 steps), measured. atan2(0, 0) is 0 with Status::kDomain.
constexpr Result<Turns> atan2_turns_checked(std::int32_t y, std::int32_t x) {
  if (x == 0 && y == 0) return {0, Status::kDomain};
  const std::int64_t ax = x < 0 ? -static_cast<std::int64_t>(x) : x;
  const std::int64_t ay = y < 0 ? -static_cast<std::int64_t>(y) : y;
  std::uint32_t t = 0;
  if (ay == 0) {
    t = 0;
  } else if (ax == 0) {
    t = kQuarterTurn;
  } else if (ax == ay) {
    t = kQuarterTurn / 2;
  } else {
    t = detail::atan_first_quadrant(ay, ax);
  }
  if (x < 0) t = kHalfTurn - t;
  return {y < 0 ? 0u - t : t, Status::kOk};
}
constexpr Turns atan2_turns(std::int32_t y, std::int32_t x) { return atan2_turns_checked(y, x).value; }

// atan2(y, x) in Q16_16 radians, in [-pi, pi] (atan2(0, -1) is +pi; -pi only for y < 0 within
// half an LSB of it). |error| <= 0.5 LSB + 3.5e-8 rad, measured. atan2(0, 0) = 0, Status::kDomain.
constexpr Result<Q16_16> atan2_checked(std::int32_t y, std::int32_t x) {
  const Result<Turns> t = atan2_turns_checked(y, x);
  // Half a turn is +pi, or -pi when y < 0 (a true angle within half an LSB above -pi).
  if (t.value == kHalfTurn) return {y < 0 ? -kPiQ16 : kPiQ16, t.status};
  // Two's complement reinterpretation of the wrapped angle, without implementation-defined casts.
  const std::int32_t s = t.value < kHalfTurn ? static_cast<std::int32_t>(t.value)
                                             : -static_cast<std::int32_t>(0u - t.value);
  return {rad_from_turns(s), t.status};
}
constexpr Q16_16 atan2(std::int32_t y, std::int32_t x) { return atan2_checked(y, x).value; }
template <typename S, int F>
constexpr Q16_16 atan2(Q<S, F> y, Q<S, F> x) {
  static_assert(std::is_signed_v<S>, "atan2 takes signed coordinates");
  return atan2(static_cast<std::int32_t>(y.raw()), static_cast<std::int32_t>(x.raw()));
}

}  // namespace aibo::fx

#endif
