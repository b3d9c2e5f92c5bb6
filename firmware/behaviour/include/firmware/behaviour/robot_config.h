// The robot and field the firmware's geometry assumes: the body's height above the floor and the
// known sizes the vision pipeline turns into distances (paper III-B: "distance ... from the known
// object sizes"). One place, named constants with their sources, instead of literals at the call
// sites. The head chain (neck and camera offsets) and the camera intrinsics are ers7-target.md's
// figures and stay the defaults of vision::CameraModel; they are not repeated here.
//
// Sources:
//  - Body height: ers7-target.md gives none. 95 mm is the simulated ERS-7's standing height
//    (host_sim BodyPose::height_mm, "our estimate"); vision::CameraModel's own default of 130 mm
//    is an unsourced placeholder. To be replaced by the motion module's standing posture.
//  - Field objects: the simulator's world files (host_sim/scenarios/*.json, the paper's
//    four-legged-league field): ball radius_mm 42 (all three scenarios), beacons with two 100 mm
//    colour bands above a 200 mm white base, goals height_mm 300 (lab) under the
//    simulator's 20 mm roof (host_sim/src/world.cpp add_goal): 320 mm to the top. tests/behaviour checks
//    these constants against the shipped scenarios, so a world-file change cannot go unnoticed.
// Units: mm. Memory: none.
#ifndef AIBO_FIRMWARE_BEHAVIOUR_ROBOT_CONFIG_H
#define AIBO_FIRMWARE_BEHAVIOUR_ROBOT_CONFIG_H

#include <cstdint>

#include "firmware/vision/vision_frame.h"

namespace aibo::behaviour {

inline constexpr std::int32_t kSimErs7BodyHeightMm = 95;
inline constexpr std::int32_t kLabBallDiameterMm = 84;        // 2 x radius_mm 42
inline constexpr std::int32_t kLabBeaconColourHeightMm = 200;  // 2 bands x 100 mm
inline constexpr std::int32_t kLabGoalHeightMm = 320;  // 300 mm walls + 20 mm roof

struct RobotFieldConfig {
  std::int32_t body_height_mm;
  std::int32_t ball_diameter_mm;
  std::int32_t beacon_height_mm;  // both colour bands, what the beacon detector measures
  std::int32_t goal_height_mm;
};

// The simulated ERS-7 on the simulator's legged-league field.
inline constexpr RobotFieldConfig kSimLabConfig{kSimErs7BodyHeightMm, kLabBallDiameterMm,
                                                kLabBeaconColourHeightMm, kLabGoalHeightMm};

// Writes the configuration into the vision parameters (body height in the camera model's 1/10 mm).
// Heights up to 1 m and sizes up to 10 m are accepted; false (params untouched) beyond, or for a
// non-positive value.
constexpr bool apply_config(const RobotFieldConfig& c, vision::VisionParams* params) {
  constexpr std::int32_t kMaxHeightMm = 1000;   // an ERS-7 is about 30 cm tall
  constexpr std::int32_t kMaxSizeMm = 10000;    // larger than any field object
  const bool ok = params != nullptr && c.body_height_mm > 0 && c.body_height_mm <= kMaxHeightMm &&
                  c.ball_diameter_mm > 0 && c.ball_diameter_mm <= kMaxSizeMm &&
                  c.beacon_height_mm > 0 && c.beacon_height_mm <= kMaxSizeMm &&
                  c.goal_height_mm > 0 && c.goal_height_mm <= kMaxSizeMm;
  if (!ok) return false;
  params->camera.body_height_dmm = c.body_height_mm * 10;
  params->objects.ball_diameter_mm = c.ball_diameter_mm;
  params->objects.beacon_height_mm = c.beacon_height_mm;
  params->objects.goal_height_mm = c.goal_height_mm;
  return true;
}

}  // namespace aibo::behaviour

#endif
