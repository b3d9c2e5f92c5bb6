#include "firmware/behaviour/body_attitude.h"

#include "firmware/vision/vision_math.h"

namespace aibo::behaviour {
namespace {

std::uint64_t square(std::int32_t v) {
  const std::int64_t w = v;
  const auto a = static_cast<std::uint64_t>(w < 0 ? -w : w);  // <= 2^31: exact in int64
  return a * a;
}

}  // namespace

const char* attitude_status_name(AttitudeStatus s) {
  switch (s) {
    case AttitudeStatus::kOk: return "ok";
    case AttitudeStatus::kNoGravity: return "no gravity (|a| < 0.5 g)";
    case AttitudeStatus::kTooStrong: return "too strong (|a| > 1.5 g)";
    case AttitudeStatus::kNotStanding: return "not standing (tilt or roll > 45 deg)";
  }
  return "unknown";
}

BodyAttitude attitude_from_accel(const hal::Acceleration& accel) {
  constexpr auto kMin = static_cast<std::uint64_t>(kMinGravityUmS2);
  constexpr auto kMax = static_cast<std::uint64_t>(kMaxGravityUmS2);
  const std::uint64_t xz2 = square(accel.x_um_s2) + square(accel.z_um_s2);  // < 2^63
  const std::uint64_t n2 = xz2 + square(accel.y_um_s2);                    // < 2^64
  if (n2 < kMin * kMin) return BodyAttitude{0, 0, AttitudeStatus::kNoGravity};
  if (n2 > kMax * kMax) return BodyAttitude{0, 0, AttitudeStatus::kTooStrong};
  // Every component is now within 1.5 g (< 2^24), so the negation and the root fit easily.
  const std::int64_t ax = accel.x_um_s2, ay = accel.y_um_s2, az = accel.z_um_s2;
  const std::int64_t xz = vision::isqrt64(xz2);  // <= 1.5 g
  BodyAttitude a{vision::atan2_urad(-ax, az), vision::atan2_urad(ay, xz), AttitudeStatus::kOk};
  const bool standing = a.tilt_urad >= -kMaxStandingUrad && a.tilt_urad <= kMaxStandingUrad &&
                        a.roll_urad >= -kMaxStandingUrad && a.roll_urad <= kMaxStandingUrad;
  if (!standing) a.status = AttitudeStatus::kNotStanding;
  return a;
}

}  // namespace aibo::behaviour
