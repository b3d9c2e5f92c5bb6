// Scoring the vision pipeline against the simulator's ground truth (host tool, not firmware).
// The definitions are in docs/evaluation.md; the numbers below are the ones it names.
//
// - Pixels: a pixel is correct when the segmented label equals the ground-truth label; the tag
//   pixels of the OPEN-R frame (first 16 of the last row) are not image and are skipped. Per label
//   the rate is correct / ground-truth pixels of that label (recall).
// - Objects: a ground-truth object is *visible* when its colour-coded pixels reach the per-type
//   minimum (kMin*); a report *detects* it when the report's type is the object's type and their
//   bounding boxes intersect. One report detects at most one object and vice versa. A report that
//   intersects no ground-truth object of its type with any coloured pixel at all is a *false
//   positive*; a report on an object already detected by another report is a *duplicate*; a report
//   on an object below the visibility minimum is *ignored* (neither).
// - Lines: a ground-truth line piece (a straight painted segment, not the centre circle) is
//   *detectable* when its image polyline is at least kMinLinePx long and at least half of its
//   samples show white in the ground-truth label image. A reported line *matches* a piece when all
//   kLineSamples points spread along the report lie within kLineTolPx plus the piece's half width
//   (in pixels, at the nearest sample) of the polyline of the piece's world segment, and at least
//   one lies within that distance of the piece itself. A reported line that lies in that sense
//   along no ground-truth piece at all (circle chords and short pieces included), nor - for a
//   border - along the edge between floor and what stands on it, is a false positive.
// - Intersections: a ground-truth junction is *detectable* when it is in the image (kJunctionInsetPx
//   from the edge) and both of its lines have a detectable piece; a reported field-line
//   intersection detects it within kJunctionTolPx. A reported field-line intersection farther than
//   kJunctionFpTolPx from every junction of the world's lines (projected, in view or not) is a false
//   positive. Intersections involving a border are counted but not scored.
#ifndef AIBO_HOST_SIM_TOOLS_EVAL_METRICS_H
#define AIBO_HOST_SIM_TOOLS_EVAL_METRICS_H

#include <array>
#include <cstdint>
#include <vector>

namespace aibo::eval {

inline constexpr int kLabels = 9;
inline constexpr int kObjectTypes = 9;  // aibo::vision::ObjectType values 0..8

// Visibility minimums (coloured ground-truth pixels), set above the firmware's own minimum region
// sizes (6, 8 per band, 40, 30 px) so that an object the firmware could not see by design does not
// count as a miss.
inline constexpr int kMinBallPx = 20;
inline constexpr int kMinBeaconBandPx = 15;  // each of the two colour bands
inline constexpr int kMinGoalPx = 60;
inline constexpr int kMinRobotPx = 60;

inline constexpr double kMinLinePx = 24.0;
inline constexpr int kLineSamples = 5;
inline constexpr double kLineTolPx = 3.0;
inline constexpr double kJunctionInsetPx = 4.0;
inline constexpr double kJunctionTolPx = 8.0;
inline constexpr double kJunctionFpTolPx = 12.0;

const char* object_type_name(int type);

struct PixelScore {
  std::array<std::uint64_t, kLabels> truth{};    // ground-truth pixels per label
  std::array<std::uint64_t, kLabels> correct{};  // of those, segmented as that label
  std::uint64_t pixels = 0, hits = 0;
  double accuracy() const {
    return pixels ? static_cast<double>(hits) / static_cast<double>(pixels) : 0.0;
  }
  void add(const PixelScore& o);
};
// truth and predicted: width * height label codes.
PixelScore score_pixels(const std::uint8_t* truth, const std::uint8_t* predicted, int width,
                        int height);

struct Box {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // inclusive; empty when x1 < x0
  bool empty() const { return x1 < x0 || y1 < y0; }
};
bool boxes_intersect(const Box& a, const Box& b);

struct TruthObject {
  int type = -1;        // ObjectType, -1 for things the pipeline does not know (walls, boxes)
  int world_index = 0;
  Box box;              // of the coloured pixels
  int coloured_px = 0;  // all colour bands
  bool visible = false; // meets the per-type minimum
  double distance_mm = 0, bearing_rad = 0;
};
struct ReportedObject {
  int type = 0;
  Box box;
  double distance_mm = 0, bearing_rad = 0;
};
struct ObjectMatch {
  int truth = -1, report = -1;
};
struct ObjectScore {
  std::array<int, kObjectTypes> visible{}, detected{}, false_pos{}, duplicates{}, ignored{};
  std::vector<ObjectMatch> matches;       // detected pairs
  std::vector<int> false_pos_reports;     // report indices
  int total_visible() const;
  int total_detected() const;
  int total_false_pos() const;
};
ObjectScore score_objects(const std::vector<TruthObject>& truth,
                          const std::vector<ReportedObject>& reports);

struct Pt {
  double u = 0, v = 0;
};
struct TruthLinePiece {
  int feature = 0;       // world segment index (circle chords: >= number of segments)
  bool circle = false;
  std::vector<Pt> pts;   // image polyline (distorted pixel coordinates)
  std::vector<double> half_width_px;  // per point
  double white_fraction = 0;  // samples labelled white in the ground truth
  // false: the centre line lies off the image, only the paint beside it is in view. Such a piece
  // is never detectable (the detector reports centre lines it sees), but a report along it is
  // on paint, no false positive.
  bool centre_in_view = true;
  // pts' first / last point is the paint's cap beyond the segment's end (half a line width on the
  // floor): matched against, but no part of length_px().
  bool cap_front = false, cap_back = false;
  double length_px() const;
  bool detectable() const;
};
struct ReportedLine {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // image, pixels
  bool border = false;
  bool on_floor_edge = false;  // lies along the floor's edge in the ground truth (counts for borders)
};
struct TruthJunction {
  int feature_a = 0, feature_b = 0;
  Pt p;
  bool in_view = false;  // the renderer lists it as visible
};
struct ReportedJunction {
  Pt p;
  bool with_border = false;
};
struct LineScore {
  int detectable = 0, detected = 0, reported = 0, false_pos = 0;
  int junctions_detectable = 0, junctions_detected = 0, junctions_reported = 0,
      junctions_false_pos = 0, junctions_with_border = 0;
  std::vector<int> missed_pieces;     // indices into the truth pieces
  std::vector<int> false_pos_lines;   // report indices
};
double point_polyline_px(const Pt& p, const std::vector<Pt>& poly, double* half_width,
                         const std::vector<double>* half_widths);
LineScore score_lines(const std::vector<TruthLinePiece>& pieces,
                      const std::vector<ReportedLine>& lines,
                      const std::vector<TruthJunction>& junctions,
                      const std::vector<ReportedJunction>& reported_junctions, int width,
                      int height);

}  // namespace aibo::eval

#endif
