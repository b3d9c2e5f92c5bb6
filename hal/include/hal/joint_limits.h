// ERS-7 head joint angles and their limits, in integer micro-radians as OPEN-R reports them.
//
// Limits (../shared/docs/ers7-target.md): tilt -75..0 deg, pan -88..88 deg, nod -15..45 deg, and
// tilt and nod limit each other: "tilt in -75..-39 => nod in 5..45; tilt in -40..0 => nod in
// -5..45". Both statements hold at once, so where they overlap (tilt in -40..-39) the stricter
// one wins: nod >= 5 deg whenever tilt <= -39 deg, nod >= -5 deg otherwise. The coupling is
// therefore always stricter than nod's own -15 deg, which never binds on its own.
// Outcome of an out-of-range angle: check_head_angles() rejects it (kOutOfRange);
// clamp_head_angles() clamps tilt and pan into their ranges, then nod into the range the clamped
// tilt allows, returns kClamped and says which joints moved. Motion targets and sensor readings
// both go through clamp_head_angles(). Degrees convert to micro-radians with round-half-away
// rounding at compile time (no floating point). Memory: 12 bytes per HeadAngles.
#ifndef AIBO_HAL_JOINT_LIMITS_H
#define AIBO_HAL_JOINT_LIMITS_H

#include <cstdint>

#include "hal/status.h"

namespace aibo::hal {

struct HeadAngles {
  std::int32_t tilt_urad;
  std::int32_t pan_urad;
  std::int32_t nod_urad;
};

constexpr bool operator==(const HeadAngles& a, const HeadAngles& b) {
  return a.tilt_urad == b.tilt_urad && a.pan_urad == b.pan_urad && a.nod_urad == b.nod_urad;
}

// pi/180 * 1e12: micro-radians per degree, scaled by 1e6 so that whole degrees convert exactly
// to the nearest micro-radian. |deg| <= 360 keeps deg * this below 2^63.
inline constexpr std::int64_t kMicroRadPerDegreeE6 = 17453292520;

constexpr std::int32_t degrees_to_urad(std::int32_t deg) {
  const std::int64_t scaled = static_cast<std::int64_t>(deg) * kMicroRadPerDegreeE6;
  const std::int64_t half = 500000;
  return static_cast<std::int32_t>(scaled >= 0 ? (scaled + half) / 1000000
                                               : -((-scaled + half) / 1000000));
}

namespace ers7 {
inline constexpr std::int32_t kTiltMinUrad = degrees_to_urad(-75);
inline constexpr std::int32_t kTiltMaxUrad = degrees_to_urad(0);
inline constexpr std::int32_t kPanMinUrad = degrees_to_urad(-88);
inline constexpr std::int32_t kPanMaxUrad = degrees_to_urad(88);
inline constexpr std::int32_t kNodMinUrad = degrees_to_urad(-15);
inline constexpr std::int32_t kNodMaxUrad = degrees_to_urad(45);
// Tilt at or below this keeps the nod from going below kNodMinLowTiltUrad.
inline constexpr std::int32_t kCouplingTiltUrad = degrees_to_urad(-39);
inline constexpr std::int32_t kNodMinLowTiltUrad = degrees_to_urad(5);
inline constexpr std::int32_t kNodMinHighTiltUrad = degrees_to_urad(-5);
}  // namespace ers7

// Which joints clamp_head_angles() moved.
enum JointBit : std::uint8_t { kTiltBit = 1, kPanBit = 2, kNodBit = 4 };

// Lowest nod the given tilt allows (tilt assumed within its own range).
constexpr std::int32_t nod_min_for_tilt(std::int32_t tilt_urad) {
  const std::int32_t coupled = tilt_urad <= ers7::kCouplingTiltUrad ? ers7::kNodMinLowTiltUrad
                                                                     : ers7::kNodMinHighTiltUrad;
  return coupled > ers7::kNodMinUrad ? coupled : ers7::kNodMinUrad;
}

constexpr Status check_head_angles(const HeadAngles& a) {
  if (a.tilt_urad < ers7::kTiltMinUrad || a.tilt_urad > ers7::kTiltMaxUrad) {
    return Status::kOutOfRange;
  }
  if (a.pan_urad < ers7::kPanMinUrad || a.pan_urad > ers7::kPanMaxUrad) return Status::kOutOfRange;
  if (a.nod_urad < nod_min_for_tilt(a.tilt_urad) || a.nod_urad > ers7::kNodMaxUrad) {
    return Status::kOutOfRange;
  }
  return Status::kOk;
}

namespace detail {
constexpr std::int32_t clamp_i32(std::int32_t v, std::int32_t lo, std::int32_t hi) {
  return v < lo ? lo : (v > hi ? hi : v);
}
}  // namespace detail

// `out` always receives legal angles; `moved` (optional) gets the JointBit mask of clamped joints.
constexpr Status clamp_head_angles(const HeadAngles& in, HeadAngles* out,
                                   std::uint8_t* moved = nullptr) {
  if (out == nullptr) return Status::kNullArgument;
  HeadAngles r{};
  r.tilt_urad = detail::clamp_i32(in.tilt_urad, ers7::kTiltMinUrad, ers7::kTiltMaxUrad);
  r.pan_urad = detail::clamp_i32(in.pan_urad, ers7::kPanMinUrad, ers7::kPanMaxUrad);
  r.nod_urad = detail::clamp_i32(in.nod_urad, nod_min_for_tilt(r.tilt_urad), ers7::kNodMaxUrad);
  std::uint8_t mask = 0;
  if (r.tilt_urad != in.tilt_urad) mask = static_cast<std::uint8_t>(mask | kTiltBit);
  if (r.pan_urad != in.pan_urad) mask = static_cast<std::uint8_t>(mask | kPanBit);
  if (r.nod_urad != in.nod_urad) mask = static_cast<std::uint8_t>(mask | kNodBit);
  *out = r;
  if (moved != nullptr) *moved = mask;
  return mask == 0 ? Status::kOk : Status::kClamped;
}

}  // namespace aibo::hal

#endif
