// One camera frame through the whole baseline pipeline (paper section III): frame check ->
// segmentation and run-length encoding (one fused pass) -> regions -> camera pose and horizon ->
// objects -> lines. The same call runs in the OPEN-R binding and in host_sim.
//
// Memory: the caller owns the VisionWorkspace (label image, runs, regions: 164 KB; static storage
// on the robot) and the FrameResult (a plain struct with fixed capacities, pinned below for the
// ERS-7). No heap. A refused frame leaves a valid, empty result with the reason in `status`; a
// pool that fills sets a flag and the rest of the result stays valid.
#ifndef AIBO_FIRMWARE_VISION_VISION_FRAME_H
#define AIBO_FIRMWARE_VISION_VISION_FRAME_H

#include <cstddef>
#include <cstdint>

#include "firmware/runtime/fatal.h"
#include "firmware/vision/camera_geometry.h"
#include "firmware/vision/colour_cube.h"
#include "firmware/vision/frame_view.h"
#include "firmware/vision/lines.h"
#include "firmware/vision/objects.h"
#include "firmware/vision/regions.h"
#include "firmware/vision/run_length.h"

namespace aibo::vision {

// What changes in the line detector on a walking robot's frames (VisionParams::walking). The
// walk's motion blurs a frame by a few pixels: the one or two pixels of carpet between a far line
// and the wall are smeared away, so the wall dip finds nothing there (lab seeds 1-12 walking: -1
// piece) and only costs time; and a corner's paint smeared past the corner looks like a short
// line far behind a near one (the reach to the horizon's one walking false positive: seed 8,
// frame 51). Lab seeds 1-12 pooled: standing 97.5 % of the line pieces (885/908) with the
// standing rules, walking 98.4 % (1069/1086) with these, no false positive (docs/evaluation.md,
// "Lines, session 9").
struct WalkingLineParams {
  std::int32_t wall_dip_px = 0;        // replaces LineParams::wall_dip_px
  std::int32_t further_reach_px = 64;  // replaces LineParams::further_reach_px
};

struct VisionParams {
  LabelMask run_mask = kObjectLabels;  // the paper leaves green and white to the line detector
  std::int32_t merge_gap_px = 0;       // runs merge when they touch (4-connectivity)
  CameraModel camera;
  ObjectParams objects;
  LineParams lines;                  // a standing robot's frames
  WalkingLineParams walking_lines;   // what replaces some of `lines` while the robot walks
  // Per frame, from the motion the caller commands: true while the robot walks (the frame is
  // taken during the walk). The behaviour's VisionConsumer sets it.
  bool walking = false;
};

// The line parameters of a frame: params.lines, with params.walking_lines in place while the
// robot walks.
LineParams frame_line_params(const VisionParams& params);

struct VisionWorkspace {
  LabelImage labels;
  RunList runs;
  RegionList regions;
};

enum FrameFlags : std::uint16_t {
  kRunsTruncated = 1u << 0,
  kRegionsTruncated = 1u << 1,
  kChainsTruncated = 1u << 2,
  kLinesTruncated = 1u << 3,
  kNoHorizon = 1u << 4,  // camera looks straight up or down; horizon tests skipped
};

struct FrameResult {
  FrameStatus status;
  std::uint8_t reserved;
  std::uint16_t flags;  // FrameFlags
  std::uint16_t frame_width, frame_height;
  std::uint16_t run_count;
  std::uint16_t region_count;
  Horizon horizon;
  ObjectList objects;
  LineResult lines;
};
AIBO_ERS7_SIZE(FrameResult, 4412);

// From a checked HAL frame (the OPEN-R binding and host_sim hand the firmware a hal::FrameView).
FrameStatus process_frame(const hal::FrameView& frame, const CameraPose& pose,
                          const DefaultCube& cube, const VisionParams& params, VisionWorkspace& ws,
                          FrameResult& out);

// From raw OPEN-R H/M/L-layer bytes.
FrameStatus process_frame(const std::uint8_t* data, std::size_t bytes, std::uint32_t data_type,
                          std::int32_t width, std::int32_t height, const CameraPose& pose,
                          const DefaultCube& cube, const VisionParams& params, VisionWorkspace& ws,
                          FrameResult& out);

}  // namespace aibo::vision

#endif
