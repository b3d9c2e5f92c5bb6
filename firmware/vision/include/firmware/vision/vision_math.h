// Integer trigonometry and square roots for the vision geometry, in the units the vision code
// uses: angles in micro-radians (int32, OPEN-R's joint unit) and Q14 sines (16384 = 1.0). A thin
// layer over the project's fixed_point library (fixed_point/trig.h, elementary.h): sin/cos are
// fixed_point's binary-angle sine (error 3e-9) rounded to Q14; atan2 is its CORDIC atan2 (error
// 3.5e-8 rad) in micro-radians, rounded, for any int64 coordinates (scaled into 32 bits first);
// isqrt64 is exact (floor). Memory: none of its own. No overflow for any input.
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
// div_round(n, d) by one 32-bit division when |n|, |d| < 2^30 (then |n| + |d| / 2 < 2^31): the
// same quotient, without the 64-bit division's library call on the 32-bit CPU; else div_round.
constexpr std::int64_t div_round_fit(std::int64_t n, std::int64_t d) {
  constexpr std::int64_t kFit = std::int64_t{1} << 30;
  if (n > -kFit && n < kFit && d > -kFit && d < kFit && d != 0) {
    const auto an = static_cast<std::uint32_t>(n < 0 ? -n : n);
    const auto ad = static_cast<std::uint32_t>(d < 0 ? -d : d);
    const auto q = static_cast<std::int64_t>((an + ad / 2) / ad);
    return (n < 0) != (d < 0) ? -q : q;
  }
  return div_round(n, d);
}

}  // namespace aibo::vision

#endif
