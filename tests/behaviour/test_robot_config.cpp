// The robot/field configuration (firmware/behaviour/robot_config.h) against its sources: the
// simulated robot's standing height and the field objects of every shipped scenario's world file.
#include "firmware/behaviour/robot_config.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "host_sim/camera.h"
#include "host_sim/world.h"
#include "host_sim/world_file.h"

namespace aibo::behaviour {
namespace {

TEST(RobotConfig, BodyHeightIsTheSimulatedRobots) {
  EXPECT_EQ(kSimLabConfig.body_height_mm, std::lround(sim::BodyPose{}.height_mm));
}

TEST(RobotConfig, ObjectSizesAreTheWorldFiles) {
  for (const char* name : {"lab", "corridor-carpet", "corridor-plain"}) {
    sim::World w;
    std::string err;
    ASSERT_TRUE(sim::load_world_file(sim::scenario_path(AIBO_SIM_SCENARIO_DIR, name), &w, &err))
        << err;
    int balls = 0, beacons = 0, goals = 0;
    std::map<int, double> goal_top_mm;
    for (const sim::Primitive& p : w.primitives) {
      const sim::Object& o = w.objects[static_cast<std::size_t>(p.object)];
      if (o.kind == sim::ObjectKind::kBall) {
        ++balls;
        EXPECT_EQ(std::lround(2 * p.radius_mm), kSimLabConfig.ball_diameter_mm) << name;
      }
      if (o.kind == sim::ObjectKind::kGoal) {
        ++goals;
        // A goal stands on the floor; its highest part is the roof on top of its walls.
        goal_top_mm[p.object] = std::max(goal_top_mm[p.object], p.z_mm + p.sz_mm);
      }
      if (o.kind == sim::ObjectKind::kBeacon) {
        double lo = 1e9, hi = -1e9;
        for (const sim::Band& b : p.bands) {
          const sim::Label l = w.materials[static_cast<std::size_t>(b.material)].label;
          if (l == sim::Label::kPink || l == sim::Label::kYellow || l == sim::Label::kBlue) {
            lo = std::min(lo, b.z0_mm);
            hi = std::max(hi, b.z1_mm);
          }
        }
        ++beacons;
        EXPECT_EQ(std::lround(hi - lo), kSimLabConfig.beacon_height_mm) << name;
      }
    }
    for (const auto& [object, top_mm] : goal_top_mm)
      EXPECT_EQ(std::lround(top_mm), kSimLabConfig.goal_height_mm) << name << " goal " << object;
    EXPECT_GE(balls, 1) << name;
    EXPECT_GE(beacons, 1) << name;
    if (std::string(name) == "lab") {
      EXPECT_GE(goals, 1);
    }
  }
}

TEST(RobotConfig, ApplyWritesTheVisionParameters) {
  vision::VisionParams p;
  ASSERT_TRUE(apply_config(kSimLabConfig, &p));
  EXPECT_EQ(p.camera.body_height_dmm, 950);
  EXPECT_EQ(p.objects.ball_diameter_mm, 84);
  EXPECT_FALSE(apply_config(kSimLabConfig, nullptr));
}

}  // namespace
}  // namespace aibo::behaviour
