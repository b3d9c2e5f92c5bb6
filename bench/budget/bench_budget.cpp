// Host microbenchmarks of the budget stages (docs/budget.md): the CMVision-style reference
// kernels on the five real ERS-7 frames (synthetic frames without ../shared). Host times say
// little about the robot; the counts under qemu (tests/budget) are the budget. JSON output:
//   bench_budget --benchmark_format=json
// The firmware pipeline's stages: bench_vision_stages.cpp, in the same binary.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <memory>

#include "bench_frames.h"
#include "budget_ref/cmvision_ref.h"

namespace {

namespace ref = aibo::budget_ref;
namespace bt = aibo::budget_test;

struct State {
  aibo::bench_budget::BenchData data;
  std::vector<std::vector<std::uint8_t>> camera;       // OPEN-R buffers
  std::vector<std::vector<std::uint8_t>> labels;       // segmented frames
  std::unique_ptr<ref::RunList> runs = std::make_unique<ref::RunList>();
  std::unique_ptr<ref::RegionList> regions = std::make_unique<ref::RegionList>();
};

State& state_data() {
  static State s = [] {
    State st;
    st.data = aibo::bench_budget::load_bench_data(aibo::bench_budget::shared_real_dir());
    for (const auto& f : st.data.frames) {
      st.camera.push_back(bt::to_openr(f));
      st.labels.emplace_back(bt::kPlaneBytes);
    }
    return st;
  }();
  return s;
}

ref::FrameBands bands(const std::vector<std::uint8_t>& cam) {
  return ref::FrameBands{cam.data(), cam.data() + 2 * bt::kWidth, cam.data() + bt::kWidth,
                         bt::kWidth, bt::kHeight, 6 * bt::kWidth};
}

void label_all(State& s) {
  for (std::size_t i = 0; i < s.camera.size(); ++i) {
    ref::segment(bands(s.camera[i]), s.data.table.data(), s.labels[i].data());
  }
}

void BM_RefSegmentation(benchmark::State& st) {
  State& s = state_data();
  std::size_t i = 0;
  for (auto _ : st) {
    const std::size_t k = i++ % s.camera.size();
    benchmark::DoNotOptimize(ref::segment(bands(s.camera[k]), s.data.table.data(), s.labels[k].data()));
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations()) * bt::kPlaneBytes);
  st.SetLabel(s.data.source + " frames");
}
BENCHMARK(BM_RefSegmentation);

void BM_RefRuns(benchmark::State& st) {
  State& s = state_data();
  label_all(s);
  std::size_t i = 0;
  for (auto _ : st) {
    const std::size_t k = i++ % s.labels.size();
    benchmark::DoNotOptimize(ref::encode_runs(s.labels[k].data(), bt::kWidth, bt::kHeight, *s.runs));
    benchmark::ClobberMemory();
  }
  st.counters["runs"] = s.runs->count;
  st.SetLabel(s.data.source + " frames");
}
BENCHMARK(BM_RefRuns);

void BM_RefRegions(benchmark::State& st) {
  State& s = state_data();
  label_all(s);
  std::size_t i = 0;
  for (auto _ : st) {
    st.PauseTiming();
    const std::size_t k = i++ % s.labels.size();
    ref::encode_runs(s.labels[k].data(), bt::kWidth, bt::kHeight, *s.runs);
    st.ResumeTiming();
    ref::connect_runs(*s.runs);
    benchmark::DoNotOptimize(ref::extract_regions(*s.runs, *s.regions));
    benchmark::ClobberMemory();
  }
  st.counters["regions"] = s.regions->count;
  st.SetLabel(s.data.source + " frames");
}
BENCHMARK(BM_RefRegions);

void BM_RefPipeline(benchmark::State& st) {
  State& s = state_data();
  std::size_t i = 0;
  for (auto _ : st) {
    const std::size_t k = i++ % s.camera.size();
    ref::segment(bands(s.camera[k]), s.data.table.data(), s.labels[k].data());
    ref::encode_runs(s.labels[k].data(), bt::kWidth, bt::kHeight, *s.runs);
    ref::connect_runs(*s.runs);
    benchmark::DoNotOptimize(ref::extract_regions(*s.runs, *s.regions));
    benchmark::ClobberMemory();
  }
  st.SetLabel(s.data.source + " frames");
}
BENCHMARK(BM_RefPipeline);

}  // namespace
