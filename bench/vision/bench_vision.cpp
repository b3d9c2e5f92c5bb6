// Per-stage benchmarks of the vision pipeline (host): segmentation per cube layout, the fused and
// separate segmentation + run-length designs, regions, objects, lines and the whole frame. Frames:
// the five real ERS-7 frames through the imported 7general.tm when ../shared is present (cycled),
// else the synthetic scene. Run: build/<dir>/bench/vision/bench_vision
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "firmware/vision/segmentation.h"
#include "firmware/vision/vision_frame.h"
#include "real_frames.h"

using namespace aibo::vision;

namespace {

struct Frames {
  std::vector<std::vector<std::uint8_t>> openr;
  bool real = false;
};

const Frames& frames() {
  static const Frames f = [] {
    Frames out;
    std::vector<host::HostImage> imgs;
    if (bench::load_real_frames(&imgs)) {
      out.real = true;
    } else {
      imgs.push_back(host::synthetic_scene(host::SceneSpec{}, nullptr));
    }
    for (const auto& i : imgs) out.openr.push_back(host::to_openr_frame(i));
    return out;
  }();
  return f;
}

template <typename Cube>
const Cube& cube() {
  static const Cube* c = [] {
    auto* k = new Cube();
    if (!bench::load_7general(*k)) {
      // No real table (or a two-level cube too small for it): a map from the synthetic scene.
      k->fill([](std::uint32_t iy, std::uint32_t icb, std::uint32_t icr) {
        const auto y = cell_centre_value(iy, Cube::kYBits),
                   cb = cell_centre_value(icb, Cube::kCbBits),
                   cr = cell_centre_value(icr, Cube::kCrBits);
        if (cr > 175 && cb < 100) return Label::kOrange;
        if (cb < 90) return Label::kYellow;
        if (cb > 140) return Label::kBlue;
        if (cr > 185) return Label::kPink;
        if (y > 130) return Label::kWhite;
        if (y < 80 && cr < 110) return Label::kGreen;
        return Label::kUnknown;
      });
    }
    return k;
  }();
  return *c;
}

YCbCrFrame view(std::size_t i) {
  const auto& f = frames().openr[i % frames().openr.size()];
  YCbCrFrame v;
  openr_frame_view(f.data(), f.size(), 24, 208, 160, &v);
  return v;
}

template <typename Cube>
void BM_Segment(benchmark::State& state) {
  const Cube& c = cube<Cube>();
  auto img = std::make_unique<LabelImage>();
  std::size_t i = 0;
  for (auto _ : state) {
    segment_frame(view(i++), c, *img);
    benchmark::DoNotOptimize(img->px[80][100]);
  }
  state.counters["real"] = frames().real;
  state.counters["bytes"] = static_cast<double>(Cube::kBytes);
}
BENCHMARK_TEMPLATE(BM_Segment, Cube128Byte);
BENCHMARK_TEMPLATE(BM_Segment, Cube128TwoLevel);
BENCHMARK_TEMPLATE(BM_Segment, Cube64Byte);
BENCHMARK_TEMPLATE(BM_Segment, Cube64Nibble);
BENCHMARK_TEMPLATE(BM_Segment, Cube32Y64Byte);
BENCHMARK_TEMPLATE(BM_Segment, Cube32Y64Nibble);
BENCHMARK_TEMPLATE(BM_Segment, Cube16Y64Byte);
BENCHMARK_TEMPLATE(BM_Segment, Cube16Y64Nibble);

// Design choice 1: segmentation and run-length encoding as two passes or one fused pass.
// Design choice 2: encode only the object colours (paper) or every label.
void BM_SegmentThenEncode(benchmark::State& state) {
  const LabelMask mask = state.range(0) ? kAllLabels : kObjectLabels;
  auto img = std::make_unique<LabelImage>();
  auto runs = std::make_unique<RunList>();
  std::size_t i = 0;
  for (auto _ : state) {
    segment_frame(view(i++), cube<DefaultCube>(), *img);
    encode_runs(*img, mask, *runs);
    benchmark::DoNotOptimize(runs->count);
  }
  state.counters["runs"] = runs->count;
}
BENCHMARK(BM_SegmentThenEncode)->Arg(0)->Arg(1);

void BM_SegmentAndEncodeFused(benchmark::State& state) {
  const LabelMask mask = state.range(0) ? kAllLabels : kObjectLabels;
  auto img = std::make_unique<LabelImage>();
  auto runs = std::make_unique<RunList>();
  std::size_t i = 0;
  for (auto _ : state) {
    segment_and_encode(view(i++), cube<DefaultCube>(), mask, *img, *runs);
    benchmark::DoNotOptimize(runs->count);
  }
  state.counters["runs"] = runs->count;
}
BENCHMARK(BM_SegmentAndEncodeFused)->Arg(0)->Arg(1);

// Per-frame inputs of the later stages, prepared once per frame.
struct Prepared {
  std::unique_ptr<VisionWorkspace> ws = std::make_unique<VisionWorkspace>();
  std::unique_ptr<RunList> runs_copy = std::make_unique<RunList>();
};

void prepare(std::size_t i, Prepared& p, LabelMask mask) {
  segment_and_encode(view(i), cube<DefaultCube>(), mask, p.ws->labels, p.ws->runs);
  *p.runs_copy = p.ws->runs;
  form_regions(p.ws->runs, 0, p.ws->regions);
}

void BM_EncodeRuns(benchmark::State& state) {
  const LabelMask mask = state.range(0) ? kAllLabels : kObjectLabels;
  std::vector<Prepared> ps(frames().openr.size());
  for (std::size_t i = 0; i < ps.size(); ++i) prepare(i, ps[i], mask);
  auto runs = std::make_unique<RunList>();
  std::size_t i = 0, total = 0;
  for (auto _ : state) {
    encode_runs(ps[i++ % ps.size()].ws->labels, mask, *runs);
    total += runs->count;
  }
  state.counters["runs_per_frame"] =
      static_cast<double>(total) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_EncodeRuns)->Arg(0)->Arg(1);

// range(0): 0 = runs of the object colours only (the paper), 1 = runs of every label;
// range(1): merge gap in pixels.
void BM_Regions(benchmark::State& state) {
  std::vector<Prepared> ps(frames().openr.size());
  for (std::size_t i = 0; i < ps.size(); ++i)
    prepare(i, ps[i], state.range(0) ? kAllLabels : kObjectLabels);
  auto runs = std::make_unique<RunList>();
  auto regions = std::make_unique<RegionList>();
  std::size_t i = 0, total = 0;
  for (auto _ : state) {
    // form_regions rewrites the runs' parents; it resets them itself, so reusing the list is exact.
    form_regions(ps[i++ % ps.size()].ws->runs, static_cast<std::int32_t>(state.range(1)), *regions);
    total += regions->count;
  }
  state.counters["regions_per_frame"] =
      static_cast<double>(total) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_Regions)->Args({0, 0})->Args({1, 0})->Args({0, 2});

const CameraPose kPose{-174533, 0, 0, 0, 0};

void BM_Objects(benchmark::State& state) {
  std::vector<Prepared> ps(frames().openr.size());
  for (std::size_t i = 0; i < ps.size(); ++i) prepare(i, ps[i], kObjectLabels);
  const CameraFrame cam = camera_frame(kPose, CameraModel{});
  const Horizon hz = compute_horizon(cam, 208);
  ObjectList out{};
  std::size_t i = 0;
  for (auto _ : state) {
    recognise_objects(ps[i++ % ps.size()].ws->regions, 208, 160, cam, hz, ObjectParams{}, out);
    benchmark::DoNotOptimize(out.count);
  }
}
BENCHMARK(BM_Objects);

void BM_CameraPose(benchmark::State& state) {
  std::int32_t t = -174533;
  for (auto _ : state) {
    const CameraFrame cam = camera_frame(CameraPose{t, 1000, 2000, 3000, -4000}, CameraModel{});
    const Horizon hz = compute_horizon(cam, 208);
    benchmark::DoNotOptimize(hz.v_at_left_q4);
    ++t;
  }
}
BENCHMARK(BM_CameraPose);

void BM_Lines(benchmark::State& state) {
  std::vector<Prepared> ps(frames().openr.size());
  for (std::size_t i = 0; i < ps.size(); ++i) prepare(i, ps[i], kObjectLabels);
  const CameraFrame cam = camera_frame(kPose, CameraModel{});
  const Horizon hz = compute_horizon(cam, 208);
  auto out = std::make_unique<LineResult>();
  std::size_t i = 0;
  for (auto _ : state) {
    detect_lines(ps[i++ % ps.size()].ws->labels, cam, hz, LineParams{}, *out);
    benchmark::DoNotOptimize(out->line_count);
  }
}
BENCHMARK(BM_Lines);

void BM_WholeFrame(benchmark::State& state) {
  auto ws = std::make_unique<VisionWorkspace>();
  auto out = std::make_unique<FrameResult>();
  const VisionParams params;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& f = frames().openr[i++ % frames().openr.size()];
    process_frame(f.data(), f.size(), 24, 208, 160, kPose, cube<DefaultCube>(), params, *ws, *out);
    benchmark::DoNotOptimize(out->objects.count);
  }
  state.counters["real"] = frames().real;
}
BENCHMARK(BM_WholeFrame);

}  // namespace
