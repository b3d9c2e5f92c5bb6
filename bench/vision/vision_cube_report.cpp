// Colour-cube options report (host tool): size and pixel accuracy of each cube layout against the
// paper's 128^3 cube, on (a) real ERS-7 frames labelled by Tekkotsu's 7general.tm (train on frames
// 1-3, test on 4-5) and (b) synthetic pixels drawn around the ERS-7 patch statistics. Also counts
// runs and regions on the real frames and, with --images DIR, writes the segmented pictures.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "firmware/vision/colour_cube.h"
#include "firmware/vision/cube_training.h"
#include "firmware/vision/regions.h"
#include "firmware/vision/run_length.h"
#include "firmware/vision/segmentation.h"
#include "firmware/vision/vision_frame.h"
#include "real_frames.h"

using namespace aibo::vision;

namespace {

// Pictures: panels of 208x160 side by side.
struct Canvas {
  int w, h;
  std::vector<std::uint8_t> rgb;
  Canvas(int w_, int h_) : w(w_), h(h_), rgb(static_cast<std::size_t>(w_ * h_ * 3), 0) {}
  void put(int x, int y, std::uint32_t c) {
    if (x < 0 || y < 0 || x >= w || y >= h) return;
    std::uint8_t* o = &rgb[static_cast<std::size_t>((y * w + x) * 3)];
    o[0] = static_cast<std::uint8_t>(c >> 16);
    o[1] = static_cast<std::uint8_t>(c >> 8);
    o[2] = static_cast<std::uint8_t>(c);
  }
  void box(int ox, int x0, int y0, int x1, int y1, std::uint32_t c) {
    for (int x = x0; x <= x1; ++x) {
      put(ox + x, y0, c);
      put(ox + x, y1, c);
    }
    for (int y = y0; y <= y1; ++y) {
      put(ox + x0, y, c);
      put(ox + x1, y, c);
    }
  }
  void line(int ox, int x0, int y0, int x1, int y1, std::uint32_t c) {
    const int n = std::max(std::abs(x1 - x0), std::abs(y1 - y0)) + 1;
    for (int i = 0; i <= n; ++i) put(ox + x0 + (x1 - x0) * i / n, y0 + (y1 - y0) * i / n, c);
  }
};

// Panels: original | segmented | regions | objects and lines.
void draw_pipeline(const host::HostImage& img, const VisionWorkspace& ws, const FrameResult& r,
                   const std::string& path) {
#if defined(AIBO_VISION_HAVE_PNG)
  Canvas c(4 * 208, 160);
  for (int y = 0; y < 160; ++y)
    for (int x = 0; x < 208; ++x) {
      const std::size_t p = static_cast<std::size_t>(y * 208 + x);
      const Rgb8 o = ycbcr_to_rgb(img.y[p], img.cb[p], img.cr[p]);
      const std::uint32_t rgb = (std::uint32_t{o.r} << 16) | (std::uint32_t{o.g} << 8) | o.b;
      c.put(x, y, rgb);
      c.put(208 + x, y, label_display_rgb(ws.labels.at(x, y)));
      c.put(3 * 208 + x, y, (rgb >> 2) & 0x3f3f3fu);
    }
  for (int y = 0; y < 160; ++y)
    for (int x = 0; x < 208; ++x) c.put(2 * 208 + x, y, 0x202020);
  for (int i = 0; i < ws.regions.count; ++i) {
    const Region& g = ws.regions.regions[i];
    if (g.pixels < 6) continue;
    c.box(2 * 208, g.x_min, g.y_min, g.x_max, g.y_max,
          label_display_rgb(static_cast<Label>(g.label)));
  }
  if (r.horizon.valid)
    c.line(3 * 208, 0, r.horizon.v_at_left_q4 / 16, 207, r.horizon.v_at_right_q4 / 16, 0x808080);
  for (int i = 0; i < r.objects.count; ++i) {
    const VisionObject& o = r.objects.objects[i];
    const std::uint32_t col =
        o.type == ObjectType::kBall                                                 ? 0xff8000
        : o.type == ObjectType::kGoalBlue                                           ? 0x40a0ff
        : o.type == ObjectType::kGoalYellow                                         ? 0xffe000
        : (o.type == ObjectType::kRobotRed || o.type == ObjectType::kRobotDarkBlue) ? 0xd00000
                                                                                    : 0xffffff;
    c.box(3 * 208, o.x_min, o.y_min, o.x_max, o.y_max, col);
  }
  for (int i = 0; i < r.lines.edge_count; ++i)
    c.put(3 * 208 + r.lines.edges[i].x_q4 / 16, r.lines.edges[i].y_q4 / 16, 0xffff00);
  for (int i = 0; i < r.lines.line_count; ++i) {
    const FieldLine& l = r.lines.lines[i];
    c.line(3 * 208, l.x0_q4 / 16, l.y0_q4 / 16, l.x1_q4 / 16, l.y1_q4 / 16,
           l.type == LineType::kFieldLine ? 0xff60c0 : 0xff0000);
  }
  for (int i = 0; i < r.lines.intersection_count; ++i) {
    const LineIntersection& x = r.lines.intersections[i];
    c.box(3 * 208, x.x_q4 / 16 - 2, x.y_q4 / 16 - 2, x.x_q4 / 16 + 2, x.y_q4 / 16 + 2, 0x00ffff);
  }
  host::write_png_rgb(path, c.w, c.h, c.rgb);
#else
  (void)img;
  (void)ws;
  (void)r;
  (void)path;
#endif
}

struct Dataset {
  std::string name;
  std::vector<LabelledSample> train, test;
};

template <typename Cube>
double accuracy(const Cube& c, const std::vector<LabelledSample>& s) {
  std::size_t ok = 0;
  for (const auto& p : s) ok += c.lookup(p.y, p.cb, p.cr) == p.label;
  return 100.0 * static_cast<double>(ok) / static_cast<double>(s.size());
}

template <typename Cube>
double segment_ns(const Cube& c, const std::vector<std::vector<std::uint8_t>>& frames) {
  auto img = std::make_unique<LabelImage>();
  YCbCrFrame f;
  const int reps = 200;
  const auto t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < reps; ++r)
    for (const auto& fr : frames) {
      openr_frame_view(fr.data(), fr.size(), 24, 208, 160, &f);
      segment_frame(f, c, *img);
    }
  const auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::nano>(t1 - t0).count() /
         (reps * static_cast<double>(frames.size()));
}

struct Row {
  std::string name;
  std::size_t bytes;
  double acc[2];
  double us;
  std::uint32_t detail[2];
};

template <typename Cube>
void measure(const char* name, const std::vector<std::unique_ptr<Cube128Byte>>& refs,
             const std::vector<Dataset>& ds, const std::vector<std::vector<std::uint8_t>>& frames,
             std::vector<Row>* rows) {
  Row row{name, Cube::kBytes, {0, 0}, 0, {0, 0}};
  auto c = std::make_unique<Cube>();
  for (std::size_t d = 0; d < ds.size(); ++d) {
    if (downsample_majority(*refs[d], *c) != CubeStatus::kOk) {
      row.acc[d] = -1;
      continue;
    }
    row.acc[d] = accuracy(*c, ds[d].test);
    row.detail[d] = c->detail_blocks_used();
  }
  row.us = segment_ns(*c, frames) / 1000.0;
  rows->push_back(row);
}

}  // namespace

int main(int argc, char** argv) {
  std::string image_dir;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::string(argv[i]) == "--images") image_dir = argv[i + 1];

  std::vector<host::HostImage> frames;
  auto truth_cube = std::make_unique<Cube16Y64Byte>();
  const bool have_real = bench::load_real_frames(&frames) && bench::load_7general(*truth_cube);
  std::vector<Dataset> ds;
  std::vector<std::vector<std::uint8_t>> openr;
  if (have_real) {
    Dataset real{"real ERS-7 (7general.tm labels)", {}, {}};
    auto labels = std::make_unique<LabelImage>();
    auto runs = std::make_unique<RunList>();
    auto regions = std::make_unique<RegionList>();
    std::printf("## Real frames through the imported 7general.tm\n\n");
    std::printf("| frame | object runs | all runs | object regions (gap 0) | regions >= 10 px |\n");
    std::printf("|---|---|---|---|---|\n");
    for (std::size_t i = 0; i < frames.size(); ++i) {
      openr.push_back(host::to_openr_frame(frames[i]));
      YCbCrFrame f;
      openr_frame_view(openr.back().data(), openr.back().size(), 24, 208, 160, &f);
      segment_frame(f, *truth_cube, *labels);
      encode_runs(*labels, kAllLabels, *runs);
      const int all_runs = runs->count;
      encode_runs(*labels, kObjectLabels, *runs);
      form_regions(*runs, 0, *regions);
      int big = 0, roots = 0;
      for (int r = 0; r < regions->count; ++r) big += regions->regions[r].pixels >= 10;
      for (int r = 0; r < runs->count; ++r) roots += runs->runs[r].parent == r;
      std::printf("| easytrain_test%zu | %d | %d | %d%s | %d |\n", i + 1, runs->count, all_runs,
                  roots, regions->truncated ? " (pool full)" : "", big);
      std::vector<std::uint8_t> mask(static_cast<std::size_t>(208 * 160));
      for (int y = 0; y < 160; ++y)
        for (int x = 0; x < 208; ++x)
          mask[static_cast<std::size_t>(y * 208 + x)] = labels->px[y][x];
      // The tag pixels are not image data: leave them out of the data set.
      for (int x = 0; x < 16; ++x) mask[static_cast<std::size_t>(159 * 208 + x)] = 255;
      auto s = host::samples_from_image(frames[i], mask);
      auto& dst = i < 3 ? real.train : real.test;
      dst.insert(dst.end(), s.begin(), s.end());
      if (!image_dir.empty()) {
        auto default_cube = std::make_unique<DefaultCube>();
        bench::load_7general(*default_cube);
        auto pws = std::make_unique<VisionWorkspace>();
        auto res = std::make_unique<FrameResult>();
        process_frame(openr.back().data(), openr.back().size(), 24, 208, 160,
                      CameraPose{-174533, 0, 0, 0, 0}, *default_cube, VisionParams{}, *pws, *res);
        std::printf("|   (pipeline: %u objects, %u lines) | | | | |\n", res->objects.count,
                    res->lines.line_count);
        draw_pipeline(frames[i], *pws, *res,
                      image_dir + "/vision_real_" + std::to_string(i + 1) + ".png");
      }
    }
    ds.push_back(std::move(real));
  } else {
    std::printf("real data absent: synthetic data set only\n");
    host::SceneSpec spec;
    openr.push_back(host::to_openr_frame(host::synthetic_scene(spec, nullptr)));
  }
  ds.push_back({"synthetic ERS-7 patches", host::synthetic_patch_samples(11, 6000),
                host::synthetic_patch_samples(12, 3000)});

  auto ws = std::make_unique<TrainingWorkspace>();
  std::vector<std::unique_ptr<Cube128Byte>> refs;
  std::printf(
      "\n## Training (LAB vs YCbCr), 128^3 byte cube\n\n| data set | train px | test px | "
      "LAB-trained %% | YCbCr-trained %% | labelled LAB cells |\n|---|---|---|---|---|---|\n");
  for (auto& d : ds) {
    TrainingParams p;
    p.space = TrainSpace::kYCbCr;
    train_grid(d.train.data(), d.train.size(), p, *ws);
    auto yc = std::make_unique<Cube128Byte>();
    derive_cube(*ws, *yc);
    p.space = TrainSpace::kLab;
    train_grid(d.train.data(), d.train.size(), p, *ws);
    auto ref = std::make_unique<Cube128Byte>();
    derive_cube(*ws, *ref);
    std::printf("| %s | %zu | %zu | %.2f | %.2f | %u (%.2f %%) |\n", d.name.c_str(), d.train.size(),
                d.test.size(), accuracy(*ref, d.test), accuracy(*yc, d.test), ws->labelled_cells,
                100.0 * ws->labelled_cells / kTrainGridCells);
    refs.push_back(std::move(ref));
  }
  std::vector<Row> rows;
  measure<Cube128Byte>("128x128x128 byte (paper)", refs, ds, openr, &rows);
  measure<Cube128TwoLevel>("128x128x128 two-level 4^3 blocks", refs, ds, openr, &rows);
  measure<ColourCube<CubeFormat<7, 7, 7, CubePacking::kTwoLevel, 16384>>>(
      "128x128x128 two-level, 16384 blocks", refs, ds, openr, &rows);
  measure<Cube64Byte>("64x64x64 byte", refs, ds, openr, &rows);
  measure<ColourCube<CubeFormat<5, 6, 6, CubePacking::kByte>>>("32x64x64 byte", refs, ds, openr,
                                                               &rows);
  measure<Cube64Nibble>("64x64x64 nibble", refs, ds, openr, &rows);
  measure<Cube32Y64Nibble>("32x64x64 nibble", refs, ds, openr, &rows);
  measure<Cube16Y64Byte>("16x64x64 byte (CMVision)", refs, ds, openr, &rows);
  measure<Cube16Y64Nibble>("16x64x64 nibble", refs, ds, openr, &rows);
  measure<ColourCube<CubeFormat<5, 5, 5, CubePacking::kNibble>>>("32x32x32 nibble", refs, ds, openr,
                                                                 &rows);
  std::printf("\n## Cube options (LAB-trained, derived from the 128^3 cube by majority)\n\n");
  std::printf("| layout | bytes | fits 256 KB L2 | ");
  for (auto& d : ds) std::printf("%s %% (delta pp) | ", d.name.c_str());
  std::printf("detail blocks | host segmentation us/frame |\n|---|---|---|");
  for (std::size_t d = 0; d < ds.size(); ++d) std::printf("---|");
  std::printf("---|---|\n");
  for (const auto& r : rows) {
    std::printf("| %s | %zu | %s | ", r.name.c_str(), r.bytes, r.bytes <= 262144 ? "yes" : "no");
    for (std::size_t d = 0; d < ds.size(); ++d)
      std::printf("%.2f (%+.2f) | ", r.acc[d], r.acc[d] - rows[0].acc[d]);
    std::printf("%u / %u | %.1f |\n", r.detail[0], ds.size() > 1 ? r.detail[1] : 0u, r.us);
  }
  if (!image_dir.empty()) {
    // The synthetic scene through a cube trained on another draw of it.
    host::SceneSpec spec;
    spec.seed = 100;
    std::vector<std::uint8_t> truth;
    const auto train_img = host::synthetic_scene(spec, &truth);
    const auto samples = host::samples_from_image(train_img, truth, 1);
    train_grid(samples.data(), samples.size(), TrainingParams{}, *ws);
    auto cube = std::make_unique<DefaultCube>();
    derive_cube(*ws, *cube);
    spec.seed = 7;
    const auto img = host::synthetic_scene(spec, nullptr);
    const auto bytes = host::to_openr_frame(img);
    auto pws = std::make_unique<VisionWorkspace>();
    auto res = std::make_unique<FrameResult>();
    process_frame(bytes.data(), bytes.size(), 24, 208, 160, CameraPose{-174533, 0, 0, 0, 0}, *cube,
                  VisionParams{}, *pws, *res);
    draw_pipeline(img, *pws, *res, image_dir + "/vision_synthetic_pipeline.png");
  }
  return 0;
}
