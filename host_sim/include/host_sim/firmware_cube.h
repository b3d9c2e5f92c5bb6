// The colour cube the simulated robot's firmware uses, trained off-board as the paper's baseline
// is (III-A): labelled pixels -> train_grid (firmware/vision/cube_training.h) -> DefaultCube. The
// labels come from the simulator's ground truth instead of a person with a paint tool.
//
// Views: for every colour-coded object of the world (beacons, goals, ball, robots) the robot is
// placed in front of it (between it and the field centre), facing it, with the head aimed at its
// middle; the ball gets a second, close view looking down; plus the world's start view. Every
// pixel of every view (the tag row excluded) is a sample, unknown included (it teaches "no
// colour"). Deterministic: same world and seed, same cube on every target.
// Memory: the 2.3 MB training workspace and the frames are on the heap (host code).
#ifndef AIBO_HOST_SIM_FIRMWARE_CUBE_H
#define AIBO_HOST_SIM_FIRMWARE_CUBE_H

#include <cstddef>
#include <cstdint>

#include "firmware/vision/colour_cube.h"
#include "firmware/vision/cube_training.h"
#include "host_sim/world.h"

namespace aibo::sim {

struct CubeTrainingReport {
  int views = 0;
  std::size_t samples = 0;
  std::uint32_t labelled_cells = 0;
  vision::TrainStatus status = vision::TrainStatus::kNoSamples;
};

// lux > 0 trains under that illuminance at the world's reference point (else the world's own).
vision::TrainStatus train_cube_for_world(const World& world, std::uint64_t seed, double lux,
                                         vision::DefaultCube* cube, CubeTrainingReport* report);

}  // namespace aibo::sim

#endif
