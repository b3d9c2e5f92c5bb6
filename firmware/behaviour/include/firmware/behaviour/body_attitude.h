// Body tilt and roll from the accelerometer's gravity vector (paper III: the camera pose is the
// joint angles plus the body's tilt and roll; ers7-target.md: "Body tilt and roll come from the
// accelerometer").
//
// Input: hal::Acceleration, the specific force in 10^-6 m/s^2 along the body's x (forward),
// y (left), z (up) axes (hal/sensors.h): a robot standing still reads +g on z. Output: tilt
// (positive = nose down) and roll (positive = right side down) in micro-radians, in the
// convention of vision::camera_frame(), which rotates the body by Rx(roll) Ry(tilt). The body's up
// axis seen in the body frame is then (-cos r sin t, sin r, cos r cos t), so
//   tilt = atan2(-ax, az),   roll = atan2(ay, sqrt(ax^2 + az^2)),
// which inverts the gravity direction exactly for every attitude (heading is not observable from
// gravity; a body rotated in another Euler order, e.g. the simulator's Ry(pitch) Rx(roll), gives
// the same gravity direction and a residual heading difference of about pitch * roll).
// Accuracy: the CORDIC atan2 (3.5e-8 rad) and the rounding to 1 urad; the floor square root loses
// under 1 unit of a value >= 4.9e6, i.e. < 2e-7 rad. Measured against a double reference in
// tests/behaviour/test_body_attitude.cpp (max error stated there, <= 1 urad).
// Bad input, each with a defined outcome (the result is level, 0 / 0, with the status):
//  - kNoGravity: |a| < kMinGravityUmS2 (the zero vector of a backend before its first sensor
//    frame, a dead sensor): there is no direction to take.
//  - kTooStrong: |a| > kMaxGravityUmS2 (a shock, a kick, overflow-sized values): the vector is
//    dominated by the body's own acceleration, not gravity.
//  - kNotStanding: |tilt| or |roll| > kMaxStandingUrad (fallen over, lifted): the floor-plane
//    geometry of a standing robot does not hold. The measured angles are still returned.
// Overflow: the squares of int32 components are formed in uint64 (each < 2^62, their sum of three
// < 2^64); the components are range-checked before any negation. Memory: none.
#ifndef AIBO_FIRMWARE_BEHAVIOUR_BODY_ATTITUDE_H
#define AIBO_FIRMWARE_BEHAVIOUR_BODY_ATTITUDE_H

#include <cstdint>

#include "hal/sensors.h"

namespace aibo::behaviour {

enum class AttitudeStatus : std::uint8_t {
  kOk = 0,
  kNoGravity = 1,
  kTooStrong = 2,
  kNotStanding = 3,
};

const char* attitude_status_name(AttitudeStatus s);

// Standard gravity, 9.80665 m/s^2 in the accelerometer's unit.
inline constexpr std::int32_t kGravityUmS2 = 9806650;
// Half and one and a half g: a walking ERS-7's vertical bob (the simulator's 4 mm at 4 Hz,
// +-2.5 m/s^2) stays well inside; outside, the reading is not a gravity direction.
inline constexpr std::int32_t kMinGravityUmS2 = kGravityUmS2 / 2;
inline constexpr std::int32_t kMaxGravityUmS2 = kGravityUmS2 + kGravityUmS2 / 2;
// 45 degrees: a standing or walking ERS-7 sways a few degrees; beyond this it is not on its feet.
inline constexpr std::int32_t kMaxStandingUrad = 785398;

struct BodyAttitude {
  std::int32_t tilt_urad;  // positive = nose down
  std::int32_t roll_urad;  // positive = right side down
  AttitudeStatus status;
};

BodyAttitude attitude_from_accel(const hal::Acceleration& accel);

}  // namespace aibo::behaviour

#endif
