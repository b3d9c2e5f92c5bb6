// Budget workload: the firmware's whole-frame call, aibo::vision::process_frame (segmentation and
// runs in one pass, regions, camera pose and horizon, objects, lines), on a sequence of frames,
// run under qemu-mipsel with the budget plugin (tests/budget/CMakeLists.txt,
// tools/budget/RunBudget.cmake).
//
//   vision_workload [--frames <raw file>] [--table <.tm file> --col <.col file>] [--synthetic <n>]
//
// Before the first frame: the colour cube is imported through firmware/vision's .tm import
// (vision_setup.h; frame 0 of the counts, not part of the budget). Per frame: mark the frame, let
// the "camera" DMA the OPEN-R buffer, then one process_frame() call. Prints one line per frame
// (`frame <i> runs <n> regions <m> objects <k> lines <l> status <s>`) that the report shows beside
// the counts, and exits non-zero when a frame is refused.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "budget_frames.h"
#include "budget_markers.h"
#include "firmware/vision/vision_frame.h"
#include "hal/openr_image_layout.h"
#include "vision_setup.h"

namespace {

namespace bt = aibo::budget_test;
namespace openr = aibo::hal::openr;
namespace vision = aibo::vision;

// Static, like the robot build's state: the plugin sees the addresses a robot build would use.
std::uint8_t g_camera[openr::kFrameBytes];
vision::DefaultCube g_cube;
vision::VisionWorkspace g_ws;
vision::FrameResult g_out;
const vision::VisionParams g_params{};

std::vector<std::uint8_t> read_bytes(const std::string& path) {
  std::vector<std::uint8_t> d;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return d;
  std::uint8_t buf[65536];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) d.insert(d.end(), buf, buf + n);
  std::fclose(f);
  return d;
}

}  // namespace

int main(int argc, char** argv) {
  std::string frames_path, table_path, col_path;
  int synthetic = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--frames") {
      frames_path = argv[i + 1];
    } else if (a == "--table") {
      table_path = argv[i + 1];
    } else if (a == "--col") {
      col_path = argv[i + 1];
    } else if (a == "--synthetic") {
      synthetic = std::atoi(argv[i + 1]);
    } else {
      std::fprintf(stderr, "vision_workload: unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  std::vector<bt::PlanarFrame> frames;
  if (!frames_path.empty()) {
    frames = bt::load_raw_frames(frames_path);
    if (frames.empty()) {
      std::fprintf(stderr, "vision_workload: cannot read frames from %s\n", frames_path.c_str());
      return 2;
    }
  }
  for (int i = 0; i < synthetic; ++i) frames.push_back(bt::synthetic_frame(i));

  std::vector<std::uint8_t> tm;
  std::string col;
  if (table_path.empty()) {
    tm = bt::tmap_file_from_cells(bt::synthetic_table());
    col = bt::kTekkotsuCol;
  } else {
    tm = read_bytes(table_path);
    const std::vector<std::uint8_t> c = read_bytes(col_path.empty() ? std::string() : col_path);
    col.assign(c.begin(), c.end());
  }
  const vision::TmapStatus ts = bt::import_cube(tm, col, g_cube);
  if (ts != vision::TmapStatus::kOk || frames.empty()) {
    std::fprintf(stderr, "vision_workload: cube import: %s; %zu frames\n",
                 vision::tmap_status_name(ts), frames.size());
    return 2;
  }

  std::vector<std::vector<std::uint8_t>> camera_frames;
  for (const auto& f : frames) camera_frames.push_back(bt::to_openr(f));

  int errors = 0;
  for (std::size_t i = 0; i < camera_frames.size(); ++i) {
    aibo_budget_frame_mark();
    aibo_budget_dma_frame(g_camera, camera_frames[i].data(), sizeof g_camera);
    const vision::FrameStatus s =
        vision::process_frame(g_camera, sizeof g_camera, openr::kDataTypeYCrCbHpf, openr::kWidth,
                              openr::kHeight, bt::kBudgetPose, g_cube, g_params, g_ws, g_out);
    if (s != vision::FrameStatus::kOk) ++errors;
    std::printf("frame %zu runs %u regions %u objects %u lines %u flags %u status %d\n", i + 1,
                static_cast<unsigned>(g_out.run_count), static_cast<unsigned>(g_out.region_count),
                static_cast<unsigned>(g_out.objects.count),
                static_cast<unsigned>(g_out.lines.line_count), static_cast<unsigned>(g_out.flags),
                static_cast<int>(s));
  }
  aibo_budget_frame_mark();  // closes the last frame: what follows is tear-down
  return errors == 0 ? 0 : 1;
}
