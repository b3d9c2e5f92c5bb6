// Host microbenchmarks of the firmware pipeline on the recorded simulator sequences of the budget
// (issue 5: "one benchmark per firmware stage on recorded simulator frames, with JSON output"):
// lab standing, lab walking and corridor-plain walking, 5 frames each, rendered and with the cube
// trained from the ground truth by the same code as the budget workload under qemu
// (tests/budget/workload/sim_sequence.h), before the first benchmark of the sequence runs.
//
// Benchmarks BM_Sim/<sequence>/<stage>, stage = segmentation_runs (the fused segment_and_encode
// pass), regions, pose, objects, lines, frame (the whole process_frame()); the frames in turn,
// one stage call per iteration (items = frames). Counters: runs_per_frame, regions_per_frame,
// frames. JSON: bench_budget --benchmark_filter=BM_Sim --benchmark_format=json (docs/budget.md).
// Host times are indicative only; the budget is the counts under qemu.
#include <benchmark/benchmark.h>

#include <array>
#include <memory>
#include <string>

#include "bench_stages.h"
#include "sim_sequence.h"

namespace {

namespace bb = aibo::bench_budget;
namespace bt = aibo::budget_test;

bb::StageData& sim_data(std::size_t seq) {
  static std::array<std::unique_ptr<bb::StageData>, bt::kSimSequences.size()> cache;
  if (!cache[seq]) {
    auto d = std::make_unique<bb::StageData>();
    const bt::SimSequenceSpec& spec = bt::kSimSequences[seq];
    std::vector<bt::SimFrame> frames;
    std::string err;
    int views = 0;
    d->params = bt::sim_vision_params();
    d->ok = bt::make_sim_sequence(spec.scenario, spec.walking, bt::kSimSeed, bt::kSimFrames,
                                  d->cube.get(), &frames, &err, &views);
    d->label = std::string("simulator ") + spec.name + (d->ok ? "" : ": " + err);
    for (auto& f : frames) d->ok = bb::add_frame(*d, std::move(f.openr), f.pose) && d->ok;
    cache[seq] = std::move(d);
  }
  return *cache[seq];
}

struct StageName {
  bb::Stage stage;
  const char* name;
};
constexpr std::array<StageName, 6> kStages{{
    {bb::Stage::kSegmentationRuns, "segmentation_runs"},
    {bb::Stage::kRegions, "regions"},
    {bb::Stage::kPose, "pose"},
    {bb::Stage::kObjects, "objects"},
    {bb::Stage::kLines, "lines"},
    {bb::Stage::kFrame, "frame"},
}};

const bool g_registered = [] {
  for (std::size_t q = 0; q < bt::kSimSequences.size(); ++q) {
    for (const StageName& s : kStages) {
      const std::string name =
          std::string("BM_Sim/") + bt::kSimSequences[q].name + "/" + s.name;
      const bb::Stage stage = s.stage;
      benchmark::RegisterBenchmark(name.c_str(), [q, stage](benchmark::State& st) {
        bb::run_stage(st, sim_data(q), stage);
      });
    }
  }
  return true;
}();

}  // namespace
