#include "run_closed_loop.h"

#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <vector>

#include "hal/openr_image_layout.h"
#include "host_sim/det_math.h"
#include "firmware/behaviour/ball_chaser.h"
#include "host_sim/firmware_cube.h"
#include "host_sim/firmware_link.h"
#include "host_sim/simulator.h"
#include "host_sim/world_file.h"
#include "image_io.h"

namespace aibo::sim::tools {
namespace {

int fail(const std::string& why) {
  std::fprintf(stderr, "aibo-sim: %s\n", why.c_str());
  return 1;
}

bool file_exists(const std::string& path) { return static_cast<bool>(std::ifstream(path)); }

const char* phase_name(behaviour::ChasePhase p) {
  switch (p) {
    case behaviour::ChasePhase::kSearchHead: return "searching (head sweep)";
    case behaviour::ChasePhase::kSearchTurn: return "searching (turning)";
    case behaviour::ChasePhase::kTrack: return "tracking";
    case behaviour::ChasePhase::kAtBall: return "at the ball";
  }
  return "?";
}

bool parse_pose(const std::string& s, double out[3]) {
  std::istringstream in(s);
  std::string item;
  int n = 0;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const double d = std::strtod(item.c_str(), &end);
    if (n >= 3 || item.empty() || end == nullptr || *end != '\0' || !(d > -1e9 && d < 1e9)) return false;
    out[n++] = d;
  }
  return n == 3;
}

// Writes PREFIX.png, PREFIX_labels.png and PREFIX.openr of one frame.
bool write_frame(const std::string& prefix, const std::uint8_t* openr, const GroundTruth& t,
                 std::string* err) {
  io::YcbcrImage img;
  io::openr_to_image(openr, &img);
  std::vector<std::uint8_t> rgb;
  io::ycbcr_to_rgb(img, &rgb);
  if (!io::write_png_rgb(prefix + ".png", img.width, img.height, rgb, err)) return false;
  io::labels_to_rgb(t.labels, &rgb);
  if (!io::write_png_rgb(prefix + "_labels.png", kImageWidth, kImageHeight, rgb, err)) return false;
  return io::write_file(prefix + ".openr", openr, static_cast<std::size_t>(hal::openr::kFrameBytes), err);
}

// Writes truth.jsonl (and every Nth frame) as frames come.
struct Recorder {
  const World* world = nullptr;
  std::string out;
  int every = 0;
  std::FILE* log = nullptr;
  std::string err;
  bool add(const std::uint8_t* openr, const GroundTruth& t) {
    if (log == nullptr) return true;
    std::string js = truth_to_json(*world, t);
    for (char& c : js) if (c == '\n') c = ' ';
    std::fprintf(log, "%s\n", js.c_str());
    if (every > 0 && t.frame_counter % static_cast<std::uint32_t>(every) == 0) {
      char name[32];
      std::snprintf(name, sizeof name, "/frame%05u", t.frame_counter);
      return write_frame(out + name, openr, t, &err);
    }
    return true;
  }
  ~Recorder() {
    if (log != nullptr) std::fclose(log);
  }
};

void print_pose(const RobotState& s) {
  std::printf("true pose (%.1f, %.1f) mm %.1f deg; odometry (%.1f, %.1f) mm %.1f deg; head %.1f, %.1f, %.1f deg; %u slips, %u blocked steps\n",
              s.body.x_mm, s.body.y_mm, dm::rad_to_deg(s.body.yaw_rad), s.odom_x_mm, s.odom_y_mm,
              dm::rad_to_deg(s.odom_yaw_rad), dm::rad_to_deg(s.head.tilt_rad),
              dm::rad_to_deg(s.head.pan_rad), dm::rad_to_deg(s.head.nod_rad), s.slips, s.collisions);
}

void print_ball(const World& w, const RobotState& s) {
  for (const Object& o : w.objects) {
    if (o.kind != ObjectKind::kBall) continue;
    const double dx = o.x_mm - s.body.x_mm, dy = o.y_mm - s.body.y_mm;
    double b = dm::atan2(dy, dx) - s.body.yaw_rad;
    while (b > dm::kPi) b -= 2 * dm::kPi;
    while (b < -dm::kPi) b += 2 * dm::kPi;
    std::printf("ball '%s': distance %.0f mm, bearing %.1f deg (true)\n", o.name.c_str(),
                dm::sqrt(dx * dx + dy * dy), dm::rad_to_deg(b));
    return;
  }
  std::printf("ball: none in this world\n");
}

}  // namespace

CLI::App* add_run_command(CLI::App* app, RunOptions* o, const std::string& scenario_dir) {
  o->scenario_dir = scenario_dir;
  CLI::App* run = app->add_subcommand(
      "run", "closed-loop run of a scenario: the firmware drives the robot through the OPEN-R binding");
  run->add_option("--scenario", o->scenario, "lab, corridor-plain, corridor-carpet or a world file")
      ->capture_default_str();
  run->add_option("--scenario-dir", o->scenario_dir, "folder of the shipped scenarios")
      ->capture_default_str();
  run->add_option("--time", o->seconds, "simulated time in s (0 < T <= 3600)")->capture_default_str();
  run->add_option("--seconds", o->seconds, "the same as --time");
  run->add_option("--seed", o->seed, "noise seed")->capture_default_str();
  run->add_option("--lux", o->lux, "illuminance at the reference point (0: as in the world file)");
  run->add_option("--consumer", o->consumer,
                  "firmware behind the binding: ball (vision + walk to the ball), brightness "
                  "(pan towards light) or script (no firmware: scripted motion)")
      ->capture_default_str();
  run->add_option("--pose", o->pose, "start pose x_mm,y_mm,yaw_deg (default: the world's start)");
  run->add_option("--out", o->out, "folder for truth.jsonl (and frames with --every)");
  run->add_option("--every", o->every, "write every Nth frame (PNG, label PNG, raw OPEN-R) into --out");
  return run;
}

int run_command(const RunOptions& o) {
  if (!(o.seconds > 0.0 && o.seconds <= 3600.0)) {
    std::ostringstream m;
    m << "run: --time/--seconds must be in (0, 3600] s, got " << o.seconds;
    return fail(m.str());
  }
  if (!(o.lux >= 0.0 && o.lux <= 100000.0)) return fail("run: --lux must be in 0..100000");
  if (o.every < 0 || o.every > 100000) return fail("run: --every must be in 0..100000");
  const bool script = o.consumer == "script";
  ConsumerKind kind = ConsumerKind::kBall;
  if (!script && !parse_consumer(o.consumer, &kind)) {
    return fail("run: unknown consumer '" + o.consumer + "' (ball, brightness or script)");
  }
  std::string path = o.scenario;
  if (is_scenario_name(o.scenario)) {
    path = scenario_path(o.scenario_dir, o.scenario);
  } else if (!file_exists(o.scenario)) {
    return fail("run: unknown scenario '" + o.scenario +
                "' (lab, corridor-plain, corridor-carpet or a world file)");
  }
  World w;
  std::string err;
  if (!load_world_file(path, &w, &err)) return fail(err);

  LinkOptions lo;
  lo.consumer = kind;
  lo.seed = o.seed;
  lo.lux = o.lux;
  if (!o.pose.empty()) {
    double p[3];
    if (!parse_pose(o.pose, p)) return fail("run: --pose wants x_mm,y_mm,yaw_deg, got '" + o.pose + "'");
    const double hx = w.floor.length_mm * 0.5, hy = w.floor.width_mm * 0.5;
    if (p[0] < -hx || p[0] > hx || p[1] < -hy || p[1] > hy || p[2] < -360.0 || p[2] > 360.0) {
      return fail("run: pose is off the floor of '" + w.name + "' or its yaw outside -360..360 deg");
    }
    lo.has_start = true;
    lo.start.x_mm = p[0];
    lo.start.y_mm = p[1];
    lo.start.yaw_rad = dm::deg_to_rad(p[2]);
  }

  Recorder rec;
  rec.world = &w;
  rec.out = o.out;
  rec.every = o.every;
  if (!o.out.empty()) {
    rec.log = std::fopen((o.out + "/truth.jsonl").c_str(), "wb");
    if (rec.log == nullptr) return fail(o.out + "/truth.jsonl: cannot create (does the folder exist?)");
  }
  const std::int64_t end_us = dm::round_to_i64(o.seconds * 1e6);

  if (script) {
    SimOptions so;
    so.seed = o.seed;
    so.lux = o.lux;
    Simulator sim(w, so);
    if (lo.has_start) sim.robot_model().reset(lo.start, HeadAngles{});
    std::vector<std::uint8_t> frame(static_cast<std::size_t>(hal::openr::kFrameBytes));
    GroundTruth t;
    std::uint64_t digest = 0xcbf29ce484222325ULL;
    while (sim.now_us() < end_us) {
      sim.step(scripted_motion(static_cast<double>(sim.now_us()) * 1e-6));
      if (!sim.frame_due()) continue;
      sim.render_frame(frame.data(), &t);
      for (std::uint8_t b : frame) digest = (digest ^ b) * 0x100000001b3ULL;
      for (std::uint8_t b : t.labels) digest = (digest ^ b) * 0x100000001b3ULL;
      if (!rec.add(frame.data(), t)) return fail(rec.err);
    }
    std::printf("%s: %.1f s simulated, %u frames, consumer script (no firmware), frame digest %016llx\n",
                w.name.c_str(), o.seconds, sim.frames(), static_cast<unsigned long long>(digest));
    print_pose(sim.robot());
    print_ball(w, sim.robot());
    return 0;
  }

  std::unique_ptr<vision::DefaultCube> cube;
  if (kind == ConsumerKind::kBall) {
    cube = std::make_unique<vision::DefaultCube>();
    CubeTrainingReport rep;
    if (train_cube_for_world(w, o.seed, o.lux, cube.get(), &rep) != vision::TrainStatus::kOk) {
      return fail("run: training the colour cube from ground truth failed");
    }
    lo.cube = cube.get();
  }
  FirmwareLink link(w, lo);
  if (!link.ok()) return fail("run: " + link.error());
  while (link.simulator().now_us() < end_us) {
    link.step();
    if (link.frame_rendered() && !rec.add(link.last_frame(), link.last_truth())) return fail(rec.err);
  }
  const LinkStats s = link.stats();
  std::printf("%s: %.1f s simulated, %u frames, consumer %s, command digest %016llx\n", w.name.c_str(),
              o.seconds, link.simulator().frames(), consumer_name(kind),
              static_cast<unsigned long long>(link.command_digest()));
  std::printf("binding: %u images processed (%u rejected), %u sensor frames; applied %u head commands (%u frames, %u clamped), %u walk requests\n",
              s.binding_images, s.binding_images_rejected, s.binding_sensor_frames, s.head_vectors,
              s.head_frames_applied, s.head_frames_clamped, s.walk_requests);
  if (const behaviour::BallChaser* fw = link.ball_chaser()) {
    std::printf("firmware: ball seen in %u of %u frames, now %s\n", fw->frames_with_ball(),
                fw->frames(), phase_name(fw->phase()));
  }
  print_pose(link.simulator().robot());
  print_ball(w, link.simulator().robot());
  return 0;
}

}  // namespace aibo::sim::tools
