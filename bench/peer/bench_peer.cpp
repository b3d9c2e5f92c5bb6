// The same stages by the tool a user would pick instead: OpenCV (docs/budget.md, "Peer").
//   colour lookup: the same 64 KB table, one lookup per pixel into a cv::Mat of labels;
//   regions: per colour class, cv::compare to a mask and cv::connectedComponentsWithStats
//            (4-connectivity, the same as the reference's union-find).
// BM_PeerRatio times ours and theirs on the same frames inside one benchmark run and reports
// ratio_ours_over_theirs (< 1: ours is faster) for the region stage and the whole pipeline.
// BM_PeerRatioVision does the same for the firmware pipeline (firmware/vision): ours =
// segment_frame() through the DefaultCube, then encode_runs() + form_regions() over the object
// colours (what process_frame() does); theirs = the same cube's lookup into a cv::Mat, then
// cv::compare + cv::connectedComponentsWithStats for each object colour the cube can produce.
//   bench_peer --benchmark_format=json
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "bench_frames.h"
#include "budget_ref/cmvision_ref.h"
#include "firmware/vision/regions.h"
#include "firmware/vision/segmentation.h"
#include "hal/openr_image_layout.h"
#include "vision_setup.h"

namespace {

namespace ref = aibo::budget_ref;
namespace bt = aibo::budget_test;

// 7general.tm classes 1..6 (0 is unclassified).
constexpr int kClasses = 7;

struct Data {
  aibo::bench_budget::BenchData d;
  std::vector<std::vector<std::uint8_t>> camera;
  std::vector<cv::Mat> y, cb, cr;  // OpenCV's natural input: one plane each
  std::vector<std::uint8_t> labels = std::vector<std::uint8_t>(bt::kPlaneBytes);
  cv::Mat cv_labels = cv::Mat(bt::kHeight, bt::kWidth, CV_8U);
  cv::Mat mask, cc, stats, centroids;
  std::unique_ptr<ref::RunList> runs = std::make_unique<ref::RunList>();
  std::unique_ptr<ref::RegionList> regions = std::make_unique<ref::RegionList>();
};

Data& data() {
  static Data s = [] {
    Data x;
    x.d = aibo::bench_budget::load_bench_data(aibo::bench_budget::shared_real_dir());
    for (auto& f : x.d.frames) {
      x.camera.push_back(bt::to_openr(f));
      x.y.push_back(cv::Mat(bt::kHeight, bt::kWidth, CV_8U, f.y.data()).clone());
      x.cb.push_back(cv::Mat(bt::kHeight, bt::kWidth, CV_8U, f.cb.data()).clone());
      x.cr.push_back(cv::Mat(bt::kHeight, bt::kWidth, CV_8U, f.cr.data()).clone());
    }
    return x;
  }();
  return s;
}

// ---- ours ----
void ours_segment(Data& s, std::size_t k) {
  const auto& cam = s.camera[k];
  const ref::FrameBands b{cam.data(), cam.data() + 2 * bt::kWidth, cam.data() + bt::kWidth,
                          bt::kWidth, bt::kHeight, 6 * bt::kWidth};
  ref::segment(b, s.d.table.data(), s.labels.data());
}
int ours_regions(Data& s) {
  ref::encode_runs(s.labels.data(), bt::kWidth, bt::kHeight, *s.runs);
  ref::connect_runs(*s.runs);
  ref::extract_regions(*s.runs, *s.regions);
  return s.regions->count;
}

// ---- theirs ----
void cv_segment(Data& s, std::size_t k) {
  const std::uint8_t* t = s.d.table.data();
  for (int r = 0; r < bt::kHeight; ++r) {
    const std::uint8_t* py = s.y[k].ptr<std::uint8_t>(r);
    const std::uint8_t* pu = s.cb[k].ptr<std::uint8_t>(r);
    const std::uint8_t* pv = s.cr[k].ptr<std::uint8_t>(r);
    std::uint8_t* out = s.cv_labels.ptr<std::uint8_t>(r);
    for (int c = 0; c < bt::kWidth; ++c) {
      out[c] = t[((py[c] >> 4) << 12) | ((pu[c] >> 2) << 6) | (pv[c] >> 2)];
    }
  }
}
int cv_regions(Data& s) {
  int total = 0;
  for (int c = 1; c < kClasses; ++c) {
    cv::compare(s.cv_labels, c, s.mask, cv::CMP_EQ);
    total += cv::connectedComponentsWithStats(s.mask, s.cc, s.stats, s.centroids, 4, CV_32S) - 1;
  }
  return total;
}

void BM_OursSegmentation(benchmark::State& st) {
  Data& s = data();
  std::size_t i = 0;
  for (auto _ : st) {
    ours_segment(s, i++ % s.camera.size());
    benchmark::ClobberMemory();
  }
  st.SetLabel(s.d.source + " frames");
}
BENCHMARK(BM_OursSegmentation);

void BM_OpenCvSegmentation(benchmark::State& st) {
  Data& s = data();
  std::size_t i = 0;
  for (auto _ : st) {
    cv_segment(s, i++ % s.camera.size());
    benchmark::ClobberMemory();
  }
  st.SetLabel(s.d.source + " frames");
}
BENCHMARK(BM_OpenCvSegmentation);

void BM_OursRegions(benchmark::State& st) {
  Data& s = data();
  std::size_t i = 0;
  int n = 0;
  for (auto _ : st) {
    st.PauseTiming();
    ours_segment(s, i++ % s.camera.size());
    st.ResumeTiming();
    n = ours_regions(s);
    benchmark::DoNotOptimize(n);
  }
  st.counters["regions"] = n;
}
BENCHMARK(BM_OursRegions);

void BM_OpenCvRegions(benchmark::State& st) {
  Data& s = data();
  std::size_t i = 0;
  int n = 0;
  for (auto _ : st) {
    st.PauseTiming();
    cv_segment(s, i++ % s.camera.size());
    st.ResumeTiming();
    n = cv_regions(s);
    benchmark::DoNotOptimize(n);
  }
  st.counters["regions"] = n;
}
BENCHMARK(BM_OpenCvRegions);

// Both implementations, alternating frame by frame in the same run.
void BM_PeerRatio(benchmark::State& st) {
  Data& s = data();
  using clock = std::chrono::steady_clock;
  double ours_seg = 0, ours_reg = 0, cv_seg = 0, cv_reg = 0;
  std::size_t i = 0;
  for (auto _ : st) {
    const std::size_t k = i++ % s.camera.size();
    auto t0 = clock::now();
    ours_segment(s, k);
    auto t1 = clock::now();
    benchmark::DoNotOptimize(ours_regions(s));
    auto t2 = clock::now();
    cv_segment(s, k);
    auto t3 = clock::now();
    benchmark::DoNotOptimize(cv_regions(s));
    auto t4 = clock::now();
    ours_seg += std::chrono::duration<double>(t1 - t0).count();
    ours_reg += std::chrono::duration<double>(t2 - t1).count();
    cv_seg += std::chrono::duration<double>(t3 - t2).count();
    cv_reg += std::chrono::duration<double>(t4 - t3).count();
  }
  const double n = static_cast<double>(st.iterations());
  st.counters["ours_pipeline_us"] = 1e6 * (ours_seg + ours_reg) / n;
  st.counters["opencv_pipeline_us"] = 1e6 * (cv_seg + cv_reg) / n;
  st.counters["ratio_segmentation"] = ours_seg / cv_seg;
  st.counters["ratio_regions"] = ours_reg / cv_reg;
  st.counters["ratio_ours_over_theirs"] = (ours_seg + ours_reg) / (cv_seg + cv_reg);
  st.SetLabel(s.d.source + " frames, OpenCV " CV_VERSION);
}
BENCHMARK(BM_PeerRatio);

// ---- the firmware pipeline against OpenCV ----
namespace vision = aibo::vision;

struct VisionPeer {
  std::unique_ptr<vision::DefaultCube> cube = std::make_unique<vision::DefaultCube>();
  std::vector<vision::YCbCrFrame> views;
  std::unique_ptr<vision::LabelImage> labels = std::make_unique<vision::LabelImage>();
  std::unique_ptr<vision::RunList> runs = std::make_unique<vision::RunList>();
  std::unique_ptr<vision::RegionList> regions = std::make_unique<vision::RegionList>();
  std::vector<std::uint8_t> cv_classes;  // object labels the cube can produce
  bool ok = false;
};

VisionPeer& vision_peer() {
  static VisionPeer v = [] {
    VisionPeer p;
    Data& s = data();
    p.ok = bt::import_cube(bt::tmap_file_from_cells(s.d.table), bt::kTekkotsuCol, *p.cube) ==
           vision::TmapStatus::kOk;
    for (const auto& cam : s.camera) {
      vision::YCbCrFrame f{};
      p.ok = p.ok && vision::openr_frame_view(cam.data(), cam.size(),
                                              aibo::hal::openr::kDataTypeYCrCbHpf, bt::kWidth,
                                              bt::kHeight, &f) == vision::FrameStatus::kOk;
      p.views.push_back(f);
    }
    for (const auto& m : bt::kTekkotsuMapping) {
      if ((vision::kObjectLabels & vision::label_bit(m.label)) != 0)
        p.cv_classes.push_back(vision::label_index(m.label));
    }
    return p;
  }();
  return v;
}

void ours_vision_segment(VisionPeer& p, std::size_t k) {
  vision::segment_frame(p.views[k], *p.cube, *p.labels);
}
int ours_vision_regions(VisionPeer& p) {
  vision::encode_runs(*p.labels, vision::kObjectLabels, *p.runs);
  vision::form_regions(*p.runs, 0, *p.regions);
  return p.regions->count;
}
void cv_vision_segment(Data& s, VisionPeer& p, std::size_t k) {
  for (int r = 0; r < bt::kHeight; ++r) {
    const std::uint8_t* py = s.y[k].ptr<std::uint8_t>(r);
    const std::uint8_t* pu = s.cb[k].ptr<std::uint8_t>(r);
    const std::uint8_t* pv = s.cr[k].ptr<std::uint8_t>(r);
    std::uint8_t* out = s.cv_labels.ptr<std::uint8_t>(r);
    for (int c = 0; c < bt::kWidth; ++c) out[c] = vision::label_index(p.cube->lookup(py[c], pu[c], pv[c]));
  }
  // The OPEN-R tag bytes at the start of the last row are not image: unknown, as in ours.
  std::uint8_t* last = s.cv_labels.ptr<std::uint8_t>(bt::kHeight - 1);
  for (int c = 0; c < aibo::hal::openr::kTagPixels; ++c) last[c] = 0;
}
int cv_vision_regions(Data& s, VisionPeer& p) {
  int total = 0;
  for (std::uint8_t c : p.cv_classes) {
    cv::compare(s.cv_labels, c, s.mask, cv::CMP_EQ);
    total += cv::connectedComponentsWithStats(s.mask, s.cc, s.stats, s.centroids, 4, CV_32S) - 1;
  }
  return total;
}

// Ours and OpenCV alternating frame by frame in the same run. The region counts must agree (the
// same labels, the same 4-connectivity; the tag pixels of the last row are unknown in both).
void BM_PeerRatioVision(benchmark::State& st) {
  Data& s = data();
  VisionPeer& p = vision_peer();
  if (!p.ok) {
    st.SkipWithError("cube or frame set-up failed");
    return;
  }
  using clock = std::chrono::steady_clock;
  double ours_seg = 0, ours_reg = 0, cv_seg = 0, cv_reg = 0;
  long ours_regions = 0, cv_regions_n = 0;
  std::size_t i = 0;
  for (auto _ : st) {
    const std::size_t k = i++ % p.views.size();
    auto t0 = clock::now();
    ours_vision_segment(p, k);
    auto t1 = clock::now();
    const int nr = ours_vision_regions(p);
    auto t2 = clock::now();
    cv_vision_segment(s, p, k);
    auto t3 = clock::now();
    const int nc = cv_vision_regions(s, p);
    auto t4 = clock::now();
    benchmark::DoNotOptimize(nr);
    benchmark::DoNotOptimize(nc);
    ours_regions += nr;
    cv_regions_n += nc;
    ours_seg += std::chrono::duration<double>(t1 - t0).count();
    ours_reg += std::chrono::duration<double>(t2 - t1).count();
    cv_seg += std::chrono::duration<double>(t3 - t2).count();
    cv_reg += std::chrono::duration<double>(t4 - t3).count();
  }
  if (ours_regions != cv_regions_n) {
    st.SkipWithError("ours and OpenCV found different region counts");
    return;
  }
  const double n = static_cast<double>(st.iterations());
  st.counters["regions_per_frame"] = static_cast<double>(ours_regions) / n;
  st.counters["ours_pipeline_us"] = 1e6 * (ours_seg + ours_reg) / n;
  st.counters["opencv_pipeline_us"] = 1e6 * (cv_seg + cv_reg) / n;
  st.counters["ratio_segmentation"] = ours_seg / cv_seg;
  st.counters["ratio_regions"] = ours_reg / cv_reg;
  st.counters["ratio_ours_over_theirs"] = (ours_seg + ours_reg) / (cv_seg + cv_reg);
  st.SetLabel(s.d.source + " frames, firmware/vision DefaultCube, OpenCV " CV_VERSION);
}
BENCHMARK(BM_PeerRatioVision);

}  // namespace
