// Host microbenchmarks of the firmware pipeline (firmware/vision), one per stage of
// process_frame(), on the same frames and the same cube as the budget run under qemu: the five
// real ERS-7 frames through 7general.tm imported into the DefaultCube (synthetic frames and table
// without ../shared). Host times say little about the robot; the counts under qemu
// (tests/budget, docs/budget.md) are the budget. Part of bench_budget (JSON:
// --benchmark_format=json).
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "bench_frames.h"
#include "firmware/vision/segmentation.h"
#include "firmware/vision/vision_frame.h"
#include "hal/openr_image_layout.h"
#include "vision_setup.h"

namespace {

namespace bt = aibo::budget_test;
namespace vision = aibo::vision;
namespace openr = aibo::hal::openr;

// One frame's inputs and the output of every stage, so each stage's benchmark reads the state the
// stage before it leaves (form_regions re-initialises the union-find, so it can be repeated).
struct FrameState {
  std::vector<std::uint8_t> camera;  // OPEN-R buffer
  vision::YCbCrFrame view{};
  std::unique_ptr<vision::VisionWorkspace> ws = std::make_unique<vision::VisionWorkspace>();
  std::unique_ptr<vision::FrameResult> out = std::make_unique<vision::FrameResult>();
  vision::CameraFrame cam{};
};

struct VisionData {
  std::string source;
  std::unique_ptr<vision::DefaultCube> cube = std::make_unique<vision::DefaultCube>();
  vision::VisionParams params{};
  std::vector<FrameState> frames;
  bool ok = false;
};

VisionData& vision_data() {
  static VisionData v = [] {
    VisionData d;
    const auto data = aibo::bench_budget::load_bench_data(aibo::bench_budget::shared_real_dir());
    d.source = data.source;
    d.ok = bt::import_cube(bt::tmap_file_from_cells(data.table), bt::kTekkotsuCol, *d.cube) ==
           vision::TmapStatus::kOk;
    for (const auto& f : data.frames) {
      FrameState s;
      s.camera = bt::to_openr(f);
      d.ok = d.ok && vision::openr_frame_view(s.camera.data(), s.camera.size(),
                                              openr::kDataTypeYCrCbHpf, openr::kWidth,
                                              openr::kHeight, &s.view) == vision::FrameStatus::kOk;
      d.ok = d.ok && vision::process_frame(s.camera.data(), s.camera.size(),
                                           openr::kDataTypeYCrCbHpf, openr::kWidth,
                                           openr::kHeight, bt::kBudgetPose, *d.cube, d.params,
                                           *s.ws, *s.out) == vision::FrameStatus::kOk;
      s.cam = vision::camera_frame(bt::kBudgetPose, d.params.camera);
      d.frames.push_back(std::move(s));
    }
    return d;
  }();
  return v;
}

template <typename Fn>
void run_stage(benchmark::State& st, Fn&& fn) {
  VisionData& d = vision_data();
  if (!d.ok) {
    st.SkipWithError("frame or cube set-up failed");
    return;
  }
  std::size_t i = 0;
  for (auto _ : st) {
    fn(d, d.frames[i++ % d.frames.size()]);
    benchmark::ClobberMemory();
  }
  double runs = 0, regions = 0;
  for (const auto& f : d.frames) {
    runs += f.out->run_count;
    regions += f.out->region_count;
  }
  st.counters["runs_per_frame"] = runs / static_cast<double>(d.frames.size());
  st.counters["regions_per_frame"] = regions / static_cast<double>(d.frames.size());
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations()));
  st.SetLabel(d.source + " frames, DefaultCube");
}

// segment_frame(): the lookup alone (the pipeline fuses it with the run encoder).
void BM_VisionSegmentation(benchmark::State& st) {
  run_stage(st, [](VisionData& d, FrameState& f) {
    vision::segment_frame(f.view, *d.cube, f.ws->labels);
  });
}
BENCHMARK(BM_VisionSegmentation);

// encode_runs() on the labelled frame (the runs stage of the budget).
void BM_VisionRuns(benchmark::State& st) {
  run_stage(st, [](VisionData& d, FrameState& f) {
    vision::encode_runs(f.ws->labels, d.params.run_mask, f.ws->runs);
  });
}
BENCHMARK(BM_VisionRuns);

// segment_and_encode(): the fused pass process_frame() runs (segmentation + runs).
void BM_VisionSegmentAndEncode(benchmark::State& st) {
  run_stage(st, [](VisionData& d, FrameState& f) {
    vision::segment_and_encode(f.view, *d.cube, d.params.run_mask, f.ws->labels, f.ws->runs);
  });
}
BENCHMARK(BM_VisionSegmentAndEncode);

void BM_VisionRegions(benchmark::State& st) {
  run_stage(st, [](VisionData& d, FrameState& f) {
    benchmark::DoNotOptimize(vision::form_regions(f.ws->runs, d.params.merge_gap_px, f.ws->regions));
  });
}
BENCHMARK(BM_VisionRegions);

void BM_VisionPose(benchmark::State& st) {
  run_stage(st, [](VisionData& d, FrameState& f) {
    f.cam = vision::camera_frame(bt::kBudgetPose, d.params.camera);
    f.out->horizon = vision::compute_horizon(f.cam, openr::kWidth);
  });
}
BENCHMARK(BM_VisionPose);

void BM_VisionObjects(benchmark::State& st) {
  run_stage(st, [](VisionData& d, FrameState& f) {
    vision::recognise_objects(f.ws->regions, openr::kWidth, openr::kHeight, f.cam, f.out->horizon,
                              d.params.objects, f.out->objects);
  });
}
BENCHMARK(BM_VisionObjects);

void BM_VisionLines(benchmark::State& st) {
  run_stage(st, [](VisionData& d, FrameState& f) {
    benchmark::DoNotOptimize(
        vision::detect_lines(f.ws->labels, f.cam, f.out->horizon, d.params.lines, f.out->lines));
  });
}
BENCHMARK(BM_VisionLines);

// The whole-frame call, as the robot runs it.
void BM_VisionFrame(benchmark::State& st) {
  run_stage(st, [](VisionData& d, FrameState& f) {
    benchmark::DoNotOptimize(vision::process_frame(
        f.camera.data(), f.camera.size(), openr::kDataTypeYCrCbHpf, openr::kWidth,
        openr::kHeight, bt::kBudgetPose, *d.cube, d.params, *f.ws, *f.out));
  });
}
BENCHMARK(BM_VisionFrame);

}  // namespace
