#include "firmware/vision/camera_geometry.h"

#include "firmware/vision/vision_math.h"

namespace aibo::vision {

namespace {

using Mat = std::int32_t[3][3];

void rot_x(std::int32_t a, Mat m) {
  const std::int32_t c = cos_q14(a), s = sin_q14(a);
  const std::int32_t r[3][3] = {{kOneQ14, 0, 0}, {0, c, -s}, {0, s, c}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[i][j] = r[i][j];
}
// Positive angle turns x towards -z (nose down).
void rot_y(std::int32_t a, Mat m) {
  const std::int32_t c = cos_q14(a), s = sin_q14(a);
  const std::int32_t r[3][3] = {{c, 0, s}, {0, kOneQ14, 0}, {-s, 0, c}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[i][j] = r[i][j];
}
void rot_z(std::int32_t a, Mat m) {
  const std::int32_t c = cos_q14(a), s = sin_q14(a);
  const std::int32_t r[3][3] = {{c, -s, 0}, {s, c, 0}, {0, 0, kOneQ14}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[i][j] = r[i][j];
}
void mat_mul(const Mat a, const Mat b, Mat out) {
  std::int32_t t[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const std::int64_t s = static_cast<std::int64_t>(a[i][0]) * b[0][j] +
                             static_cast<std::int64_t>(a[i][1]) * b[1][j] +
                             static_cast<std::int64_t>(a[i][2]) * b[2][j];
      t[i][j] = static_cast<std::int32_t>(div_round(s, kOneQ14));
    }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out[i][j] = t[i][j];
}
// m * v for v in 1/10 mm.
void mat_vec(const Mat m, const std::int32_t v[3], std::int32_t out[3]) {
  for (int i = 0; i < 3; ++i) {
    const std::int64_t s = static_cast<std::int64_t>(m[i][0]) * v[0] +
                           static_cast<std::int64_t>(m[i][1]) * v[1] +
                           static_cast<std::int64_t>(m[i][2]) * v[2];
    out[i] = static_cast<std::int32_t>(div_round(s, kOneQ14));
  }
}

// Camera-frame ray (x right, y down, z forward) of a pixel, in the head's axes (forward, left, up),
// Q14 with forward = 1. Pixels within 2^16 Q4 of the centre divide in 32 bits (div_round_fit).
void head_ray(const CameraModel& m, std::int32_t u_q4, std::int32_t v_q4, std::int32_t h[3]) {
  const std::int64_t xr =
      div_round_fit(static_cast<std::int64_t>(u_q4 - m.cx_q4) * kOneQ14, m.fx_q4);
  const std::int64_t yd =
      div_round_fit(static_cast<std::int64_t>(v_q4 - m.cy_q4) * kOneQ14, m.fy_q4);
  h[0] = kOneQ14;
  h[1] = static_cast<std::int32_t>(-xr);
  h[2] = static_cast<std::int32_t>(-yd);
}

}  // namespace

CameraFrame camera_frame(const CameraPose& pose, const CameraModel& model) {
  CameraFrame cam{};
  cam.model = model;
  std::int32_t body[3][3], t[3][3], tilt[3][3], pan[3][3], nod[3][3];
  rot_x(pose.body_roll_urad, body);
  rot_y(pose.body_tilt_urad, t);
  mat_mul(body, t, body);
  rot_y(-pose.head_tilt_urad, tilt);
  rot_z(pose.head_pan_urad, pan);
  rot_y(-pose.head_nod_urad, nod);
  std::int32_t neck_r[3][3], head_r[3][3];
  mat_mul(body, tilt, neck_r);
  mat_mul(neck_r, pan, head_r);
  mat_mul(head_r, nod, head_r);
  // Camera position: body -> neck base -> along the tilted neck -> camera offset in the head.
  const std::int32_t neck_base[3] = {model.neck_x_dmm, 0, model.neck_z_dmm};
  const std::int32_t neck[3] = {0, 0, model.neck_length_dmm};
  const std::int32_t cam_off[3] = {model.camera_x_dmm, 0, model.camera_z_dmm};
  std::int32_t p0[3], p1[3], p2[3];
  mat_vec(body, neck_base, p0);
  mat_vec(neck_r, neck, p1);
  mat_vec(head_r, cam_off, p2);
  for (int i = 0; i < 3; ++i) cam.pos_dmm[i] = p0[i] + p1[i] + p2[i];
  cam.pos_dmm[2] += model.body_height_dmm;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) cam.rot_q14[i][j] = head_r[i][j];
  return cam;
}

void pixel_ray(const CameraFrame& cam, std::int32_t u_q4, std::int32_t v_q4, std::int32_t out[3]) {
  std::int32_t h[3];
  head_ray(cam.model, u_q4, v_q4, h);
  for (int i = 0; i < 3; ++i) {
    const std::int64_t s = static_cast<std::int64_t>(cam.rot_q14[i][0]) * h[0] +
                           static_cast<std::int64_t>(cam.rot_q14[i][1]) * h[1] +
                           static_cast<std::int64_t>(cam.rot_q14[i][2]) * h[2];
    out[i] = static_cast<std::int32_t>(div_round(s, kOneQ14));
  }
}

std::int32_t ray_up_component(const CameraFrame& cam, std::int32_t u_q4, std::int32_t v_q4) {
  std::int32_t d[3];
  pixel_ray(cam, u_q4, v_q4, d);
  return d[2];
}

Horizon compute_horizon(const CameraFrame& cam, std::int32_t width) {
  // up(u, v) = R20 - R21 * (u - cx) / fx - R22 * (v - cy) / fy = 0  =>  v = cy + fy (R20 - R21 xr)
  // / R22.
  Horizon hz{};
  const CameraModel& m = cam.model;
  const std::int64_t r20 = cam.rot_q14[2][0], r21 = cam.rot_q14[2][1], r22 = cam.rot_q14[2][2];
  // |R22| below 1/64 means the optical axis is within ~1 degree of vertical.
  if (r22 > -256 && r22 < 256) {
    hz.valid = false;
    hz.up_x_q14 = 0;
    hz.up_y_q14 = -kOneQ14;
    return hz;
  }
  auto v_at = [&](std::int32_t u_q4) {
    const std::int64_t xr = div_round(static_cast<std::int64_t>(u_q4 - m.cx_q4) * kOneQ14, m.fx_q4);
    // The head ray is (1, -xr, -yd): its up component R20 - R21 xr - R22 yd vanishes at
    // yd = (R20 - R21 xr) / R22 (all Q14).
    const std::int64_t yd = div_round(r20 * kOneQ14 - r21 * xr, r22);
    return static_cast<std::int32_t>(m.cy_q4 + div_round(yd * m.fy_q4, kOneQ14));
  };
  hz.valid = true;
  hz.v_at_left_q4 = v_at(0);
  hz.v_at_right_q4 = v_at(width * 16);
  // Up is perpendicular to the horizon direction (width, dv), pointing to smaller v when the
  // camera is upright (R22 > 0 means the head's up axis points up).
  const std::int64_t du = static_cast<std::int64_t>(width) * 16;
  const std::int64_t dv = hz.v_at_right_q4 - hz.v_at_left_q4;
  const std::int64_t len = isqrt64(static_cast<std::uint64_t>(du * du + dv * dv));
  std::int64_t ux = div_round(dv * kOneQ14, len), uy = div_round(-du * kOneQ14, len);
  if (r22 < 0) {
    ux = -ux;
    uy = -uy;
  }
  hz.up_x_q14 = static_cast<std::int32_t>(ux);
  hz.up_y_q14 = static_cast<std::int32_t>(uy);
  return hz;
}

bool pixel_to_ground(const CameraFrame& cam, std::int32_t u_q4, std::int32_t v_q4,
                     std::int32_t max_range_mm, std::int32_t* x_mm, std::int32_t* y_mm) {
  std::int32_t d[3];
  pixel_ray(cam, u_q4, v_q4, d);
  if (d[2] >= 0 || cam.pos_dmm[2] <= 0) return false;
  // p = pos + t d with t = -pos_z / d_z; in 1/10 mm. In 32 bits (div_round_fit) when the
  // products and floor points fit (the ERS-7's camera height and ranges always do).
  const std::int64_t gx =
      cam.pos_dmm[0] + div_round_fit(static_cast<std::int64_t>(cam.pos_dmm[2]) * d[0], -d[2]);
  const std::int64_t gy =
      cam.pos_dmm[1] + div_round_fit(static_cast<std::int64_t>(cam.pos_dmm[2]) * d[1], -d[2]);
  const std::int64_t lim = static_cast<std::int64_t>(max_range_mm) * 10;
  if (gx > lim || gx < -lim || gy > lim || gy < -lim) return false;
  *x_mm = static_cast<std::int32_t>(div_round_fit(gx, 10));
  *y_mm = static_cast<std::int32_t>(div_round_fit(gy, 10));
  return true;
}

std::int32_t pixel_bearing_urad(const CameraFrame& cam, std::int32_t u_q4, std::int32_t v_q4) {
  std::int32_t d[3];
  pixel_ray(cam, u_q4, v_q4, d);
  return atan2_urad(d[1], d[0]);
}

void position_from_size(const CameraFrame& cam, std::int32_t u_q4, std::int32_t v_q4,
                        std::int32_t size_mm, std::int32_t size_px_q4, std::int32_t* x_mm,
                        std::int32_t* y_mm) {
  *x_mm = 0;
  *y_mm = 0;
  if (size_px_q4 <= 0 || size_mm <= 0) return;
  // Depth along the optical axis: f * size / size_px (f and size_px both Q4). The head ray has
  // forward component 1, so the object sits at depth * ray; capped at 100 m.
  std::int64_t depth_mm =
      div_round(static_cast<std::int64_t>(cam.model.fy_q4) * size_mm, size_px_q4);
  if (depth_mm > 100000) depth_mm = 100000;
  std::int32_t d[3];
  pixel_ray(cam, u_q4, v_q4, d);
  *x_mm = static_cast<std::int32_t>(div_round(cam.pos_dmm[0], 10) +
                                    div_round(depth_mm * d[0], kOneQ14));
  *y_mm = static_cast<std::int32_t>(div_round(cam.pos_dmm[1], 10) +
                                    div_round(depth_mm * d[1], kOneQ14));
}

}  // namespace aibo::vision
