// The ERS-7 camera: pinhole intrinsics with radial/tangential distortion at 208x160, the head
// kinematics from the joint angles, and the joint limits (with the tilt/nod coupling).
//
// Facts from ../shared/docs/ers7-target.md: fx 198.807, fy 200.333, cx 102.689, cy 85.0399,
// k1 -0.147005, k2 0.38485, p1 -0.00347777, p2 0.00012873 (OpenCV model, pixel centres at
// integer coordinates); neck 80 mm; camera 81.06 mm forward of and 14.6 mm above the nod axis;
// neck-tilt joint 67.5 mm forward of and 19.5 mm above the body frame origin (our reading of
// "19.5 mm / 67.5 mm"). Joint ranges: tilt -75..0 deg, pan -88..88 deg, nod -15..45 deg; tilt
// at or below -39 deg needs nod >= 5 deg, otherwise nod >= -5 deg.
// Conventions: tilt < 0 leans the neck forward and down, pan > 0 turns left, nod > 0 raises the
// view. Body frame: x forward, y left, z up; pitch > 0 is nose down, roll > 0 is right side down.
// Camera frame (OpenCV): x right, y down, z along the optical axis.
#ifndef AIBO_HOST_SIM_CAMERA_H
#define AIBO_HOST_SIM_CAMERA_H

#include <string>

namespace aibo::sim {

inline constexpr int kImageWidth = 208;
inline constexpr int kImageHeight = 160;
inline constexpr int kImagePixels = kImageWidth * kImageHeight;

struct Intrinsics {
  double fx = 198.807, fy = 200.333, cx = 102.689, cy = 85.0399;
  double k1 = -0.147005, k2 = 0.38485, p1 = -0.00347777, p2 = 0.00012873;
};

struct HeadAngles {
  double tilt_rad = 0, pan_rad = 0, nod_rad = 0;
};

struct JointLimits {
  double tilt_min_deg = -75, tilt_max_deg = 0;
  double pan_min_deg = -88, pan_max_deg = 88;
  double nod_min_deg = -15, nod_max_deg = 45;
  double coupling_tilt_deg = -39;     // tilt at or below this ...
  double coupled_nod_min_deg = 5;     // ... needs nod at least this
  double uncoupled_nod_min_deg = -5;  // otherwise nod at least this
};

// Empty string when the angles are reachable, else a one-line reason.
std::string check_head_angles(const HeadAngles& h, const JointLimits& lim = JointLimits());
// The nearest reachable angles (each joint clamped, nod clamped to the coupled range).
HeadAngles clamp_head_angles(const HeadAngles& h, const JointLimits& lim = JointLimits());

struct BodyPose {
  double x_mm = 0, y_mm = 0, yaw_rad = 0;
  double height_mm = 95;  // body frame origin above the floor (standing; our estimate)
  double pitch_rad = 0, roll_rad = 0;
};

struct CameraPose {
  double pos_mm[3] = {0, 0, 0};
  double axis[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};  // axis[k] = camera axis k in world
};

CameraPose camera_pose(const BodyPose& body, const HeadAngles& head);

// World point -> distorted pixel coordinates. False when the point is behind the camera (or
// closer than 1 mm to its plane); u, v may lie outside the image.
bool project_point(const Intrinsics& k, const CameraPose& cam, const double p_mm[3], double* u,
                   double* v);
// Distorted pixel -> undistorted normalised coordinates (x/z, y/z), by fixed-point iteration.
void undistort(const Intrinsics& k, double u, double v, double* xn, double* yn);
void distort(const Intrinsics& k, double xn, double yn, double* u, double* v);

}  // namespace aibo::sim

#endif
