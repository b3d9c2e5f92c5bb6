// Frames per second of the renderer: one 208x160 frame in the OPEN-R layout plus ground truth.
// Run: bench_host_sim --benchmark_filter=Lab (items_per_second = frames/s, single thread).
#include <benchmark/benchmark.h>

#include <vector>

#include "hal/openr_image_layout.h"
#include "host_sim/det_math.h"
#include "host_sim/renderer.h"
#include "host_sim/world_file.h"

namespace {

using namespace aibo::sim;

void render_loop(benchmark::State& state, const char* scenario, double x, double y, double yaw_deg,
                 double tilt_deg, bool truth, double pan_rate) {
  World w;
  std::string err;
  if (!load_world_file(scenario_path(AIBO_SIM_SCENARIO_DIR, scenario), &w, &err)) {
    state.SkipWithError(err.c_str());
    return;
  }
  Renderer r(w);
  std::vector<std::uint8_t> frame(aibo::hal::openr::kFrameBytes);
  GroundTruth t;
  RenderInput in;
  in.body.x_mm = x;
  in.body.y_mm = y;
  in.body.yaw_rad = dm::deg_to_rad(yaw_deg);
  in.head.tilt_rad = dm::deg_to_rad(tilt_deg);
  in.head_rate.pan_rad = pan_rate;
  std::uint32_t n = 0;
  for (auto _ : state) {
    in.frame_counter = n++;
    // Sweep the pan so the views differ frame to frame, as on a moving robot.
    in.head.pan_rad = dm::deg_to_rad(static_cast<double>(n % 60) - 30.0);
    r.render(in, frame.data(), truth ? &t : nullptr);
    benchmark::DoNotOptimize(frame.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

void BM_LabWithTruth(benchmark::State& s) { render_loop(s, "lab", 1100, -350, 15, -14, true, 0.0); }
void BM_LabWithTruthMotionBlur(benchmark::State& s) { render_loop(s, "lab", 1100, -350, 15, -14, true, 2.0); }
void BM_LabFrameOnly(benchmark::State& s) { render_loop(s, "lab", 1100, -350, 15, -14, false, 0.0); }
void BM_CorridorPlainWithTruth(benchmark::State& s) { render_loop(s, "corridor-plain", -3000, 0, 0, -8, true, 0.0); }
void BM_CorridorCarpetWithTruth(benchmark::State& s) { render_loop(s, "corridor-carpet", -2500, 0, 0, -12, true, 0.0); }

BENCHMARK(BM_LabWithTruth)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LabWithTruthMotionBlur)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LabFrameOnly)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CorridorPlainWithTruth)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CorridorCarpetWithTruth)->Unit(benchmark::kMillisecond);

}  // namespace
