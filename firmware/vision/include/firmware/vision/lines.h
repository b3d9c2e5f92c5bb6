// Field-line and border detection on the label image and the frame's Y band (paper III-B).
//
// Scan lines 4 px apart (scan_spacing_px), perpendicular to the horizon so that they stay vertical
// in the world when the camera rolls, are walked from the bottom of the image upwards: each is
// clipped to the image analytically and stepped one pixel at a time along its major axis in
// 32-bit Q16, and the search ends just past the horizon. The paper's rule stops each at its first
// accepted edge; by default every second scan line goes on past a field line to one more edge, and
// so does the next one when it found a field line there (max_edges_per_scan 2, further_scan_every
// 2, further_after_behind, with up to max_edges_after_behind 3 edges there; max_edges_per_scan 1
// restores the paper's rule), never past the border:
// green, then a run of white, unknown and - given the Y band - carpet-labelled pixels brighter
// than the carpet's running level (min_line_contrast_*: far lines thinner than a pixel, which the
// cube labels green), then green again is a field line when the run, projected onto the floor, is
// about as wide as a painted line (line_width_mm; a wall's face projects many times wider) - or,
// measured a second time across along the horizon, the two chords give a strip that narrow (a
// line crossed at a glancing angle) -, and otherwise the border; green then white with no green
// beyond (a white run of at least min_border_white_px, then any other colour or the image end) is
// the border. A scan line that starts on paint (a line running off the image) is measured across
// through its cut run. A field line's edge point is its run's middle (a cut run's: the middle of
// the chord across), a border's the floor's last pixel. Heuristic filters: at least
// min_green_px green before the white, and the edge point below the horizon (lines are on the
// floor). Cross scans along the horizon (cross_scan_spacing_px, labels only) add the edge points of
// lines steeper than 45 degrees, which the scan lines up cross at a glancing angle or not at all;
// their own chains give lines kept when steep and not found already. Edge points of neighbouring
// scan lines are chained when they continue a straight line
// within join_tolerance_q4 (or, for steep chains, within it of the chain's direction); chains of
// at least min_line_points are fitted by least squares
// (orthogonal fit: the principal axis of the points' covariance) and kept when the RMS residual is
// below max_residual_q4 and no point is farther than max_point_offset_q4; a chain that fails is
// split at its point farthest from its chord (a corner) and the parts are fitted again. Pairs of
// lines of at least min_intersection_points meeting at more than min_intersection_angle in the
// image and min_ground_intersection_angle on the floor, inside the image (plus a margin), within
// intersection_reach_px of both segments and intersection_on_px of one give intersections. Lines
// and intersections are reported in image coordinates and, through the camera pose, on the floor
// relative to the robot.
// Capacities: kMaxScanLines covers the image diagonal at 4 px; kMaxChains, kMaxLines,
// kMaxIntersections, kMaxSplitRanges below. Overflow of any of them is flagged in LineResult and
// drops the extra. Memory: the result below (~3.9 KB) plus ~6 KB of stack (chains, fit buffers).
// Scaling: every product in the scan and the chaining stays in 32 bits (bounds in the source);
// the floor-width test compares cross-multiplied rays of a per-frame affine ray table in 64 bits
// (no division); fits and intersections use 64-bit sums.
// Units: pixels Q4, directions Q14 unit vectors, angles micro-radians, floor positions mm.
#ifndef AIBO_FIRMWARE_VISION_LINES_H
#define AIBO_FIRMWARE_VISION_LINES_H

#include <cstdint>

#include "firmware/vision/camera_geometry.h"
#include "firmware/vision/frame_view.h"

namespace aibo::vision {

// The 208x160 diagonal is 263 px; at the smallest spacing allowed (2 px) that is 132 scan lines.
inline constexpr int kMaxScanLines = 136;
inline constexpr int kMinScanSpacingPx = 2;
// Wider spacing than a quarter of the image width sees no line; the bound keeps the chain
// tolerances' products in 32 bits.
inline constexpr int kMaxScanSpacingPx = 52;
// Edges one scan line may accept (max_edges_per_scan): beyond the nearest field line a scan line
// crosses at most two more painted lines in any view of the field (a T's bar and the line behind
// it, or both sides of the centre circle), and the border always ends it.
inline constexpr int kMaxEdgesPerScan = 4;
// Edges one cross scan may accept: a row of the floor crosses at most four steep lines in a view
// of the field (both sides of a penalty box and the lines beside it); more are dropped.
inline constexpr int kMaxEdgesPerCrossScan = 4;
// Edge points of one frame: at the default 4 px spacing at most 67 scan lines meet the image, so
// this holds two edges for every one of them (the field's lines behind the nearest one); the
// frame result's memory budget (vision_frame.h) keeps it at that. More edges (a smaller spacing,
// more edges a scan line) than fit are dropped, the last scan lines' first, and edges_truncated
// is set. The cross scans' edges follow the scan lines' up, so they are the first dropped.
inline constexpr int kMaxEdgePoints = kMaxScanLines;
// Open chains at a time: a view holds a handful of lines (the paper's fields: at most about six in
// view); 16 leaves room for noise chains.
inline constexpr int kMaxChains = 16;
// Lines of one frame: 8 (the paper's fields show at most about six) dropped the last-fitted
// lines in 4-16 of the 200 test frames of each lab seed (the centre circle's chords, short pieces
// behind the nearest line and the cross scans' lines come last); at 12 none of the 2,400 frames of
// seeds 1-12 is truncated (44 hold 9 or more, one 12). Intersections are every pair.
inline constexpr int kMaxLines = 12;
// Pending parts of one chain while it is split at corners: each split pushes two parts and pops
// one, so a chain of n points needs at most n / (min_line_points - 1) + 1 entries; 16 covers the
// longest chain (136 points) split into lines of at least 9 points, or any chain of 45 points at
// the minimum of 4. Beyond that the part is dropped and lines_truncated is set.
inline constexpr int kMaxSplitRanges = 16;
inline constexpr int kMaxIntersections = kMaxLines * (kMaxLines - 1) / 2;  // every pair

// Largest accepted line_width_mm: keeps the squared floor-width comparison inside 64 bits.
inline constexpr std::int32_t kMaxLineWidthMm = 1 << 24;
// Largest line_width_factor: keeps the floor-width products inside 64 bits with kMaxLineWidthMm.
inline constexpr std::int32_t kMaxLineWidthFactor = 8;

// Largest intersection margin / reach: far beyond the image diagonal, and it keeps the reach
// products (Q4 x Q14) in range.
inline constexpr std::int32_t kMaxIntersectionReachPx = 4096;

// Largest wall_dip_px: a far line and the blurred carpet before the wall span a few pixels; the
// search reads that many pixels of a run whose Y falls early (kWallDipFallPx), so its cost grows
// with it.
inline constexpr std::int32_t kMaxWallDipPx = 64;
// The dip's fall must come within this many pixels of the run's first: a far line just before
// the wall is 1-3 px wide in the image, and its blur 1-2 px more. The search of a run whose Y
// has not fallen by then (the wall's base alone, a bright wall) ends there, so every wall costs
// at most this many pixels.
inline constexpr std::int32_t kWallDipFallPx = 6;

enum class LineType : std::uint8_t { kFieldLine = 0, kBorder = 1 };

struct LineParams {
  // false: the robot's world has no painted field (a corridor, the paper's section IV setting
  // outside the lab), so the stage is left out: detect_lines checks its inputs as always and
  // returns an empty LineResult (no scan line walked). Field lines are what the detector assumes
  // (green-white-green), and anything it finds elsewhere is a false positive by construction.
  bool enabled = true;
  std::int32_t scan_spacing_px = 4;
  // Edges a scan line may accept, 1..kMaxEdgesPerScan. 1 is the paper's rule (III-B): the scan
  // ends at its first edge. With more, a scan line goes on upwards after a field line (a
  // green-white-green run with carpet beyond it) to find the lines behind it; the border always
  // ends the scan. Default 2 (every second scan line, further_scan_every): measured against the
  // paper's rule in docs/evaluation.md ("Lines, session 3"), within the 3 ms pipeline budget.
  std::int32_t max_edges_per_scan = 2;
  // With max_edges_per_scan > 1, only every further_scan_every-th scan line goes on past its
  // first edge (1: all of them; 2, the default, halves the cost of the second edge: the lines
  // behind are farther, and chains bridge max_scan_gap = 2 scan lines).
  std::int32_t further_scan_every = 2;
  // A scan line off that schedule goes on past its first edge as well when the scan line before
  // it found a field line behind a field line: the second look is spent where a line behind is in
  // view, which then gets the points of every scan line (the even scan lines give half, and the
  // nearer line hides part of the rest). A border found behind does not count: the walk on to
  // the wall is most of what further_scan_every 1 costs. Measured in docs/evaluation.md ("Lines,
  // session 5").
  bool further_after_behind = true;
  // Edges such a following scan line may accept, 1..kMaxEdgesPerScan (it looks as far as
  // max_edges_per_scan when smaller). A line behind a line behind is in view there as well: a
  // T's bar behind a box's line, the far side of the centre circle. The scheduled scan lines keep
  // max_edges_per_scan; a third edge on all of them costs more than the 3 ms budget leaves
  // (docs/evaluation.md, "Lines, session 7").
  std::int32_t max_edges_after_behind = 3;
  // Past a field line, the search for the next edge ends this many pixels beyond it (0: at the
  // horizon). The lines behind the nearest one mostly lie close behind it in the image (a T's
  // bar, the other side of a box or circle); a standing robot also sees far lines more than 64 px
  // behind a near one: to the horizon, lab seeds 1-12 standing +4 pieces (+15 with wall_dip_px),
  // no false positive. A walking robot's frames use 64 (VisionParams::walking: motion blur smears
  // a corner's paint into a short line beyond it; docs/evaluation.md, "Lines, session 9").
  std::int32_t further_reach_px = 0;
  // Edge points a chain made only of edges behind a field line needs to be fitted (the others need
  // min_line_points): only every further_scan_every-th scan line looks behind, and a line behind
  // is partly hidden by the nearer one, so it yields about half the points. 3 gained 0..+9.8 points
  // on lab seeds 1-12 with no false positive (docs/evaluation.md, "Lines, session 4"). Field lines
  // only, as for hidden_gap_chains: a border (the field's long edge) always needs
  // min_line_points, and three points of one were a wall's corner or a beacon's foot (seeds 13-60:
  // two false borders fewer, pieces -1; docs/evaluation.md, "Lines, session 10").
  std::int32_t min_behind_line_points = 3;
  // A chain of fewer than min_line_points (but min_behind_line_points) is fitted as well when every
  // scan line it skips stopped at a field line nearer than it (by join_tolerance_q4 along the
  // scan): those could not see it, as for a line behind; a chain of neighbouring scan lines
  // shows no such evidence and still needs min_line_points.
  bool hidden_gap_chains = true;
  // Cross scans: lines along the horizon, cross_scan_spacing_px apart (0: none), walked over the
  // floor below the horizon, labels only. A line steeper than 45 degrees in the image (a line
  // receding from the robot) runs nearly along the scan lines up: few of them cross it, each at a
  // glancing angle, so it yields too few edge points; a cross scan crosses it nearly square. Every
  // green-white-green run of a painted line's width on the floor is an edge point (up to
  // kMaxEdgesPerCrossScan a cross scan); their chains are fitted as the others', and a fitted line
  // is kept when it is steeper than 45 degrees and no line of the scans up lies along it.
  // Default 8: on their own (measured before min_behind_line_points) lab standing +0.9..+6.5
  // points on seeds 1-6 and +0..+4.2 on 7-12, no false positive, within the 3 ms pipeline budget
  // (docs/evaluation.md, "Lines, session 4").
  std::int32_t cross_scan_spacing_px = 8;
  // Edge points a cross-scan chain needs to be fitted: at 8 px spacing a steep line 24 px long in
  // the image (the evaluation's shortest) meets three cross scans.
  std::int32_t min_cross_line_points = 3;
  // A cross-scan point beyond a border of the scans up (the floor's edge) by more than this
  // (Q4, across the border, towards the horizon; 0: kept) is no paint on the floor: the cross
  // scans have no end at the border as the scans up do, and they met a wall's or a beacon's edge
  // with carpet-labelled specks beside it (two such points and one on the floor made a steep
  // line). Default 2 px: lab seeds 1-36 unchanged; 37-60 walking two false lines fewer and one
  // piece more (1-4 px alike; docs/evaluation.md, "Lines, session 10").
  std::int32_t cross_beyond_border_q4 = 32;
  std::int32_t min_green_px = 2;
  // Hard cap on a field line's white run; the real test is line_width_mm on the floor.
  std::int32_t max_line_width_px = 64;
  // Painted line width: a green-white-green run is a field line only when its two ends project
  // onto the floor at most line_width_factor x line_width_mm + one pixel's footprint at each end
  // apart.
  std::int32_t line_width_mm = 25;
  // The run may be at most this many line widths wide on the floor (plus the blur allowance):
  // 2 lets a line crossed at 30 degrees or more pass along the scan line; a line crossed at a
  // more glancing angle passes the second test across the run (see lines.cpp).
  std::int32_t line_width_factor = 2;
  // White pixels a field line's run must hold; the rest may be unknown (blur-mixed) pixels.
  std::int32_t min_line_white_px = 1;
  // Luminance test (only with the frame's Y band): a carpet-labelled or unknown pixel counts as
  // paint when its Y exceeds the carpet's running level along the scan line by at least
  // min_line_contrast_y and by min_line_contrast_pct percent of that level. A far line thinner
  // than a pixel is blurred into carpet-coloured pixels that the cube labels green, yet they are
  // still far brighter than the carpet (lab: carpet Y 45-57, such a line 75-110, paint 130-160).
  std::int32_t min_line_contrast_y = 16;
  std::int32_t min_line_contrast_pct = 40;
  std::int32_t min_border_white_px = 4;
  // A run that is no field line (the border, or too wide) whose Y shows a dip (a rise, a fall by
  // min_line_contrast_y within kWallDipFallPx pixels of its start, then a rise by as much within
  // wall_dip_px) is a far line just in front of the wall with the blurred carpet between them:
  // its part before the fall is tested as a field line, and the wall beyond it ends the scan
  // line (as the border does). 0: off. Only with the frame's Y band. 20 px: lab seeds 1-12 standing +10 pieces, no false
  // positive. Off on a walking robot's frames (VisionParams::walking): motion blur smears the gap
  // away (walking -1 piece), and its cost would put lab walking's cold first frame at 3.04 ms
  // high, over the 3 ms budget gate (docs/evaluation.md, "Lines, session 9").
  std::int32_t wall_dip_px = 20;
  std::int32_t join_tolerance_q4 = 3 * 16;
  // A chain of one point fixes no direction: the next joins it when it rises at most this many
  // pixels per scan spacing along the scan (plus the join tolerance). 1 (45 degrees; was 3):
  // steeper lines are the cross scans' (cross_scan_spacing_px), and a steep first step mostly
  // joins the points of two lines (a far line's and, on the next scan line, a nearer one's),
  // which then both stay unfitted.
  std::int32_t chain_start_slope = 1;
  std::int32_t max_scan_gap = 2;  // scan lines an edge may skip within a chain
  std::int32_t min_line_points = 4;
  std::int32_t max_residual_q4 = 16;                  // 1 px RMS
  // The RMS a chain of fewer than min_line_points points (behind a field line, or across hidden
  // gaps: min_behind_line_points) may fit with, Q4. Three points fix a line with one degree of
  // freedom to spare, and a far line's points lie on it within their rounding; three points of
  // different things (a far corner's two arms and a near line's edge) fit at 0.7 px. Default
  // 0.5 px: seeds 13-60 one false line fewer, no piece lost (0.375 px loses two; docs/
  // evaluation.md, "Lines, session 10").
  std::int32_t max_short_residual_q4 = 8;
  // No point of a line farther from it than this (edge points of a straight edge sampled at
  // pixel centres stray by at most about a pixel); a chain with one is split or dropped. 1.25 px
  // (was 2): a chain that runs on around a shallow corner (a line meeting the border line at 20
  // degrees far away) is split there instead of reported bent past the corner; lab seeds 1-12
  // +9 line pieces standing, +3 walking, no false positive (docs/evaluation.md, "Lines, session 4").
  std::int32_t max_point_offset_q4 = 20;              // 1.25 px
  // A fitted line whose two points at one end both lie off it on the same side, the outer one
  // farther and more than this (Q4), is fitted again without them: a chain that ran on around a
  // corner too shallow for the offset limit (a line meeting the far line along the wall at a T)
  // is reported bent past the corner by a few pixels otherwise. When both ends bend, the one
  // whose outer point lies farther off is cut. 0: off. 0.5 px: lab seeds 1-12 walking +5 pieces,
  // standing unchanged, no false positive (docs/evaluation.md, "Lines, session 5"; the choice of
  // end, session 7: +1 standing).
  std::int32_t end_bend_q4 = 8;
  // A bent chain (end_bend_q4) whose two parts at its corner (the member farthest from the chord)
  // are both long enough to be fitted is split there, as a chain that fits badly is, instead of
  // losing its last two points: at a junction at a small angle in the image both arms are lines,
  // and the cut left the chain running on past the corner. Lab seeds 1-12, with
  // corner_residual_q4: standing +1 piece, walking +2 (docs/evaluation.md, "Lines, session 8").
  bool bend_split = true;
  // A chain that fits within the limits but with at least this residual (Q4; 0: off) and is long
  // enough for two lines is split at its corner when both parts fit with at most two thirds of its
  // residual each and turn by at least corner_min_sin_q14 (a staircase of a straight line drawn
  // on whole rows halves its residual in parts too, but does not turn). 0.25 px: lab seeds 1-12
  // standing +3 pieces, walking +3, no false positive (docs/evaluation.md, "Lines, session 8").
  std::int32_t corner_residual_q4 = 4;
  std::int32_t corner_min_sin_q14 = 1429;  // sine of 5 degrees
  // A chain's first or last point that lies beyond a scan line without a point of the chain
  // (chains bridge max_scan_gap) is left out of its fit while the rest still has the points it
  // needs: where a line ends at a T, the scan line through the junction sees the bar and the one
  // after it a point of the bar on the line's extension, which stretched the line past its end.
  // Lab seeds 1-12: standing +6 pieces, walking -1, no false positive (docs/evaluation.md,
  // "Lines, session 5").
  bool drop_gap_ends = true;
  // The corner point of a split is left out of both parts (it may lie on either line), except
  // from a part that is then too short to be fitted: that one keeps it.
  bool keep_short_corner = true;
  // A line cut where a scan line starts whose chord along the horizon finds no carpet at an end
  // runs along the horizon (a near line along the image's bottom edge): its run along the scan
  // line is then measured as part of its width, and its centre put half a line width on the floor
  // before its far edge.
  bool cut_along_scan = true;
  std::int32_t min_intersection_angle_urad = 436332;  // 25 degrees
  // Both lines of an intersection hold at least this many edge points.
  std::int32_t min_intersection_points = 6;
  // Both lines on the floor: the angle between their floor directions (the field's lines meet at
  // right angles there; the centre circle's chords at the small angle the arc turns by).
  std::int32_t min_ground_intersection_angle_urad = 1047198;  // 60 degrees
  std::int32_t intersection_margin_px = 16;
  // The crossing must lie on both fitted segments or at most this far beyond their ends: the
  // first-edge scan loses a stem's last scan lines before a T (the bar in front hides them), while
  // chords of the centre circle cross far beyond their ends.
  std::int32_t intersection_reach_px = 24;
  // ... and on one of the two segments or at most this far beyond its end (the corner point a
  // chain is split at is dropped, and scan lines lie 4 px apart).
  std::int32_t intersection_on_px = 8;
  std::int32_t max_ground_range_mm = 6000;
};

// Which scan found an edge point: a scan line up at its first edge, a scan line up past a field
// line (a line behind the nearest), a cross scan along the horizon, or a scan line up at its
// first pixel, on a line cut by the image's edge whose centre was put half a line width back
// along the scan line (LineParams::cut_along_scan).
enum class EdgeOrigin : std::uint8_t { kNearest = 0, kCross = 1, kBehind = 2, kCutAlong = 3 };

struct EdgePoint {
  std::int32_t x_q4, y_q4;
  std::int16_t scan;  // scan-line index (of its family: scans up, or cross scans)
  LineType type;
  EdgeOrigin origin;
};

struct FieldLine {
  LineType type;
  std::uint8_t points;
  bool on_ground;  // both floor end points exist
  std::uint8_t reserved;
  std::int32_t dir_x_q14, dir_y_q14;        // unit direction
  std::int32_t mean_x_q4, mean_y_q4;        // a point on the line (the points' centroid)
  std::int32_t x0_q4, y0_q4, x1_q4, y1_q4;  // end points (extreme projected points)
  std::int32_t residual_q4;                 // RMS distance of the points from the line
  std::int32_t ground_x0_mm, ground_y0_mm, ground_x1_mm, ground_y1_mm;
};

struct LineIntersection {
  std::uint8_t line_a, line_b;
  bool on_ground;
  std::uint8_t reserved;
  std::int32_t angle_urad;  // between the two lines, 0..pi/2
  std::int32_t x_q4, y_q4;
  std::int32_t ground_x_mm, ground_y_mm;
};

struct LineResult {
  EdgePoint edges[kMaxEdgePoints];
  FieldLine lines[kMaxLines];
  LineIntersection intersections[kMaxIntersections];
  std::uint16_t edge_count;
  std::uint8_t scan_lines;
  std::uint8_t line_count;
  std::uint8_t intersection_count;
  bool chains_truncated;
  bool lines_truncated;
  bool edges_truncated;  // more edge points than kMaxEdgePoints: the extra were dropped
};

// kBadFrame: a label image of no or oversized dimensions, or a Y band that does not match it.
enum class LineStatus : std::uint8_t { kOk = 0, kBadParams = 1, kBadFrame = 2 };

// Least-squares line through points (Q4): the orthogonal fit shared by the detector and its tests.
// Returns false for fewer than two distinct points.
bool fit_line(const std::int32_t* x_q4, const std::int32_t* y_q4, std::int32_t n, FieldLine* out);

// yuv: the frame the labels came from, for the luminance test; nullptr scans the labels alone.
LineStatus detect_lines(const LabelImage& img, const YCbCrFrame* yuv, const CameraFrame& cam,
                        const Horizon& horizon, const LineParams& params, LineResult& out);
LineStatus detect_lines(const LabelImage& img, const CameraFrame& cam, const Horizon& horizon,
                        const LineParams& params, LineResult& out);

}  // namespace aibo::vision

#endif
