// The budget's simulator sequences (issue 5: standing, walking, lab and corridor scenarios),
// shared by the budget workload under qemu (sim_workload.cpp) and the host microbenchmarks
// (bench/budget/bench_sim_stages.cpp), so both measure the same frames.
//
// make_sim_sequence(): host_sim's simulator core (docs/simulator.md) loads a shipped scenario,
// trains the DefaultCube from the ground truth exactly as the simulated robot's firmware gets it
// (host_sim/src/firmware_cube.cpp, train_cube_for_world), steps the simulator and renders every
// 4th camera frame from 0.6 s on until n are kept. Motions (deterministic: same scenario and
// seed, same frames on every target):
//  - standing: the robot stands at the world's start pose and sweeps its head (pan +-40 deg,
//    tilt -20 deg);
//  - walking: host_sim's scripted_motion() (walk forward at 180 mm/s turning slowly, head sweeping
//    and looking down now and then).
// The pose of a frame is the robot's head angles, body level (what the simulated robot's firmware
// passes, firmware/behaviour/vision_consumer.cpp, robot_config.h); sim_vision_params() are the ball chaser's.
//
// A recording (write/read_sim_recording) holds the cube and the frames as raw bytes in the
// writing build's byte order: it is read back by the same build.
#ifndef AIBO_TESTS_BUDGET_SIM_SEQUENCE_H
#define AIBO_TESTS_BUDGET_SIM_SEQUENCE_H

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "firmware/vision/vision_frame.h"

namespace aibo::budget_test {

// One frame of a sequence: the rendered OPEN-R buffer and the pose the robot's sensors report.
struct SimFrame {
  std::vector<std::uint8_t> openr;
  aibo::vision::CameraPose pose;
};

struct SimSequenceSpec {
  const char* name;      // report and benchmark name
  const char* scenario;  // host_sim scenario
  bool walking;
};

// The sequences of the budget run (tests/budget/CMakeLists.txt) and the benchmarks.
inline constexpr std::array<SimSequenceSpec, 3> kSimSequences{{
    {"lab-standing", "lab", false},
    {"lab-walking", "lab", true},
    {"corridor-plain-walking", "corridor-plain", true},
}};
inline constexpr int kSimFrames = 5;          // frames a sequence
inline constexpr std::uint64_t kSimSeed = 1;  // simulator and training seed

// The simulated robot's VisionParams (firmware/behaviour/vision_consumer.cpp, robot_config.h).
aibo::vision::VisionParams sim_vision_params();

// Loads `scenario` (a shipped scenario name or a world file path), trains *cube and renders n
// frames into *frames. False with *err on failure; *views = the training views used.
bool make_sim_sequence(const std::string& scenario, bool walking, std::uint64_t seed, int n,
                       aibo::vision::DefaultCube* cube, std::vector<SimFrame>* frames,
                       std::string* err, int* views);

bool write_sim_recording(const std::string& path, const aibo::vision::DefaultCube& cube,
                         const std::vector<SimFrame>& frames);
bool read_sim_recording(const std::string& path, aibo::vision::DefaultCube* cube,
                        std::vector<SimFrame>* frames);

}  // namespace aibo::budget_test

#endif
