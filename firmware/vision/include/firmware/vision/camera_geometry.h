// Camera pose from the ERS-7's joint angles and body attitude, the horizon, pixel rays, and their
// intersection with the ground plane (paper III: "the robot's joint angles ... tilt, pan and roll
// of the camera"; III-B: distance and bearing from known sizes and the camera pose).
//
// Frames: the ground frame has its origin on the floor below the body frame's origin, x forward,
// y left, z up. Body: tilted by body_tilt (positive = nose down) and rolled by body_roll
// (positive = right side down) from the accelerometer, its origin body_height above the floor.
// Head chain (ers7-target.md): neck-tilt joint 67.5 mm forward / 19.5 mm up of the body frame,
// tilt (-75..0 deg, negative = looking down), 80 mm neck to the pan joint (positive = left), nod
// at the top of the neck (positive = chin up; an assumption), camera 81.06 mm forward of and
// 14.6 mm above the nod axis. Camera axes: x right, y down, z forward; intrinsics in Q4 pixels.
// Units: angles micro-radians; rotations Q14; lengths 1/10 mm (int32) inside, mm in results.
// Overflow: every product is at most Q14 x 2^17 and accumulated in 64 bits.
#ifndef AIBO_FIRMWARE_VISION_CAMERA_GEOMETRY_H
#define AIBO_FIRMWARE_VISION_CAMERA_GEOMETRY_H

#include <cstdint>

namespace aibo::vision {

struct CameraPose {
  std::int32_t head_tilt_urad;
  std::int32_t head_pan_urad;
  std::int32_t head_nod_urad;
  std::int32_t body_tilt_urad;
  std::int32_t body_roll_urad;
};

struct CameraModel {
  // Published 208x160 calibration (ers7-target.md): fx 198.807, fy 200.333, cx 102.689, cy 85.04.
  std::int32_t fx_q4 = 3181;
  std::int32_t fy_q4 = 3205;
  std::int32_t cx_q4 = 1643;
  std::int32_t cy_q4 = 1361;
  // Body frame height above the floor when standing: not in our sources; 130 mm is only a default.
  // The robot's consumer sets it from behaviour::RobotFieldConfig (firmware/behaviour).
  std::int32_t body_height_dmm = 1300;
  std::int32_t neck_x_dmm = 675;
  std::int32_t neck_z_dmm = 195;
  std::int32_t neck_length_dmm = 800;
  std::int32_t camera_x_dmm = 811;  // 81.06 mm
  std::int32_t camera_z_dmm = 146;
};

struct CameraFrame {
  std::int32_t rot_q14[3][3];  // columns: the head's forward, left, up axes in the ground frame
  std::int32_t pos_dmm[3];     // camera centre in the ground frame, 1/10 mm
  CameraModel model;
};

// The horizon in the image: v = v_at_u0 + slope * (u - 0), both Q4 / Q14; valid is false when the
// camera looks straight up or down (no horizon line in the image plane).
struct Horizon {
  bool valid;
  std::int32_t v_at_left_q4;   // at u = 0
  std::int32_t v_at_right_q4;  // at u = width
  std::int32_t up_x_q14;       // unit vector pointing "up" in the image, perpendicular to it
  std::int32_t up_y_q14;
};

CameraFrame camera_frame(const CameraPose& pose, const CameraModel& model);

// height_above_horizon_q4 (objects.h) for the per-pixel tests of the line scan, with one 32-bit
// division instead of a 64-bit one (a library call on the 32-bit CPU). horizon_height() is built
// once a frame; fast is true for a valid horizon of an image at most kHorizonFastMaxQ4 / 16 pixels
// wide whose ends lie within 2^28 Q4 of the top and 2^15 Q4 of each other. Then, for pixels
// 0 <= u_q4, v_q4 <= kHorizonFastMaxQ4, horizon_height_fast_q4() is the same integer formula
// (v_left + round(dv u / (16 width)) - v, ties away from zero, clamped to +-10^6) without
// overflow: |dv u| < 2^15 x 2^13 = 2^28, plus half the divisor below 2^29; |v_left| + |q| + |v| <
// 2^28 + 2^28 + 2^13 < 2^31. Otherwise the caller uses height_above_horizon_q4.
inline constexpr std::int32_t kHorizonFastMaxQ4 = 1 << 13;

struct HorizonHeight {
  bool fast;
  std::int32_t v_left_q4, dv_q4;
  std::uint32_t width_q4, half_width_q4;
};

constexpr HorizonHeight horizon_height(const Horizon& h, std::int32_t width) {
  HorizonHeight hh{false, 0, 0, 1, 0};
  if (!h.valid || width < 1 || width > kHorizonFastMaxQ4 / 16) return hh;
  const std::int64_t dv = static_cast<std::int64_t>(h.v_at_right_q4) - h.v_at_left_q4;
  if (dv >= (1 << 15) || dv <= -(1 << 15) || h.v_at_left_q4 >= (1 << 28) ||
      h.v_at_left_q4 <= -(1 << 28))
    return hh;
  hh.fast = true;
  hh.v_left_q4 = h.v_at_left_q4;
  hh.dv_q4 = static_cast<std::int32_t>(dv);
  hh.width_q4 = static_cast<std::uint32_t>(width) * 16;
  hh.half_width_q4 = static_cast<std::uint32_t>(width) * 8;
  return hh;
}

// hh.fast, 0 <= u_q4, v_q4 <= kHorizonFastMaxQ4 (see above).
constexpr std::int32_t horizon_height_fast_q4(const HorizonHeight& hh, std::int32_t u_q4,
                                              std::int32_t v_q4) {
  const std::int32_t n = hh.dv_q4 * u_q4;
  const std::uint32_t an = static_cast<std::uint32_t>(n < 0 ? -n : n);
  const std::int32_t q = static_cast<std::int32_t>((an + hh.half_width_q4) / hh.width_q4);
  const std::int32_t d = hh.v_left_q4 + (n < 0 ? -q : q) - v_q4;
  return d > 1000000 ? 1000000 : d < -1000000 ? -1000000 : d;
}


// World direction (Q14, not normalised) of the ray through pixel (u, v) in Q4 pixels.
void pixel_ray(const CameraFrame& cam, std::int32_t u_q4, std::int32_t v_q4, std::int32_t out[3]);
// Positive when the pixel's ray points above the horizontal.
std::int32_t ray_up_component(const CameraFrame& cam, std::int32_t u_q4, std::int32_t v_q4);

Horizon compute_horizon(const CameraFrame& cam, std::int32_t width);

// Where the pixel's ray meets the floor, in mm in the ground frame; false if it does not (ray at
// or above the horizon, or farther than max_range_mm).
bool pixel_to_ground(const CameraFrame& cam, std::int32_t u_q4, std::int32_t v_q4,
                     std::int32_t max_range_mm, std::int32_t* x_mm, std::int32_t* y_mm);

// Bearing of a pixel's ray (micro-radians, positive = left of straight ahead).
std::int32_t pixel_bearing_urad(const CameraFrame& cam, std::int32_t u_q4, std::int32_t v_q4);

// Floor position (mm, ground frame) of an object of known size seen size_px_q4 tall or wide
// around pixel (u, v): depth = f * size / size_px along the pixel's ray (capped at 100 m).
void position_from_size(const CameraFrame& cam, std::int32_t u_q4, std::int32_t v_q4,
                        std::int32_t size_mm, std::int32_t size_px_q4, std::int32_t* x_mm,
                        std::int32_t* y_mm);

}  // namespace aibo::vision

#endif
