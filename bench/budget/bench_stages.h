// The per-stage benchmark machinery of bench_budget, shared by the benchmarks on the real/
// synthetic frames (bench_vision_stages.cpp) and on the recorded simulator sequences
// (bench_sim_stages.cpp): one frame's inputs and every stage's output, and one call of a stage
// of process_frame() on them. Each stage's benchmark reads the state the stage before it leaves
// (form_regions re-initialises the union-find, so it can be repeated).
#ifndef AIBO_BENCH_BUDGET_STAGES_H
#define AIBO_BENCH_BUDGET_STAGES_H

#include <benchmark/benchmark.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "firmware/vision/segmentation.h"
#include "firmware/vision/vision_frame.h"
#include "hal/openr_image_layout.h"

namespace aibo::bench_budget {

struct FrameState {
  std::vector<std::uint8_t> camera;  // OPEN-R buffer
  aibo::vision::CameraPose pose{};
  aibo::vision::YCbCrFrame view{};
  std::unique_ptr<aibo::vision::VisionWorkspace> ws =
      std::make_unique<aibo::vision::VisionWorkspace>();
  std::unique_ptr<aibo::vision::FrameResult> out = std::make_unique<aibo::vision::FrameResult>();
  aibo::vision::CameraFrame cam{};
};

struct StageData {
  std::string label;  // what the frames are
  std::unique_ptr<aibo::vision::DefaultCube> cube = std::make_unique<aibo::vision::DefaultCube>();
  aibo::vision::VisionParams params{};
  std::vector<FrameState> frames;
  bool ok = false;
};

// Adds one frame (OPEN-R buffer and pose) and runs the whole pipeline on it once, so every stage
// finds its input. False when the frame is rejected.
inline bool add_frame(StageData& d, std::vector<std::uint8_t> camera,
                      const aibo::vision::CameraPose& pose) {
  namespace openr = aibo::hal::openr;
  FrameState s;
  s.camera = std::move(camera);
  s.pose = pose;
  const bool ok =
      aibo::vision::openr_frame_view(s.camera.data(), s.camera.size(), openr::kDataTypeYCrCbHpf,
                                     openr::kWidth, openr::kHeight,
                                     &s.view) == aibo::vision::FrameStatus::kOk &&
      aibo::vision::process_frame(s.camera.data(), s.camera.size(), openr::kDataTypeYCrCbHpf,
                                  openr::kWidth, openr::kHeight, s.pose, *d.cube, d.params, *s.ws,
                                  *s.out) == aibo::vision::FrameStatus::kOk;
  s.cam = aibo::vision::camera_frame(s.pose, d.params.camera);
  d.frames.push_back(std::move(s));
  return ok;
}

enum class Stage {
  kSegmentation,      // segment_frame(): the lookup alone (the pipeline fuses it with the runs)
  kRuns,              // encode_runs() on the labelled frame
  kSegmentationRuns,  // segment_and_encode(): the fused pass process_frame() runs
  kRegions,
  kPose,
  kObjects,
  kLines,
  kFrame  // the whole process_frame() call, as the robot runs it
};

inline void run_stage_once(Stage stage, StageData& d, FrameState& f) {
  namespace vision = aibo::vision;
  namespace openr = aibo::hal::openr;
  switch (stage) {
    case Stage::kSegmentation:
      vision::segment_frame(f.view, *d.cube, f.ws->labels);
      break;
    case Stage::kRuns:
      vision::encode_runs(f.ws->labels, d.params.run_mask, f.ws->runs);
      break;
    case Stage::kSegmentationRuns:
      vision::segment_and_encode(f.view, *d.cube, d.params.run_mask, f.ws->labels, f.ws->runs);
      break;
    case Stage::kRegions:
      benchmark::DoNotOptimize(
          vision::form_regions(f.ws->runs, d.params.merge_gap_px, f.ws->regions));
      break;
    case Stage::kPose:
      f.cam = vision::camera_frame(f.pose, d.params.camera);
      f.out->horizon = vision::compute_horizon(f.cam, openr::kWidth);
      break;
    case Stage::kObjects:
      vision::recognise_objects(f.ws->regions, openr::kWidth, openr::kHeight, f.cam,
                                f.out->horizon, d.params.objects, f.out->objects);
      break;
    case Stage::kLines:
      benchmark::DoNotOptimize(
          vision::detect_lines(f.ws->labels, f.cam, f.out->horizon, d.params.lines, f.out->lines));
      break;
    case Stage::kFrame:
      benchmark::DoNotOptimize(vision::process_frame(
          f.camera.data(), f.camera.size(), openr::kDataTypeYCrCbHpf, openr::kWidth,
          openr::kHeight, f.pose, *d.cube, d.params, *f.ws, *f.out));
      break;
  }
}

// The benchmark loop: the frames in turn, one stage call per iteration; counters runs_per_frame
// and regions_per_frame (of the object colours), items = stage calls (frames).
inline void run_stage(benchmark::State& st, StageData& d, Stage stage) {
  if (!d.ok || d.frames.empty()) {
    st.SkipWithError(("frame or cube set-up failed: " + d.label).c_str());
    return;
  }
  std::size_t i = 0;
  for (auto _ : st) {
    run_stage_once(stage, d, d.frames[i++ % d.frames.size()]);
    benchmark::ClobberMemory();
  }
  double runs = 0, regions = 0;
  for (const auto& f : d.frames) {
    runs += f.out->run_count;
    regions += f.out->region_count;
  }
  st.counters["runs_per_frame"] = runs / static_cast<double>(d.frames.size());
  st.counters["regions_per_frame"] = regions / static_cast<double>(d.frames.size());
  st.counters["frames"] = static_cast<double>(d.frames.size());
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations()));
  st.SetLabel(d.label);
}

}  // namespace aibo::bench_budget

#endif
