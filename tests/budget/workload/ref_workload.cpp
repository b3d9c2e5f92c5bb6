// Budget workload: the CMVision-style reference pipeline on a sequence of frames, run under
// qemu-mipsel with the budget plugin (tests/budget/CMakeLists.txt, tools/budget/RunBudget.cmake).
//
//   ref_workload [--frames <raw file>] [--table <TMAP file>] [--synthetic <n>]
//
// Per frame: mark the frame, let the "camera" DMA the OPEN-R buffer, then segment, encode runs,
// connect and extract regions. Prints one line per frame (`frame <i> runs <n> regions <m>
// status <s>`) that the report shows beside the counts, and exits non-zero on a kernel error.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "budget_frames.h"
#include "budget_markers.h"
#include "budget_ref/cmvision_ref.h"
#include "hal/openr_image_layout.h"

namespace {

namespace ref = aibo::budget_ref;
namespace bt = aibo::budget_test;
namespace openr = aibo::hal::openr;

// Static, like firmware state: the plugin then sees the addresses a robot build would use.
std::uint8_t g_camera[openr::kFrameBytes];
std::uint8_t g_table[ref::kTableBytes];
std::uint8_t g_labels[bt::kPlaneBytes];
ref::RunList g_runs;
ref::RegionList g_regions;

}  // namespace

int main(int argc, char** argv) {
  std::string frames_path, table_path;
  int synthetic = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--frames") {
      frames_path = argv[i + 1];
    } else if (a == "--table") {
      table_path = argv[i + 1];
    } else if (a == "--synthetic") {
      synthetic = std::atoi(argv[i + 1]);
    } else {
      std::fprintf(stderr, "ref_workload: unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  std::vector<bt::PlanarFrame> frames;
  if (!frames_path.empty()) {
    frames = bt::load_raw_frames(frames_path);
    if (frames.empty()) {
      std::fprintf(stderr, "ref_workload: cannot read frames from %s\n", frames_path.c_str());
      return 2;
    }
  }
  for (int i = 0; i < synthetic; ++i) frames.push_back(bt::synthetic_frame(i));
  std::vector<std::uint8_t> table =
      table_path.empty() ? bt::synthetic_table() : bt::load_tmap(table_path);
  if (table.size() != static_cast<std::size_t>(ref::kTableBytes) || frames.empty()) {
    std::fprintf(stderr, "ref_workload: no table or no frames\n");
    return 2;
  }
  std::memcpy(g_table, table.data(), table.size());

  std::vector<std::vector<std::uint8_t>> camera_frames;
  for (const auto& f : frames) camera_frames.push_back(bt::to_openr(f));

  int errors = 0;
  for (std::size_t i = 0; i < camera_frames.size(); ++i) {
    aibo_budget_frame_mark();
    aibo_budget_dma_frame(g_camera, camera_frames[i].data(), sizeof g_camera);
    const ref::FrameBands bands{g_camera + openr::kYOffset, g_camera + openr::kCbOffset,
                                g_camera + openr::kCrOffset, openr::kWidth, openr::kHeight,
                                openr::kRowStride};
    ref::Status s = ref::segment(bands, g_table, g_labels);
    if (s == ref::Status::kOk) s = ref::encode_runs(g_labels, bt::kWidth, bt::kHeight, g_runs);
    if (s == ref::Status::kOk) s = ref::connect_runs(g_runs);
    if (s == ref::Status::kOk) s = ref::extract_regions(g_runs, g_regions);
    if (s != ref::Status::kOk) ++errors;
    std::printf("frame %zu runs %d regions %d status %d\n", i + 1, g_runs.count,
                g_regions.count, static_cast<int>(s));
  }
  aibo_budget_frame_mark();  // closes the last frame: what follows is tear-down
  return errors == 0 ? 0 : 1;
}
