// `aibo-sim run`: a closed-loop run of a scenario for a given simulated time. The firmware (the
// ball chaser or the brightness seeker) drives the simulated robot through the OPEN-R binding and
// its shim (host_sim/firmware_link.h); `--consumer script` keeps the scripted motion without
// firmware. Prints a summary (frames, commands applied, digest, final pose, ball distance);
// --out DIR writes truth.jsonl and, with --every N, every Nth frame's PNG, label PNG and raw
// OPEN-R layer. Bad input exits non-zero with one line on stderr.
#ifndef AIBO_HOST_SIM_TOOLS_RUN_CLOSED_LOOP_H
#define AIBO_HOST_SIM_TOOLS_RUN_CLOSED_LOOP_H

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

namespace aibo::sim::tools {

struct RunOptions {
  std::string scenario = "lab";
  std::string scenario_dir;
  double seconds = 10;
  std::uint64_t seed = 1;
  double lux = 0;
  std::string consumer = "ball";  // ball, brightness or script
  std::string pose;               // x_mm,y_mm,yaw_deg (default: the world's start)
  std::string out;
  int every = 0;
};

// Adds the `run` subcommand to `app` (options bound to *o); scenario_dir is its default folder.
CLI::App* add_run_command(CLI::App* app, RunOptions* o, const std::string& scenario_dir);
int run_command(const RunOptions& o);

}  // namespace aibo::sim::tools

#endif
