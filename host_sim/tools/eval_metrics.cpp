#include "eval_metrics.h"

#include <algorithm>
#include <cmath>

namespace aibo::eval {

namespace {

// OPEN-R tag bytes: the first 16 pixels of the last row are not image (hal/openr_image_layout.h).
constexpr int kTagPixels = 16;

double seg_dist(const Pt& p, const Pt& a, const Pt& b) {
  const double dx = b.u - a.u, dy = b.v - a.v;
  const double l2 = dx * dx + dy * dy;
  double t = l2 > 0 ? ((p.u - a.u) * dx + (p.v - a.v) * dy) / l2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = a.u + t * dx - p.u, ey = a.v + t * dy - p.v;
  return std::sqrt(ex * ex + ey * ey);
}

}  // namespace

const char* object_type_name(int type) {
  static const char* const kNames[kObjectTypes] = {
      "ball", "beacon pink/yellow", "beacon yellow/pink", "beacon pink/blue", "beacon blue/pink",
      "goal yellow", "goal blue", "robot red", "robot dark blue"};
  return type >= 0 && type < kObjectTypes ? kNames[type] : "other";
}

void PixelScore::add(const PixelScore& o) {
  for (int i = 0; i < kLabels; ++i) {
    truth[static_cast<std::size_t>(i)] += o.truth[static_cast<std::size_t>(i)];
    correct[static_cast<std::size_t>(i)] += o.correct[static_cast<std::size_t>(i)];
  }
  pixels += o.pixels;
  hits += o.hits;
}

PixelScore score_pixels(const std::uint8_t* truth, const std::uint8_t* predicted, int width,
                        int height) {
  PixelScore s;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      if (y == height - 1 && x < kTagPixels) continue;
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                            static_cast<std::size_t>(x);
      const int t = truth[i];
      if (t >= kLabels) continue;
      ++s.pixels;
      ++s.truth[static_cast<std::size_t>(t)];
      if (predicted[i] == t) {
        ++s.hits;
        ++s.correct[static_cast<std::size_t>(t)];
      }
    }
  return s;
}

bool boxes_intersect(const Box& a, const Box& b) {
  if (a.empty() || b.empty()) return false;
  return a.x0 <= b.x1 && b.x0 <= a.x1 && a.y0 <= b.y1 && b.y0 <= a.y1;
}

int ObjectScore::total_visible() const {
  int n = 0;
  for (int v : visible) n += v;
  return n;
}
int ObjectScore::total_detected() const {
  int n = 0;
  for (int v : detected) n += v;
  return n;
}
int ObjectScore::total_false_pos() const {
  int n = 0;
  for (int v : false_pos) n += v;
  return n;
}

ObjectScore score_objects(const std::vector<TruthObject>& truth,
                          const std::vector<ReportedObject>& reports) {
  ObjectScore s;
  std::vector<int> truth_taken(truth.size(), -1);
  for (const TruthObject& t : truth)
    if (t.visible && t.type >= 0 && t.type < kObjectTypes) ++s.visible[static_cast<std::size_t>(t.type)];
  // Reports in order; each takes the first free visible object of its type it overlaps.
  for (std::size_t r = 0; r < reports.size(); ++r) {
    const ReportedObject& rep = reports[r];
    if (rep.type < 0 || rep.type >= kObjectTypes) continue;
    const auto ty = static_cast<std::size_t>(rep.type);
    int hit = -1, taken_hit = -1, faint_hit = -1;
    for (std::size_t i = 0; i < truth.size(); ++i) {
      const TruthObject& t = truth[i];
      if (t.type != rep.type || t.coloured_px <= 0 || !boxes_intersect(t.box, rep.box)) continue;
      if (!t.visible) {
        if (faint_hit < 0) faint_hit = static_cast<int>(i);
      } else if (truth_taken[i] < 0) {
        if (hit < 0) hit = static_cast<int>(i);
      } else if (taken_hit < 0) {
        taken_hit = static_cast<int>(i);
      }
    }
    if (hit >= 0) {
      truth_taken[static_cast<std::size_t>(hit)] = static_cast<int>(r);
      ++s.detected[ty];
      s.matches.push_back(ObjectMatch{hit, static_cast<int>(r)});
    } else if (taken_hit >= 0) {
      ++s.duplicates[ty];
    } else if (faint_hit >= 0) {
      ++s.ignored[ty];
    } else {
      ++s.false_pos[ty];
      s.false_pos_reports.push_back(static_cast<int>(r));
    }
  }
  return s;
}

double TruthLinePiece::length_px() const {
  double l = 0;
  const std::size_t first = cap_front ? 1 : 0;
  const std::size_t end = cap_back && !pts.empty() ? pts.size() - 1 : pts.size();
  for (std::size_t i = first + 1; i < end; ++i)
    l += std::hypot(pts[i].u - pts[i - 1].u, pts[i].v - pts[i - 1].v);
  return l;
}

bool TruthLinePiece::detectable() const {
  return !circle && centre_in_view && length_px() >= kMinLinePx && white_fraction >= 0.5;
}

double point_polyline_px(const Pt& p, const std::vector<Pt>& poly, double* half_width,
                         const std::vector<double>* half_widths) {
  double best = 1e30;
  double hw = 0;
  if (poly.size() == 1) {
    best = std::hypot(p.u - poly[0].u, p.v - poly[0].v);
    if (half_widths != nullptr && !half_widths->empty()) hw = (*half_widths)[0];
  }
  for (std::size_t i = 1; i < poly.size(); ++i) {
    const double d = seg_dist(p, poly[i - 1], poly[i]);
    if (d < best) {
      best = d;
      if (half_widths != nullptr && half_widths->size() == poly.size())
        hw = std::max((*half_widths)[i - 1], (*half_widths)[i]);
    }
  }
  if (half_width != nullptr) *half_width = hw;
  return best;
}

namespace {

// Within tolerance of a piece: distance minus the piece's local half width.
bool near_piece(const Pt& p, const TruthLinePiece& piece) {
  double hw = 0;
  const double d = point_polyline_px(p, piece.pts, &hw, &piece.half_width_px);
  return d <= kLineTolPx + hw;
}

std::array<Pt, kLineSamples> samples_of(const ReportedLine& l) {
  std::array<Pt, kLineSamples> s{};
  for (int i = 0; i < kLineSamples; ++i) {
    const double f = static_cast<double>(i) / static_cast<double>(kLineSamples - 1);
    s[static_cast<std::size_t>(i)] = Pt{l.x0 + f * (l.x1 - l.x0), l.y0 + f * (l.y1 - l.y0)};
  }
  return s;
}

}  // namespace

LineScore score_lines(const std::vector<TruthLinePiece>& pieces,
                      const std::vector<ReportedLine>& lines,
                      const std::vector<TruthJunction>& junctions,
                      const std::vector<ReportedJunction>& reported_junctions, int width,
                      int height) {
  LineScore s;
  s.reported = static_cast<int>(lines.size());
  std::vector<bool> piece_hit(pieces.size(), false);
  for (std::size_t r = 0; r < lines.size(); ++r) {
    const auto smp = samples_of(lines[r]);
    bool along_truth = true;  // every sample near some piece
    for (const Pt& p : smp) {
      bool any = false;
      for (const TruthLinePiece& piece : pieces) any = any || near_piece(p, piece);
      along_truth = along_truth && any;
    }
    // Pieces of one world segment are judged together (occlusion splits a line into pieces).
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      bool all_on_feature = true, one_on_piece = false;
      for (const Pt& p : smp) {
        bool on_feature = false;
        for (const TruthLinePiece& q : pieces)
          if (q.feature == pieces[i].feature) on_feature = on_feature || near_piece(p, q);
        all_on_feature = all_on_feature && on_feature;
        one_on_piece = one_on_piece || near_piece(p, pieces[i]);
      }
      if (all_on_feature && one_on_piece) piece_hit[i] = true;
    }
    if (!along_truth && !(lines[r].border && lines[r].on_floor_edge)) {
      ++s.false_pos;
      s.false_pos_lines.push_back(static_cast<int>(r));
    }
  }
  std::vector<int> features_detectable;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    if (!pieces[i].detectable()) continue;
    ++s.detectable;
    features_detectable.push_back(pieces[i].feature);
    if (piece_hit[i])
      ++s.detected;
    else
      s.missed_pieces.push_back(static_cast<int>(i));
  }
  auto has = [&](int f) {
    return std::find(features_detectable.begin(), features_detectable.end(), f) !=
           features_detectable.end();
  };
  for (const TruthJunction& j : junctions) {
    if (!j.in_view || j.p.u < kJunctionInsetPx || j.p.v < kJunctionInsetPx ||
        j.p.u > width - 1 - kJunctionInsetPx || j.p.v > height - 1 - kJunctionInsetPx)
      continue;
    if (!has(j.feature_a) || !has(j.feature_b)) continue;
    ++s.junctions_detectable;
    for (const ReportedJunction& r : reported_junctions)
      if (!r.with_border && std::hypot(r.p.u - j.p.u, r.p.v - j.p.v) <= kJunctionTolPx) {
        ++s.junctions_detected;
        break;
      }
  }
  for (const ReportedJunction& r : reported_junctions) {
    if (r.with_border) {
      ++s.junctions_with_border;
      continue;
    }
    ++s.junctions_reported;
    bool near = false;
    for (const TruthJunction& j : junctions)
      near = near || std::hypot(r.p.u - j.p.u, r.p.v - j.p.v) <= kJunctionFpTolPx;
    if (!near) ++s.junctions_false_pos;
  }
  return s;
}

}  // namespace aibo::eval
