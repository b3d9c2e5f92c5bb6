#include "firmware/vision/lines.h"

#include "firmware/vision/objects.h"
#include "firmware/vision/vision_math.h"

namespace aibo::vision {

namespace {

constexpr std::uint8_t kGreen = label_index(Label::kGreen);
constexpr std::uint8_t kWhite = label_index(Label::kWhite);
constexpr std::uint8_t kUnknown = label_index(Label::kUnknown);

struct Chain {
  std::int16_t first, last, prev;  // edge indices (prev: the one before last, or -1)
  std::int16_t count;
  LineType type;
  std::int16_t members[kMaxEdgePoints];
};

// Chain storage is part of the stack frame of detect_lines: 16 x 280 bytes.
struct Chains {
  Chain c[kMaxChains];
  int n;
};

// Whether a green-white-green run from pixel (x0, y0) to (x1, y1) is as narrow on the floor as a
// painted line: both ends project to the floor and lie at most twice the line width apart, plus
// one pixel's floor footprint at each end (the optics blur widens a line by about a pixel each
// side). (bx, by) is the pixel below the run, whose distance to (x0, y0) is that footprint. A
// wall's face does not project onto the floor at its true position: its top lands far behind its
// base (or above the horizon), so the run reads many line widths wide.
bool run_has_line_width(const CameraFrame& cam, std::int32_t x0, std::int32_t y0,
                        std::int32_t x1, std::int32_t y1, std::int32_t bx, std::int32_t by,
                        const LineParams& p) {
  std::int32_t ax_mm, ay_mm, ex_mm, ey_mm, fx_mm, fy_mm;
  if (!pixel_to_ground(cam, x0 * 16 + 8, y0 * 16 + 8, p.max_ground_range_mm, &ax_mm, &ay_mm) ||
      !pixel_to_ground(cam, x1 * 16 + 8, y1 * 16 + 8, p.max_ground_range_mm, &ex_mm, &ey_mm) ||
      !pixel_to_ground(cam, bx * 16 + 8, by * 16 + 8, p.max_ground_range_mm, &fx_mm, &fy_mm))
    return false;
  const std::int64_t dx = static_cast<std::int64_t>(ex_mm) - ax_mm;
  const std::int64_t dy = static_cast<std::int64_t>(ey_mm) - ay_mm;
  const std::int64_t bdx = static_cast<std::int64_t>(fx_mm) - ax_mm;
  const std::int64_t bdy = static_cast<std::int64_t>(fy_mm) - ay_mm;
  // Beyond 2^30 mm (only with an absurd max_ground_range_mm) the squares could overflow: such a
  // run is no painted line anyway.
  constexpr std::int64_t kLim = static_cast<std::int64_t>(1) << 30;
  if (dx > kLim || dx < -kLim || dy > kLim || dy < -kLim || bdx > kLim || bdx < -kLim ||
      bdy > kLim || bdy < -kLim)
    return false;
  const std::int64_t run_mm =
      static_cast<std::int64_t>(isqrt64(static_cast<std::uint64_t>(dx * dx + dy * dy)));
  const std::int64_t px_mm =
      static_cast<std::int64_t>(isqrt64(static_cast<std::uint64_t>(bdx * bdx + bdy * bdy)));
  return run_mm <= 2 * static_cast<std::int64_t>(p.line_width_mm) + 2 * px_mm;
}

}  // namespace

bool fit_line(const std::int32_t* xs, const std::int32_t* ys, std::int32_t n, FieldLine* out) {
  if (n < 2) return false;
  std::int64_t sx = 0, sy = 0;
  for (std::int32_t i = 0; i < n; ++i) {
    sx += xs[i];
    sy += ys[i];
  }
  const std::int64_t mx = div_round(sx, n), my = div_round(sy, n);
  // Second moments of the centred points (Q8); |dx| < 2^13, n <= 136: sums below 2^35.
  std::int64_t sxx = 0, syy = 0, sxy = 0;
  for (std::int32_t i = 0; i < n; ++i) {
    const std::int64_t dx = xs[i] - mx, dy = ys[i] - my;
    sxx += dx * dx;
    syy += dy * dy;
    sxy += dx * dy;
  }
  if (sxx + syy == 0) return false;
  // Principal axis angle: theta = atan2(2 Sxy, Sxx - Syy) / 2.
  const std::int32_t twice = atan2_urad(2 * sxy, sxx - syy);
  const std::int32_t theta = twice / 2;
  out->dir_x_q14 = cos_q14(theta);
  out->dir_y_q14 = sin_q14(theta);
  out->mean_x_q4 = static_cast<std::int32_t>(mx);
  out->mean_y_q4 = static_cast<std::int32_t>(my);
  // Smallest eigenvalue = ((Sxx + Syy) - sqrt((Sxx - Syy)^2 + 4 Sxy^2)) / 2: the residual energy.
  const std::int64_t d = sxx - syy;
  // Both terms below 2^70 would overflow: scale down first (values below 2^35 => squares < 2^70).
  int shift = 0;
  while (((d < 0 ? -d : d) >> shift) > (static_cast<std::int64_t>(1) << 30) ||
         ((sxy < 0 ? -sxy : sxy) >> shift) > (static_cast<std::int64_t>(1) << 30))
    ++shift;
  const std::int64_t ds = d / (static_cast<std::int64_t>(1) << shift);
  const std::int64_t ss = sxy / (static_cast<std::int64_t>(1) << shift);
  const std::int64_t root =
      static_cast<std::int64_t>(isqrt64(static_cast<std::uint64_t>(ds * ds + 4 * ss * ss)))
      << shift;
  std::int64_t lmin = (sxx + syy - root) / 2;
  if (lmin < 0) lmin = 0;
  out->residual_q4 = static_cast<std::int32_t>(isqrt64(static_cast<std::uint64_t>(lmin / n)));
  // End points: extreme projections onto the direction.
  std::int64_t tmin = 0, tmax = 0;
  for (std::int32_t i = 0; i < n; ++i) {
    const std::int64_t t = (xs[i] - mx) * out->dir_x_q14 + (ys[i] - my) * out->dir_y_q14;
    if (i == 0 || t < tmin) tmin = t;
    if (i == 0 || t > tmax) tmax = t;
  }
  out->x0_q4 = static_cast<std::int32_t>(mx + div_round(tmin * out->dir_x_q14, kOneQ14 * kOneQ14));
  out->y0_q4 = static_cast<std::int32_t>(my + div_round(tmin * out->dir_y_q14, kOneQ14 * kOneQ14));
  out->x1_q4 = static_cast<std::int32_t>(mx + div_round(tmax * out->dir_x_q14, kOneQ14 * kOneQ14));
  out->y1_q4 = static_cast<std::int32_t>(my + div_round(tmax * out->dir_y_q14, kOneQ14 * kOneQ14));
  out->points = static_cast<std::uint8_t>(n > 255 ? 255 : n);
  return true;
}

LineStatus detect_lines(const LabelImage& img, const CameraFrame& cam, const Horizon& hz,
                        const LineParams& p, LineResult& out) {
  out.edge_count = 0;
  out.scan_lines = 0;
  out.line_count = 0;
  out.intersection_count = 0;
  out.chains_truncated = false;
  out.lines_truncated = false;
  if (p.scan_spacing_px < kMinScanSpacingPx || p.min_green_px < 1 || p.max_line_width_px < 1 ||
      p.min_border_white_px < 1 || p.min_line_points < 2 || p.max_scan_gap < 1 ||
      p.min_line_points > kMaxEdgePoints || p.line_width_mm < 1 || p.min_line_white_px < 0)
    return LineStatus::kBadParams;
  const std::int32_t w = img.width, h = img.height;
  // Scan direction: up in the world (perpendicular to the horizon); offsets along the horizon.
  const std::int32_t ux = hz.up_x_q14, uy = hz.up_y_q14;
  const std::int32_t hx = -uy, hy = ux;  // along the horizon
  // Half the diagonal, rounded up, bounds both the offsets and the steps along a scan line.
  const std::int32_t half =
      static_cast<std::int32_t>(isqrt64(static_cast<std::uint64_t>(w * w + h * h))) / 2 + 2;
  const std::int64_t cx = static_cast<std::int64_t>(w) * kOneQ14 / 2;
  const std::int64_t cy = static_cast<std::int64_t>(h) * kOneQ14 / 2;
  std::int32_t scan = 0;
  for (std::int32_t s = -half; s <= half && scan < kMaxScanLines; s += p.scan_spacing_px, ++scan) {
    std::int32_t green = 0;
    bool done = false;
    // Walk from the bottom (t = -half, up vector points up) to the top, one pixel per step.
    std::int32_t prev_x = -1, prev_y = -1;
    for (std::int32_t t = -half; t <= half && !done; ++t) {
      const std::int64_t fx =
          cx + static_cast<std::int64_t>(s) * hx + static_cast<std::int64_t>(t) * ux;
      const std::int64_t fy =
          cy + static_cast<std::int64_t>(s) * hy + static_cast<std::int64_t>(t) * uy;
      if (fx < 0 || fy < 0) continue;
      const std::int32_t x = static_cast<std::int32_t>(fx >> 14),
                         y = static_cast<std::int32_t>(fy >> 14);
      if (x >= w || y >= h || (x == prev_x && y == prev_y)) continue;
      const std::int32_t prev_below_x = prev_x < 0 ? x : prev_x;
      const std::int32_t prev_below_y = prev_y < 0 ? y : prev_y;
      prev_x = x;
      prev_y = y;
      const std::uint8_t l = img.px[y][x];
      if (l == kGreen) {
        ++green;
        continue;
      }
      if ((l != kWhite && l != kUnknown) || green < p.min_green_px) {
        green = 0;
        continue;
      }
      // Green -> white: measure the run of white (and of unknown: the optics blur mixes a thin
      // line's pixels with the carpet, and those mixed pixels are no colour class) and what lies
      // beyond it.
      std::int32_t white = 0, run = 0;
      std::uint8_t beyond = 0xff;  // 0xff: the image ends
      std::int32_t lx = x, ly = y;
      std::int32_t lx_last = x, ly_last = y;  // the last white pixel of the run
      for (std::int32_t t2 = t; t2 <= half; ++t2) {
        const std::int64_t gx =
            cx + static_cast<std::int64_t>(s) * hx + static_cast<std::int64_t>(t2) * ux;
        const std::int64_t gy =
            cy + static_cast<std::int64_t>(s) * hy + static_cast<std::int64_t>(t2) * uy;
        if (gx < 0 || gy < 0) break;
        const std::int32_t qx = static_cast<std::int32_t>(gx >> 14),
                           qy = static_cast<std::int32_t>(gy >> 14);
        if (qx >= w || qy >= h) break;
        if (qx == lx && qy == ly && t2 != t) continue;
        lx = qx;
        ly = qy;
        const std::uint8_t q = img.px[qy][qx];
        if (q != kWhite && q != kUnknown) {
          beyond = q;
          break;
        }
        if (q == kWhite) ++white;
        ++run;
        lx_last = qx;
        ly_last = qy;
      }
      LineType type;
      if (beyond == kGreen && run <= p.max_line_width_px && white >= p.min_line_white_px &&
          run_has_line_width(cam, x, y, lx_last, ly_last, prev_below_x, prev_below_y, p)) {
        type = LineType::kFieldLine;
      } else if (white >= p.min_border_white_px) {
        // White with no green beyond, or far wider on the floor than a painted line (the base of
        // a wall seen with the floor behind or the carpet beyond its top): the border.
        type = LineType::kBorder;
      } else {
        green = 0;
        continue;
      }
      const std::int32_t ex = x * 16 + 8, ey = y * 16 + 8;
      // Filter: edges of interest lie on the floor, below the horizon.
      if (hz.valid && height_above_horizon_q4(hz, w, ex, ey) > 0) {
        done = true;
        break;
      }
      EdgePoint& e = out.edges[out.edge_count++];
      e.x_q4 = ex;
      e.y_q4 = ey;
      e.scan = static_cast<std::int16_t>(scan);
      e.type = type;
      e.reserved = 0;
      done = true;
    }
  }
  out.scan_lines = static_cast<std::uint8_t>(scan);

  // Chain edge points of neighbouring scan lines that continue a straight line.
  Chains ch;
  ch.n = 0;
  for (std::int32_t i = 0; i < out.edge_count; ++i) {
    const EdgePoint& e = out.edges[i];
    int best = -1;
    std::int64_t best_err = 0;
    for (int k = 0; k < ch.n; ++k) {
      Chain& c = ch.c[k];
      const EdgePoint& last = out.edges[c.last];
      if (c.type != e.type || e.scan - last.scan > p.max_scan_gap) continue;
      const std::int64_t gap = e.scan - last.scan;
      std::int64_t err;
      if (c.prev >= 0) {
        // Predict along the chain's last step, scaled by the scan-line gap.
        const EdgePoint& pv = out.edges[c.prev];
        const std::int64_t steps = last.scan - pv.scan;
        const std::int64_t dx = e.x_q4 - last.x_q4 - div_round((last.x_q4 - pv.x_q4) * gap, steps);
        const std::int64_t dy = e.y_q4 - last.y_q4 - div_round((last.y_q4 - pv.y_q4) * gap, steps);
        err = (dx < 0 ? -dx : dx) + (dy < 0 ? -dy : dy);
        if (err > p.join_tolerance_q4) continue;
      } else {
        // A single point fixes no direction: accept slopes up to 3 (rise per scan spacing).
        const std::int64_t dx = e.x_q4 - last.x_q4, dy = e.y_q4 - last.y_q4;
        const std::int64_t along = (dx * ux + dy * uy) / kOneQ14;
        err = along < 0 ? -along : along;
        if (err > 3 * static_cast<std::int64_t>(p.scan_spacing_px) * 16 * gap + p.join_tolerance_q4)
          continue;
      }
      if (best < 0 || err < best_err) {
        best = k;
        best_err = err;
      }
    }
    if (best >= 0) {
      Chain& c = ch.c[best];
      c.prev = c.last;
      c.last = static_cast<std::int16_t>(i);
      c.members[c.count++] = static_cast<std::int16_t>(i);
    } else if (ch.n < kMaxChains) {
      Chain& c = ch.c[ch.n++];
      c.first = c.last = static_cast<std::int16_t>(i);
      c.prev = -1;
      c.count = 1;
      c.type = e.type;
      c.members[0] = static_cast<std::int16_t>(i);
    } else {
      out.chains_truncated = true;
    }
  }

  // Fit each long enough chain.
  for (int k = 0; k < ch.n; ++k) {
    const Chain& c = ch.c[k];
    if (c.count < p.min_line_points) continue;
    std::int32_t xs[kMaxEdgePoints], ys[kMaxEdgePoints];
    for (int m = 0; m < c.count; ++m) {
      xs[m] = out.edges[c.members[m]].x_q4;
      ys[m] = out.edges[c.members[m]].y_q4;
    }
    FieldLine fl{};
    if (!fit_line(xs, ys, c.count, &fl) || fl.residual_q4 > p.max_residual_q4) continue;
    if (out.line_count >= kMaxLines) {
      out.lines_truncated = true;
      continue;
    }
    fl.type = c.type;
    fl.on_ground = pixel_to_ground(cam, fl.x0_q4, fl.y0_q4, p.max_ground_range_mm, &fl.ground_x0_mm,
                                   &fl.ground_y0_mm) &&
                   pixel_to_ground(cam, fl.x1_q4, fl.y1_q4, p.max_ground_range_mm, &fl.ground_x1_mm,
                                   &fl.ground_y1_mm);
    if (!fl.on_ground) fl.ground_x0_mm = fl.ground_y0_mm = fl.ground_x1_mm = fl.ground_y1_mm = 0;
    out.lines[out.line_count++] = fl;
  }

  // Intersections of pairs at a large enough angle, inside the image plus a margin.
  const std::int32_t min_sin = sin_q14(p.min_intersection_angle_urad);
  const std::int32_t margin_q4 = p.intersection_margin_px * 16;
  for (int a = 0; a < out.line_count; ++a)
    for (int b = a + 1; b < out.line_count; ++b) {
      const FieldLine& la = out.lines[a];
      const FieldLine& lb = out.lines[b];
      // cross = sin of the angle between them (Q14).
      const std::int64_t cross = (static_cast<std::int64_t>(la.dir_x_q14) * lb.dir_y_q14 -
                                  static_cast<std::int64_t>(la.dir_y_q14) * lb.dir_x_q14) /
                                 kOneQ14;
      if ((cross < 0 ? -cross : cross) < min_sin) continue;
      // Solve ma + s da = mb + t db for s: s = ((mb - ma) x db) / (da x db).
      const std::int64_t rx = lb.mean_x_q4 - la.mean_x_q4, ry = lb.mean_y_q4 - la.mean_y_q4;
      const std::int64_t num = rx * lb.dir_y_q14 - ry * lb.dir_x_q14;  // Q4 * Q14
      if (cross == 0) continue;
      const std::int64_t s_q4 = div_round(num, cross);  // Q4 px along la
      const std::int64_t ix = la.mean_x_q4 + div_round(s_q4 * la.dir_x_q14, kOneQ14);
      const std::int64_t iy = la.mean_y_q4 + div_round(s_q4 * la.dir_y_q14, kOneQ14);
      if (ix < -margin_q4 || iy < -margin_q4 || ix > w * 16 + margin_q4 || iy > h * 16 + margin_q4)
        continue;
      LineIntersection& li = out.intersections[out.intersection_count++];
      li.line_a = static_cast<std::uint8_t>(a);
      li.line_b = static_cast<std::uint8_t>(b);
      li.reserved = 0;
      const std::int64_t dot = (static_cast<std::int64_t>(la.dir_x_q14) * lb.dir_x_q14 +
                                static_cast<std::int64_t>(la.dir_y_q14) * lb.dir_y_q14) /
                               kOneQ14;
      li.angle_urad = atan2_urad(cross < 0 ? -cross : cross, dot < 0 ? -dot : dot);
      li.x_q4 = static_cast<std::int32_t>(ix);
      li.y_q4 = static_cast<std::int32_t>(iy);
      li.on_ground = pixel_to_ground(cam, li.x_q4, li.y_q4, p.max_ground_range_mm, &li.ground_x_mm,
                                     &li.ground_y_mm);
      if (!li.on_ground) li.ground_x_mm = li.ground_y_mm = 0;
    }
  return LineStatus::kOk;
}

}  // namespace aibo::vision
