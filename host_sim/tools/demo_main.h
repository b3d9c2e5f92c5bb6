// `aibo-sim demo`: the project's main job (tools/run-main). Trains a cube from rendered labelled
// frames of a scenario (as `aibo-sim eval` does), runs a few frames through the firmware pipeline
// and writes, per frame, one PNG with the five panels of the paper's figures 2-6 side by side
// (original, segmented, regions, recognised objects, lines) plus summary.md / summary.json:
// accuracy against the ground truth and the host wall time of every stage (std::chrono).
#ifndef AIBO_HOST_SIM_TOOLS_DEMO_MAIN_H
#define AIBO_HOST_SIM_TOOLS_DEMO_MAIN_H

#include <cstdint>
#include <string>
#include <vector>

namespace aibo::eval {

struct DemoConfig {
  std::string scenario = "lab";
  std::string scenario_dir;
  std::string out_dir;
  int frames = 4;         // standing frames shown (plus one walking frame)
  int train_frames = 25;
  std::uint64_t seed = 1;
  int scale = 2;          // panel magnification in the PNGs
  int repeats = 20;       // timing repetitions per frame and stage
};

// Returns 0 on success; writes the files it made to *written. On failure a one-line reason.
int run_demo(const DemoConfig& cfg, std::vector<std::string>* written, std::string* err);

}  // namespace aibo::eval

#endif
