#include "eval_cli.h"

#include <cstdio>

#include "demo_main.h"
#include "eval_core.h"

namespace aibo::eval {

struct EvalCommandState {
  EvalConfig eval;
  std::string space = "lab";
  bool json = false;
  DemoConfig demo;
};

namespace {

int fail(const std::string& why) {
  std::fprintf(stderr, "aibo-sim: %s\n", why.c_str());
  return 1;
}

}  // namespace

EvalCommands add_eval_commands(CLI::App& app, const std::string& default_scenario_dir) {
  EvalCommands c;
  c.state = std::make_shared<EvalCommandState>();
  EvalCommandState& s = *c.state;
  s.eval.scenario_dir = default_scenario_dir;
  s.demo.scenario_dir = default_scenario_dir;

  c.eval = app.add_subcommand("eval", "accuracy of the vision pipeline against the ground truth");
  c.eval->add_option("--scenario", s.eval.scenario, "lab, corridor-plain, corridor-carpet or a world file")
      ->capture_default_str();
  c.eval->add_option("--scenario-dir", s.eval.scenario_dir, "folder of the shipped scenarios")
      ->capture_default_str();
  c.eval->add_option("--train-frames", s.eval.train_frames, "labelled frames the cube is trained on")
      ->check(CLI::Range(1, 500))->capture_default_str();
  c.eval->add_option("--test-frames", s.eval.test_frames, "held-out standing frames")
      ->check(CLI::Range(1, 5000))->capture_default_str();
  c.eval->add_option("--walk-frames", s.eval.walk_frames, "held-out walking frames")
      ->check(CLI::Range(1, 5000))->capture_default_str();
  c.eval->add_option("--seed", s.eval.seed, "seed of poses, light and noise")->capture_default_str();
  c.eval->add_option("--space", s.space, "training space of the cube used for objects and lines")
      ->check(CLI::IsMember({"lab", "ycbcr"}))->capture_default_str();
  c.eval->add_option("--lux", s.eval.lux, "centre illuminance (0: the world file's)")
      ->check(CLI::Range(0.0, 100000.0));
  c.eval->add_option("--train-spread", s.eval.train_spread, "relative light variation, training")
      ->check(CLI::Range(0.0, 0.9))->capture_default_str();
  c.eval->add_option("--test-spread", s.eval.test_spread, "relative light variation, test")
      ->check(CLI::Range(0.0, 0.9))->capture_default_str();
  c.eval->add_flag("--json", s.json, "print JSON instead of the table");

  c.demo = app.add_subcommand("demo", "the main job: pipeline pictures and summary of a scenario");
  c.demo->add_option("--scenario", s.demo.scenario, "lab, corridor-plain, corridor-carpet or a world file")
      ->capture_default_str();
  c.demo->add_option("--scenario-dir", s.demo.scenario_dir, "folder of the shipped scenarios")
      ->capture_default_str();
  c.demo->add_option("--out", s.demo.out_dir, "output folder (created)")->required();
  c.demo->add_option("--frames", s.demo.frames, "standing frames shown (plus one walking)")
      ->check(CLI::Range(1, 20))->capture_default_str();
  c.demo->add_option("--train-frames", s.demo.train_frames, "labelled frames the cube is trained on")
      ->check(CLI::Range(1, 500))->capture_default_str();
  c.demo->add_option("--seed", s.demo.seed, "seed of poses, light and noise")->capture_default_str();
  c.demo->add_option("--scale", s.demo.scale, "magnification of the pictures")
      ->check(CLI::Range(1, 4))->capture_default_str();
  c.demo->add_option("--repeats", s.demo.repeats, "timing repetitions per frame")
      ->check(CLI::Range(1, 10000))->capture_default_str();
  return c;
}

int EvalCommands::run() const {
  EvalCommandState& s = *state;
  std::string err;
  if (eval != nullptr && eval->parsed()) {
    s.eval.space = s.space == "ycbcr" ? vision::TrainSpace::kYCbCr : vision::TrainSpace::kLab;
    EvalReport r;
    if (!run_eval(s.eval, &r, &err)) return fail(err);
    if (s.json)
      std::fputs(report_json(r).c_str(), stdout);
    else
      print_report(r, stdout);
    return 0;
  }
  if (demo != nullptr && demo->parsed()) {
    std::vector<std::string> files;
    if (run_demo(s.demo, &files, &err) != 0) return fail(err);
    std::printf("aibo-sim demo: %zu files in %s:\n", files.size(), s.demo.out_dir.c_str());
    for (const std::string& f : files) std::printf("  %s\n", f.c_str());
    return 0;
  }
  return fail("no eval/demo command");
}

}  // namespace aibo::eval
