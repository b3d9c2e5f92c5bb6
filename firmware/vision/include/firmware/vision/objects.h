// Object recognition from regions with the paper's geometric and heuristic constraints (III-B):
// the orange ball, the four two-colour beacons (pink above yellow, yellow above pink, pink above
// blue, blue above pink), the yellow and blue goals, and red and dark-blue robots.
//
// Constraints: minimum size, density (pixels / bounding box), aspect ratio (height / width) and
// position relative to the horizon from the camera pose. The probability of an object is the
// product of its conformities, each min(observed, expected) / max(observed, expected) (the paper's
// example: expected aspect 2.0, observed 1.5 -> 0.75). Measured extents are uncertain by
// kExtentTolerancePx (optics blur and mixed pixels at the edges), so an observation conforms fully
// when it is within that tolerance of the expected value; a density above the expected one
// conforms fully. What a box edge cut by the image border or hidden behind a nearer object
// (an "open" edge) does not show is not judged: an aspect ratio with an open edge, a cut beacon
// band's width, a goal's bottom on the floor when it is hidden.
// Position relative to the horizon: objects on the floor have their bottom below it; a goal or a
// robot of known height H standing on the floor is crossed by the horizon at the fraction
// camera height / H from its bottom, at any distance (the paper's "position relative to the
// horizon", made quantitative).
// Pink exists only on beacons: a yellow or blue region stacked with pink is a beacon band, never
// a goal, even when the beacon as a whole conforms too little to be reported; nor is one standing
// on white (a beacon's pole) half and one band height below its bottom edge.
// A goal is seen from the field in front of it, so from beyond goal_view_offset_mm it shows its
// front: a box of goal colour, all edges seen, narrower in units of its known height than the
// narrowest view of the goal from its distance is something else of that colour (a 300 mm cube).
// With only its bottom hidden or cut by the border, the ray through its top edge meets the goal's
// height at its farthest distance, and a box narrower than a goal there is something else (a
// beacon's band over the bottom border); with its top in view and another edge open, it must
// cover goal_min_seen_q8 of the least a goal covers from that far.
// A ball is one colour: robot colours inside its disc make it a robot's patch.
// Occlusion: a goal seen behind a robot or the ball is assembled from its pieces on either side
// of the occluder, and the occluder's share of the box counts towards the goal's density; an
// occluder overlapping or just beside an edge hides it.
// Distance and bearing: from the known object size along the pixel ray, or from where the pixel
// ray of a point of known height (the floor under an object, the ball's centre, a goal's or a
// robot's top) meets that height (camera_geometry.h); a robot's centre lies
// robot_centre_behind_mm beyond the floor point under its nearest foot.
// Bounded work: one pass over the regions bins them by label, keeping the kMaxCandidatesPerColour
// largest regions of each object colour; everything after works on those bins.
// Units: probability Q15 (32768 = 1), positions mm, bearing micro-radians, pixels Q4 where named.
#ifndef AIBO_FIRMWARE_VISION_OBJECTS_H
#define AIBO_FIRMWARE_VISION_OBJECTS_H

#include <cstdint>

#include "firmware/vision/camera_geometry.h"
#include "firmware/vision/frame_view.h"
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

// Object types as bits of ObjectParams::types.
inline constexpr int kObjectTypeCount = 9;
constexpr std::uint16_t object_type_bit(ObjectType t) {
  return static_cast<std::uint16_t>(1u << static_cast<unsigned>(t));
}
inline constexpr std::uint16_t kAllObjectTypes = (1u << kObjectTypeCount) - 1;
inline constexpr std::uint16_t kGoalTypes =
    object_type_bit(ObjectType::kGoalYellow) | object_type_bit(ObjectType::kGoalBlue);

// The field has one ball, four beacons and two goals; a legged-league team has four robots.
inline constexpr int kMaxRobotsPerColour = 4;
inline constexpr int kMaxObjects = 1 + 4 + 2 + 2 * kMaxRobotsPerColour;  // 15
// Eight largest regions per colour: more than the parts of all objects of one colour that can be
// in view (a goal, two beacon halves, robots), while bounding the pair search to 8 x 8.
inline constexpr int kMaxCandidatesPerColour = 8;
// One pixel per measured extent (width or height): the optics blur the edges over about a pixel
// and the segmented boundary falls on either side of a mixed pixel.
inline constexpr std::int32_t kExtentTolerancePx = 1;

struct ObjectParams {
  // Known sizes (mm): assumptions for a legged-league field, to be set per field.
  std::int32_t ball_diameter_mm = 80;
  std::int32_t beacon_height_mm = 200;  // both colour bands
  std::int32_t beacon_diameter_mm = 100;
  std::int32_t goal_height_mm = 320;    // 300 mm walls under a 20 mm roof (the lab's goals)
  // The lab's goals outside: 800 mm mouth between 20 mm side walls, 300 mm deep behind a 20 mm
  // back wall (host_sim world.cpp add_goal).
  std::int32_t goal_width_mm = 840;
  std::int32_t goal_depth_mm = 320;
  // How far to the side of a goal's axis the camera can be: half the carpet's width (the lab's
  // floor is 4,200 mm wide). From farther away than this a goal shows its front.
  std::int32_t goal_view_offset_mm = 2100;
  std::int32_t robot_height_mm = 280;   // ERS-7 standing, head up (278 mm, Sony's figure)
  // The floor point under a robot's lowest pixel is its nearest foot: 75..135 mm before its centre
  // for an ERS-7-sized robot (legs 95 mm before and behind, 55 mm beside the centre) seen from any
  // side; the middle of that range.
  std::int32_t robot_centre_behind_mm = 105;
  std::uint16_t min_ball_pixels = 6;
  std::uint16_t min_beacon_part_pixels = 8;
  std::uint16_t min_goal_pixels = 40;
  std::uint16_t min_robot_pixels = 30;
  // Expected properties: aspect ratios Q8 (256 = 1.0), densities Q8.
  std::uint16_t ball_aspect_q8 = 256;
  std::uint16_t ball_density_q8 = 201;        // pi / 4 of the bounding box
  std::uint16_t beacon_aspect_q8 = 512;       // 2.0 (the paper's example)
  std::uint16_t beacon_density_q8 = 217;      // 0.85
  // A goal is a box open at the front: 320 mm high, 840 mm wide seen from the front or the back
  // (0.38) and 320 mm deep from the side (1.0); any aspect in between conforms.
  std::uint16_t goal_aspect_min_q8 = 97;
  std::uint16_t goal_aspect_max_q8 = 256;
  std::uint16_t goal_density_q8 = 154;        // 0.6
  // Of a goal whose top edge is in view, at least this share of the least a goal can cover as far
  // away as its top allows must be seen (Q8, at most 256): 0.2. In the lab scenario's 2,400 test
  // frames, goals seen with their top and another edge open showed 0.28 and more, a beacon's band
  // whose partner a robot hid 0.11.
  std::uint16_t goal_min_seen_q8 = 51;
  std::uint16_t robot_density_q8 = 102;       // 0.4
  std::uint16_t min_probability_q15 = 16384;  // 0.5
  // The horizon's uncertainty (the pose's error), Q4 pixels: objects on the floor must not lie
  // more than this above the horizon, beacons must reach above it by at least minus this, and
  // where the horizon crosses a goal or a robot is judged to within this.
  std::int32_t horizon_margin_q4 = 8 * 16;
  // The object types the robot's world contains (object_type_bit of each; the bits above
  // kObjectTypeCount are ignored): a type not in the world model is never reported. The field
  // has them all; the paper's section IV setting outside the field (host_sim's corridors) has no
  // goals, but boxes of the goals' colours, which a goal seen from its side cannot be told from
  // (docs/evaluation.md, "Objects: the corridors"). As LineParams::enabled, host_sim sets it
  // from the world file.
  std::uint16_t types = kAllObjectTypes;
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

// labels (optional): the frame's label image, for what lies under a goal candidate - a goal stands
// on the carpet, a beacon's band on its white pole (the band's other colour may be out of view).
void recognise_objects(const RegionList& regions, std::int32_t width, std::int32_t height,
                       const CameraFrame& cam, const Horizon& horizon, const ObjectParams& params,
                       ObjectList& out, const LabelImage* labels = nullptr);

}  // namespace aibo::vision

#endif
