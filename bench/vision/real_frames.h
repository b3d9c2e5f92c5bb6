// Loads the five real ERS-7 frames of ../shared/data/real/tekkotsu_ers7 and the 7general.tm
// table (host tools only). Tekkotsu stores Y, Cb, Cr in a PNG's R, G, B.
#ifndef AIBO_BENCH_VISION_REAL_FRAMES_H
#define AIBO_BENCH_VISION_REAL_FRAMES_H

#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "firmware/vision/tmap_io.h"
#include "vision_host/vision_host.h"

namespace aibo::vision::bench {

inline std::string real_dir() {
  const char* env = std::getenv("AIBO_SHARED_DIR");
  return std::string(env ? env : "/work/shared") + "/data/real/tekkotsu_ers7";
}

inline const TmapClassMapping k7GeneralMapping[] = {
    {"green", Label::kGreen}, {"yellow", Label::kYellow}, {"orange", Label::kOrange},
    {"pink", Label::kPink},   {"blue", Label::kBlue},     {"unsaturated", Label::kWhite}};

inline bool load_real_frames(std::vector<host::HostImage>* out) {
#if defined(AIBO_VISION_HAVE_PNG)
  for (int i = 1; i <= 5; ++i) {
    host::HostImage img;
    if (!host::read_png_ycbcr(real_dir() + "/images/easytrain_test" + std::to_string(i) + ".png",
                              &img))
      return false;
    out->push_back(std::move(img));
  }
  return true;
#else
  (void)out;
  return false;
#endif
}

// Imports 7general.tm into any cube format.
template <typename Cube>
bool load_7general(Cube& cube) {
  std::vector<std::uint8_t> tm, col;
  if (!host::read_file(real_dir() + "/thresholds/7general.tm", &tm) ||
      !host::read_file(real_dir() + "/thresholds/default.col", &col))
    return false;
  TmapClasses classes;
  TmapView view;
  if (parse_col(reinterpret_cast<const char*>(col.data()), col.size(), classes) !=
          TmapStatus::kOk ||
      parse_tmap(tm.data(), tm.size(), view) != TmapStatus::kOk)
    return false;
  return import_tmap(view, classes, k7GeneralMapping, 6, cube) == TmapStatus::kOk;
}

}  // namespace aibo::vision::bench

#endif
