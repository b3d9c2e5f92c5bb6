#include "firmware/vision/vision_math.h"

#include "fixed_point/elementary.h"
#include "fixed_point/trig.h"

namespace aibo::vision {

namespace {

// Micro-radians to binary angle (2^32 units per turn): round(a * 2^32 / (2 pi 10^6)) mod 2^32.
// The 64-bit product wraps modulo 2^64, which is the reduction modulo one turn (the constant is
// 2^64 / (2 pi 10^6), rounded; its error moves the result by less than 0.001 units).
fx::Turns turns_from_urad(std::int32_t a) {
  constexpr std::uint64_t kTurnsPerUradQ32 = 2935890503282u;
  const auto raw = static_cast<std::uint64_t>(static_cast<std::int64_t>(a));
  return static_cast<fx::Turns>((raw * kTurnsPerUradQ32 + (std::uint64_t{1} << 31)) >> 32);
}

// Q2_30 -> Q14, rounded half away from zero.
std::int32_t q30_to_q14(std::int32_t v) {
  return v >= 0 ? (v + (1 << 15)) >> 16 : -((-v + (1 << 15)) >> 16);
}

}  // namespace

std::int32_t sin_q14(std::int32_t angle_urad) {
  return q30_to_q14(fx::sin_turns(turns_from_urad(angle_urad)).raw());
}

std::int32_t cos_q14(std::int32_t angle_urad) {
  return q30_to_q14(fx::cos_turns(turns_from_urad(angle_urad)).raw());
}

std::int32_t atan2_urad(std::int64_t y, std::int64_t x) {
  // fixed_point's atan2 takes 32-bit coordinates: scale both down together (the direction is kept
  // up to the dropped low bits). INT64_MIN is nudged first so its magnitude exists.
  if (x == std::numeric_limits<std::int64_t>::min()) ++x;
  if (y == std::numeric_limits<std::int64_t>::min()) ++y;
  constexpr std::int64_t kLimit = std::int64_t{1} << 30;
  while (x >= kLimit || x <= -kLimit || y >= kLimit || y <= -kLimit) {
    x /= 2;
    y /= 2;
  }
  const fx::Turns t = fx::atan2_turns(static_cast<std::int32_t>(y), static_cast<std::int32_t>(x));
  // Signed turns in [-2^31, 2^31) to micro-radians: s * 2 pi 10^6 / 2^32, rounded.
  const std::int64_t s = t < fx::kHalfTurn ? static_cast<std::int64_t>(t)
                                           : static_cast<std::int64_t>(t) - (std::int64_t{1} << 32);
  if (s == -(std::int64_t{1} << 31)) return kPiMicroRad;  // the half turn: atan2(0, -x) = +pi
  return static_cast<std::int32_t>(div_round(s * kTwoPiMicroRad, std::int64_t{1} << 32));
}

// Exact floor, faster than fixed_point's 32 steps of 64-bit arithmetic on the 32-bit CPU: below
// 2^32 the 32-bit root; above, r0 = isqrt32(v / 4^k) with k the least shift that brings v below
// 2^32, then the low k bits one by one. floor(sqrt(v)) lies in [r0 2^k, (r0 + 1) 2^k): r0^2 4^k <=
// floor(v / 4^k) 4^k <= v, and (r0 + 1)^2 > v / 4^k. Candidates stay below (r0 + 1) 2^k <= 2^32
// (r0 < 2^16), so their squares fit 64 bits.
std::uint32_t isqrt64(std::uint64_t v) {
  if (v <= 0xffffffffu) return fx::isqrt32(static_cast<std::uint32_t>(v));
  int k = 1;
  while ((v >> (2 * k)) > 0xffffffffu) ++k;
  std::uint32_t r = fx::isqrt32(static_cast<std::uint32_t>(v >> (2 * k))) << k;
  for (std::uint32_t bit = std::uint32_t{1} << (k - 1); bit != 0; bit >>= 1) {
    const std::uint64_t t = static_cast<std::uint64_t>(r) + bit;
    if (t * t <= v) r += bit;
  }
  return r;
}

}  // namespace aibo::vision
