// Integer trigonometry and square roots for the vision geometry (private to firmware/vision until
// the project's fixed_point library is committed; then these forward to it).
//
// Angles are micro-radians in int32 (OPEN-R's joint unit). sin/cos return Q14 (16384 = 1.0),
// from a 257-entry quarter-wave table (Q15) with linear interpolation: error below 2e-5 before the
// final rounding to Q14. atan2 returns micro-radians in [-pi, pi] from a 257-entry atan table over
// [0, 1] (Q24 ratio, linear interpolation): error below 3 micro-radians for any int64 inputs.
// isqrt64 is exact (floor). Memory: 2 KB of constant tables. No overflow for any int32 input.
#ifndef AIBO_FIRMWARE_VISION_VISION_MATH_H
#define AIBO_FIRMWARE_VISION_VISION_MATH_H

#include <cstdint>

namespace aibo::vision {

inline constexpr std::int32_t kPiMicroRad = 3141593;
inline constexpr std::int32_t kHalfPiMicroRad = 1570796;
inline constexpr std::int32_t kTwoPiMicroRad = 6283185;
inline constexpr std::int32_t kOneQ14 = 16384;

std::int32_t sin_q14(std::int32_t angle_urad);
std::int32_t cos_q14(std::int32_t angle_urad);
std::int32_t atan2_urad(std::int64_t y, std::int64_t x);
std::uint32_t isqrt64(std::uint64_t v);

// Rounded a*b / 2^14 for Q14 products (|a|, |b| < 2^17).
constexpr std::int32_t mul_q14(std::int32_t a, std::int32_t b) {
  const std::int64_t p = static_cast<std::int64_t>(a) * b;
  return static_cast<std::int32_t>(p >= 0 ? (p + 8192) / 16384 : -((-p + 8192) / 16384));
}
// Rounded division, halves away from zero; d != 0.
constexpr std::int64_t div_round(std::int64_t n, std::int64_t d) {
  const bool neg = (n < 0) != (d < 0);
  const std::int64_t an = n < 0 ? -n : n, ad = d < 0 ? -d : d;
  const std::int64_t q = (an + ad / 2) / ad;
  return neg ? -q : q;
}

}  // namespace aibo::vision

#endif
