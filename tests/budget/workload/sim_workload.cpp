// Budget workload on recorded simulator frames (issue 5: standing, walking, lab and corridor
// scenarios): the simulator core (host_sim, docs/simulator.md) renders a short sequence, then the
// firmware's aibo::vision::process_frame() runs on each frame under qemu-mipsel with the budget
// plugin (tests/budget/CMakeLists.txt, tools/budget/RunBudget.cmake).
//
//   sim_workload --scenario <lab|corridor-plain|...> --motion <standing|walking> [--frames <n>]
//                [--seed <s>] [--record <file>]
//   sim_workload --replay <file>
//
// --record renders the sequence and trains the cube, writes both to <file> (this binary's own
// byte order: the file is read back by the same build) and stops; --replay runs the pipeline on a
// recorded file. RunBudget.cmake records without the plugin (rendering under the plugin's cache
// model costs ~4x the qemu time) and measures the replay; without either option one process
// does both, rendering before the first frame marker.
//
// Everything that is not robot work happens BEFORE the first frame marker, so the plugin puts it
// in frame 0 ("other", never a stage): loading the world, training the cube from the ground truth
// exactly as the simulated robot's firmware gets it (host_sim/src/firmware_cube.cpp,
// train_cube_for_world), stepping the simulator and rendering every frame of the sequence. Then per
// frame: mark the frame, let the "camera" DMA the rendered OPEN-R buffer into the camera buffer,
// one process_frame() call with the robot's head angles as the pose.
//
// Motions (deterministic: same scenario and seed, same frames on every target):
//  - standing: the robot stands at the world's start pose and sweeps its head (pan +-40 deg,
//    tilt -20 deg); every 4th camera frame is kept;
//  - walking: host_sim's scripted_motion() (walk forward at 180 mm/s turning slowly, head sweeping
//    and looking down now and then) from 0.6 s on; every 4th camera frame is kept.
// Either way the rendering is never inside a measured frame. Prints the same per-frame line as vision_workload (`frame <i> runs <n> regions <m> ...`).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "budget_markers.h"
#include "firmware/vision/vision_frame.h"
#include "hal/openr_image_layout.h"
#include "host_sim/det_math.h"
#include "host_sim/firmware_cube.h"
#include "host_sim/simulator.h"
#include "host_sim/world_file.h"

namespace {

namespace openr = aibo::hal::openr;
namespace sim = aibo::sim;
namespace vision = aibo::vision;

// Static, like the robot build's state (and like vision_workload).
std::uint8_t g_camera[openr::kFrameBytes];
vision::DefaultCube g_cube;
vision::VisionWorkspace g_ws;
vision::FrameResult g_out;

// One frame of the sequence: the rendered buffer and the pose the robot's sensors report.
struct SimFrame {
  std::vector<std::uint8_t> openr;
  vision::CameraPose pose;
};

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
    // Head joints only, body level: what the simulated robot's firmware passes
    // (host_sim/src/firmware_ball_chaser.cpp).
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

bool write_recording(const std::string& path, const std::vector<SimFrame>& frames) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return false;
  const std::uint32_t n = static_cast<std::uint32_t>(frames.size());
  bool ok = std::fwrite(kMagic, sizeof kMagic, 1, f) == 1 && std::fwrite(&n, sizeof n, 1, f) == 1 &&
            std::fwrite(&g_cube, sizeof g_cube, 1, f) == 1;
  for (const SimFrame& fr : frames) {
    ok = ok && std::fwrite(&fr.pose, sizeof fr.pose, 1, f) == 1 &&
         std::fwrite(fr.openr.data(), fr.openr.size(), 1, f) == 1;
  }
  return std::fclose(f) == 0 && ok;
}

bool read_recording(const std::string& path, std::vector<SimFrame>* frames) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  char magic[sizeof kMagic];
  std::uint32_t n = 0;
  bool ok = std::fread(magic, sizeof magic, 1, f) == 1 &&
            std::memcmp(magic, kMagic, sizeof kMagic) == 0 && std::fread(&n, sizeof n, 1, f) == 1 &&
            n >= 1 && n <= 100 && std::fread(&g_cube, sizeof g_cube, 1, f) == 1;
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

}  // namespace

int main(int argc, char** argv) {
  std::string scenario = "lab", motion = "standing", record_path, replay_path;
  int n = 5;
  std::uint64_t seed = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--scenario") {
      scenario = argv[i + 1];
    } else if (a == "--motion") {
      motion = argv[i + 1];
    } else if (a == "--frames") {
      n = std::atoi(argv[i + 1]);
    } else if (a == "--record") {
      record_path = argv[i + 1];
    } else if (a == "--replay") {
      replay_path = argv[i + 1];
    } else if (a == "--seed") {
      seed = std::strtoull(argv[i + 1], nullptr, 10);
    } else {
      std::fprintf(stderr, "sim_workload: unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  if ((motion != "standing" && motion != "walking") || n < 1 || n > 100) {
    std::fprintf(stderr, "sim_workload: --motion standing|walking, --frames 1..100\n");
    return 2;
  }
  std::vector<SimFrame> frames;
  if (!replay_path.empty()) {
    if (!read_recording(replay_path, &frames)) {
      std::fprintf(stderr, "sim_workload: cannot read the recording %s\n", replay_path.c_str());
      return 2;
    }
  } else {
    sim::World world;
    std::string err;
    const std::string path = sim::is_scenario_name(scenario)
                                 ? sim::scenario_path(AIBO_SIM_SCENARIO_DIR, scenario)
                                 : scenario;
    if (!sim::load_world_file(path, &world, &err)) {
      std::fprintf(stderr, "sim_workload: %s\n", err.c_str());
      return 2;
    }
    sim::CubeTrainingReport report;
    const vision::TrainStatus ts = sim::train_cube_for_world(world, seed, 0.0, &g_cube, &report);
    if (ts != vision::TrainStatus::kOk) {
      std::fprintf(stderr, "sim_workload: cube training failed (%d)\n", static_cast<int>(ts));
      return 2;
    }
    frames = record(world, seed, motion == "walking", n);
    if (!record_path.empty()) {
      if (!write_recording(record_path, frames)) {
        std::fprintf(stderr, "sim_workload: cannot write %s\n", record_path.c_str());
        return 2;
      }
      std::printf("recorded %zu frames, cube from %d views\n", frames.size(), report.views);
      return 0;
    }
  }

  // As the simulated robot's firmware (host_sim/src/firmware_ball_chaser.cpp).
  vision::VisionParams params;
  params.camera.body_height_dmm = 950;
  params.objects.ball_diameter_mm = 84;

  int errors = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    aibo_budget_frame_mark();
    aibo_budget_dma_frame(g_camera, frames[i].openr.data(), sizeof g_camera);
    const vision::FrameStatus st =
        vision::process_frame(g_camera, sizeof g_camera, openr::kDataTypeYCrCbHpf, openr::kWidth,
                              openr::kHeight, frames[i].pose, g_cube, params, g_ws, g_out);
    if (st != vision::FrameStatus::kOk) ++errors;
    std::printf("frame %zu runs %u regions %u objects %u lines %u flags %u status %d\n", i + 1,
                static_cast<unsigned>(g_out.run_count), static_cast<unsigned>(g_out.region_count),
                static_cast<unsigned>(g_out.objects.count),
                static_cast<unsigned>(g_out.lines.line_count), static_cast<unsigned>(g_out.flags),
                static_cast<int>(st));
  }
  aibo_budget_frame_mark();  // closes the last frame: what follows is tear-down
  return errors == 0 ? 0 : 1;
}
