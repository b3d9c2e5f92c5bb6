// Host microbenchmarks of the firmware pipeline (firmware/vision), one per stage of
// process_frame(), on the same frames and the same cube as the budget run under qemu: the five
// real ERS-7 frames through 7general.tm imported into the DefaultCube (synthetic frames and table
// without ../shared). Host times say little about the robot; the counts under qemu
// (tests/budget, docs/budget.md) are the budget. Part of bench_budget (JSON:
// --benchmark_format=json). The same stages on the simulator sequences: bench_sim_stages.cpp.
#include <benchmark/benchmark.h>

#include "bench_frames.h"
#include "bench_stages.h"
#include "vision_setup.h"

namespace {

namespace bb = aibo::bench_budget;
namespace bt = aibo::budget_test;

bb::StageData& vision_data() {
  static bb::StageData v = [] {
    bb::StageData d;
    const auto data = bb::load_bench_data(bb::shared_real_dir());
    d.label = data.source + " frames, DefaultCube";
    d.ok = bt::import_cube(bt::tmap_file_from_cells(data.table), bt::kTekkotsuCol, *d.cube) ==
           aibo::vision::TmapStatus::kOk;
    for (const auto& f : data.frames) {
      d.ok = bb::add_frame(d, bt::to_openr(f), bt::kBudgetPose) && d.ok;
    }
    return d;
  }();
  return v;
}

void BM_VisionSegmentation(benchmark::State& st) {
  bb::run_stage(st, vision_data(), bb::Stage::kSegmentation);
}
BENCHMARK(BM_VisionSegmentation);

void BM_VisionRuns(benchmark::State& st) { bb::run_stage(st, vision_data(), bb::Stage::kRuns); }
BENCHMARK(BM_VisionRuns);

void BM_VisionSegmentAndEncode(benchmark::State& st) {
  bb::run_stage(st, vision_data(), bb::Stage::kSegmentationRuns);
}
BENCHMARK(BM_VisionSegmentAndEncode);

void BM_VisionRegions(benchmark::State& st) {
  bb::run_stage(st, vision_data(), bb::Stage::kRegions);
}
BENCHMARK(BM_VisionRegions);

void BM_VisionPose(benchmark::State& st) { bb::run_stage(st, vision_data(), bb::Stage::kPose); }
BENCHMARK(BM_VisionPose);

void BM_VisionObjects(benchmark::State& st) {
  bb::run_stage(st, vision_data(), bb::Stage::kObjects);
}
BENCHMARK(BM_VisionObjects);

void BM_VisionLines(benchmark::State& st) { bb::run_stage(st, vision_data(), bb::Stage::kLines); }
BENCHMARK(BM_VisionLines);

void BM_VisionFrame(benchmark::State& st) { bb::run_stage(st, vision_data(), bb::Stage::kFrame); }
BENCHMARK(BM_VisionFrame);

}  // namespace
