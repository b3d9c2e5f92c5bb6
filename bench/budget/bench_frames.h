// Frames for the host benchmarks: the five real ERS-7 frames when ../shared is present (PNG with
// R = Y, G = Cb, B = Cr, read with libpng), else the synthetic lab scenes of the budget tests;
// the table is 7general.tm or the synthetic one. Shared by bench/budget and bench/peer.
#ifndef AIBO_BENCH_BUDGET_FRAMES_H
#define AIBO_BENCH_BUDGET_FRAMES_H

#include <png.h>

#include <string>
#include <vector>

#include "budget_frames.h"

namespace aibo::bench_budget {

struct BenchData {
  std::vector<aibo::budget_test::PlanarFrame> frames;
  std::vector<std::uint8_t> table;
  std::string source;  // "real" or "synthetic"
};

inline bool read_yuv_png(const std::string& path, aibo::budget_test::PlanarFrame* f) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, path.c_str())) return false;
  img.format = PNG_FORMAT_RGB;
  std::vector<std::uint8_t> rgb(PNG_IMAGE_SIZE(img));
  if (!png_image_finish_read(&img, nullptr, rgb.data(), 0, nullptr) ||
      img.width != aibo::budget_test::kWidth || img.height != aibo::budget_test::kHeight) {
    return false;
  }
  const std::size_t n = aibo::budget_test::kPlaneBytes;
  f->y.resize(n);
  f->cb.resize(n);
  f->cr.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    f->y[i] = rgb[3 * i];
    f->cb[i] = rgb[3 * i + 1];
    f->cr[i] = rgb[3 * i + 2];
  }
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
