#include "demo_main.h"

#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "eval_core.h"
#include "hal/openr_image_layout.h"
#include "image_io.h"

namespace aibo::eval {

namespace v = aibo::vision;

namespace {

constexpr int kW = hal::openr::kWidth, kH = hal::openr::kHeight;
constexpr int kPanels = 5;
constexpr int kGap = 4;  // pixels between panels (before scaling)

struct Canvas {
  int w = 0, h = 0;
  std::vector<std::uint8_t> rgb;
  void put(int x, int y, std::uint32_t c) {
    if (x < 0 || y < 0 || x >= w || y >= h) return;
    std::uint8_t* p = &rgb[static_cast<std::size_t>((y * w + x) * 3)];
    p[0] = static_cast<std::uint8_t>(c >> 16);
    p[1] = static_cast<std::uint8_t>(c >> 8);
    p[2] = static_cast<std::uint8_t>(c);
  }
};

// One 208x160 panel at offset ox inside the canvas (before scaling).
struct Panel {
  Canvas* c;
  int ox;
  void put(int x, int y, std::uint32_t col) {
    if (x < 0 || y < 0 || x >= kW || y >= kH) return;
    c->put(ox + x, y, col);
  }
  void line(double x0, double y0, double x1, double y1, std::uint32_t col) {
    const int n = static_cast<int>(std::max(std::fabs(x1 - x0), std::fabs(y1 - y0))) + 1;
    for (int i = 0; i <= n; ++i) {
      const double f = static_cast<double>(i) / n;
      put(static_cast<int>(std::lround(x0 + f * (x1 - x0))),
          static_cast<int>(std::lround(y0 + f * (y1 - y0))), col);
    }
  }
  void box(int x0, int y0, int x1, int y1, std::uint32_t col) {
    line(x0, y0, x1, y0, col);
    line(x1, y0, x1, y1, col);
    line(x1, y1, x0, y1, col);
    line(x0, y1, x0, y0, col);
  }
  void cross(double x, double y, int r, std::uint32_t col) {
    line(x - r, y, x + r, y, col);
    line(x, y - r, x, y + r, col);
  }
  void image(const std::vector<std::uint8_t>& rgb, double dim) {
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        const std::uint8_t* p = &rgb[static_cast<std::size_t>((y * kW + x) * 3)];
        auto d = [dim](std::uint8_t b) { return static_cast<std::uint32_t>(std::lround(b * dim)); };
        put(x, y, d(p[0]) << 16 | d(p[1]) << 8 | d(p[2]));
      }
  }
};

std::uint32_t label_rgb(int label) {
  static const std::uint32_t k[9] = {0x000000, 0xff69b4, 0xffe600, 0x3c8cff, 0xff8c00,
                                     0xdc0000, 0x00008c, 0xffffff, 0x009600};
  return label >= 0 && label < 9 ? k[label] : 0x808080;
}

// Display colour of an object type: its (top) colour.
std::uint32_t object_rgb(v::ObjectType t) {
  switch (t) {
    case v::ObjectType::kBall: return 0xff8c00;
    case v::ObjectType::kBeaconPinkOverYellow:
    case v::ObjectType::kBeaconPinkOverBlue: return 0xff69b4;
    case v::ObjectType::kBeaconYellowOverPink:
    case v::ObjectType::kGoalYellow: return 0xffe600;
    case v::ObjectType::kBeaconBlueOverPink:
    case v::ObjectType::kGoalBlue: return 0x3c8cff;
    case v::ObjectType::kRobotRed: return 0xff2020;
    case v::ObjectType::kRobotDarkBlue: return 0x4040ff;
  }
  return 0xffffff;
}

void draw_horizon(Panel& p, const v::Horizon& h) {
  if (!h.valid) return;
  p.line(0, h.v_at_left_q4 / 16.0, kW, h.v_at_right_q4 / 16.0, 0x909090);
}

Canvas compose(const SimFrame& f, const v::VisionWorkspace& ws, const v::FrameResult& r) {
  Canvas c;
  c.w = kPanels * kW + (kPanels - 1) * kGap;
  c.h = kH;
  c.rgb.assign(static_cast<std::size_t>(c.w * c.h * 3), 40);
  sim::io::YcbcrImage img;
  sim::io::openr_to_image(f.openr.data(), &img);
  std::vector<std::uint8_t> orig;
  sim::io::ycbcr_to_rgb(img, &orig);
  const std::vector<std::uint8_t> seg = segmented_labels(ws);
  std::vector<std::uint8_t> seg_rgb;
  sim::io::labels_to_rgb(seg, &seg_rgb);

  Panel p0{&c, 0}, p1{&c, kW + kGap}, p2{&c, 2 * (kW + kGap)}, p3{&c, 3 * (kW + kGap)},
      p4{&c, 4 * (kW + kGap)};
  p0.image(orig, 1.0);  // fig. 2: the image
  p1.image(seg_rgb, 1.0);  // fig. 3: segmented
  // Fig. 4: the regions (object colours, 6 pixels or more) filled with their colour, with boxes.
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) p2.put(x, y, 0x000000);
  for (int i = 0; i < ws.runs.count; ++i) {
    const v::Run& run = ws.runs.runs[i];
    if (run.region == v::kNoRegion || ws.regions.regions[run.region].pixels < 6) continue;
    for (int k = 0; k < run.length; ++k) p2.put(run.x + k, run.y, label_rgb(run.label) & 0x9f9f9f);
  }
  for (int i = 0; i < ws.regions.count; ++i) {
    const v::Region& rg = ws.regions.regions[i];
    if (rg.pixels < 6) continue;
    p2.box(rg.x_min, rg.y_min, rg.x_max, rg.y_max, label_rgb(rg.label));
  }
  // Fig. 5: recognised objects on the image, and the horizon.
  p3.image(orig, 0.75);
  draw_horizon(p3, r.horizon);
  for (int i = 0; i < r.objects.count; ++i) {
    const v::VisionObject& o = r.objects.objects[i];
    const std::uint32_t col = object_rgb(o.type);
    p3.box(o.x_min - 1, o.y_min - 1, o.x_max + 1, o.y_max + 1, col);
    p3.box(o.x_min - 2, o.y_min - 2, o.x_max + 2, o.y_max + 2, col);
    p3.cross(o.centroid_x_q4 / 16.0, o.centroid_y_q4 / 16.0, 2, 0xffffff);
    if (o.type == v::ObjectType::kBeaconPinkOverBlue || o.type == v::ObjectType::kBeaconPinkOverYellow ||
        o.type == v::ObjectType::kBeaconYellowOverPink || o.type == v::ObjectType::kBeaconBlueOverPink)
      p3.line(o.x_min, (o.y_min + o.y_max) / 2.0, o.x_max, (o.y_min + o.y_max) / 2.0, 0xffffff);
  }
  // Fig. 6: lines on the dimmed segmentation: scan-line edge points (yellow), field lines (pink),
  // borders (cyan), intersections (red crosses), horizon (grey).
  p4.image(seg_rgb, 0.45);
  draw_horizon(p4, r.horizon);
  for (int i = 0; i < r.lines.edge_count; ++i) {
    const v::EdgePoint& e = r.lines.edges[i];
    p4.put(static_cast<int>(e.x_q4 / 16), static_cast<int>(e.y_q4 / 16), 0xffff00);
  }
  for (int i = 0; i < r.lines.line_count; ++i) {
    const v::FieldLine& l = r.lines.lines[i];
    const std::uint32_t col = l.type == v::LineType::kBorder ? 0x00e0e0 : 0xff40ff;
    for (int d = -1; d <= 1; ++d)
      p4.line(l.x0_q4 / 16.0, l.y0_q4 / 16.0 + d * 0.5, l.x1_q4 / 16.0, l.y1_q4 / 16.0 + d * 0.5, col);
  }
  for (int i = 0; i < r.lines.intersection_count; ++i) {
    const v::LineIntersection& j = r.lines.intersections[i];
    p4.cross(j.x_q4 / 16.0, j.y_q4 / 16.0, 4, 0xff2020);
  }
  return c;
}

Canvas scaled(const Canvas& in, int s) {
  if (s <= 1) return in;
  Canvas o;
  o.w = in.w * s;
  o.h = in.h * s;
  o.rgb.resize(static_cast<std::size_t>(o.w * o.h * 3));
  for (int y = 0; y < o.h; ++y)
    for (int x = 0; x < o.w; ++x)
      for (int k = 0; k < 3; ++k)
        o.rgb[static_cast<std::size_t>((y * o.w + x) * 3 + k)] =
            in.rgb[static_cast<std::size_t>(((y / s) * in.w + x / s) * 3 + k)];
  return o;
}

bool ensure_dir(const std::string& d, std::string* err) {
  std::string cur;
  std::istringstream in(d);
  std::string part;
  if (!d.empty() && d[0] == '/') cur = "/";
  while (std::getline(in, part, '/')) {
    if (part.empty()) continue;
    cur += part + "/";
    struct stat st {};
    if (stat(cur.c_str(), &st) == 0) {
      if (!S_ISDIR(st.st_mode)) {
        *err = cur + ": exists and is not a folder";
        return false;
      }
      continue;
    }
    if (mkdir(cur.c_str(), 0755) != 0) {
      *err = cur + ": cannot create the folder";
      return false;
    }
  }
  return true;
}

// How much a frame shows: visible objects count three, detectable lines one.
int interest(const Scene& s, const SimFrame& f) {
  int n = 0;
  for (const TruthObject& o : truth_objects(s.world, f.truth)) n += o.visible ? 3 : 0;
  std::vector<TruthLinePiece> pieces;
  std::vector<TruthJunction> j;
  truth_lines(s, f.truth, &pieces, &j);
  for (const TruthLinePiece& p : pieces) n += p.detectable() ? 1 : 0;
  return n;
}

}  // namespace

int run_demo(const DemoConfig& cfg, std::vector<std::string>* written, std::string* err) {
  Scene s;
  if (!load_scene(cfg.scenario, cfg.scenario_dir, &s, err)) return 1;
  if (!ensure_dir(cfg.out_dir, err)) return 1;
  using clk = std::chrono::steady_clock;
  const auto t_render0 = clk::now();
  const std::vector<SimFrame> train = standing_frames(s, cfg.train_frames, cfg.seed * 2 + 1, LightRange{0, 0.1});
  const double render_ms =
      std::chrono::duration<double, std::milli>(clk::now() - t_render0).count() / std::max(1, cfg.train_frames);
  const auto t_train0 = clk::now();
  TrainedCube cube;
  if (!train_cube(train, v::TrainSpace::kLab, &cube, err)) return 1;
  const double train_ms = std::chrono::duration<double, std::milli>(clk::now() - t_train0).count();

  // Candidates: held-out standing frames and walking frames; show the ones with most in view.
  std::vector<SimFrame> cand = standing_frames(s, std::max(12, 4 * cfg.frames), cfg.seed * 2 + 2, LightRange{0, 0.2});
  std::vector<SimFrame> walk = walking_frames(s, 24, cfg.seed * 2 + 3, LightRange{0, 0.2});
  std::vector<std::pair<int, int>> order;  // (-interest, index)
  for (std::size_t i = 0; i < cand.size(); ++i) order.emplace_back(-interest(s, cand[i]), static_cast<int>(i));
  std::sort(order.begin(), order.end());
  std::vector<const SimFrame*> shown;
  for (int i = 0; i < cfg.frames && i < static_cast<int>(order.size()); ++i)
    shown.push_back(&cand[static_cast<std::size_t>(order[static_cast<std::size_t>(i)].second)]);
  int best_walk = 0, best_walk_score = -1;
  for (std::size_t i = 0; i < walk.size(); ++i) {
    const int sc = interest(s, walk[i]);
    if (sc > best_walk_score) {
      best_walk_score = sc;
      best_walk = static_cast<int>(i);
    }
  }
  if (!walk.empty()) shown.push_back(&walk[static_cast<std::size_t>(best_walk)]);

  const v::VisionParams params = params_for(s.world);
  auto ws = std::make_unique<v::VisionWorkspace>();
  auto res = std::make_unique<v::FrameResult>();
  ConditionStats stats;
  std::vector<StageTimes> times;
  std::ostringstream per_frame;
  for (std::size_t i = 0; i < shown.size(); ++i) {
    const SimFrame& f = *shown[i];
    StageTimes t;
    if (run_pipeline_timed(f, *cube.cube, params, *ws, *res, cfg.repeats, &t) != v::FrameStatus::kOk) {
      *err = "the pipeline refused a rendered frame";
      return 1;
    }
    times.push_back(t);
    ConditionStats one;
    score_frame(s, f, *ws, *res, static_cast<int>(i), &one);
    score_frame(s, f, *ws, *res, static_cast<int>(i), &stats);
    char name[64];
    std::snprintf(name, sizeof name, "frame_%02zu%s.png", i + 1, f.walking ? "_walking" : "");
    const std::string path = cfg.out_dir + "/" + name;
    const Canvas c = scaled(compose(f, *ws, *res), cfg.scale);
    if (!sim::io::write_png_rgb(path, c.w, c.h, c.rgb, err)) return 1;
    written->push_back(path);
    int vis = 0, det = 0;
    for (int k = 0; k < kObjectTypes; ++k) {
      vis += one.visible[static_cast<std::size_t>(k)];
      det += one.detected[static_cast<std::size_t>(k)];
    }
    int fp = 0;
    for (int k = 0; k < kObjectTypes; ++k) fp += one.false_pos[static_cast<std::size_t>(k)];
    std::string objs;
    for (int k = 0; k < res->objects.count; ++k) {
      const v::VisionObject& o = res->objects.objects[k];
      char b[128];
      std::snprintf(b, sizeof b, "%s%s %.2f m %.0f deg", objs.empty() ? "" : "; ",
                    object_type_name(static_cast<int>(o.type)), o.distance_mm / 1000.0,
                    o.bearing_urad * 1e-6 * 180.0 / 3.14159265358979);
      objs += b;
    }
    char row[512];
    std::snprintf(row, sizeof row,
                  "| %s | %s | (%.0f, %.0f) mm, %.0f deg; head %.0f/%.0f/%.0f deg; %.0f lux | %.1f %% | %d/%d, %d FP | %d/%d, %d FP | %s |\n",
                  name, f.walking ? "walking" : "standing", f.truth.body.x_mm, f.truth.body.y_mm,
                  f.truth.body.yaw_rad * 180 / 3.14159265358979, f.truth.head.tilt_rad * 180 / 3.14159265358979,
                  f.truth.head.pan_rad * 180 / 3.14159265358979, f.truth.head.nod_rad * 180 / 3.14159265358979,
                  f.lux, 100 * one.frame_accuracy[0], det, vis, fp, one.lines.detected,
                  one.lines.detectable, one.lines.false_pos, objs.empty() ? "-" : objs.c_str());
    per_frame << row;
  }
  StageTimes mean;
  for (const StageTimes& t : times) {
    mean.segment_us += t.segment_us / static_cast<double>(times.size());
    mean.regions_us += t.regions_us / static_cast<double>(times.size());
    mean.pose_us += t.pose_us / static_cast<double>(times.size());
    mean.objects_us += t.objects_us / static_cast<double>(times.size());
    mean.lines_us += t.lines_us / static_cast<double>(times.size());
  }
  int vis = 0, det = 0, fp = 0;
  for (int k = 0; k < kObjectTypes; ++k) {
    vis += stats.visible[static_cast<std::size_t>(k)];
    det += stats.detected[static_cast<std::size_t>(k)];
    fp += stats.false_pos[static_cast<std::size_t>(k)];
  }
  std::ostringstream md;
  md.setf(std::ios::fixed);
  md.precision(1);
  md << "# aibo-sim demo: " << s.world.name << "\n\n"
     << "Cube: LAB-trained (firmware/vision's nearest-neighbour training) from " << cfg.train_frames
     << " rendered frames with ground-truth labels (" << cube.samples << " pixels, "
     << cube.labelled_cells << " labelled cells of 262,144), seed " << cfg.seed << ".\n"
     << "Each PNG: original | segmented | regions (6 px or more, boxes) | recognised objects "
        "(boxes in the object's colour, beacons with a bar, horizon grey) | lines (edge points "
        "yellow, field lines pink, borders cyan, intersections red crosses).\n\n"
     << "| image | robot | pose, head tilt/pan/nod, light | pixel accuracy | objects detected | "
        "lines detected | reported objects |\n|---|---|---|---|---|---|---|\n"
     << per_frame.str() << "\n"
     << "Over these frames: pixel accuracy " << 100 * mean_of(stats.frame_accuracy) << " +- "
     << 100 * std_of(stats.frame_accuracy) << " %, objects " << det << "/" << vis << " with " << fp
     << " false positives, lines " << stats.lines.detected << "/" << stats.lines.detectable
     << " with " << stats.lines.false_pos << " false positives (definitions: docs/evaluation.md; "
     << "for the full figures run `aibo-sim eval --scenario " << cfg.scenario << "`).\n\n";
  md.precision(1);
  md << "## Per-stage cost (host wall time, std::chrono, mean of " << cfg.repeats
     << " runs per frame)\n\n| stage | us/frame |\n|---|---|\n"
     << "| segmentation + run-length encoding | " << mean.segment_us << " |\n"
     << "| regions (union-find) | " << mean.regions_us << " |\n"
     << "| camera pose + horizon | " << mean.pose_us << " |\n"
     << "| objects | " << mean.objects_us << " |\n"
     << "| lines | " << mean.lines_us << " |\n"
     << "| **sum** | **" << mean.total() << "** |\n\n"
     << "Rendering a frame with ground truth took " << render_ms << " ms, training the cube "
     << train_ms << " ms (host). Host times say little about the ERS-7's 576 MHz RM7000: see "
        "docs/budget.md for the instruction- and cache-counting estimate of the robot's cost.\n";
  const std::string md_path = cfg.out_dir + "/summary.md";
  const std::string text = md.str();
  if (!sim::io::write_file(md_path, text.data(), text.size(), err)) return 1;
  written->push_back(md_path);
  std::ostringstream js;
  js << "{\"scenario\": \"" << cfg.scenario << "\", \"frames\": " << shown.size()
     << ", \"pixel_accuracy_mean\": " << mean_of(stats.frame_accuracy)
     << ", \"objects_visible\": " << vis << ", \"objects_detected\": " << det
     << ", \"objects_false_positives\": " << fp << ", \"lines_detectable\": " << stats.lines.detectable
     << ", \"lines_detected\": " << stats.lines.detected << ", \"lines_false_positives\": "
     << stats.lines.false_pos << ", \"stage_us\": {\"segment_rle\": " << mean.segment_us
     << ", \"regions\": " << mean.regions_us << ", \"pose_horizon\": " << mean.pose_us
     << ", \"objects\": " << mean.objects_us << ", \"lines\": " << mean.lines_us
     << ", \"sum\": " << mean.total() << "}}\n";
  const std::string js_path = cfg.out_dir + "/summary.json";
  const std::string jtext = js.str();
  if (!sim::io::write_file(js_path, jtext.data(), jtext.size(), err)) return 1;
  written->push_back(js_path);
  return 0;
}

}  // namespace aibo::eval
