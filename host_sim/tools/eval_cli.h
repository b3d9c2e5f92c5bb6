// Registers `aibo-sim eval` (accuracy against the simulator's ground truth, eval_core.h) and
// `aibo-sim demo` (the main job's pictures and summary, demo_main.h) with the aibo-sim command
// line, so that aibo_sim_main.cpp needs only a registration and a dispatch line.
#ifndef AIBO_HOST_SIM_TOOLS_EVAL_CLI_H
#define AIBO_HOST_SIM_TOOLS_EVAL_CLI_H

#include <CLI/CLI.hpp>

#include <memory>
#include <string>

namespace aibo::eval {

struct EvalCommandState;

struct EvalCommands {
  CLI::App* eval = nullptr;
  CLI::App* demo = nullptr;
  std::shared_ptr<EvalCommandState> state;
  bool parsed() const { return (eval != nullptr && eval->parsed()) || (demo != nullptr && demo->parsed()); }
  // Runs the parsed command; 0 on success, non-zero with one line on stderr otherwise.
  int run() const;
};

EvalCommands add_eval_commands(CLI::App& app, const std::string& default_scenario_dir);

}  // namespace aibo::eval

#endif
