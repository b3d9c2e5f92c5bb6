// The renderer: one camera frame of a world in the OPEN-R layout, with its ground truth.
//
// Per pixel a ray from the ERS-7 camera (camera.h: intrinsics, distortion, head kinematics) is
// intersected with the floor, its painted lines and the primitives of the world objects. Floor
// light comes from per-lamp light maps with shadows cast by the objects (50 mm cells, lamps as
// points or tubes of kTubeSamples points, so shadow edges are soft); objects are lit directly
// (cosine lobe lamps, no shadows on objects) plus ambient; glossy materials add Blinn-Phong
// highlights of every lamp. The sensor model turns radiance into electrons (channel
// sensitivities, shutter, the corner colour cast: corners bluer and brighter), blurs optically
// (3-tap [1 2 1] each way) and along the image motion of head and body during the exposure, adds
// shot and read noise, saturates at the full well and at the digital maximum, applies analogue
// gain and white balance, encodes with a 1/2.2 gamma and converts to BT.601 full-range YCbCr.
// The high-frequency Y sub-bands are written as their bias (128: no detail above the 208x160
// layer); the tag row carries the frame counter. Only + - * / and sqrt in double precision and
// integer maths are used (det_math.h), so every target writes the same bytes.
#ifndef AIBO_HOST_SIM_RENDERER_H
#define AIBO_HOST_SIM_RENDERER_H

#include <cstdint>
#include <string>
#include <vector>

#include "host_sim/camera.h"
#include "host_sim/world.h"

namespace aibo::sim {

// Object-id codes of the ground truth image besides the objects (object index + 1).
inline constexpr std::uint8_t kTruthNothing = 0;  // background beyond every surface
inline constexpr std::uint8_t kTruthFloor = 254;
inline constexpr std::uint8_t kTruthLine = 255;

// Camera response and noise. Calibrated so that the lab scenario at 1000 lux and the default
// settings renders patches near the ERS-7 statistics of ../shared/docs/ers7-target.md.
struct SensorModel {
  double full_well_e = 3000;          // electrons at the saturation level
  double read_noise_e = 3.0;          // electrons, per channel
  // Noise std multiplier per channel: the ERS-7's blue channel is the noisiest (patch std of Cb
  // about twice that of Y and Cr in ers7-target.md).
  Rgb noise_gain{0.6, 0.8, 2.2};
  // Relative channel sensitivity: the ERS-7's warm cast (white reads Cb 104, Cr 141 at 5000 K).
  Rgb sensitivity{1.175, 1.0, 0.588};
  double electrons_per_lux_s = 809.0; // electrons per (lux * s) at radiance pi (reflectance 1)
  Rgb corner_gain{0.06, 0.10, 0.6};  // extra gain at the image corners (quadratic in radius)
  double gamma = 2.2;
};
SensorModel default_sensor_model();

struct RenderInput {
  BodyPose body;
  HeadAngles head;
  // Velocities over the exposure (motion blur): head joints, body yaw (rad/s).
  HeadAngles head_rate;
  double body_yaw_rate = 0;
  CameraSettings camera;
  std::vector<double> light_scales;  // per lamp, then ambient (lighting.h); empty = all 1
  double light_gain = 1.0;           // multiplies every lamp and the ambient (sets the lux)
  std::uint64_t seed = 1;
  std::uint32_t frame_counter = 0;
  std::int64_t time_us = 0;
};

struct VisibleObject {
  int object = 0;           // index into World::objects
  int pixels = 0;
  int min_x = 0, min_y = 0, max_x = 0, max_y = 0;
  double distance_mm = 0;   // on the floor, from the robot's body origin to the object
  double bearing_rad = 0;   // relative to the robot's heading, left positive
  double camera_distance_mm = 0;  // from the camera to the object's reference point
  bool centre_projects = false;   // the reference point projects into the image ...
  double centre_u = 0, centre_v = 0;  // ... at these pixel coordinates
};

struct VisibleLine {
  int feature = 0;  // segments first, then circles (each circle split into kCircleChords chords)
  double x0_mm, y0_mm, x1_mm, y1_mm;  // visible piece on the floor
  double u0, v0, u1, v1;              // its end points in the image
  // false: the piece's centre line lies just off the image while its paint beside it is in view
  // (a line along the image's edge): its end points are off the image.
  bool centre_in_view = true;
  // The sampling step at its ends: the piece's true ends lie up to this far beyond them (a piece
  // of one 20 mm sample is measured again at 2 mm steps).
  double end_step_mm = 20.0;
};

struct VisibleIntersection {
  int feature_a = 0, feature_b = 0;
  char kind = 'X';  // 'L' corner, 'T' junction, 'X' crossing
  double x_mm = 0, y_mm = 0;
  double u = 0, v = 0;
};

inline constexpr int kCircleChords = 32;

struct GroundTruth {
  std::int64_t time_us = 0;
  std::uint32_t frame_counter = 0;
  BodyPose body;
  HeadAngles head;
  CameraPose camera;
  double lux_at_reference = 0;
  std::vector<std::uint8_t> labels;      // kImagePixels, Label codes
  std::vector<std::uint8_t> object_ids;  // kImagePixels, object index + 1 or kTruth*
  std::vector<VisibleObject> objects;
  std::vector<VisibleLine> lines;
  std::vector<VisibleIntersection> intersections;
};

class Renderer {
 public:
  explicit Renderer(const World& world, SensorModel sensor = default_sensor_model(),
                    Intrinsics intrinsics = Intrinsics());
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // openr must hold hal::openr::kFrameBytes bytes; truth may be null.
  void render(const RenderInput& in, std::uint8_t* openr, GroundTruth* truth);

  // Linear electrons (per channel) of the last frame before noise, for tests and tools.
  const std::vector<double>& last_expected_electrons() const;
  const World& world() const;
  const Intrinsics& intrinsics() const;
  // The scale that makes the unshadowed illuminance at the world's reference point `lux`.
  double light_gain_for_lux(double lux) const;

  struct Impl;

 private:
  Impl* impl_;
};

// Digest-friendly serialisations (byte-order independent).
std::string truth_to_json(const World& world, const GroundTruth& t);

}  // namespace aibo::sim

#endif
