#include "host_sim/camera.h"

#include <sstream>

#include "host_sim/det_math.h"

namespace aibo::sim {
namespace {

constexpr double kTiltJointForwardMm = 67.5;
constexpr double kTiltJointUpMm = 19.5;
constexpr double kNeckMm = 80.0;
constexpr double kCameraForwardMm = 81.06;
constexpr double kCameraUpMm = 14.6;

struct Mat3 {
  double m[3][3];
};

Mat3 mul(const Mat3& a, const Mat3& b) {
  Mat3 r{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      r.m[i][j] = a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j];
    }
  }
  return r;
}

void apply(const Mat3& a, const double v[3], double out[3]) {
  for (int i = 0; i < 3; ++i) out[i] = a.m[i][0] * v[0] + a.m[i][1] * v[1] + a.m[i][2] * v[2];
}

Mat3 rot_x(double a) {
  double s = 0, c = 0;
  dm::sincos(a, &s, &c);
  return Mat3{{{1, 0, 0}, {0, c, -s}, {0, s, c}}};
}
Mat3 rot_y(double a) {
  double s = 0, c = 0;
  dm::sincos(a, &s, &c);
  return Mat3{{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}};
}
Mat3 rot_z(double a) {
  double s = 0, c = 0;
  dm::sincos(a, &s, &c);
  return Mat3{{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
}

double clampd(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }

}  // namespace

std::string check_head_angles(const HeadAngles& h, const JointLimits& lim) {
  const double t = dm::rad_to_deg(h.tilt_rad);
  const double p = dm::rad_to_deg(h.pan_rad);
  const double n = dm::rad_to_deg(h.nod_rad);
  std::ostringstream o;
  if (!(t >= lim.tilt_min_deg && t <= lim.tilt_max_deg)) {
    o << "head tilt " << t << " deg outside " << lim.tilt_min_deg << ".." << lim.tilt_max_deg;
  } else if (!(p >= lim.pan_min_deg && p <= lim.pan_max_deg)) {
    o << "head pan " << p << " deg outside " << lim.pan_min_deg << ".." << lim.pan_max_deg;
  } else if (!(n >= lim.nod_min_deg && n <= lim.nod_max_deg)) {
    o << "head nod " << n << " deg outside " << lim.nod_min_deg << ".." << lim.nod_max_deg;
  } else if (t <= lim.coupling_tilt_deg && n < lim.coupled_nod_min_deg) {
    o << "head nod " << n << " deg below " << lim.coupled_nod_min_deg << " while tilt " << t
      << " deg <= " << lim.coupling_tilt_deg << " (tilt/nod coupling)";
  } else if (t > lim.coupling_tilt_deg && n < lim.uncoupled_nod_min_deg) {
    o << "head nod " << n << " deg below " << lim.uncoupled_nod_min_deg << " (tilt/nod coupling)";
  }
  return o.str();
}

HeadAngles clamp_head_angles(const HeadAngles& h, const JointLimits& lim) {
  HeadAngles r;
  const double t = clampd(h.tilt_rad, dm::deg_to_rad(lim.tilt_min_deg), dm::deg_to_rad(lim.tilt_max_deg));
  r.tilt_rad = t;
  r.pan_rad = clampd(h.pan_rad, dm::deg_to_rad(lim.pan_min_deg), dm::deg_to_rad(lim.pan_max_deg));
  const double nod_min = t <= dm::deg_to_rad(lim.coupling_tilt_deg)
                             ? dm::deg_to_rad(lim.coupled_nod_min_deg)
                             : dm::deg_to_rad(lim.uncoupled_nod_min_deg);
  r.nod_rad = clampd(h.nod_rad, nod_min, dm::deg_to_rad(lim.nod_max_deg));
  return r;
}

CameraPose camera_pose(const BodyPose& body, const HeadAngles& head) {
  // World <- body: yaw about z, then pitch (nose down = rotation about +y), then roll.
  const Mat3 r_body = mul(mul(rot_z(body.yaw_rad), rot_y(body.pitch_rad)), rot_x(body.roll_rad));
  // Body <- neck: tilt about y; a negative tilt leans the neck forward (positive y rotation).
  const Mat3 r_neck = mul(r_body, rot_y(-head.tilt_rad));
  // Neck <- head: pan about z at the top of the neck, then nod about y (positive nod looks up).
  const Mat3 r_head = mul(mul(r_neck, rot_z(head.pan_rad)), rot_y(-head.nod_rad));

  const double tilt_joint_b[3] = {kTiltJointForwardMm, 0.0, kTiltJointUpMm};
  const double neck_n[3] = {0.0, 0.0, kNeckMm};
  const double cam_h[3] = {kCameraForwardMm, 0.0, kCameraUpMm};
  double a[3], b[3], c[3];
  apply(r_body, tilt_joint_b, a);
  apply(r_neck, neck_n, b);
  apply(r_head, cam_h, c);
  CameraPose cp;
  cp.pos_mm[0] = body.x_mm + a[0] + b[0] + c[0];
  cp.pos_mm[1] = body.y_mm + a[1] + b[1] + c[1];
  cp.pos_mm[2] = body.height_mm + a[2] + b[2] + c[2];
  // Camera x = -head y (right), camera y = -head z (down), camera z = head x (forward).
  for (int i = 0; i < 3; ++i) {
    cp.axis[0][i] = -r_head.m[i][1];
    cp.axis[1][i] = -r_head.m[i][2];
    cp.axis[2][i] = r_head.m[i][0];
  }
  return cp;
}

void distort(const Intrinsics& k, double xn, double yn, double* u, double* v) {
  const double r2 = xn * xn + yn * yn;
  const double radial = 1.0 + k.k1 * r2 + k.k2 * r2 * r2;
  const double xd = xn * radial + 2.0 * k.p1 * xn * yn + k.p2 * (r2 + 2.0 * xn * xn);
  const double yd = yn * radial + k.p1 * (r2 + 2.0 * yn * yn) + 2.0 * k.p2 * xn * yn;
  *u = k.fx * xd + k.cx;
  *v = k.fy * yd + k.cy;
}

void undistort(const Intrinsics& k, double u, double v, double* xn, double* yn) {
  const double xd = (u - k.cx) / k.fx;
  const double yd = (v - k.cy) / k.fy;
  double x = xd, y = yd;
  // The ERS-7 distortion is mild (under 2 % at the corners): 20 iterations converge to 1e-15.
  for (int i = 0; i < 20; ++i) {
    const double r2 = x * x + y * y;
    const double radial = 1.0 + k.k1 * r2 + k.k2 * r2 * r2;
    const double dx = 2.0 * k.p1 * x * y + k.p2 * (r2 + 2.0 * x * x);
    const double dy = k.p1 * (r2 + 2.0 * y * y) + 2.0 * k.p2 * x * y;
    x = (xd - dx) / radial;
    y = (yd - dy) / radial;
  }
  *xn = x;
  *yn = y;
}

bool project_point(const Intrinsics& k, const CameraPose& cam, const double p_mm[3], double* u,
                   double* v) {
  const double d[3] = {p_mm[0] - cam.pos_mm[0], p_mm[1] - cam.pos_mm[1], p_mm[2] - cam.pos_mm[2]};
  const double zc = cam.axis[2][0] * d[0] + cam.axis[2][1] * d[1] + cam.axis[2][2] * d[2];
  if (!(zc > 1.0)) return false;
  const double xc = cam.axis[0][0] * d[0] + cam.axis[0][1] * d[1] + cam.axis[0][2] * d[2];
  const double yc = cam.axis[1][0] * d[0] + cam.axis[1][1] * d[1] + cam.axis[1][2] * d[2];
  const double xn = xc / zc, yn = yc / zc;
  // Far outside the field of view the distortion polynomial folds back; report those as not
  // projectable rather than as a wrong pixel.
  if (xn * xn + yn * yn > 1.0) return false;
  distort(k, xn, yn, u, v);
  return true;
}

}  // namespace aibo::sim
