// Budget workload on recorded simulator frames (issue 5: standing, walking, lab and corridor
// scenarios): the simulator core (host_sim, docs/simulator.md) renders a short sequence, then the
// firmware's aibo::vision::process_frame() runs on each frame under qemu-mipsel with the budget
// plugin (tests/budget/CMakeLists.txt, tools/budget/RunBudget.cmake).
//
//   sim_workload --scenario <lab|corridor-plain|...> --motion <standing|walking> [--frames <n>]
//                [--seed <s>] [--record <file>]
//   sim_workload [--motion <standing|walking>] --replay <file>
//
// The motion (standing unless given) also marks the frames as a walking robot's or not
// (VisionParams::walking), as the robot's consumer does; RunBudget.cmake passes it with --replay.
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
// The sequences, motions and the recording format are sim_sequence.h's (shared with the host
// benchmarks, bench/budget/bench_sim_stages.cpp). Either way the rendering is never inside a
// measured frame. Prints the same per-frame line as vision_workload (`frame <i> runs <n> regions
// <m> ...`).
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "budget_markers.h"
#include "firmware/vision/vision_frame.h"
#include "hal/openr_image_layout.h"
#include "sim_sequence.h"

namespace {

namespace openr = aibo::hal::openr;
namespace vision = aibo::vision;
namespace bt = aibo::budget_test;

// Static, like the robot build's state (and like vision_workload).
std::uint8_t g_camera[openr::kFrameBytes];
vision::DefaultCube g_cube;
vision::VisionWorkspace g_ws;
vision::FrameResult g_out;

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
  std::vector<bt::SimFrame> frames;
  if (!replay_path.empty()) {
    if (!bt::read_sim_recording(replay_path, &g_cube, &frames)) {
      std::fprintf(stderr, "sim_workload: cannot read the recording %s\n", replay_path.c_str());
      return 2;
    }
  } else {
    std::string err;
    int views = 0;
    if (!bt::make_sim_sequence(scenario, motion == "walking", seed, n, &g_cube, &frames, &err,
                               &views)) {
      std::fprintf(stderr, "sim_workload: %s\n", err.c_str());
      return 2;
    }
    if (!record_path.empty()) {
      if (!bt::write_sim_recording(record_path, g_cube, frames)) {
        std::fprintf(stderr, "sim_workload: cannot write %s\n", record_path.c_str());
        return 2;
      }
      std::printf("recorded %zu frames, cube from %d views\n", frames.size(), views);
      return 0;
    }
  }

  // As the simulated robot's firmware (firmware/behaviour/vision_consumer.cpp, robot_config.h).
  // The walking sequences' frames are taken during the walk (VisionParams::walking), as the
  // consumer marks them on the robot.
  vision::VisionParams params = bt::sim_vision_params();
  params.walking = motion == "walking";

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
