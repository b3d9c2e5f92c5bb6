// Frames for the host benchmarks: the five real ERS-7 frames when ../shared is present (PNG with
// R = Y, G = Cb, B = Cr, read by vision_host's read_png_ycbcr), else the synthetic lab scenes of
// the budget tests; the table is 7general.tm or the synthetic one. Shared by bench/budget and bench/peer.
#ifndef AIBO_BENCH_BUDGET_FRAMES_H
#define AIBO_BENCH_BUDGET_FRAMES_H

#include <string>
#include <utility>
#include <vector>

#include "budget_frames.h"
#include "vision_host/vision_host.h"

namespace aibo::bench_budget {

struct BenchData {
  std::vector<aibo::budget_test::PlanarFrame> frames;
  std::vector<std::uint8_t> table;
  std::string source;  // "real" or "synthetic"
};

inline bool read_yuv_png(const std::string& path, aibo::budget_test::PlanarFrame* f) {
  aibo::vision::host::HostImage img;
  if (!aibo::vision::host::read_png_ycbcr(path, &img) || img.width != aibo::budget_test::kWidth ||
      img.height != aibo::budget_test::kHeight)
    return false;
  f->y = std::move(img.y);
  f->cb = std::move(img.cb);
  f->cr = std::move(img.cr);
  return true;
}

inline BenchData load_bench_data(const std::string& shared_real_dir) {
  BenchData d;
  const std::string dir = shared_real_dir + "/tekkotsu_ers7";
  if (!shared_real_dir.empty()) {
    d.table = aibo::budget_test::load_tmap(dir + "/thresholds/7general.tm");
    for (int i = 1; i <= 5 && !d.table.empty(); ++i) {
      aibo::budget_test::PlanarFrame f;
      if (!read_yuv_png(dir + "/images/easytrain_test" + std::to_string(i) + ".png", &f)) break;
      d.frames.push_back(std::move(f));
    }
  }
  if (d.frames.size() == 5 && !d.table.empty()) {
    d.source = "real";
    return d;
  }
  d.frames.clear();
  for (int i = 0; i < 5; ++i) d.frames.push_back(aibo::budget_test::synthetic_frame(i));
  d.table = aibo::budget_test::synthetic_table();
  d.source = "synthetic";
  return d;
}

// ../shared/data/real relative to the source tree, or "" when absent.
inline std::string shared_real_dir() {
  const std::string p = std::string(AIBO_SOURCE_DIR) + "/../shared/data/real";
  std::FILE* f = std::fopen((p + "/README.md").c_str(), "rb");
  if (!f) return "";
  std::fclose(f);
  return p;
}

}  // namespace aibo::bench_budget

#endif
