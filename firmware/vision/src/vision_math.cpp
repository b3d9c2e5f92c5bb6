#include "firmware/vision/vision_math.h"

namespace aibo::vision {

namespace {
#include "vision_tables.inc"

// Phase of an angle in units of 2*pi / 2^20, in [0, 2^20).
std::int32_t phase20(std::int32_t angle_urad) {
  std::int64_t a = static_cast<std::int64_t>(angle_urad) % kTwoPiMicroRad;
  if (a < 0) a += kTwoPiMicroRad;
  return static_cast<std::int32_t>((a * (1 << 20) + kTwoPiMicroRad / 2) / kTwoPiMicroRad) &
         ((1 << 20) - 1);
}

// sin over a quarter wave: w in [0, 2^18], Q15 result.
std::int32_t quarter_sin_q15(std::int32_t w) {
  const std::int32_t i = w >> 10;
  if (i >= 256) return kSinQuarterQ15[256];
  const std::int32_t f = w & 1023;
  return kSinQuarterQ15[i] + ((kSinQuarterQ15[i + 1] - kSinQuarterQ15[i]) * f + 512) / 1024;
}

std::int32_t sin_phase_q14(std::int32_t p) {
  const std::int32_t quadrant = p >> 18;
  const std::int32_t w = p & ((1 << 18) - 1);
  const std::int32_t s = (quadrant & 1) ? quarter_sin_q15((1 << 18) - w) : quarter_sin_q15(w);
  const std::int32_t q14 = (s + 1) >> 1;
  return quadrant >= 2 ? -q14 : q14;
}

// atan(t / 2^24) for t in [0, 2^24], micro-radians.
std::int32_t atan_unit(std::int64_t t) {
  const std::int64_t i = t >> 16;
  if (i >= 256) return kAtanMicroRad[256];
  const std::int64_t f = t & 65535;
  return static_cast<std::int32_t>(kAtanMicroRad[i] +
                                   ((kAtanMicroRad[i + 1] - kAtanMicroRad[i]) * f + 32768) / 65536);
}
}  // namespace

std::int32_t sin_q14(std::int32_t angle_urad) { return sin_phase_q14(phase20(angle_urad)); }

std::int32_t cos_q14(std::int32_t angle_urad) {
  return sin_phase_q14((phase20(angle_urad) + (1 << 18)) & ((1 << 20) - 1));
}

std::int32_t atan2_urad(std::int64_t y, std::int64_t x) {
  // Magnitudes: keep below 2^38 so the Q24 ratio fits; the shift does not change the angle beyond
  // the rounding of the lowest bits. INT64_MIN is clamped first so its magnitude exists.
  if (x == std::numeric_limits<std::int64_t>::min()) ++x;
  if (y == std::numeric_limits<std::int64_t>::min()) ++y;
  std::int64_t ax = x < 0 ? -x : x, ay = y < 0 ? -y : y;
  while (ax >= (static_cast<std::int64_t>(1) << 38) || ay >= (static_cast<std::int64_t>(1) << 38)) {
    ax >>= 1;
    ay >>= 1;
  }
  if (ax == 0 && ay == 0) return 0;
  std::int32_t a;
  if (ay <= ax) {
    a = atan_unit((ay * (1 << 24) + ax / 2) / ax);
  } else {
    a = kHalfPiMicroRad - atan_unit((ax * (1 << 24) + ay / 2) / ay);
  }
  if (x < 0) a = kPiMicroRad - a;
  return y < 0 ? -a : a;
}

std::uint32_t isqrt64(std::uint64_t v) {
  std::uint64_t r = 0;
  std::uint64_t bit = static_cast<std::uint64_t>(1) << 62;
  while (bit > v) bit >>= 2;
  while (bit != 0) {
    if (v >= r + bit) {
      v -= r + bit;
      r = (r >> 1) + bit;
    } else {
      r >>= 1;
    }
    bit >>= 2;
  }
  return static_cast<std::uint32_t>(r);
}

}  // namespace aibo::vision
