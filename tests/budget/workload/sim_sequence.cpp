#include "sim_sequence.h"

#include <cstdio>
#include <cstring>
#include <memory>
#include <type_traits>

#include "firmware/behaviour/robot_config.h"
#include "hal/openr_image_layout.h"
#include "host_sim/det_math.h"
#include "host_sim/firmware_cube.h"
#include "host_sim/simulator.h"
#include "host_sim/world_file.h"

namespace aibo::budget_test {

namespace {

namespace openr = aibo::hal::openr;
namespace sim = aibo::sim;
namespace vision = aibo::vision;

std::int32_t to_urad(double rad) {
  return static_cast<std::int32_t>(sim::dm::round_to_i64(rad * 1e6));
}

sim::MotionRequest standing_motion(double t_s) {
  sim::MotionRequest r;
  r.head_target.pan_rad = sim::dm::deg_to_rad(40.0) * sim::dm::sin(0.9 * t_s);
  r.head_target.tilt_rad = sim::dm::deg_to_rad(-20.0);
  r.head_target.nod_rad = sim::dm::deg_to_rad(5.0);
  return r;
}

// Steps the simulator and renders every 4th camera frame after `settle_us` until n are kept.
std::vector<SimFrame> record(const sim::World& world, std::uint64_t seed, bool walking, int n) {
  constexpr std::int64_t kSettleUs = 600000;  // the gait and the head reach their motion first
  constexpr std::uint32_t kKeepEvery = 4;     // frames differ (~133 ms apart), as in aibo-sim eval
  sim::SimOptions o;
  o.seed = seed;
  auto s = std::make_unique<sim::Simulator>(world, o);
  std::vector<SimFrame> frames;
  std::uint32_t seen = 0;
  while (static_cast<int>(frames.size()) < n) {
    const double t = static_cast<double>(s->now_us()) * 1e-6;
    s->step(walking ? sim::scripted_motion(t) : standing_motion(t));
    if (!s->frame_due()) continue;
    if (s->now_us() < kSettleUs || (seen++ % kKeepEvery) != 0) {
      s->skip_frame();
      continue;
    }
    SimFrame f;
    f.openr.resize(static_cast<std::size_t>(openr::kFrameBytes));
    sim::GroundTruth truth;
    s->render_frame(f.openr.data(), &truth);
    const sim::RobotState& st = s->robot();
    f.pose = vision::CameraPose{to_urad(st.head.tilt_rad), to_urad(st.head.pan_rad),
                                to_urad(st.head.nod_rad), 0, 0};
    frames.push_back(std::move(f));
  }
  return frames;
}

constexpr char kMagic[8] = {'A', 'I', 'B', 'O', 'S', 'I', 'M', '1'};
static_assert(std::is_trivially_copyable_v<vision::DefaultCube> &&
                  std::is_trivially_copyable_v<vision::CameraPose>,
              "the recording stores the cube and poses as raw bytes");

}  // namespace

vision::VisionParams sim_vision_params() {
  vision::VisionParams params;
  behaviour::apply_config(behaviour::kSimLabConfig, &params);
  return params;
}

bool make_sim_sequence(const std::string& scenario, bool walking, std::uint64_t seed, int n,
                       vision::DefaultCube* cube, std::vector<SimFrame>* frames, std::string* err,
                       int* views) {
  sim::World world;
  const std::string path = sim::is_scenario_name(scenario)
                               ? sim::scenario_path(AIBO_SIM_SCENARIO_DIR, scenario)
                               : scenario;
  if (!sim::load_world_file(path, &world, err)) return false;
  sim::CubeTrainingReport report;
  const vision::TrainStatus ts = sim::train_cube_for_world(world, seed, 0.0, cube, &report);
  if (ts != vision::TrainStatus::kOk) {
    *err = "cube training failed (" + std::to_string(static_cast<int>(ts)) + ")";
    return false;
  }
  *views = report.views;
  *frames = record(world, seed, walking, n);
  return true;
}

bool write_sim_recording(const std::string& path, const vision::DefaultCube& cube,
                         const std::vector<SimFrame>& frames) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return false;
  const std::uint32_t n = static_cast<std::uint32_t>(frames.size());
  bool ok = std::fwrite(kMagic, sizeof kMagic, 1, f) == 1 && std::fwrite(&n, sizeof n, 1, f) == 1 &&
            std::fwrite(&cube, sizeof cube, 1, f) == 1;
  for (const SimFrame& fr : frames) {
    ok = ok && std::fwrite(&fr.pose, sizeof fr.pose, 1, f) == 1 &&
         std::fwrite(fr.openr.data(), fr.openr.size(), 1, f) == 1;
  }
  return std::fclose(f) == 0 && ok;
}

bool read_sim_recording(const std::string& path, vision::DefaultCube* cube,
                        std::vector<SimFrame>* frames) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  char magic[sizeof kMagic];
  std::uint32_t n = 0;
  bool ok = std::fread(magic, sizeof magic, 1, f) == 1 &&
            std::memcmp(magic, kMagic, sizeof kMagic) == 0 && std::fread(&n, sizeof n, 1, f) == 1 &&
            n >= 1 && n <= 100 && std::fread(cube, sizeof *cube, 1, f) == 1;
  for (std::uint32_t i = 0; ok && i < n; ++i) {
    SimFrame fr;
    fr.openr.resize(static_cast<std::size_t>(openr::kFrameBytes));
    ok = std::fread(&fr.pose, sizeof fr.pose, 1, f) == 1 &&
         std::fread(fr.openr.data(), fr.openr.size(), 1, f) == 1;
    if (ok) frames->push_back(std::move(fr));
  }
  std::fclose(f);
  return ok;
}

}  // namespace aibo::budget_test
