// Object recognition from regions with the paper's geometric and heuristic constraints (III-B):
// the orange ball, the four two-colour beacons (pink above yellow, yellow above pink, pink above
// blue, blue above pink), the yellow and blue goals, and red and dark-blue robots.
//
// Constraints: minimum size, density (pixels / bounding box), aspect ratio (height / width) and
// position relative to the horizon from the camera pose. The probability of an object is the
// product of its conformities, each min(observed, expected) / max(observed, expected) (the paper's
// example: expected aspect 2.0, observed 1.5 -> 0.75); a density above the expected one conforms
// fully, and an aspect ratio is not judged when the region touches the image border (cut off).
// Distance and bearing: from the known object size along the pixel ray (camera_geometry.h); robots,
// whose size varies with pose, from the floor point under their region.
// Bounded work: only the kMaxCandidatesPerColour largest regions of each colour are considered.
// Units: probability Q15 (32768 = 1), positions mm, bearing micro-radians, pixels Q4 where named.
#ifndef AIBO_FIRMWARE_VISION_OBJECTS_H
#define AIBO_FIRMWARE_VISION_OBJECTS_H

#include <cstdint>

#include "firmware/vision/camera_geometry.h"
#include "firmware/vision/regions.h"

namespace aibo::vision {

enum class ObjectType : std::uint8_t {
  kBall = 0,
  kBeaconPinkOverYellow = 1,
  kBeaconYellowOverPink = 2,
  kBeaconPinkOverBlue = 3,
  kBeaconBlueOverPink = 4,
  kGoalYellow = 5,
  kGoalBlue = 6,
  kRobotRed = 7,
  kRobotDarkBlue = 8,
};

// The field has one ball, four beacons and two goals; a legged-league team has four robots.
inline constexpr int kMaxRobotsPerColour = 4;
inline constexpr int kMaxObjects = 1 + 4 + 2 + 2 * kMaxRobotsPerColour;  // 15
// Eight largest regions per colour: more than the parts of all objects of one colour that can be
// in view (a goal, two beacon halves, robots), while bounding the pair search to 8 x 8.
inline constexpr int kMaxCandidatesPerColour = 8;

struct ObjectParams {
  // Known sizes (mm): assumptions for a legged-league field, to be set per field.
  std::int32_t ball_diameter_mm = 80;
  std::int32_t beacon_height_mm = 200;  // both colour bands
  std::int32_t goal_height_mm = 300;
  std::uint16_t min_ball_pixels = 6;
  std::uint16_t min_beacon_part_pixels = 8;
  std::uint16_t min_goal_pixels = 40;
  std::uint16_t min_robot_pixels = 30;
  // Expected properties: aspect ratios Q8 (256 = 1.0), densities Q8.
  std::uint16_t ball_aspect_q8 = 256;
  std::uint16_t ball_density_q8 = 201;        // pi / 4 of the bounding box
  std::uint16_t beacon_aspect_q8 = 512;       // 2.0 (the paper's example)
  std::uint16_t beacon_density_q8 = 217;      // 0.85
  std::uint16_t goal_aspect_q8 = 96;          // 300 / 800 mm
  std::uint16_t goal_density_q8 = 154;        // 0.6
  std::uint16_t robot_density_q8 = 102;       // 0.4
  std::uint16_t min_probability_q15 = 16384;  // 0.5
  // Objects on the floor must not lie more than this above the horizon (Q4 pixels), and beacons
  // must reach above the horizon by at least minus this.
  std::int32_t horizon_margin_q4 = 8 * 16;
};

struct VisionObject {
  ObjectType type;
  std::uint8_t reserved;
  std::uint16_t probability_q15;
  std::uint16_t region[2];  // regions used (the second only for beacons, else kNoRegion)
  std::uint8_t x_min, y_min, x_max, y_max;
  std::uint16_t centroid_x_q4, centroid_y_q4;
  std::int32_t x_mm, y_mm;    // floor position in the ground frame
  std::int32_t distance_mm;   // from the ground frame origin
  std::int32_t bearing_urad;  // positive = left
};

struct ObjectList {
  VisionObject objects[kMaxObjects];
  std::uint8_t count;
};

// Signed height of a pixel above the horizon line, Q4 pixels (0 if the horizon is not valid).
std::int32_t height_above_horizon_q4(const Horizon& h, std::int32_t width, std::int32_t u_q4,
                                     std::int32_t v_q4);
// min/max ratio, Q15.
std::uint16_t conformity_q15(std::uint32_t observed, std::uint32_t expected);

void recognise_objects(const RegionList& regions, std::int32_t width, std::int32_t height,
                       const CameraFrame& cam, const Horizon& horizon, const ObjectParams& params,
                       ObjectList& out);

}  // namespace aibo::vision

#endif
