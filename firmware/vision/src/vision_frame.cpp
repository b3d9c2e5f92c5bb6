#include "firmware/vision/vision_frame.h"

namespace aibo::vision {

namespace {

void clear_result(FrameResult& out) {
  out.status = FrameStatus::kOk;
  out.reserved = 0;
  out.flags = 0;
  out.frame_width = 0;
  out.frame_height = 0;
  out.run_count = 0;
  out.region_count = 0;
  out.horizon = Horizon{};
  out.objects.count = 0;
  out.lines.edge_count = 0;
  out.lines.scan_lines = 0;
  out.lines.line_count = 0;
  out.lines.intersection_count = 0;
  out.lines.chains_truncated = false;
  out.lines.lines_truncated = false;
}

}  // namespace

LineParams frame_line_params(const VisionParams& params) {
  LineParams p = params.lines;
  if (params.walking) {
    p.wall_dip_px = params.walking_lines.wall_dip_px;
    p.further_reach_px = params.walking_lines.further_reach_px;
  }
  return p;
}

namespace {

FrameStatus run_pipeline(const YCbCrFrame& f, const CameraPose& pose, const DefaultCube& cube,
                         const VisionParams& params, VisionWorkspace& ws, FrameResult& out) {
  if (params.merge_gap_px < 0 || params.merge_gap_px > kMaxMergeGapPx || params.camera.fx_q4 <= 0 ||
      params.camera.fy_q4 <= 0) {
    out.status = FrameStatus::kBadParams;
    return out.status;
  }
  const std::int32_t width = f.width, height = f.height;
  out.frame_width = static_cast<std::uint16_t>(width);
  out.frame_height = static_cast<std::uint16_t>(height);

  segment_and_encode(f, cube, params.run_mask, ws.labels, ws.runs);
  form_regions(ws.runs, params.merge_gap_px, ws.regions);
  out.run_count = ws.runs.count;
  out.region_count = ws.regions.count;
  if (ws.runs.truncated) out.flags |= kRunsTruncated;
  if (ws.regions.truncated) out.flags |= kRegionsTruncated;

  const CameraFrame cam = camera_frame(pose, params.camera);
  out.horizon = compute_horizon(cam, width);
  if (!out.horizon.valid) out.flags |= kNoHorizon;

  recognise_objects(ws.regions, width, height, cam, out.horizon, params.objects, out.objects,
                    &ws.labels);
  // A standing robot's frames take params.lines as they are (no copy).
  const LineStatus ls =
      params.walking
          ? detect_lines(ws.labels, &f, cam, out.horizon, frame_line_params(params), out.lines)
          : detect_lines(ws.labels, &f, cam, out.horizon, params.lines, out.lines);
  if (ls != LineStatus::kOk) {
    clear_result(out);
    out.status = FrameStatus::kBadParams;
    return out.status;
  }
  if (out.lines.chains_truncated) out.flags |= kChainsTruncated;
  if (out.lines.lines_truncated) out.flags |= kLinesTruncated;
  return FrameStatus::kOk;
}

}  // namespace

FrameStatus process_frame(const hal::FrameView& frame, const CameraPose& pose,
                          const DefaultCube& cube, const VisionParams& params, VisionWorkspace& ws,
                          FrameResult& out) {
  clear_result(out);
  YCbCrFrame f{};
  const FrameStatus fs = frame_from_hal(frame, &f);
  if (fs != FrameStatus::kOk) {
    out.status = fs;
    return fs;
  }
  return run_pipeline(f, pose, cube, params, ws, out);
}

FrameStatus process_frame(const std::uint8_t* data, std::size_t bytes, std::uint32_t data_type,
                          std::int32_t width, std::int32_t height, const CameraPose& pose,
                          const DefaultCube& cube, const VisionParams& params, VisionWorkspace& ws,
                          FrameResult& out) {
  clear_result(out);
  YCbCrFrame f{};
  const FrameStatus fs = openr_frame_view(data, bytes, data_type, width, height, &f);
  if (fs != FrameStatus::kOk) {
    out.status = fs;
    return fs;
  }
  return run_pipeline(f, pose, cube, params, ws, out);
}

}  // namespace aibo::vision
