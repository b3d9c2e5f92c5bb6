#include "eval_core.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cmath>
#include <map>
#include <sstream>

#include "hal/openr_image_layout.h"
#include "host_sim/camera.h"
#include "host_sim/det_math.h"
#include "host_sim/lighting.h"
#include "host_sim/rng.h"
#include "host_sim/robot.h"
#include "host_sim/world_file.h"
#include "image_io.h"
#include "vision_host/vision_host.h"

namespace aibo::eval {

namespace v = aibo::vision;
using aibo::sim::GroundTruth;
using aibo::sim::World;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::int64_t kCameraPeriodNumUs = 100000;  // camera frame n at n * 100000 / 3 us

double uni(sim::Rng& r, double lo, double hi) { return lo + (hi - lo) * r.uniform(); }

bool is_target_kind(sim::ObjectKind k) {
  return k == sim::ObjectKind::kBall || k == sim::ObjectKind::kBeacon ||
         k == sim::ObjectKind::kGoal || k == sim::ObjectKind::kRobot;
}

// A start position on the floor, at least 300 mm from every object's reference point and inside
// the floor by 15 %.
void random_position(const World& w, sim::Rng& r, double* x, double* y) {
  for (int tries = 0; tries < 200; ++tries) {
    *x = uni(r, -0.4, 0.4) * w.floor.length_mm;
    *y = uni(r, -0.4, 0.4) * w.floor.width_mm;
    bool ok = true;
    for (const sim::Object& o : w.objects) {
      if (o.kind == sim::ObjectKind::kWall) continue;
      if (std::hypot(o.x_mm - *x, o.y_mm - *y) < 300.0) ok = false;
    }
    if (ok) return;
  }
}

// Yaw towards a random object the pipeline knows (or any direction, one time in five).
double random_yaw(const World& w, sim::Rng& r, double x, double y, bool* looking_at_object) {
  std::vector<int> targets;
  for (std::size_t i = 0; i < w.objects.size(); ++i)
    if (is_target_kind(w.objects[i].kind)) targets.push_back(static_cast<int>(i));
  *looking_at_object = !targets.empty() && r.uniform() >= 0.2;
  if (!*looking_at_object) return uni(r, -kPi, kPi);
  const std::size_t k = static_cast<std::size_t>(r.next_u64() % targets.size());
  const sim::Object& o = w.objects[static_cast<std::size_t>(targets[k])];
  return std::atan2(o.y_mm - y, o.x_mm - x) + uni(r, -0.35, 0.35);
}

sim::RenderInput base_input(Scene& s, double lux, std::uint64_t seed, std::uint32_t counter,
                            std::int64_t time_us) {
  sim::RenderInput in;
  in.camera = s.world.camera;
  in.light_scales = sim::light_scales_at(s.world.lighting, static_cast<double>(time_us) * 1e-3);
  in.light_gain = lux > 0 ? s.renderer->light_gain_for_lux(lux) : 1.0;
  in.seed = seed;
  in.frame_counter = counter;
  in.time_us = time_us;
  return in;
}

double pick_lux(const Scene& s, sim::Rng& r, LightRange light) {
  const double base = light.lux > 0 ? light.lux : sim::floor_lux_at(
      s.world.lighting, sim::light_scales_at(s.world.lighting, 0.0),
      s.world.lighting.reference_x_mm, s.world.lighting.reference_y_mm);
  return base * uni(r, 1.0 - light.spread, 1.0 + light.spread);
}

}  // namespace

bool load_scene(const std::string& scenario, const std::string& scenario_dir, Scene* out,
                std::string* err) {
  const std::string path =
      sim::is_scenario_name(scenario) ? sim::scenario_path(scenario_dir, scenario) : scenario;
  if (!sim::load_world_file(path, &out->world, err)) return false;
  out->renderer = std::make_unique<sim::Renderer>(out->world);
  return true;
}

std::vector<SimFrame> standing_frames(Scene& s, int n, std::uint64_t seed, LightRange light) {
  std::vector<SimFrame> frames;
  sim::Rng r(seed * 0x9e3779b97f4a7c15ULL + 17);
  for (int i = 0; i < n; ++i) {
    SimFrame f;
    f.lux = pick_lux(s, r, light);
    sim::RenderInput in = base_input(s, f.lux, seed * 1000003ULL + static_cast<std::uint64_t>(i),
                                     static_cast<std::uint32_t>(i), 0);
    random_position(s.world, r, &in.body.x_mm, &in.body.y_mm);
    bool at_object = false;
    in.body.yaw_rad = sim::dm::wrap_angle(random_yaw(s.world, r, in.body.x_mm, in.body.y_mm, &at_object));
    if (at_object) {
      in.head.tilt_rad = sim::dm::deg_to_rad(uni(r, -30.0, 0.0));
      in.head.pan_rad = sim::dm::deg_to_rad(uni(r, -25.0, 25.0));
      in.head.nod_rad = sim::dm::deg_to_rad(uni(r, -5.0, 25.0));
    } else {  // look at the floor in front (lines, junctions)
      in.head.tilt_rad = sim::dm::deg_to_rad(uni(r, -55.0, -20.0));
      in.head.pan_rad = sim::dm::deg_to_rad(uni(r, -40.0, 40.0));
      in.head.nod_rad = sim::dm::deg_to_rad(uni(r, 5.0, 30.0));
    }
    in.head = sim::clamp_head_angles(in.head);
    f.openr.resize(static_cast<std::size_t>(hal::openr::kFrameBytes));
    s.renderer->render(in, f.openr.data(), &f.truth);
    frames.push_back(std::move(f));
  }
  return frames;
}

// Legs of 2.4 s: accelerate from a random pose towards an object, walk at 150..250 mm/s turning
// slowly, the head sweeping left and right; every 4th camera frame after the first 0.6 s is kept.
std::vector<SimFrame> walking_frames(Scene& s, int n, std::uint64_t seed, LightRange light) {
  std::vector<SimFrame> frames;
  sim::Rng r(seed * 0xbf58476d1ce4e5b9ULL + 29);
  sim::RobotModel robot(s.world, seed ^ 0xa5a5ULL);
  int leg = 0;
  while (static_cast<int>(frames.size()) < n) {
    sim::BodyPose start;
    random_position(s.world, r, &start.x_mm, &start.y_mm);
    bool at_object = false;
    start.yaw_rad = sim::dm::wrap_angle(random_yaw(s.world, r, start.x_mm, start.y_mm, &at_object));
    sim::MotionRequest req;
    req.vx_mm_s = uni(r, 150.0, 250.0);
    req.omega_rad_s = uni(r, -0.3, 0.3);
    const double tilt = sim::dm::deg_to_rad(uni(r, -25.0, -5.0));
    const double nod = sim::dm::deg_to_rad(uni(r, 0.0, 15.0));
    const double pan_amp = sim::dm::deg_to_rad(uni(r, 15.0, 45.0));
    const double pan_w = uni(r, 1.5, 3.0), pan_phase = uni(r, 0.0, 2 * kPi);
    sim::HeadAngles head0{tilt, pan_amp * std::sin(pan_phase), nod};
    head0 = sim::clamp_head_angles(head0);
    robot.reset(start, head0);
    const double lux = pick_lux(s, r, light);
    std::uint32_t cam_frame = 0;
    for (std::int64_t t_us = 0; t_us < 2400000 && static_cast<int>(frames.size()) < n;
         t_us += 1000) {
      const double t = static_cast<double>(t_us) * 1e-6;
      req.head_target = sim::HeadAngles{tilt, pan_amp * std::sin(pan_w * t + pan_phase), nod};
      robot.step(req, 0.001);
      const std::int64_t due = static_cast<std::int64_t>(cam_frame) * kCameraPeriodNumUs / 3;
      if (due > t_us + 1000 || due < t_us) continue;
      const std::uint32_t k = cam_frame++;
      if (t_us < 600000 || k % 4 != 0) continue;
      const sim::RobotState& st = robot.state();
      SimFrame f;
      f.walking = true;
      f.lux = lux;
      sim::RenderInput in = base_input(s, lux, seed * 7919ULL + static_cast<std::uint64_t>(leg) * 131 + k,
                                       k, t_us);
      in.body = st.body;
      in.head = st.head;
      in.head_rate = st.head_rate;
      in.body_yaw_rate = st.omega_rad_s;
      f.openr.resize(static_cast<std::size_t>(hal::openr::kFrameBytes));
      s.renderer->render(in, f.openr.data(), &f.truth);
      frames.push_back(std::move(f));
    }
    ++leg;
  }
  return frames;
}

bool train_cube(const std::vector<SimFrame>& frames, v::TrainSpace space, TrainedCube* out,
                std::string* err) {
  std::vector<v::LabelledSample> samples;
  for (const SimFrame& f : frames) {
    sim::io::YcbcrImage img;
    sim::io::openr_to_image(f.openr.data(), &img);
    v::host::HostImage hi;
    hi.width = img.width;
    hi.height = img.height;
    hi.y = img.y;
    hi.cb = img.cb;
    hi.cr = img.cr;
    const int w = img.width, h = img.height;
    std::vector<std::uint8_t> mask(static_cast<std::size_t>(w * h), 255);
    for (int y = 1; y < h - 1; ++y)
      for (int x = 1; x < w - 1; ++x) {
        const std::uint8_t l = f.truth.labels[static_cast<std::size_t>(y * w + x)];
        bool uniform = true;
        for (int dy = -1; dy <= 1 && uniform; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            if (f.truth.labels[static_cast<std::size_t>((y + dy) * w + x + dx)] != l) uniform = false;
        if (y == h - 2 && x < hal::openr::kTagPixels + 1) uniform = false;
        if (uniform) mask[static_cast<std::size_t>(y * w + x)] = l;
      }
    const std::vector<v::LabelledSample> s = v::host::samples_from_image(hi, mask);
    samples.insert(samples.end(), s.begin(), s.end());
  }
  auto ws = std::make_unique<v::TrainingWorkspace>();
  v::TrainingParams tp;
  tp.space = space;
  const v::TrainStatus st = v::train_grid(samples.data(), samples.size(), tp, *ws);
  if (st != v::TrainStatus::kOk) {
    *err = "training failed (status " + std::to_string(static_cast<int>(st)) + ")";
    return false;
  }
  out->cube = std::make_unique<v::DefaultCube>();
  if (v::derive_cube(*ws, *out->cube) != v::TrainStatus::kOk) {
    *err = "deriving the cube failed";
    return false;
  }
  out->labelled_cells = ws->labelled_cells;
  out->samples = samples.size();
  return true;
}

v::VisionParams params_for(const World& w) {
  v::VisionParams p;
  // The world model says whether there is a field: no painted lines (the corridors), no line stage.
  p.lines.enabled = !w.lines.segments.empty();
  // Measurement knob (docs/evaluation.md, Lines): the edges a scan line may accept.
  if (const char* e = std::getenv("AIBO_EVAL_LINE_EDGES")) p.lines.max_edges_per_scan = std::atoi(e);
  if (const char* e = std::getenv("AIBO_EVAL_LINE_WIDTH_FACTOR")) p.lines.line_width_factor = std::atoi(e);
  if (const char* e = std::getenv("AIBO_EVAL_LINE_FURTHER_EVERY")) p.lines.further_scan_every = std::atoi(e);
  if (const char* e = std::getenv("AIBO_EVAL_LINE_SPACING")) p.lines.scan_spacing_px = std::atoi(e);
  if (const char* e = std::getenv("AIBO_EVAL_LINE_BEHIND_POINTS")) p.lines.min_behind_line_points = std::atoi(e);
  if (const char* e = std::getenv("AIBO_EVAL_LINE_AFTER_BEHIND")) p.lines.further_after_behind = std::atoi(e) != 0;
  if (const char* e = std::getenv("AIBO_EVAL_LINE_MIN_GREEN")) p.lines.min_green_px = std::atoi(e);
  if (const char* e = std::getenv("AIBO_EVAL_LINE_EDGES_AFTER_BEHIND")) p.lines.max_edges_after_behind = std::atoi(e);
  if (const char* e = std::getenv("AIBO_EVAL_LINE_END_BEND_Q4")) p.lines.end_bend_q4 = std::atoi(e);
  if (const char* e = std::getenv("AIBO_EVAL_LINE_BEND_SPLIT")) p.lines.bend_split = std::atoi(e) != 0;
  if (const char* e = std::getenv("AIBO_EVAL_LINE_WALL_DIP")) p.lines.wall_dip_px = std::atoi(e);
  if (const char* e = std::getenv("AIBO_EVAL_LINE_CORNER_RES_Q4")) p.lines.corner_residual_q4 = std::atoi(e);
  if (const char* e = std::getenv("AIBO_EVAL_LINE_CORNER_SIN")) p.lines.corner_min_sin_q14 = std::atoi(e);
  if (const char* e = std::getenv("AIBO_EVAL_LINE_GAP_ENDS")) p.lines.drop_gap_ends = std::atoi(e) != 0;
  if (const char* e = std::getenv("AIBO_EVAL_LINE_SHORT_CORNER")) p.lines.keep_short_corner = std::atoi(e) != 0;
  if (const char* e = std::getenv("AIBO_EVAL_LINE_CUT_ALONG")) p.lines.cut_along_scan = std::atoi(e) != 0;
  if (const char* e = std::getenv("AIBO_EVAL_LINE_SHORT_RESIDUAL_Q4")) p.lines.max_short_residual_q4 = std::atoi(e);
  if (const char* e = std::getenv("AIBO_EVAL_LINE_CROSS_BEYOND_BORDER_Q4")) p.lines.cross_beyond_border_q4 = std::atoi(e);
  if (const char* e = std::getenv("AIBO_EVAL_LINE_START_SLOPE")) p.lines.chain_start_slope = std::atoi(e);
  if (const char* e = std::getenv("AIBO_EVAL_LINE_HIDDEN_GAPS")) p.lines.hidden_gap_chains = std::atoi(e) != 0;
  if (const char* e = std::getenv("AIBO_EVAL_LINE_CROSS")) p.lines.cross_scan_spacing_px = std::atoi(e);
  if (const char* e = std::getenv("AIBO_EVAL_LINE_CROSS_POINTS")) p.lines.min_cross_line_points = std::atoi(e);
  if (const char* e = std::getenv("AIBO_EVAL_LINE_REACH")) p.lines.further_reach_px = std::atoi(e);
  if (const char* e = std::getenv("AIBO_EVAL_WALK_WALL_DIP")) p.walking_lines.wall_dip_px = std::atoi(e);
  if (const char* e = std::getenv("AIBO_EVAL_WALK_REACH")) p.walking_lines.further_reach_px = std::atoi(e);
  if (const char* e = std::getenv("AIBO_EVAL_LINE_OFFSET_Q4")) p.lines.max_point_offset_q4 = std::atoi(e);
  if (const char* e = std::getenv("AIBO_EVAL_LINE_RESIDUAL_Q4")) p.lines.max_residual_q4 = std::atoi(e);
  if (const char* e = std::getenv("AIBO_EVAL_LINE_MIN_POINTS")) p.lines.min_line_points = std::atoi(e);
  p.camera.body_height_dmm =
      static_cast<std::int32_t>(std::lround(sim::BodyPose{}.height_mm * 10.0));
  // The world model says which object types there are (the corridors: no goals, but boxes of
  // the goals' colours): the recogniser reports only those.
  unsigned types = 0;
  for (const sim::Object& o : w.objects) {
    using T = v::ObjectType;
    switch (o.kind) {
      case sim::ObjectKind::kBall: types |= v::object_type_bit(T::kBall); break;
      case sim::ObjectKind::kBeacon:
        types |= v::object_type_bit(T::kBeaconPinkOverYellow) |
                 v::object_type_bit(T::kBeaconYellowOverPink) |
                 v::object_type_bit(T::kBeaconPinkOverBlue) |
                 v::object_type_bit(T::kBeaconBlueOverPink);
        break;
      case sim::ObjectKind::kGoal: types |= v::kGoalTypes; break;
      case sim::ObjectKind::kRobot:
        types |= v::object_type_bit(T::kRobotRed) | v::object_type_bit(T::kRobotDarkBlue);
        break;
      default: break;
    }
  }
  p.objects.types = static_cast<std::uint16_t>(types);
  bool goal_seen = false, robot_seen = false;
  for (const sim::Primitive& pr : w.primitives) {
    const sim::Object& o = w.objects[static_cast<std::size_t>(pr.object)];
    if (o.kind == sim::ObjectKind::kBall && pr.radius_mm > 0)
      p.objects.ball_diameter_mm = static_cast<std::int32_t>(std::lround(2 * pr.radius_mm));
    // Goals and robots: the top of their highest part (a goal's roof, a robot's head).
    if (o.kind == sim::ObjectKind::kGoal || o.kind == sim::ObjectKind::kRobot) {
      const bool goal = o.kind == sim::ObjectKind::kGoal;
      std::int32_t& h = goal ? p.objects.goal_height_mm : p.objects.robot_height_mm;
      bool& seen = goal ? goal_seen : robot_seen;
      const auto top = static_cast<std::int32_t>(std::lround(pr.z_mm + pr.sz_mm));
      h = seen ? std::max(h, top) : top;
      seen = true;
    }
    if (o.kind == sim::ObjectKind::kBeacon) {
      double lo = 1e9, hi = -1e9;
      for (const sim::Band& b : pr.bands) {
        const sim::Label l = w.materials[static_cast<std::size_t>(b.material)].label;
        if (l == sim::Label::kPink || l == sim::Label::kYellow || l == sim::Label::kBlue) {
          lo = std::min(lo, b.z0_mm);
          hi = std::max(hi, b.z1_mm);
        }
      }
      if (hi > lo) p.objects.beacon_height_mm = static_cast<std::int32_t>(std::lround(hi - lo));
      if (pr.radius_mm > 0)
        p.objects.beacon_diameter_mm = static_cast<std::int32_t>(std::lround(2 * pr.radius_mm));
    }
  }
  return p;
}

v::CameraPose pose_of(const GroundTruth& t) {
  auto urad = [](double rad) { return static_cast<std::int32_t>(std::lround(rad * 1e6)); };
  v::CameraPose p{};
  p.head_tilt_urad = urad(t.head.tilt_rad);
  p.head_pan_urad = urad(t.head.pan_rad);
  p.head_nod_urad = urad(t.head.nod_rad);
  p.body_tilt_urad = urad(t.body.pitch_rad);
  p.body_roll_urad = urad(t.body.roll_rad);
  return p;
}

v::FrameStatus run_pipeline(const SimFrame& f, const v::DefaultCube& cube,
                            const v::VisionParams& p, v::VisionWorkspace& ws,
                            v::FrameResult& out) {
  // The simulated robot knows whether it walks, as the robot's VisionConsumer does.
  if (p.walking == f.walking)
    return v::process_frame(f.openr.data(), f.openr.size(), hal::openr::kDataTypeYCrCbHpf,
                            hal::openr::kWidth, hal::openr::kHeight, pose_of(f.truth), cube, p,
                            ws, out);
  v::VisionParams q = p;
  q.walking = f.walking;
  return v::process_frame(f.openr.data(), f.openr.size(), hal::openr::kDataTypeYCrCbHpf,
                          hal::openr::kWidth, hal::openr::kHeight, pose_of(f.truth), cube, q, ws,
                          out);
}

v::FrameStatus run_pipeline_timed(const SimFrame& f, const v::DefaultCube& cube,
                                  const v::VisionParams& p, v::VisionWorkspace& ws,
                                  v::FrameResult& out, int repeats, StageTimes* t) {
  // The whole call first: the result we report is process_frame()'s.
  const v::FrameStatus st = run_pipeline(f, cube, p, ws, out);
  if (st != v::FrameStatus::kOk) return st;
  using clk = std::chrono::steady_clock;
  auto us = [](clk::time_point a, clk::time_point b) {
    return std::chrono::duration<double, std::micro>(b - a).count();
  };
  *t = StageTimes{};
  v::YCbCrFrame view{};
  v::openr_frame_view(f.openr.data(), f.openr.size(), hal::openr::kDataTypeYCrCbHpf,
                      hal::openr::kWidth, hal::openr::kHeight, &view);
  const v::CameraPose pose = pose_of(f.truth);
  auto objects = std::make_unique<v::ObjectList>();
  auto lines = std::make_unique<v::LineResult>();
  const int n = std::max(1, repeats);
  for (int i = 0; i < n; ++i) {
    const auto t0 = clk::now();
    v::segment_and_encode(view, cube, p.run_mask, ws.labels, ws.runs);
    const auto t1 = clk::now();
    v::form_regions(ws.runs, p.merge_gap_px, ws.regions);
    const auto t2 = clk::now();
    const v::CameraFrame cam = v::camera_frame(pose, p.camera);
    const v::Horizon hz = v::compute_horizon(cam, view.width);
    const auto t3 = clk::now();
    v::recognise_objects(ws.regions, view.width, view.height, cam, hz, p.objects, *objects,
                         &ws.labels);
    const auto t4 = clk::now();
    v::detect_lines(ws.labels, &view, cam, hz, p.lines, *lines);
    const auto t5 = clk::now();
    t->segment_us += us(t0, t1);
    t->regions_us += us(t1, t2);
    t->pose_us += us(t2, t3);
    t->objects_us += us(t3, t4);
    t->lines_us += us(t4, t5);
  }
  t->segment_us /= n;
  t->regions_us /= n;
  t->pose_us /= n;
  t->objects_us /= n;
  t->lines_us /= n;
  return st;
}

std::vector<std::uint8_t> segmented_labels(const v::VisionWorkspace& ws) {
  std::vector<std::uint8_t> out(static_cast<std::size_t>(hal::openr::kWidth * hal::openr::kHeight));
  for (int y = 0; y < hal::openr::kHeight; ++y)
    for (int x = 0; x < hal::openr::kWidth; ++x)
      out[static_cast<std::size_t>(y * hal::openr::kWidth + x)] = ws.labels.px[y][x];
  return out;
}

namespace {

// The colour labels an object shows (beacons: top band first), from its primitives.
std::vector<sim::Label> object_colours(const World& w, int object) {
  std::vector<std::pair<double, sim::Label>> bands;
  for (const sim::Primitive& pr : w.primitives) {
    if (pr.object != object) continue;
    for (const sim::Band& b : pr.bands) {
      const sim::Label l = w.materials[static_cast<std::size_t>(b.material)].label;
      if (l != sim::Label::kWhite && l != sim::Label::kGreen && l != sim::Label::kUnknown)
        bands.emplace_back(b.z0_mm, l);
    }
  }
  std::sort(bands.begin(), bands.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<sim::Label> out;
  for (const auto& b : bands)
    if (std::find(out.begin(), out.end(), b.second) == out.end()) out.push_back(b.second);
  return out;
}

}  // namespace

int world_object_type(const World& w, int object) {
  const sim::Object& o = w.objects[static_cast<std::size_t>(object)];
  const std::vector<sim::Label> c = object_colours(w, object);
  using L = sim::Label;
  switch (o.kind) {
    case sim::ObjectKind::kBall:
      return c.size() == 1 && c[0] == L::kOrange ? 0 : -1;
    case sim::ObjectKind::kBeacon:
      if (c.size() != 2) return -1;
      if (c[0] == L::kPink && c[1] == L::kYellow) return 1;
      if (c[0] == L::kYellow && c[1] == L::kPink) return 2;
      if (c[0] == L::kPink && c[1] == L::kBlue) return 3;
      if (c[0] == L::kBlue && c[1] == L::kPink) return 4;
      return -1;
    case sim::ObjectKind::kGoal:
      if (c.size() == 1 && c[0] == L::kYellow) return 5;
      if (c.size() == 1 && c[0] == L::kBlue) return 6;
      return -1;
    case sim::ObjectKind::kRobot:
      if (c.size() == 1 && c[0] == L::kRed) return 7;
      if (c.size() == 1 && c[0] == L::kDarkBlue) return 8;
      return -1;
    default:
      return -1;
  }
}

std::vector<TruthObject> truth_objects(const World& w, const GroundTruth& t) {
  std::vector<TruthObject> out;
  const int wd = sim::kImageWidth, ht = sim::kImageHeight;
  for (const sim::VisibleObject& vo : t.objects) {
    TruthObject o;
    o.world_index = vo.object;
    o.type = world_object_type(w, vo.object);
    o.distance_mm = vo.distance_mm;
    o.bearing_rad = vo.bearing_rad;
    const std::vector<sim::Label> colours = object_colours(w, vo.object);
    std::vector<int> per(colours.size(), 0);
    for (int y = 0; y < ht; ++y)
      for (int x = 0; x < wd; ++x) {
        const std::size_t i = static_cast<std::size_t>(y * wd + x);
        if (t.object_ids[i] != vo.object + 1) continue;
        const auto l = static_cast<sim::Label>(t.labels[i]);
        for (std::size_t k = 0; k < colours.size(); ++k)
          if (colours[k] == l) {
            ++per[k];
            ++o.coloured_px;
            if (o.box.empty()) o.box = Box{x, y, x, y};
            o.box.x0 = std::min(o.box.x0, x);
            o.box.y0 = std::min(o.box.y0, y);
            o.box.x1 = std::max(o.box.x1, x);
            o.box.y1 = std::max(o.box.y1, y);
          }
      }
    switch (o.type) {
      case 0: o.visible = o.coloured_px >= kMinBallPx; break;
      case 1: case 2: case 3: case 4:
        o.visible = per.size() == 2 && per[0] >= kMinBeaconBandPx && per[1] >= kMinBeaconBandPx;
        break;
      case 5: case 6: o.visible = o.coloured_px >= kMinGoalPx; break;
      case 7: case 8: o.visible = o.coloured_px >= kMinRobotPx; break;
      default: o.visible = false;
    }
    out.push_back(o);
  }
  return out;
}

std::vector<ReportedObject> reported_objects(const v::FrameResult& r) {
  std::vector<ReportedObject> out;
  for (int i = 0; i < r.objects.count; ++i) {
    const v::VisionObject& o = r.objects.objects[i];
    ReportedObject ro;
    ro.type = static_cast<int>(o.type);
    ro.box = Box{o.x_min, o.y_min, o.x_max, o.y_max};
    ro.distance_mm = o.distance_mm;
    ro.bearing_rad = static_cast<double>(o.bearing_urad) * 1e-6;
    out.push_back(ro);
  }
  return out;
}

void truth_lines(const Scene& s, const GroundTruth& t, std::vector<TruthLinePiece>* pieces,
                 std::vector<TruthJunction>* junctions) {
  const World& w = s.world;
  const sim::Intrinsics& k = s.renderer->intrinsics();
  const int nseg = static_cast<int>(w.lines.segments.size());
  const double half_w = w.lines.width_mm * 0.5;
  pieces->clear();
  junctions->clear();
  for (const sim::VisibleLine& vl : t.lines) {
    TruthLinePiece p;
    p.feature = vl.feature;
    p.circle = vl.feature >= nseg;
    p.centre_in_view = vl.centre_in_view;
    // The renderer finds a piece's ends by sampling the line every 20 mm (2 mm for a piece of one
    // such sample): the true end of the visible part lies up to that much beyond, so extend by
    // that much (within the painted segment).
    double x0 = vl.x0_mm, y0 = vl.y0_mm, x1 = vl.x1_mm, y1 = vl.y1_mm;
    // The paint's round cap: a piece that reaches its segment's end goes on half a line width
    // beyond it on the floor (the renderer paints each segment as the points within half a width
    // of it; at a corner the cap lies in the other line's paint). Matched against, not measured:
    // it is no part of the piece's length for detectable().
    double cap0 = 0, cap1 = 0;
    {
      const double ex = x1 - x0, ey = y1 - y0, el = std::hypot(ex, ey);
      if (el > 0) {
        double ext0 = vl.end_step_mm, ext1 = vl.end_step_mm;
        if (!p.circle) {
          const sim::LineSegment& sg = w.lines.segments[static_cast<std::size_t>(vl.feature)];
          const double to_end0 = std::min(std::hypot(x0 - sg.x0_mm, y0 - sg.y0_mm),
                                          std::hypot(x0 - sg.x1_mm, y0 - sg.y1_mm));
          const double to_end1 = std::min(std::hypot(x1 - sg.x0_mm, y1 - sg.y0_mm),
                                          std::hypot(x1 - sg.x1_mm, y1 - sg.y1_mm));
          ext0 = std::min(ext0, to_end0);
          ext1 = std::min(ext1, to_end1);
          if (ext0 >= to_end0) cap0 = half_w;
          if (ext1 >= to_end1) cap1 = half_w;
        }
        x0 -= ex / el * ext0;
        y0 -= ey / el * ext0;
        x1 += ex / el * ext1;
        y1 += ey / el * ext1;
      }
    }
    const double dx = x1 - x0, dy = y1 - y0;
    const double len = std::hypot(dx, dy);
    if (len <= 0) continue;
    const double nx = -dy / len, ny = dx / len;
    const int n = std::clamp(static_cast<int>(len / 10.0), 1, 600);
    int in_image = 0, white = 0;
    for (int i = 0; i <= n; ++i) {
      const double f = static_cast<double>(i) / n;
      const double x = x0 + f * dx, y = y0 + f * dy;
      const double c[3] = {x, y, 0}, a[3] = {x + nx * half_w, y + ny * half_w, 0},
                   b[3] = {x - nx * half_w, y - ny * half_w, 0};
      double u = 0, vv = 0, ua = 0, va = 0, ub = 0, vb = 0;
      if (!sim::project_point(k, t.camera, c, &u, &vv)) continue;
      double hw = 0;
      if (sim::project_point(k, t.camera, a, &ua, &va)) hw = std::max(hw, std::hypot(ua - u, va - vv));
      if (sim::project_point(k, t.camera, b, &ub, &vb)) hw = std::max(hw, std::hypot(ub - u, vb - vv));
      p.pts.push_back(Pt{u, vv});
      p.half_width_px.push_back(hw);
      const long iu = std::lround(u), iv = std::lround(vv);
      if (iu >= 0 && iv >= 0 && iu < sim::kImageWidth && iv < sim::kImageHeight) {
        ++in_image;
        if (t.labels[static_cast<std::size_t>(iv * sim::kImageWidth + iu)] ==
            static_cast<std::uint8_t>(sim::Label::kWhite))
          ++white;
      }
    }
    p.white_fraction = in_image ? static_cast<double>(white) / in_image : 0.0;
    if (p.pts.empty()) continue;
    // The caps, as one more point at each end that has one (its half width the end's).
    const auto cap_point = [&](double cap, double sx, double sy, bool front) {
      const double c[3] = {sx * cap + (front ? x0 : x1), sy * cap + (front ? y0 : y1), 0};
      double u = 0, vv = 0;
      if (cap <= 0 || !sim::project_point(k, t.camera, c, &u, &vv)) return;
      if (front) {
        p.pts.insert(p.pts.begin(), Pt{u, vv});
        p.half_width_px.insert(p.half_width_px.begin(), p.half_width_px.front());
        p.cap_front = true;
      } else {
        p.pts.push_back(Pt{u, vv});
        p.half_width_px.push_back(p.half_width_px.back());
        p.cap_back = true;
      }
    };
    cap_point(cap0, -dx / len, -dy / len, true);
    cap_point(cap1, dx / len, dy / len, false);
    pieces->push_back(std::move(p));
  }
  // Every junction of the world's straight segments, projected (in view or not) ...
  for (int i = 0; i < nseg; ++i)
    for (int j = i + 1; j < nseg; ++j) {
      const sim::LineSegment& a = w.lines.segments[static_cast<std::size_t>(i)];
      const sim::LineSegment& b = w.lines.segments[static_cast<std::size_t>(j)];
      const double rx = a.x1_mm - a.x0_mm, ry = a.y1_mm - a.y0_mm;
      const double sx = b.x1_mm - b.x0_mm, sy = b.y1_mm - b.y0_mm;
      const double den = rx * sy - ry * sx;
      if (std::fabs(den) < 1e-9) continue;
      const double qx = b.x0_mm - a.x0_mm, qy = b.y0_mm - a.y0_mm;
      const double ta = (qx * sy - qy * sx) / den, tb = (qx * ry - qy * rx) / den;
      const double la = std::hypot(rx, ry), lb = std::hypot(sx, sy);
      if (ta * la < -1 || ta * la > la + 1 || tb * lb < -1 || tb * lb > lb + 1) continue;
      const double p3[3] = {a.x0_mm + ta * rx, a.y0_mm + ta * ry, 0};
      TruthJunction jn;
      jn.feature_a = i;
      jn.feature_b = j;
      if (sim::project_point(k, t.camera, p3, &jn.p.u, &jn.p.v)) junctions->push_back(jn);
    }
  // ... and the renderer's visible ones (these also hold the centre-circle crossings).
  for (const sim::VisibleIntersection& vi : t.intersections) {
    TruthJunction jn;
    jn.feature_a = vi.feature_a;
    jn.feature_b = vi.feature_b;
    jn.p = Pt{vi.u, vi.v};
    jn.in_view = true;
    junctions->push_back(jn);
  }
}

void reported_lines(const v::FrameResult& r, const GroundTruth& t, std::vector<ReportedLine>* lines,
                    std::vector<ReportedJunction>* junctions) {
  lines->clear();
  junctions->clear();
  auto floorish = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= sim::kImageWidth || y >= sim::kImageHeight) return false;
    const std::uint8_t id = t.object_ids[static_cast<std::size_t>(y * sim::kImageWidth + x)];
    return id == sim::kTruthFloor || id == sim::kTruthLine;
  };
  for (int i = 0; i < r.lines.line_count; ++i) {
    const v::FieldLine& fl = r.lines.lines[i];
    ReportedLine l;
    l.x0 = fl.x0_q4 / 16.0;
    l.y0 = fl.y0_q4 / 16.0;
    l.x1 = fl.x1_q4 / 16.0;
    l.y1 = fl.y1_q4 / 16.0;
    l.border = fl.type == v::LineType::kBorder;
    {
      int on_edge = 0;
      for (int s = 0; s < kLineSamples; ++s) {
        const double f = static_cast<double>(s) / (kLineSamples - 1);
        const int x = static_cast<int>(std::lround(l.x0 + f * (l.x1 - l.x0)));
        const int y = static_cast<int>(std::lround(l.y0 + f * (l.y1 - l.y0)));
        bool edge = false;
        for (int d = -5; d <= 5 && !edge; ++d) edge = floorish(x, y + d) && !floorish(x, y + d - 1) &&
                                                      y + d - 1 >= 0;
        on_edge += edge ? 1 : 0;
      }
      l.on_floor_edge = on_edge >= kLineSamples - 1;
    }
    lines->push_back(l);
  }
  for (int i = 0; i < r.lines.intersection_count; ++i) {
    const v::LineIntersection& li = r.lines.intersections[i];
    ReportedJunction j;
    j.p = Pt{li.x_q4 / 16.0, li.y_q4 / 16.0};
    j.with_border = r.lines.lines[li.line_a].type == v::LineType::kBorder ||
                    r.lines.lines[li.line_b].type == v::LineType::kBorder;
    junctions->push_back(j);
  }
}

double mean_of(const std::vector<double>& x) {
  if (x.empty()) return 0;
  double s = 0;
  for (double d : x) s += d;
  return s / static_cast<double>(x.size());
}

double std_of(const std::vector<double>& x) {
  if (x.size() < 2) return 0;
  const double m = mean_of(x);
  double s = 0;
  for (double d : x) s += (d - m) * (d - m);
  return std::sqrt(s / static_cast<double>(x.size() - 1));
}

namespace {

std::string describe_box(const World& w, const GroundTruth& t, const Box& b) {
  std::map<std::string, int> counts;
  for (int y = std::max(0, b.y0); y <= std::min(sim::kImageHeight - 1, b.y1); ++y)
    for (int x = std::max(0, b.x0); x <= std::min(sim::kImageWidth - 1, b.x1); ++x) {
      const std::uint8_t id = t.object_ids[static_cast<std::size_t>(y * sim::kImageWidth + x)];
      std::string what = id == sim::kTruthFloor  ? "floor"
                         : id == sim::kTruthLine ? "line"
                         : id == sim::kTruthNothing
                             ? "background"
                             : w.objects[static_cast<std::size_t>(id - 1)].name;
      what += std::string("/") + sim::label_name(static_cast<sim::Label>(
                                     t.labels[static_cast<std::size_t>(y * sim::kImageWidth + x)]));
      ++counts[what];
    }
  std::string best;
  int n = -1;
  for (const auto& kv : counts)
    if (kv.second > n) {
      n = kv.second;
      best = kv.first;
    }
  return best;
}

// With AIBO_EVAL_OBJECTS_DEBUG naming a folder: original | segmented | ground-truth labels of a
// frame with a missed object or a large distance error, as a PNG.
void write_debug_sheet(const SimFrame& f, const std::vector<std::uint8_t>& seg, int frame_index,
                       const char* env_name = "AIBO_EVAL_OBJECTS_DEBUG") {
  const char* env = std::getenv(env_name);
  const std::string dir = env != nullptr ? env : "";
  if (dir.empty() || dir == "1") return;
  sim::io::YcbcrImage img;
  sim::io::openr_to_image(f.openr.data(), &img);
  std::vector<std::uint8_t> orig, sg, tr;
  sim::io::ycbcr_to_rgb(img, &orig);
  sim::io::labels_to_rgb(seg, &sg);
  sim::io::labels_to_rgb(f.truth.labels, &tr);
  const int w = sim::kImageWidth, h = sim::kImageHeight;
  std::vector<std::uint8_t> sheet(static_cast<std::size_t>(3 * w * h * 3));
  for (int y = 0; y < h; ++y)
    for (int k = 0; k < 3; ++k) {
      const std::vector<std::uint8_t>& src = k == 0 ? orig : k == 1 ? sg : tr;
      std::copy_n(src.begin() + static_cast<std::ptrdiff_t>(y * w * 3), w * 3,
                  sheet.begin() + static_cast<std::ptrdiff_t>((y * 3 * w + k * w) * 3));
    }
  std::string e;
  sim::io::write_png_rgb(dir + "/" + (f.walking ? "walk" : "stand") + "_" +
                             std::to_string(frame_index) + ".png",
                         3 * w, h, sheet, &e);
}

}  // namespace

void score_frame(const Scene& s, const SimFrame& f, const v::VisionWorkspace& ws,
                 const v::FrameResult& res, int frame_index, ConditionStats* c) {
  ++c->frames;
  const std::vector<std::uint8_t> seg = segmented_labels(ws);
  const PixelScore ps = score_pixels(f.truth.labels.data(), seg.data(), sim::kImageWidth,
                                     sim::kImageHeight);
  c->pixels.add(ps);
  c->frame_accuracy.push_back(ps.accuracy());

  const std::vector<TruthObject> to = truth_objects(s.world, f.truth);
  const std::vector<ReportedObject> ro = reported_objects(res);
  const ObjectScore os = score_objects(to, ro);
  for (int k = 0; k < kObjectTypes; ++k) {
    const auto i = static_cast<std::size_t>(k);
    c->visible[i] += os.visible[i];
    c->detected[i] += os.detected[i];
    c->false_pos[i] += os.false_pos[i];
    c->duplicates[i] += os.duplicates[i];
    c->ignored[i] += os.ignored[i];
  }
  if (os.total_false_pos() > 0) ++c->frames_with_false_pos;
  for (int r : os.false_pos_reports) {
    FalsePositive fp;
    fp.frame = frame_index;
    fp.type = ro[static_cast<std::size_t>(r)].type;
    fp.box = ro[static_cast<std::size_t>(r)].box;
    fp.under = describe_box(s.world, f.truth, fp.box);
    if (std::getenv("AIBO_EVAL_OBJECTS_DEBUG") != nullptr) {
      std::fprintf(stderr, "%s frame %d: false positive %s box (%d,%d)-(%d,%d)\n",
                   f.walking ? "walking" : "standing", frame_index, object_type_name(fp.type),
                   fp.box.x0, fp.box.y0, fp.box.x1, fp.box.y1);
      const Box near{fp.box.x0 - 4, fp.box.y0 - 4, fp.box.x1 + 4, fp.box.y1 + 4};
      for (int ri = 0; ri < ws.regions.count; ++ri) {
        const v::Region& rg = ws.regions.regions[ri];
        if (rg.label == v::label_index(v::Label::kWhite) ||
            rg.label == v::label_index(v::Label::kGreen) ||
            !boxes_intersect(near, Box{rg.x_min, rg.y_min, rg.x_max, rg.y_max}))
          continue;
        std::fprintf(stderr, "    region %d label %d box (%d,%d)-(%d,%d) px %d density %d/256\n",
                     ri, rg.label, rg.x_min, rg.y_min, rg.x_max, rg.y_max, rg.pixels,
                     rg.density_q8);
      }
    }
    c->false_positives.push_back(fp);
  }
  for (const ObjectMatch& m : os.matches) {
    const TruthObject& t = to[static_cast<std::size_t>(m.truth)];
    const ReportedObject& r = ro[static_cast<std::size_t>(m.report)];
    ObjectErrors& e = c->errors[static_cast<std::size_t>(t.type)];
    e.distance_abs_mm.push_back(std::fabs(r.distance_mm - t.distance_mm));
    e.distance_rel.push_back(t.distance_mm > 0 ? std::fabs(r.distance_mm - t.distance_mm) / t.distance_mm : 0);
    double db = r.bearing_rad - t.bearing_rad;
    while (db > kPi) db -= 2 * kPi;
    while (db < -kPi) db += 2 * kPi;
    e.bearing_abs_deg.push_back(std::fabs(db) * 180.0 / kPi);
    if (std::getenv("AIBO_EVAL_OBJECTS_DEBUG") != nullptr)
      std::fprintf(stderr, "%s frame %d: %s truth %.0f mm %.1f deg, reported %.0f mm %.1f deg, "
                   "box (%d,%d)-(%d,%d) truth box (%d,%d)-(%d,%d)\n",
                   f.walking ? "walking" : "standing", frame_index, object_type_name(t.type),
                   t.distance_mm, t.bearing_rad * 180.0 / kPi, r.distance_mm,
                   r.bearing_rad * 180.0 / kPi, r.box.x0, r.box.y0, r.box.x1, r.box.y1, t.box.x0,
                   t.box.y0, t.box.x1, t.box.y1);
    if (t.distance_mm > 0 && std::fabs(r.distance_mm - t.distance_mm) > 0.5 * t.distance_mm)
      write_debug_sheet(f, seg, frame_index);
  }
  // Why each visible object was missed: its colour pixels segmented right, or not.
  for (std::size_t i = 0; i < to.size(); ++i) {
    const TruthObject& t = to[i];
    if (!t.visible || t.type < 0) continue;
    bool hit = false;
    for (const ObjectMatch& m : os.matches) hit = hit || m.truth == static_cast<int>(i);
    if (hit) continue;
    int right = 0, all = 0;
    for (int y = t.box.y0; y <= t.box.y1; ++y)
      for (int x = t.box.x0; x <= t.box.x1; ++x) {
        const std::size_t p = static_cast<std::size_t>(y * sim::kImageWidth + x);
        if (f.truth.object_ids[p] != t.world_index + 1) continue;
        const std::uint8_t l = f.truth.labels[p];
        if (l == static_cast<std::uint8_t>(sim::Label::kWhite) ||
            l == static_cast<std::uint8_t>(sim::Label::kUnknown))
          continue;
        ++all;
        right += seg[p] == l ? 1 : 0;
      }
    const int cause = all > 0 && 2 * right >= all ? kMissRecognition : kMissSegmentation;
    ++c->miss_cause[static_cast<std::size_t>(t.type)][static_cast<std::size_t>(cause)];
    std::ostringstream o;
    o << "frame " << frame_index << ": " << object_type_name(t.type) << " at "
      << std::lround(t.distance_mm) << " mm, box (" << t.box.x0 << "," << t.box.y0 << ")-("
      << t.box.x1 << "," << t.box.y1 << "), " << t.coloured_px << " coloured px, "
      << (all > 0 ? 100 * right / all : 0) << " % segmented right ("
      << (cause == kMissRecognition ? "recognition" : "segmentation") << ")";
    c->object_miss_notes.push_back(o.str());
    if (std::getenv("AIBO_EVAL_OBJECTS_DEBUG") != nullptr) {  // the regions over a miss
      std::fprintf(stderr, "%s %s\n", f.walking ? "walking" : "standing", o.str().c_str());
      for (int ri = 0; ri < ws.regions.count; ++ri) {
        const v::Region& rg = ws.regions.regions[ri];
        if (rg.pixels < 4 || rg.label == v::label_index(v::Label::kWhite) ||
            rg.label == v::label_index(v::Label::kGreen) ||
            !boxes_intersect(t.box, Box{rg.x_min, rg.y_min, rg.x_max, rg.y_max}))
          continue;
        std::fprintf(stderr, "    region %d label %d box (%d,%d)-(%d,%d) px %d density %d/256\n",
                     ri, rg.label, rg.x_min, rg.y_min, rg.x_max, rg.y_max, rg.pixels,
                     rg.density_q8);
      }
      for (const ReportedObject& r : ro)
        std::fprintf(stderr, "    reported %s box (%d,%d)-(%d,%d)\n", object_type_name(r.type),
                     r.box.x0, r.box.y0, r.box.x1, r.box.y1);
      write_debug_sheet(f, seg, frame_index);
    }
  }

  std::vector<TruthLinePiece> pieces;
  std::vector<TruthJunction> junctions;
  truth_lines(s, f.truth, &pieces, &junctions);
  std::vector<ReportedLine> lines;
  std::vector<ReportedJunction> rj;
  reported_lines(res, f.truth, &lines, &rj);
  const LineScore ls = score_lines(pieces, lines, junctions, rj, sim::kImageWidth, sim::kImageHeight);
  // With AIBO_EVAL_LINES_DEBUG naming a folder: the sheet of every frame with a missed line piece
  // or a line or intersection false positive (tools/eval_line_overlay.py draws AIBO_EVAL_DEBUG's output on it).
  if (!ls.missed_pieces.empty() || ls.false_pos > 0 || ls.junctions_false_pos > 0)
    write_debug_sheet(f, seg, frame_index, "AIBO_EVAL_LINES_DEBUG");
  if (std::getenv("AIBO_EVAL_DEBUG") != nullptr) {  // line matching details, for diagnosis
    std::fprintf(stderr, "frame %d (%s)\n", frame_index, f.walking ? "walking" : "standing");
    for (const TruthLinePiece& p : pieces)
      std::fprintf(stderr, "  truth feature %d%s: (%.1f,%.1f)-(%.1f,%.1f) len %.0f px, hw %.1f px, white %.2f%s\n",
                   p.feature, p.circle ? " circle" : "", p.pts.front().u, p.pts.front().v,
                   p.pts.back().u, p.pts.back().v, p.length_px(), p.half_width_px.front(),
                   p.white_fraction, p.detectable() ? " detectable" : "");
    for (std::size_t k = 0; k < lines.size(); ++k) {
      const ReportedLine& l = lines[k];
      const v::FieldLine& fl = res.lines.lines[k];
      std::fprintf(stderr, "  reported %s: (%.1f,%.1f)-(%.1f,%.1f), %d points, rms %.2f px\n",
                   l.border ? "border" : "line", l.x0, l.y0, l.x1, l.y1, fl.points,
                   fl.residual_q4 / 16.0);
    }
    if (std::getenv("AIBO_EVAL_DEBUG_COL") != nullptr) {
      std::fprintf(stderr, "  edges:");
      for (int k = 0; k < res.lines.edge_count; ++k)
        std::fprintf(stderr, " %d:(%d,%d)%c", res.lines.edges[k].scan, res.lines.edges[k].x_q4 / 16,
                     res.lines.edges[k].y_q4 / 16,
                     res.lines.edges[k].type == v::LineType::kBorder ? 'b' : 'l');
      std::fprintf(stderr, "\n");
    }
    for (int m : ls.missed_pieces) {
      std::fprintf(stderr, "  missed piece %d\n", m);
      if (std::getenv("AIBO_EVAL_DEBUG_COL") == nullptr) continue;
      const TruthLinePiece& mp = pieces[static_cast<std::size_t>(m)];
      const Pt q = mp.pts[mp.pts.size() / 2];
      const int x = static_cast<int>(std::lround(q.u)), yc = static_cast<int>(std::lround(q.v));
      if (x < 0 || x >= sim::kImageWidth) continue;
      std::fprintf(stderr, "    column x=%d around y=%d (y: Y seg truth)\n    ", x, yc);
      for (int y = std::min(sim::kImageHeight - 1, yc + 10); y >= std::max(0, yc - 10); --y) {
        const std::size_t pi = static_cast<std::size_t>(y * sim::kImageWidth + x);
        std::fprintf(stderr, "%d:%d %d %d  ", y, f.openr[static_cast<std::size_t>(y * hal::openr::kRowStride + x)],
                     seg[pi], f.truth.labels[pi]);
      }
      std::fprintf(stderr, "\n");
    }
    for (const TruthJunction& j : junctions)
      if (j.in_view) std::fprintf(stderr, "  truth junction %d/%d at (%.1f,%.1f)\n", j.feature_a, j.feature_b, j.p.u, j.p.v);
    for (const ReportedJunction& j : rj)
      std::fprintf(stderr, "  reported junction at (%.1f,%.1f)%s\n", j.p.u, j.p.v, j.with_border ? " border" : "");
    for (int m : ls.false_pos_lines) std::fprintf(stderr, "  false positive report %d\n", m);
  }
  c->lines.detectable += ls.detectable;
  c->lines.detected += ls.detected;
  c->lines.reported += ls.reported;
  c->lines.false_pos += ls.false_pos;
  c->lines.junctions_detectable += ls.junctions_detectable;
  c->lines.junctions_detected += ls.junctions_detected;
  c->lines.junctions_reported += ls.junctions_reported;
  c->lines.junctions_false_pos += ls.junctions_false_pos;
  c->lines.junctions_with_border += ls.junctions_with_border;
  if (ls.false_pos > 0) ++c->line_frames_with_false_pos;
  for (int li : ls.false_pos_lines) {
    const ReportedLine& l = lines[static_cast<std::size_t>(li)];
    std::ostringstream o;
    o << "frame " << frame_index << ": " << (l.border ? "border" : "field line") << " ("
      << std::lround(l.x0) << "," << std::lround(l.y0) << ")-(" << std::lround(l.x1) << ","
      << std::lround(l.y1) << ")"
      << (!l.border && l.on_floor_edge ? " along the floor's edge (a border typed field line)" : "");
    if (!l.border && l.on_floor_edge) ++c->line_false_pos_floor_edge;
    c->line_false_pos_notes.push_back(o.str());
  }
  // A detectable piece is hidden when at least half of its samples have a nearer white line
  // below them on the same column, past some non-white in between.
  auto hidden_behind_nearer = [&](const TruthLinePiece& p) {
    int samples = 0, behind = 0;
    for (const Pt& q : p.pts) {
      const int x = static_cast<int>(std::lround(q.u)), y = static_cast<int>(std::lround(q.v));
      if (x < 0 || y < 0 || x >= sim::kImageWidth || y >= sim::kImageHeight) continue;
      ++samples;
      bool gap = false;
      for (int yy = y + 1; yy < sim::kImageHeight; ++yy) {
        const std::uint8_t l = f.truth.labels[static_cast<std::size_t>(yy * sim::kImageWidth + x)];
        if (l != static_cast<std::uint8_t>(sim::Label::kWhite)) gap = true;
        else if (gap) {
          ++behind;
          break;
        }
      }
    }
    return samples > 0 && 2 * behind >= samples;
  };
  for (std::size_t pi = 0; pi < pieces.size(); ++pi) {
    if (!pieces[pi].detectable() || !hidden_behind_nearer(pieces[pi])) continue;
    ++c->lines_hidden;
    bool missed = false;
    for (int mi : ls.missed_pieces) missed = missed || mi == static_cast<int>(pi);
    if (!missed) ++c->lines_hidden_detected;
  }
  for (int mi : ls.missed_pieces) {
    const TruthLinePiece& p = pieces[static_cast<std::size_t>(mi)];
    int samples = 0, behind = 0, seg_white = 0;
    for (const Pt& q : p.pts) {
      const int x = static_cast<int>(std::lround(q.u)), y = static_cast<int>(std::lround(q.v));
      if (x < 0 || y < 0 || x >= sim::kImageWidth || y >= sim::kImageHeight) continue;
      ++samples;
      if (seg[static_cast<std::size_t>(y * sim::kImageWidth + x)] ==
          static_cast<std::uint8_t>(sim::Label::kWhite))
        ++seg_white;
      // A nearer white line below on the same column, past some non-white in between.
      bool gap = false, nearer = false;
      for (int yy = y + 1; yy < sim::kImageHeight; ++yy) {
        const std::uint8_t l = f.truth.labels[static_cast<std::size_t>(yy * sim::kImageWidth + x)];
        if (l != static_cast<std::uint8_t>(sim::Label::kWhite)) gap = true;
        else if (gap) {
          nearer = true;
          break;
        }
      }
      behind += nearer ? 1 : 0;
    }
    const Pt a = p.pts.front(), b = p.pts.back();
    const double ang = std::atan2(std::fabs(b.v - a.v), std::fabs(b.u - a.u)) * 180.0 / kPi;
    int cause = kLineOther;
    if (samples > 0 && 2 * behind >= samples) cause = kLineBehindNearer;
    else if (ang > 60.0) cause = kLineSteep;
    else if (samples > 0 && 10 * seg_white < 3 * samples) cause = kLineSegmentation;
    ++c->line_miss[static_cast<std::size_t>(cause)];
    if (std::getenv("AIBO_EVAL_DEBUG") != nullptr)
      std::fprintf(stderr, "  miss cause piece %d: %s\n", mi,
                   cause == kLineBehindNearer ? "behind"
                   : cause == kLineSteep      ? "steep"
                   : cause == kLineSegmentation ? "segmentation"
                                                : "other");
  }
}

bool run_eval(const EvalConfig& cfg, EvalReport* out, std::string* err) {
  const auto t0 = std::chrono::steady_clock::now();
  out->cfg = cfg;
  Scene s;
  if (!load_scene(cfg.scenario, cfg.scenario_dir, &s, err)) return false;
  out->world = s.world.name;
  // Training and test frames are different draws (different seeds) of the same scenario.
  const std::vector<SimFrame> train =
      standing_frames(s, cfg.train_frames, cfg.seed * 2 + 1, LightRange{cfg.lux, cfg.train_spread});
  const std::vector<SimFrame> test =
      standing_frames(s, cfg.test_frames, cfg.seed * 2 + 2, LightRange{cfg.lux, cfg.test_spread});
  const std::vector<SimFrame> walk =
      walking_frames(s, cfg.walk_frames, cfg.seed * 2 + 3, LightRange{cfg.lux, cfg.test_spread});
  const v::VisionParams params = params_for(s.world);
  auto ws = std::make_unique<v::VisionWorkspace>();
  auto res = std::make_unique<v::FrameResult>();
  for (v::TrainSpace space : {v::TrainSpace::kLab, v::TrainSpace::kYCbCr}) {
    TrainedCube tc;
    if (!train_cube(train, space, &tc, err)) return false;
    SegStats& seg = space == v::TrainSpace::kLab ? out->seg_lab : out->seg_ycbcr;
    seg.labelled_cells = tc.labelled_cells;
    seg.samples = tc.samples;
    std::vector<double> acc;
    const bool primary = space == cfg.space;
    for (std::size_t i = 0; i < test.size(); ++i) {
      if (run_pipeline(test[i], *tc.cube, params, *ws, *res) != v::FrameStatus::kOk) {
        *err = "the pipeline refused a rendered frame";
        return false;
      }
      if (primary) {
        score_frame(s, test[i], *ws, *res, static_cast<int>(i), &out->standing);
        seg.total = out->standing.pixels;
        acc = out->standing.frame_accuracy;
      } else {
        const std::vector<std::uint8_t> lab = segmented_labels(*ws);
        const PixelScore ps = score_pixels(test[i].truth.labels.data(), lab.data(),
                                           sim::kImageWidth, sim::kImageHeight);
        seg.total.add(ps);
        acc.push_back(ps.accuracy());
      }
    }
    seg.mean = mean_of(acc);
    seg.std = std_of(acc);
    if (primary)
      for (std::size_t i = 0; i < walk.size(); ++i) {
        if (run_pipeline(walk[i], *tc.cube, params, *ws, *res) != v::FrameStatus::kOk) {
          *err = "the pipeline refused a rendered frame";
          return false;
        }
        score_frame(s, walk[i], *ws, *res, static_cast<int>(i), &out->walking);
      }
  }
  out->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return true;
}

namespace {

double pct(int a, int b) { return b > 0 ? 100.0 * a / b : 0.0; }
template <typename A>
int sum(const A& a) {
  int n = 0;
  for (int x : a) n += x;
  return n;
}
std::string rate(int a, int b) {
  char buf[64];
  if (b == 0) return "n/a (0 visible)";
  std::snprintf(buf, sizeof buf, "%.1f %% (%d/%d)", pct(a, b), a, b);
  return buf;
}

void print_condition(const char* name, const ConditionStats& c, std::FILE* f) {
  std::fprintf(f, "\n%s frames: %d (pixel accuracy %.2f +- %.2f %%)\n", name, c.frames,
               100 * mean_of(c.frame_accuracy), 100 * std_of(c.frame_accuracy));
  std::fprintf(f, "  %-20s %-20s %5s %5s %5s  %-11s %-22s %-10s\n", "object", "detected", "FP",
               "dup", "ign", "miss: seg/rec", "distance err mm (rel)", "bearing");
  for (int k = 0; k < kObjectTypes; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const ObjectErrors& e = c.errors[i];
    char derr[64] = "-", berr[32] = "-";
    if (!e.distance_abs_mm.empty()) {
      std::snprintf(derr, sizeof derr, "%.0f (%.1f %%)", mean_of(e.distance_abs_mm),
                    100 * mean_of(e.distance_rel));
      std::snprintf(berr, sizeof berr, "%.2f deg", mean_of(e.bearing_abs_deg));
    }
    char miss[32];
    std::snprintf(miss, sizeof miss, "%d/%d", c.miss_cause[i][kMissSegmentation],
                  c.miss_cause[i][kMissRecognition]);
    std::fprintf(f, "  %-20s %-20s %5d %5d %5d  %-13s %-22s %-10s\n", object_type_name(k),
                 rate(c.detected[i], c.visible[i]).c_str(), c.false_pos[i], c.duplicates[i],
                 c.ignored[i], miss, derr, berr);
  }
  std::fprintf(f, "  %-20s %-20s %5d %5d %5d   frames with a false positive: %d\n", "all",
               rate(sum(c.detected), sum(c.visible)).c_str(), sum(c.false_pos), sum(c.duplicates),
               sum(c.ignored), c.frames_with_false_pos);
  for (std::size_t i = 0; i < c.false_positives.size() && i < 8; ++i) {
    const FalsePositive& fp = c.false_positives[i];
    std::fprintf(f, "    false positive: frame %d %s box (%d,%d)-(%d,%d) over %s\n", fp.frame,
                 object_type_name(fp.type), fp.box.x0, fp.box.y0, fp.box.x1, fp.box.y1,
                 fp.under.c_str());
  }
  for (std::size_t i = 0; i < c.object_miss_notes.size() && i < 8; ++i)
    std::fprintf(f, "    missed: %s\n", c.object_miss_notes[i].c_str());
  const LineScore& l = c.lines;
  std::fprintf(f, "  lines: detected %s, reported %d, false positives %d (in %d frames)\n",
               rate(l.detected, l.detectable).c_str(), l.reported, l.false_pos,
               c.line_frames_with_false_pos);
  std::fprintf(f, "    false positives along the floor's edge typed as field lines: %d\n",
               c.line_false_pos_floor_edge);
  std::fprintf(f, "    missed lines by cause: behind a nearer line %d, steep (> 60 deg) %d, "
                  "not segmented white %d, other (edges, no accepted fit) %d\n",
               c.line_miss[kLineBehindNearer], c.line_miss[kLineSteep],
               c.line_miss[kLineSegmentation], c.line_miss[kLineOther]);
  std::fprintf(f, "    pieces in front (not behind a nearer line, which the first-edge scan cannot "
                  "see): detected %s\n",
               rate(l.detected - c.lines_hidden_detected, l.detectable - c.lines_hidden).c_str());
  for (std::size_t i = 0; i < c.line_false_pos_notes.size() && i < 6; ++i)
    std::fprintf(f, "    false positive: %s\n", c.line_false_pos_notes[i].c_str());
  std::fprintf(f, "  intersections: detected %s, reported %d (+%d with a border, not scored), "
                  "false positives %d\n",
               rate(l.junctions_detected, l.junctions_detectable).c_str(), l.junctions_reported,
               l.junctions_with_border, l.junctions_false_pos);
}

}  // namespace

void print_report(const EvalReport& r, std::FILE* f) {
  const EvalConfig& c = r.cfg;
  std::fprintf(f, "aibo-sim eval: scenario %s (%s), %d training frames (lux +-%.0f %%), %d standing "
                  "+ %d walking test frames (lux +-%.0f %%), seed %llu, objects and lines with "
                  "the %s-trained cube; %.1f s\n",
               c.scenario.c_str(), r.world.c_str(), c.train_frames, 100 * c.train_spread,
               c.test_frames, c.walk_frames, 100 * c.test_spread,
               static_cast<unsigned long long>(c.seed),
               c.space == v::TrainSpace::kLab ? "LAB" : "YCbCr", r.seconds);
  std::fprintf(f, "\nSegmentation, standing test frames: pixel accuracy per label (recall)\n");
  std::fprintf(f, "  %-10s %12s %12s %12s\n", "label", "truth px", "LAB %", "YCbCr %");
  for (int k = 0; k < kLabels; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const std::uint64_t n = r.seg_lab.total.truth[i];
    if (n == 0) continue;
    std::fprintf(f, "  %-10s %12llu %12.2f %12.2f\n", sim::label_name(static_cast<sim::Label>(k)),
                 static_cast<unsigned long long>(n),
                 100.0 * static_cast<double>(r.seg_lab.total.correct[i]) / static_cast<double>(n),
                 100.0 * static_cast<double>(r.seg_ycbcr.total.correct[i]) / static_cast<double>(n));
  }
  std::fprintf(f, "  %-10s %12llu %12.2f %12.2f   (all pixels)\n", "overall",
               static_cast<unsigned long long>(r.seg_lab.total.pixels),
               100 * r.seg_lab.total.accuracy(), 100 * r.seg_ycbcr.total.accuracy());
  std::fprintf(f, "  labelled training cells: LAB %u, YCbCr %u of 262,144 (%zu samples)\n",
               r.seg_lab.labelled_cells, r.seg_ycbcr.labelled_cells, r.seg_lab.samples);
  print_condition("Standing", r.standing, f);
  print_condition("Walking", r.walking, f);

  const ConditionStats& s = r.standing;
  const ConditionStats& w = r.walking;
  char b[8][96];
  std::snprintf(b[0], sizeof b[0], "%.1f +- %.1f %%", 100 * r.seg_ycbcr.mean, 100 * r.seg_ycbcr.std);
  std::snprintf(b[1], sizeof b[1], "%.1f +- %.1f %%", 100 * r.seg_lab.mean, 100 * r.seg_lab.std);
  std::snprintf(b[2], sizeof b[2], "%.1f %%, %d FP", pct(sum(s.detected), sum(s.visible)), sum(s.false_pos));
  std::snprintf(b[3], sizeof b[3], "%.1f %%, %d FP", pct(sum(w.detected), sum(w.visible)), sum(w.false_pos));
  std::snprintf(b[4], sizeof b[4], "%.1f %%, %d FP", pct(s.lines.detected, s.lines.detectable), s.lines.false_pos);
  std::snprintf(b[5], sizeof b[5], "%.1f %%, %d FP", pct(w.lines.detected, w.lines.detectable), w.lines.false_pos);
  std::snprintf(b[6], sizeof b[6], "%.1f %%, %d FP", pct(s.lines.junctions_detected, s.lines.junctions_detectable), s.lines.junctions_false_pos);
  std::snprintf(b[7], sizeof b[7], "%.1f %%, %d FP", pct(w.lines.junctions_detected, w.lines.junctions_detectable), w.lines.junctions_false_pos);
  const bool lab = c.scenario == "lab";
  auto mark = [](bool ok) { return ok ? "met" : "MISSED"; };
  const bool seg_ok = r.seg_lab.mean >= 0.97;
  const bool os_ok = pct(sum(s.detected), sum(s.visible)) >= 99 && sum(s.false_pos) == 0;
  const bool ow_ok = pct(sum(w.detected), sum(w.visible)) >= 95 && sum(w.false_pos) == 0;
  const bool ls_ok = pct(s.lines.detected, s.lines.detectable) >= 97 && s.lines.false_pos == 0;
  const bool lw_ok = pct(w.lines.detected, w.lines.detectable) >= 97 && w.lines.false_pos == 0;
  std::fprintf(f, "\nSummary                         paper                 ours                  target%s\n",
               lab ? "" : " (targets are for lab)");
  std::fprintf(f, "  segmentation, YCbCr-trained   81.2 +- 4.4 %%         %-21s -\n", b[0]);
  std::fprintf(f, "  segmentation, LAB-trained     92.7 +- 2.5 %%         %-21s >= 97 %%  %s\n", b[1], mark(seg_ok));
  std::fprintf(f, "  objects, standing             100 %%, no FP          %-21s >= 99 %%, no FP  %s\n", b[2], mark(os_ok));
  std::fprintf(f, "  objects, walking              92.7 %%, no FP         %-21s >= 95 %%, no FP  %s\n", b[3], mark(ow_ok));
  std::fprintf(f, "  lines, standing               100 %%, no FP          %-21s >= 97 %%, no FP  %s\n", b[4], mark(ls_ok));
  std::fprintf(f, "  lines, walking                93.3 %%, no FP         %-21s >= 97 %%, no FP  %s\n", b[5], mark(lw_ok));
  std::fprintf(f, "  intersections, standing       -                     %-21s -\n", b[6]);
  std::fprintf(f, "  intersections, walking        -                     %-21s -\n", b[7]);
}

namespace {

void json_condition(std::ostringstream& o, const ConditionStats& c) {
  o << "{\"frames\": " << c.frames << ", \"pixel_accuracy_mean\": " << mean_of(c.frame_accuracy)
    << ", \"pixel_accuracy_std\": " << std_of(c.frame_accuracy) << ", \"objects\": {";
  for (int k = 0; k < kObjectTypes; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const ObjectErrors& e = c.errors[i];
    o << (k ? ", " : "") << "\"" << object_type_name(k) << "\": {\"visible\": " << c.visible[i]
      << ", \"detected\": " << c.detected[i] << ", \"false_positives\": " << c.false_pos[i]
      << ", \"duplicates\": " << c.duplicates[i] << ", \"ignored\": " << c.ignored[i]
      << ", \"missed_segmentation\": " << c.miss_cause[i][kMissSegmentation]
      << ", \"missed_recognition\": " << c.miss_cause[i][kMissRecognition]
      << ", \"distance_abs_mm_mean\": " << mean_of(e.distance_abs_mm)
      << ", \"distance_rel_mean\": " << mean_of(e.distance_rel)
      << ", \"bearing_abs_deg_mean\": " << mean_of(e.bearing_abs_deg) << "}";
  }
  const LineScore& l = c.lines;
  o << "}, \"objects_visible\": " << sum(c.visible) << ", \"objects_detected\": " << sum(c.detected)
    << ", \"objects_false_positives\": " << sum(c.false_pos)
    << ", \"objects_duplicates\": " << sum(c.duplicates)
    << ", \"frames_with_object_false_positive\": " << c.frames_with_false_pos
    << ", \"lines\": {\"detectable\": " << l.detectable << ", \"detected\": " << l.detected
    << ", \"reported\": " << l.reported << ", \"false_positives\": " << l.false_pos
    << ", \"false_positives_floor_edge_as_line\": " << c.line_false_pos_floor_edge
    << ", \"missed_behind_nearer\": " << c.line_miss[kLineBehindNearer]
    << ", \"missed_steep\": " << c.line_miss[kLineSteep]
    << ", \"missed_segmentation\": " << c.line_miss[kLineSegmentation]
    << ", \"missed_other\": " << c.line_miss[kLineOther]
    << ", \"hidden_behind_nearer\": " << c.lines_hidden
    << ", \"hidden_detected\": " << c.lines_hidden_detected << "}, \"intersections\": {\"detectable\": "
    << l.junctions_detectable << ", \"detected\": " << l.junctions_detected
    << ", \"reported\": " << l.junctions_reported << ", \"with_border\": " << l.junctions_with_border
    << ", \"false_positives\": " << l.junctions_false_pos << "}}";
}

void json_seg(std::ostringstream& o, const SegStats& s) {
  o << "{\"mean\": " << s.mean << ", \"std\": " << s.std << ", \"overall\": " << s.total.accuracy()
    << ", \"labelled_cells\": " << s.labelled_cells << ", \"per_label\": {";
  bool first = true;
  for (int k = 0; k < kLabels; ++k) {
    const auto i = static_cast<std::size_t>(k);
    if (s.total.truth[i] == 0) continue;
    o << (first ? "" : ", ") << "\"" << sim::label_name(static_cast<sim::Label>(k))
      << "\": " << static_cast<double>(s.total.correct[i]) / static_cast<double>(s.total.truth[i]);
    first = false;
  }
  o << "}}";
}

}  // namespace

std::string report_json(const EvalReport& r) {
  std::ostringstream o;
  o.precision(6);
  const EvalConfig& c = r.cfg;
  o << "{\"scenario\": \"" << c.scenario << "\", \"world\": \"" << r.world
    << "\", \"train_frames\": " << c.train_frames << ", \"test_frames\": " << c.test_frames
    << ", \"walk_frames\": " << c.walk_frames << ", \"seed\": " << c.seed << ", \"space\": \""
    << (c.space == v::TrainSpace::kLab ? "lab" : "ycbcr") << "\", \"segmentation\": {\"lab\": ";
  json_seg(o, r.seg_lab);
  o << ", \"ycbcr\": ";
  json_seg(o, r.seg_ycbcr);
  o << "}, \"standing\": ";
  json_condition(o, r.standing);
  o << ", \"walking\": ";
  json_condition(o, r.walking);
  o << ", \"paper\": {\"segmentation_ycbcr\": [81.2, 4.4], \"segmentation_lab\": [92.7, 2.5], "
       "\"objects_standing\": 100, \"objects_walking\": 92.7, \"lines_standing\": 100, "
       "\"lines_walking\": 93.3}, \"targets\": {\"segmentation_lab\": 97, \"objects_standing\": 99, "
       "\"objects_walking\": 95, \"lines\": 97, \"false_positives\": 0}}\n";
  return o.str();
}

}  // namespace aibo::eval
