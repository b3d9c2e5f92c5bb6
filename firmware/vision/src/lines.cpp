#include "firmware/vision/lines.h"

#include "firmware/vision/objects.h"
#include "firmware/vision/vision_math.h"
#include "fixed_point/elementary.h"

namespace aibo::vision {

namespace {

constexpr std::uint8_t kGreen = label_index(Label::kGreen);
constexpr std::uint8_t kWhite = label_index(Label::kWhite);
constexpr std::uint8_t kUnknown = label_index(Label::kUnknown);

// A cross-scan line within 10 degrees (sin 10 deg = 0.1736, Q14) of a line of the scans up and
// within 3 px (Q4) of it is that line found again: not reported twice.
constexpr std::int32_t kCrossDuplicateSinQ14 = 2845;
constexpr std::int32_t kCrossDuplicateQ4 = 3 * 16;

// A scan line that looks past its first field line because the one before found a line behind
// it (LineParams::further_after_behind) searches as far as that line lay there plus this margin:
// 16 px covers the rise a chain may take from one scan line to the next (3 x the default 4 px
// spacing, plus the 3 px join tolerance: chain_edges' single-point rule when it was measured, now
// chain_start_slope 1; kept, as measured).
constexpr std::int32_t kFollowReachMarginPx = 16;
// A chain's first step may rise at most this many scan spacings (LineParams::chain_start_slope):
// 8 is 83 degrees, nearly along the scan line; the bound keeps the tolerance's product small.
constexpr std::int32_t kMaxChainStartSlope = 8;

// Distinct edge points a fitted line needs (fit_chains): two fix any line.
constexpr int kMinDistinctLinePoints = 3;

// A border's fitted extent ends at the last scan line that found it; the floor's edge goes on
// towards the next (scan_spacing_px on) and past it, where a blob or a wall hid it: a cross-scan
// point up to two default scan spacings beyond a border's end still lies beyond the floor's edge
// (LineParams::cross_beyond_border_q4).
constexpr std::int32_t kBorderReachPx = 8;
// Largest LineParams::cross_beyond_border_q4: a point's distance from a line inside the image
// (Q4 coordinates below 2^13) is below it, and margin_q4 x kOneQ14 stays below 2^27.
constexpr std::int32_t kMaxCrossBeyondBorderQ4 = 1 << 13;

struct Chain {
  std::int16_t first, last, prev;  // edge indices (prev: the one before last, or -1)
  std::int16_t count;
  LineType type;
  // A chain takes at most one edge point of a scan line (the next must lie on a later one).
  std::int16_t members[kMaxScanLines];
};

// Chain storage is part of the stack frame of detect_lines: 16 x 280 bytes.
struct Chains {
  Chain c[kMaxChains];
  int n;
};

// The camera ray of a pixel (x, y) as an affine function of the pixel, Q18 (Q14 x 16): the head ray
// (1, -(u - cx) / fx, -(v - cy) / fy) is affine in the pixel and the rotation is linear, so
// d = base + x * per_x + y * per_y. Built once a frame with six divisions, it replaces the
// per-run projections (pixel_to_ground: seven 64-bit divisions each) in the common case of the
// floor-width test. Usable (ok) when every component stays below 2^22 over the image, the camera
// height is at most 2^16 dmm (6.5 m), its floor position within 2^24 dmm, and the line width at
// most 2 x kFastLineWidthMm wide (line_width_mm x line_width_factor): then every product in
// fast_line_width below fits 64 bits. The position is kept in 32 bits (it is below 2^24 dmm) so
// that its products with ray components are single 32 x 32 -> 64-bit multiplications, as are
// those with the range limit when it is below 2^31 dmm (lim_32 true; any ERS-7 range is).
struct RayPlane {
  bool ok;
  bool lim_32;
  std::int32_t base[3], per_x[3], per_y[3];
  std::int32_t pos_x, pos_y, pos_z;  // dmm
  std::int32_t width_dmm;            // 10 x line_width_factor x line_width_mm, below 2^17
  std::int64_t lim_dmm;              // max_ground_range_mm x 10, the floor points' range
};

constexpr std::int32_t kRayLimitQ18 = 1 << 22;
constexpr std::int32_t kFastLineWidthMm = 1 << 12;

RayPlane ray_plane(const CameraFrame& cam, std::int32_t w, std::int32_t h, const LineParams& p) {
  RayPlane rp{};
  const CameraModel& m = cam.model;
  rp.ok = m.fx_q4 >= 256 && m.fy_q4 >= 256 && m.cx_q4 > -(1 << 20) && m.cx_q4 < (1 << 20) &&
          m.cy_q4 > -(1 << 20) && m.cy_q4 < (1 << 20) && cam.pos_dmm[2] > 0 &&
          cam.pos_dmm[2] <= (1 << 16) && cam.pos_dmm[0] > -(1 << 24) &&
          cam.pos_dmm[0] < (1 << 24) && cam.pos_dmm[1] > -(1 << 24) &&
          cam.pos_dmm[1] < (1 << 24) &&
          static_cast<std::int64_t>(p.line_width_mm) * p.line_width_factor <= 2 * kFastLineWidthMm;
  if (!rp.ok) return rp;
  // |R| <= 2^15, |8 - c| < 2^21, focal lengths >= 2^8: the quotients below 2^32 (64-bit).
  for (int i = 0; i < 3; ++i) {
    const std::int64_t r0 = cam.rot_q14[i][0], r1 = cam.rot_q14[i][1], r2 = cam.rot_q14[i][2];
    const std::int64_t b = r0 * 16 - div_round(r1 * (8 - m.cx_q4) * 16, m.fx_q4) -
                           div_round(r2 * (8 - m.cy_q4) * 16, m.fy_q4);
    const std::int64_t dx = -div_round(r1 * 256, m.fx_q4), dy = -div_round(r2 * 256, m.fy_q4);
    // Affine: the extremes over the image lie at its corners.
    for (const std::int64_t v : {b, b + dx * (w - 1), b + dy * (h - 1), b + dx * (w - 1) + dy * (h - 1)})
      if (v >= kRayLimitQ18 || v <= -kRayLimitQ18) rp.ok = false;
    if (!rp.ok) return rp;
    rp.base[i] = static_cast<std::int32_t>(b);
    rp.per_x[i] = static_cast<std::int32_t>(dx);
    rp.per_y[i] = static_cast<std::int32_t>(dy);
  }
  rp.pos_x = cam.pos_dmm[0];
  rp.pos_y = cam.pos_dmm[1];
  rp.pos_z = cam.pos_dmm[2];
  rp.width_dmm = 10 * p.line_width_factor * p.line_width_mm;
  rp.lim_dmm = static_cast<std::int64_t>(p.max_ground_range_mm) * 10;
  rp.lim_32 = rp.lim_dmm <= INT32_MAX && rp.lim_dmm >= INT32_MIN;
  return rp;
}

// Components of the ray plane at (x, y): within the corner bounds, so 32-bit.
inline std::int32_t ray_at(const RayPlane& rp, int i, std::int32_t x, std::int32_t y) {
  return rp.base[i] + x * rp.per_x[i] + y * rp.per_y[i];
}

// The bounds max(|a|, |b|) <= floor(sqrt(a^2 + b^2)) <= max + min / 2 (sqrt(M^2 + m^2) <= M +
// m^2 / 2M <= M + m / 2 for m <= M; the root and M are integers): a test monotone in the root
// (true for a root stays true for any larger one) is decided at the bounds when they agree, and
// at the exact root only when they do not. |a|, |b| < 2^62.
struct RootBounds {
  std::int64_t lo, hi;
};
inline RootBounds root_bounds(std::int64_t a, std::int64_t b) {
  if (a < 0) a = -a;
  if (b < 0) b = -b;
  return a > b ? RootBounds{a, a + b / 2} : RootBounds{b, b + a / 2};
}

// |(a, b)| <= c for a, b, c >= 0 below 2^62, compared squared after a common shift.
// max(a, b) <= |(a, b)| <= a + b and <= 1.5 max(a, b) decide most cases without squares.
bool within(std::int64_t a, std::int64_t b, std::int64_t c) {
  const std::int64_t m = a > b ? a : b;
  if (m > c) return false;
  if (a + b <= c) return true;
  // Here max(a, b) <= c < 2^62: shift all three (constant shifts: no library call) until c
  // is below 2^30, then compare squared; the lost low bits are far below a millimetre.
  while (c >= (static_cast<std::int64_t>(1) << 38)) {
    a >>= 8;
    b >>= 8;
    c >>= 8;
  }
  while (c >= (static_cast<std::int64_t>(1) << 30)) {
    a >>= 1;
    b >>= 1;
    c >>= 1;
  }
  return a * a + b * b <= c * c;
}

// Floor point of pixel (x, y) in dmm from the ray plane, with one division (pixel_to_ground
// takes seven): pos + pos_z d / a. false: no floor point within rp.lim_dmm (as
// pixel_to_ground). pos_z << 20 < 2^36, a >= 1: t < 2^36; |d| t < 2^58.
bool floor_point(const RayPlane& rp, std::int32_t x, std::int32_t y, std::int64_t* gx,
                 std::int64_t* gy) {
  const std::int32_t a = -ray_at(rp, 2, x, y);
  if (a <= 0) return false;
  const std::int32_t dx = ray_at(rp, 0, x, y), dy = ray_at(rp, 1, x, y);
  if (rp.pos_z < (1 << 12)) {
    // A camera below 2^12 dmm (409 mm: the ERS-7's is at most ~300 mm) keeps pos_z << 20 in 32
    // bits, and a < 2^22: the same quotient by one 32-bit division (the 64-bit one is a library
    // call on the 32-bit CPU, ~100 instructions). Then t < 2^32 and d t = sign(d) |d| t, one
    // unsigned 32 x 32 -> 64-bit multiplication (|d| t < 2^54), shifted as its magnitude: the
    // same truncation towards zero as below.
    const std::uint32_t t =
        (static_cast<std::uint32_t>(rp.pos_z) << 20) / static_cast<std::uint32_t>(a);
    const auto scaled = [t](std::int32_t d) {
      const auto m = static_cast<std::int64_t>(
          (static_cast<std::uint64_t>(static_cast<std::uint32_t>(d < 0 ? -d : d)) * t) >> 20);
      return d < 0 ? -m : m;
    };
    *gx = rp.pos_x + scaled(dx);
    *gy = rp.pos_y + scaled(dy);
  } else {
    const std::int64_t t = (static_cast<std::int64_t>(rp.pos_z) << 20) / a;
    const auto scaled = [t](std::int64_t d) {
      const std::int64_t v = d * t;
      return v < 0 ? -((-v) >> 20) : v >> 20;
    };
    *gx = rp.pos_x + scaled(dx);
    *gy = rp.pos_y + scaled(dy);
  }
  const std::int64_t lim = rp.lim_dmm;
  return *gx <= lim && *gx >= -lim && *gy <= lim && *gy >= -lim;
}

// 1: the ends (x0, y0) and (x1, y1) project onto the floor within range and at most twice the
// line width apart; 0: one of them does not project (above the horizon or out of range); -1: wider
// (the caller tries the blur allowance). The floor point of ray d is pos + pos_z d / a with
// a = -d_z > 0, so the two ends are pos_z (d1 a0 - d0 a1) / (a0 a1) apart: compared without a
// division. Bounds (see RayPlane): d < 2^22, so D < 2^45, pos_z D < 2^61, L a0 a1 < 2^61.
// The products are formed from 32-bit factors (one multiplication each on the 32-bit CPU, where
// a 64 x 64-bit product takes three) with the same exact values.
int fast_line_width(const RayPlane& rp, std::int32_t x0, std::int32_t y0, std::int32_t x1,
                    std::int32_t y1) {
  const std::int32_t a0 = -ray_at(rp, 2, x0, y0);
  const std::int32_t a1 = -ray_at(rp, 2, x1, y1);
  if (a0 <= 0 || a1 <= 0) return 0;
  const std::int32_t dx0 = ray_at(rp, 0, x0, y0), dy0 = ray_at(rp, 1, x0, y0);
  const std::int32_t dx1 = ray_at(rp, 0, x1, y1), dy1 = ray_at(rp, 1, x1, y1);
  const auto mul = [](std::int32_t u, std::int32_t v) { return static_cast<std::int64_t>(u) * v; };
  // Range, as pixel_to_ground: |pos + pos_z d / a| <= lim on each axis, times a (> 0).
  const auto in_range = [&](std::int32_t dx, std::int32_t dy, std::int32_t a) {
    const std::int64_t gx = mul(rp.pos_x, a) + mul(rp.pos_z, dx);
    const std::int64_t gy = mul(rp.pos_y, a) + mul(rp.pos_z, dy);
    const std::int64_t la =
        rp.lim_32 ? mul(static_cast<std::int32_t>(rp.lim_dmm), a) : rp.lim_dmm * a;
    return gx <= la && gx >= -la && gy <= la && gy >= -la;
  };
  if (!in_range(dx0, dy0, a0) || !in_range(dx1, dy1, a1)) return 0;
  std::int64_t ex = (mul(dx1, a0) - mul(dx0, a1)) * rp.pos_z;
  std::int64_t ey = (mul(dy1, a0) - mul(dy0, a1)) * rp.pos_z;
  if (ex < 0) ex = -ex;
  if (ey < 0) ey = -ey;
  const std::int64_t allowed = mul(rp.width_dmm, a0) * a1;
  return within(ex, ey, allowed) ? 1 : -1;
}

// Whether a green-white-green run from pixel (x0, y0) to (x1, y1) is as narrow on the floor as a
// painted line: both ends project to the floor and lie at most twice the line width apart, plus
// one pixel's floor footprint at each end (the optics blur widens a line by about a pixel each
// side). (bx, by) is the pixel below the run, whose distance to (x0, y0) is that footprint. A
// wall's face does not project onto the floor at its true position: its top lands far behind its
// base (or above the horizon), so the run reads many line widths wide.
// Floor points (dmm) of a run's two ends and of the pixel below it, for the second look.
struct RunFloor {
  std::int64_t ax, ay, ex, ey, bgx, bgy;
};

// 1: a painted line's width; 0: not (or an end off the floor); -1: wider than the allowance
// with all three points on the floor, in *rf (only with the ray plane): the second look across
// may still find a line crossed at a glancing angle.
int run_has_line_width(const CameraFrame& cam, const RayPlane& rp, std::int32_t x0,
                       std::int32_t y0, std::int32_t x1, std::int32_t y1, std::int32_t bx,
                       std::int32_t by, const LineParams& p, RunFloor* rf) {
  if (rp.ok) {
    const int fast = fast_line_width(rp, x0, y0, x1, y1);
    if (fast >= 0) return fast;
    // Wider than two line widths: the blur allowance, in dmm from the same rays.
    if (!floor_point(rp, x0, y0, &rf->ax, &rf->ay) || !floor_point(rp, x1, y1, &rf->ex, &rf->ey) ||
        !floor_point(rp, bx, by, &rf->bgx, &rf->bgy))
      return 0;
    const std::int64_t ax = rf->ax, ay = rf->ay, ex = rf->ex, ey = rf->ey;
    const std::int64_t bgx = rf->bgx, bgy = rf->bgy;
    // Within the range box (|.| <= lim < 2^35 dmm only for absurd ranges): differences below
    // 2^36, and beyond 2^29 the squares below could overflow; such a run is no painted line anyway.
    constexpr std::int64_t kLimDmm = static_cast<std::int64_t>(1) << 29;
    const std::int64_t rx = ex - ax, ry = ey - ay, bxd = bgx - ax, byd = bgy - ay;
    if (rx > kLimDmm || rx < -kLimDmm || ry > kLimDmm || ry < -kLimDmm || bxd > kLimDmm ||
        bxd < -kLimDmm || byd > kLimDmm || byd < -kLimDmm)
      return 0;
    // run <= 2 w + 2 px, px the footprint: decided at its bounds (root_bounds) when they agree
    // (footprints up to 1.5 x 2^29 dmm there: allowed below 2^31, squared below 2^62).
    const std::int64_t run2_dmm2 = rx * rx + ry * ry;
    const std::int64_t line2_dmm =
        10 * static_cast<std::int64_t>(p.line_width_factor) * p.line_width_mm;
    const auto fits = [run2_dmm2, line2_dmm](std::int64_t px_dmm) {
      const std::int64_t allowed_dmm = line2_dmm + 2 * px_dmm;
      return run2_dmm2 <= allowed_dmm * allowed_dmm;
    };
    const RootBounds px = root_bounds(bxd, byd);
    if (fits(px.lo)) return 1;
    if (!fits(px.hi)) return -1;
    // A pixel's footprint is below 6.5 m (2^32 dmm^2) but at the horizon: the 32-bit root then.
    const std::uint64_t px2_dmm2 = static_cast<std::uint64_t>(bxd * bxd + byd * byd);
    const std::int64_t px_dmm = static_cast<std::int64_t>(
        px2_dmm2 <= 0xffffffffu ? fx::isqrt32(static_cast<std::uint32_t>(px2_dmm2))
                                : isqrt64(px2_dmm2));
    return fits(px_dmm) ? 1 : -1;
  }
  // Beyond 2^28 mm (only with an absurd max_ground_range_mm) the squares below could overflow:
  // such a run is no painted line anyway.
  constexpr std::int64_t kLim = static_cast<std::int64_t>(1) << 28;
  std::int32_t ax_mm, ay_mm, ex_mm, ey_mm;
  if (!pixel_to_ground(cam, x0 * 16 + 8, y0 * 16 + 8, p.max_ground_range_mm, &ax_mm, &ay_mm) ||
      !pixel_to_ground(cam, x1 * 16 + 8, y1 * 16 + 8, p.max_ground_range_mm, &ex_mm, &ey_mm))
    return 0;
  const std::int64_t dx = static_cast<std::int64_t>(ex_mm) - ax_mm;
  const std::int64_t dy = static_cast<std::int64_t>(ey_mm) - ay_mm;
  if (dx > kLim || dx < -kLim || dy > kLim || dy < -kLim) return 0;
  const std::int64_t run2_mm2 = dx * dx + dy * dy;
  const std::int64_t line2_mm = static_cast<std::int64_t>(p.line_width_factor) * p.line_width_mm;
  // Most painted lines pass without the blur allowance: the third projection and the square
  // root are needed only for runs wider than two line widths.
  if (run2_mm2 <= line2_mm * line2_mm) return 1;
  std::int32_t fx_mm, fy_mm;
  if (!pixel_to_ground(cam, bx * 16 + 8, by * 16 + 8, p.max_ground_range_mm, &fx_mm, &fy_mm))
    return 0;
  const std::int64_t bdx = static_cast<std::int64_t>(fx_mm) - ax_mm;
  const std::int64_t bdy = static_cast<std::int64_t>(fy_mm) - ay_mm;
  if (bdx > kLim || bdx < -kLim || bdy > kLim || bdy < -kLim) return 0;
  // run <= 2 w + 2 px, compared squared: one square root instead of two.
  const std::int64_t px_mm =
      static_cast<std::int64_t>(isqrt64(static_cast<std::uint64_t>(bdx * bdx + bdy * bdy)));
  const std::int64_t allowed_mm = line2_mm + 2 * px_mm;
  return run2_mm2 <= allowed_mm * allowed_mm ? 1 : 0;
}

// The second look at a green-white-green run that is too wide along the scan line for a painted
// line: a line that runs nearly along the scan direction on the floor (a line receding from the
// robot, a steep line in the image) is crossed at a glancing angle, so its run projects onto the
// floor as w / sin(angle), many line widths long, while a wall's face is wide in every direction.
// The run is measured a second time across, along the horizon through its middle, and the strip
// width follows from the two chords: both pass through the strip's centre line, so their end
// points lie on its two edges and, for chord vectors u1 (along the scan) and u2 (across) on the
// floor, w = |u1 x u2| / |u1 - u2| or |u1 x u2| / |u1 + u2| (which one depends on the side the
// line leans to, unknown from two chords: the smaller width is taken). Accepted when w is at most
// line_width_factor line widths plus a pixel's footprint at each end, as the first test; a white
// blob passes only when it is about that small (a square patch of side 1.4 x that), and chaining
// then needs min_line_points of them in a straight line.
inline bool brighter(std::int32_t y_q4, std::int32_t g_q4, std::int32_t contrast_q4,
                    std::int32_t contrast_pct);

struct Across {
  std::int32_t step_x, step_y;  // Q16 step along the horizon, one pixel along its major axis
};

// Walks from the pixel centre (fx, fy) (Q16) along +/- the step over paint (white, unknown, or
// carpet-labelled and brighter than the carpet), at most max_px pixels; true when it ends on
// carpet inside the image, with (*ex, *ey) the last paint pixel. Only a carpet pixel's Y
// matters (it ends the walk unless brighter), so Y is read for those alone; a tag byte is never
// read as Y for an unknown pixel since unknown is paint either way. The image is at most
// kMaxWidth x kMaxHeight (checked by detect_lines): x << 16 < 2^31, so x < 0 or x >= width is
// one unsigned comparison of the Q16 position.
bool walk_across(const LabelImage& img, const std::uint8_t* luma, std::int32_t stride,
                 std::int32_t g_q4, const LineParams& p, std::int32_t fx, std::int32_t fy,
                 std::int32_t sx, std::int32_t sy, std::int32_t max_px, std::int32_t* ex,
                 std::int32_t* ey) {
  const std::int32_t contrast_q4 = p.min_line_contrast_y * 16;
  const std::int32_t contrast_pct = p.min_line_contrast_pct;
  const auto x_end = static_cast<std::uint32_t>(img.width) << 16;
  const auto y_end = static_cast<std::uint32_t>(img.height) << 16;
  std::int32_t lx = fx >> 16, ly = fy >> 16;
  bool on_carpet = false;
  for (std::int32_t k = 0; k <= max_px; ++k) {
    fx += sx;
    fy += sy;
    if (static_cast<std::uint32_t>(fx) >= x_end || static_cast<std::uint32_t>(fy) >= y_end) break;
    const std::int32_t qx = fx >> 16, qy = fy >> 16;
    const std::uint8_t q = img.px[qy][qx];
    if (q == kGreen) {
      if (luma == nullptr ||
          !brighter(luma[qy * stride + qx] * 16, g_q4, contrast_q4, contrast_pct)) {
        on_carpet = true;
        break;
      }
    } else if (q != kWhite && q != kUnknown) {
      break;
    }
    lx = qx;
    ly = qy;
  }
  *ex = lx;
  *ey = ly;
  return on_carpet;
}

// The chord across through (mx, my) (Q16): walked both ways (walk_across); true when both ends
// lie on carpet inside the image, with (*cx, *cy) and (*dx, *dy) its last paint pixels.
bool chord_across(const LabelImage& img, const std::uint8_t* luma, std::int32_t stride,
                  std::int32_t g_q4, const LineParams& p, const Across& ac,
                  std::int32_t mx, std::int32_t my, std::int32_t max_px, std::int32_t* cx,
                  std::int32_t* cy, std::int32_t* dx, std::int32_t* dy) {
  return walk_across(img, luma, stride, g_q4, p, mx, my, ac.step_x, ac.step_y, max_px,
                     dx, dy) &&
         walk_across(img, luma, stride, g_q4, p, mx, my, -ac.step_x, -ac.step_y, max_px,
                     cx, cy);
}

bool crossing_has_line_width(const LabelImage& img, const std::uint8_t* luma,
                             std::int32_t stride, std::int32_t g_q4,
                             const RayPlane& rp, const Across& ac, std::int32_t x0,
                             std::int32_t y0, std::int32_t x1, std::int32_t y1,
                             const RunFloor& rf, const LineParams& p) {
  // The run's middle, at a pixel centre (Q16; image coordinates below 2^9).
  const std::int32_t mx = (x0 + x1) * 32768 + 32768, my = (y0 + y1) * 32768 + 32768;
  // A line crossed at a glancing angle on the floor also lies close to the scan direction in
  // the image, so its chord across is shorter than its run along: each half is walked at most
  // the run's length (which keeps the walks along a wall's base short).
  const std::int32_t run_px = (x1 > x0 ? x1 - x0 : x0 - x1) + (y1 > y0 ? y1 - y0 : y0 - y1) + 1;
  const std::int32_t reach = 2 * run_px < p.max_line_width_px ? 2 * run_px : p.max_line_width_px;
  std::int32_t cx, cy, dx, dy;
  if (!chord_across(img, luma, stride, g_q4, p, ac, mx, my, reach, &cx, &cy, &dx, &dy))
    return false;
  std::int64_t gcx, gcy, gdx, gdy;
  if (!floor_point(rp, cx, cy, &gcx, &gcy) || !floor_point(rp, dx, dy, &gdx, &gdy))
    return false;
  const std::int64_t ax = rf.ax, ay = rf.ay, ex = rf.ex, ey = rf.ey, bgx = rf.bgx, bgy = rf.bgy;
  // Chords or a footprint of 2^15 dmm (3.3 m) or more on the floor belong to no painted line
  // seen clearly enough to measure: refused, which bounds every product below. |u| < 2^15:
  // cross < 2^31 and cross^2 < 2^62; den2 < 2^33; allowed < 2^14, so allowed^2 den2 < 2^61.
  constexpr std::int64_t kLimDmm = static_cast<std::int64_t>(1) << 15;
  const std::int64_t u1x = ex - ax, u1y = ey - ay, u2x = gdx - gcx, u2y = gdy - gcy;
  const std::int64_t fpx = bgx - ax, fpy = bgy - ay;
  for (const std::int64_t v : {u1x, u1y, u2x, u2y, fpx, fpy})
    if (v >= kLimDmm || v <= -kLimDmm) return false;
  const std::int64_t cross = u1x * u2y - u1y * u2x;
  const std::int64_t dm2 = (u1x - u2x) * (u1x - u2x) + (u1y - u2y) * (u1y - u2y);
  const std::int64_t dp2 = (u1x + u2x) * (u1x + u2x) + (u1y + u2y) * (u1y + u2y);
  // The footprint squared is below 2^31: the 32-bit root.
  const std::int64_t px_dmm = fx::isqrt32(static_cast<std::uint32_t>(fpx * fpx + fpy * fpy));
  std::int64_t allowed_dmm =
      10 * static_cast<std::int64_t>(p.line_width_factor) * p.line_width_mm + 2 * px_dmm;
  // Wider than 1.6 m (only with an absurd line width): judged against 1.6 m.
  if (allowed_dmm >= (1 << 14)) allowed_dmm = (1 << 14) - 1;
  return cross * cross <= allowed_dmm * allowed_dmm * (dm2 > dp2 ? dm2 : dp2);
}

// A line cut by the image's edge where a scan line starts (a near line running off the bottom of
// the image, often steep there): the scan line begins on its paint, so the green before it that
// the rule needs is outside the image, and the run along the scan line is cut. When the labels
// show paint at the scan line's first pixel, then green beyond within max_line_width_px, the
// line is measured across instead, along the horizon through the cut run's middle: when that
// chord ends on green at both sides within max_line_width_px and is at most line_width_factor
// line widths long on the floor (plus a pixel's footprint at each end), it is a painted line
// and its middle - a point of the line's centre line whatever the cut - is the edge point
// (*ex_q4, *ey_q4), and *after is the walk moved to the pixel beyond the run. Labels only: the
// carpet's luminance level is not known yet at a scan line's first pixel.
struct Walk;
bool cut_line_at_start(const LabelImage& img, const RayPlane& rp, const Across& ac,
                       const Walk& start, const LineParams& p, std::int32_t* ex_q4,
                       std::int32_t* ey_q4, Walk* after, bool* along);

// One scan line being walked: position (Q16) and step, pixels left.
struct Walk {
  std::int32_t fx, fy, step_x, step_y, left;
};

// The luminance test: Y (Q4) brighter than the carpet's level g_q4 by contrast_q4 and by
// contrast_pct percent of it. g_q4 below 2^12, contrast_pct at most 1000: products below 2^24.
inline bool brighter(std::int32_t y_q4, std::int32_t g_q4, std::int32_t contrast_q4,
                     std::int32_t contrast_pct) {
  const std::int32_t d = y_q4 - g_q4;
  return d >= contrast_q4 && d * 100 >= g_q4 * contrast_pct;
}

struct ScanRun {
  std::int32_t white, bright, pixels;  // white-labelled, white or brighter than carpet, all
  std::int32_t last_x, last_y;         // the run's last pixel
  std::uint8_t beyond;                 // label after the run, 0xff: the image ends
  std::int32_t green_y_q4;             // the carpet's running level where the run began (Q4)
  Walk at;                             // the walk, moved to the pixel beyond the run
};

// What the scan walks need, gathered so that they run in registers.
struct CarpetTest {
  const LabelImage* img;
  const std::uint8_t* luma;  // nullptr: labels only
  std::int32_t stride, min_green, contrast_q4, contrast_pct;
  std::int32_t tag_end;  // the last row's first tag_end bytes are tag bytes, no luminance
};

// The general walks: any step, with or without the Y band. Cold (steep rolls, labels only): out
// of the way of the row walks in the instruction cache.
//
// walk_general walks a run of white, of unknown (the optics blur mixes a thin line's pixels with
// the carpet, and those mixed pixels are no colour class) and of carpet-labelled pixels brighter
// than the carpet (a far line thinner than a pixel), from the walk's position; it stops on the
// first pixel beyond it.
__attribute__((noinline, cold)) void walk_general(const CarpetTest& ct, std::int32_t g_q4, Walk wk,
                                                  ScanRun& r) {
  const LabelImage& img = *ct.img;
  const std::uint8_t* const luma = ct.luma;
  const std::int32_t stride = ct.stride, tag_end = ct.tag_end;
  const std::int32_t last_row = img.height - 1;
  const std::int32_t contrast_q4 = ct.contrast_q4;
  r.white = r.bright = r.pixels = 0;
  r.beyond = 0xff;
  r.green_y_q4 = g_q4;
  r.last_x = wk.fx >> 16;
  r.last_y = wk.fy >> 16;
  while (wk.left > 0) {
    const std::int32_t qx = wk.fx >> 16, qy = wk.fy >> 16;
    const std::uint8_t q = img.px[qy][qx];
    const bool lit = luma != nullptr && (q != kUnknown || qy != last_row || qx >= tag_end) &&
                     brighter(luma[qy * stride + qx] * 16, g_q4, contrast_q4, ct.contrast_pct);
    if (q != kWhite && q != kUnknown && !(q == kGreen && lit)) {
      r.beyond = q;
      break;
    }
    if (q == kWhite) ++r.white;
    if (q == kWhite || lit) ++r.bright;
    ++r.pixels;
    r.last_x = qx;
    r.last_y = qy;
    wk.fx += wk.step_x;
    wk.fy += wk.step_y;
    --wk.left;
  }
  r.at = wk;
}

// A cut line's measured stretch from pixel (x0, y0) to (x1, y1), with (gx, gy) the carpet pixel
// beyond (x1, y1): on the floor at most line_width_factor line widths plus a pixel's footprint
// (x1, y1) -> (gx, gy) at each end. *foot_dmm: that footprint. A stretch or footprint of 2^15 dmm
// (3.3 m) or more on the floor is no painted line seen clearly: refused, so that the squares stay
// under 2^31.
bool cut_has_line_width(const RayPlane& rp, std::int32_t x0, std::int32_t y0, std::int32_t x1,
                        std::int32_t y1, std::int32_t gx, std::int32_t gy, const LineParams& p,
                        std::int64_t* foot_dmm) {
  std::int64_t ax, ay, bx, by, cx, cy;
  if (!floor_point(rp, x0, y0, &ax, &ay) || !floor_point(rp, x1, y1, &bx, &by) ||
      !floor_point(rp, gx, gy, &cx, &cy))
    return false;
  constexpr std::int64_t kLimDmm = static_cast<std::int64_t>(1) << 15;
  const std::int64_t ux = bx - ax, uy = by - ay, px = cx - bx, py = cy - by;
  for (const std::int64_t v : {ux, uy, px, py})
    if (v >= kLimDmm || v <= -kLimDmm) return false;
  *foot_dmm = fx::isqrt32(static_cast<std::uint32_t>(px * px + py * py));
  std::int64_t allowed_dmm =
      10 * static_cast<std::int64_t>(p.line_width_factor) * p.line_width_mm + 2 * *foot_dmm;
  if (allowed_dmm > 2 * kLimDmm) allowed_dmm = 2 * kLimDmm;
  return ux * ux + uy * uy <= allowed_dmm * allowed_dmm;
}

// The chord along the horizon found no carpet at one end: the cut line runs along the horizon,
// and the scan line crosses it nearly square (a near line along the image's bottom edge, a wide
// one across a corner). Its run from the image's edge to the carpet beyond is then part of the
// line's width (LineParams::cut_along_scan): at most line_width_factor line widths on the floor
// (plus a pixel's footprint at each end), and the line's centre lies half a line width nearer
// than its far edge, the boundary to the carpet. Along the scan line that is line_width_mm / 2
// over the footprint of the far edge's pixel, in pixel steps (at most max_line_width_px); a
// centre beyond the image's edge or within 2 px of it is not taken.
bool cut_line_along_scan(const LabelImage& img, const RayPlane& rp, const Walk& start,
                         const ScanRun& r, const LineParams& p, std::int32_t* ex_q4,
                         std::int32_t* ey_q4) {
  const std::int32_t w = img.width, h = img.height;
  const std::int32_t x0 = start.fx >> 16, y0 = start.fy >> 16;
  const std::int32_t gx = r.at.fx >> 16, gy = r.at.fy >> 16;  // the first pixel beyond the run
  // Carpet beyond, not a speck of green: min_green_px carpet pixels (the scan's own rule before
  // a run). A run that reached the image's far edge has none.
  {
    Walk g = r.at;
    for (std::int32_t k = 0; k < p.min_green_px; ++k) {
      if (g.left <= 0 || img.px[g.fy >> 16][g.fx >> 16] != kGreen) return false;
      g.fx += g.step_x;
      g.fy += g.step_y;
      --g.left;
    }
  }
  std::int64_t foot_dmm = 0;
  if (!cut_has_line_width(rp, x0, y0, r.last_x, r.last_y, gx, gy, p, &foot_dmm) || foot_dmm <= 0)
    return false;
  // Half a line width in pixel steps, Q8 (line_width_mm <= kMaxLineWidthMm: below 2^25).
  std::int64_t half_q8 = static_cast<std::int64_t>(p.line_width_mm) * 5 * 256 / foot_dmm;
  if (half_q8 > static_cast<std::int64_t>(p.max_line_width_px) * 256)
    half_q8 = static_cast<std::int64_t>(p.max_line_width_px) * 256;
  // The far edge between the last paint pixel and the carpet beyond it, moved back along the scan
  // (steps below 2^17 in Q16, half_q8 below 2^15: products below 2^32, in 64 bits).
  const std::int64_t ex16 = static_cast<std::int64_t>(r.last_x + gx) * 32768 + 32768 -
                            half_q8 * start.step_x / 256;
  const std::int64_t ey16 = static_cast<std::int64_t>(r.last_y + gy) * 32768 + 32768 -
                            half_q8 * start.step_y / 256;
  // A centre beyond the image's edge, or within 2 px of it (the half width's estimate is a pixel
  // or two off there): the line is half out of view or more, not measured.
  if (ex16 < 2 * 65536 || ey16 < 2 * 65536 ||
      ex16 >= static_cast<std::int64_t>(w - 2) * 65536 ||
      ey16 >= static_cast<std::int64_t>(h - 2) * 65536)
    return false;
  *ex_q4 = static_cast<std::int32_t>(ex16 / 4096);
  *ey_q4 = static_cast<std::int32_t>(ey16 / 4096);
  return true;
}

bool cut_line_at_start(const LabelImage& img, const RayPlane& rp, const Across& ac,
                       const Walk& start, const LineParams& p, std::int32_t* ex_q4,
                       std::int32_t* ey_q4, Walk* after, bool* along) {
  if (!rp.ok) return false;
  const std::uint8_t first = img.px[start.fy >> 16][start.fx >> 16];
  if (first != kWhite && first != kUnknown) return false;
  // At most one pixel more than a line's run may be: a scan line that starts in a wide white
  // area (a wall, a white floor) costs no more than that.
  Walk capped = start;
  if (capped.left > p.max_line_width_px + 1) capped.left = p.max_line_width_px + 1;
  const CarpetTest labels{&img, nullptr, 0, p.min_green_px, 0, 0, 0};
  ScanRun r;
  walk_general(labels, 0, capped, r);
  if (r.beyond != kGreen || r.pixels > p.max_line_width_px || r.white < p.min_line_white_px)
    return false;
  // The walk beyond the run goes on with the scan line's own count of pixels left.
  r.at.left = start.left - r.pixels;
  const std::int32_t x0 = start.fx >> 16, y0 = start.fy >> 16;
  const std::int32_t mx = (x0 + r.last_x) * 32768 + 32768, my = (y0 + r.last_y) * 32768 + 32768;
  std::int32_t cx, cy, dx, dy;
  if (!chord_across(img, nullptr, 0, 0, p, ac, mx, my, p.max_line_width_px, &cx, &cy, &dx,
                    &dy)) {
    if (!p.cut_along_scan || !cut_line_along_scan(img, rp, start, r, p, ex_q4, ey_q4)) return false;
    *after = r.at;
    *along = true;
    return true;
  }
  // The chord's ends and, for the footprint, the green pixel beyond its far end.
  const std::int32_t fx = ((dx * 65536 + 32768) + ac.step_x) >> 16;
  const std::int32_t fy = ((dy * 65536 + 32768) + ac.step_y) >> 16;
  if (fx < 0 || fy < 0 || fx >= img.width || fy >= img.height) return false;
  std::int64_t foot_dmm = 0;
  if (!cut_has_line_width(rp, cx, cy, dx, dy, fx, fy, p, &foot_dmm)) return false;
  *ex_q4 = (cx + dx) * 8 + 8;
  *ey_q4 = (cy + dy) * 8 + 8;
  *after = r.at;
  return true;
}

// A far line just in front of the wall (LineParams::wall_dip_px): the carpet between them is a
// pixel or two, blurred brighter than the carpet, so the scan's run goes on from the line into
// the wall's base and is typed the border (or, without white, is no edge). The Y band still shows
// the gap: Y rises to the line's peak, falls by min_line_contrast_y or more within kWallDipFallPx
// pixels of start (the run's first pixel), and rises again by as much towards the wall within
// wall_dip_px. On a dip whose part before the fall holds a white pixel or one brighter than the
// carpet's level g_q4 by the contrast (a line's paint), returns the number of pixels before the
// fall (the line's run), and 0 otherwise. The wall's base seen without a line before it rises
// without a fall, and its search ends after kWallDipFallPx pixels: Y alone is read until a dip is
// found. start.left > 0.
__attribute__((noinline)) std::int32_t line_before_dip(const CarpetTest& ct, std::int32_t g_q4,
                                                       const Walk& start,
                                                       const LineParams& p) {
  const LabelImage& img = *ct.img;
  const std::int32_t n = start.left < p.wall_dip_px ? start.left : p.wall_dip_px;
  const std::int32_t n_fall = n < kWallDipFallPx ? n : kWallDipFallPx;
  const std::int32_t contrast = p.min_line_contrast_y;
  const std::int32_t sx = start.step_x, sy = start.step_y;
  std::int32_t fx = start.fx, fy = start.fy;
  // The Y of the walk's next pixel, and the walk one pixel on; -1 on the last row's tag bytes,
  // which carry no luminance (no dip is measured across them).
  const auto next_luma = [&] {
    const std::int32_t x = fx >> 16, y = fy >> 16;
    fx += sx;
    fy += sy;
    if (y == img.height - 1 && x < ct.tag_end) return -1;
    return static_cast<std::int32_t>(ct.luma[y * ct.stride + x]);
  };
  // The fall: a pixel at least the contrast below the highest before it.
  std::int32_t peak = next_luma(), i = 1, low;
  if (peak < 0) return 0;
  for (;; ++i) {
    if (i >= n_fall) return 0;
    low = next_luma();
    if (low < 0) return 0;
    if (low <= peak - contrast) break;
    if (low > peak) peak = low;
  }
  // The rise beyond the gap's lowest Y (so far the fall's pixel).
  const std::int32_t fall_at = i++;
  for (;; ++i) {
    if (i >= n) return 0;
    const std::int32_t yv = next_luma();
    if (yv < 0) return 0;
    if (yv < low) {
      low = yv;
    } else if (yv >= low + contrast) {
      break;
    }
  }
  // The line's paint before the fall.
  fx = start.fx;
  fy = start.fy;
  for (std::int32_t k = 0; k < fall_at; ++k, fx += sx, fy += sy) {
    const std::int32_t x = fx >> 16, y = fy >> 16;
    if (img.px[y][x] == kWhite ||
        brighter(ct.luma[y * ct.stride + x] * 16, g_q4, ct.contrast_q4, ct.contrast_pct))
      return fall_at;
  }
  return 0;
}

// The wall dip's test of a run that is no field line (LineParams::wall_dip_px): when its Y dips
// and the part before the fall has a line's width on the floor, *r's last pixel becomes the
// part's last and true is returned. Out of line, so that the scan loop's code and registers stay
// as they are without the rule. (x, y): the run's first pixel; (bx, by): the pixel before it.
__attribute__((noinline)) bool line_at_wall_dip(const CarpetTest& ct, const CameraFrame& cam,
                                                const RayPlane& rp, std::int32_t x,
                                                std::int32_t y, std::int32_t bx, std::int32_t by,
                                                const LineParams& p, ScanRun& r,
                                                RunFloor* floor) {
  // The walk at the run's first pixel: r.at is r.pixels steps beyond it.
  Walk start = r.at;
  start.fx -= r.pixels * start.step_x;
  start.fy -= r.pixels * start.step_y;
  start.left += r.pixels;
  const std::int32_t before = line_before_dip(ct, r.green_y_q4, start, p);
  if (before == 0) return false;
  const std::int32_t lx = (start.fx + (before - 1) * start.step_x) >> 16;
  const std::int32_t ly = (start.fy + (before - 1) * start.step_y) >> 16;
  if (run_has_line_width(cam, rp, x, y, lx, ly, bx, by, p, floor) != 1) return false;
  r.last_x = lx;
  r.last_y = ly;
  return true;
}

// seek_general walks carpet from the walk's position until a run can start: a white or unknown
// pixel after at least min_green carpet pixels, or a carpet-labelled pixel brighter than the
// carpet's running level. Returns false when the walk reaches stop_left first; otherwise the walk
// stands on the run's first pixel and *green_y_q4 holds the carpet's level.
__attribute__((noinline, cold)) bool seek_general(const CarpetTest& ct, Walk& io,
                                                  std::int32_t stop_left,
                                                  std::int32_t* green_y_q4) {
  const LabelImage& img = *ct.img;
  const std::uint8_t* const luma = ct.luma;
  const std::int32_t stride = ct.stride, min_green = ct.min_green;
  const std::int32_t contrast_q4 = ct.contrast_q4, contrast_pct = ct.contrast_pct;
  const std::int32_t sx = io.step_x, sy = io.step_y;
  std::int32_t fx = io.fx, fy = io.fy, left = io.left;
  std::int32_t green = 0, g_q4 = 0;
  bool found = false;
  while (left > stop_left) {
    const std::int32_t x = fx >> 16, y = fy >> 16;
    const std::uint8_t l = img.px[y][x];
    if (l == kGreen) {
      if (luma == nullptr) {
        ++green;
      } else {
        const std::int32_t y16 = luma[y * stride + x] * 16;
        if (green >= min_green && brighter(y16, g_q4, contrast_q4, contrast_pct)) {
          found = true;
          break;
        }
        // Non-negative sum: the shift is a division by 4.
        g_q4 = green == 0 ? y16 : (3 * g_q4 + y16) >> 2;
        ++green;
      }
    } else if ((l == kWhite || l == kUnknown) && green >= min_green) {
      found = true;
      break;
    } else {
      green = 0;
    }
    fx += sx;
    fy += sy;
    --left;
  }
  io.fx = fx;
  io.fy = fy;
  io.left = left;
  *green_y_q4 = g_q4;
  return found;
}

// The row walk: a scan line whose step moves exactly one row (|step_y| one pixel: every scan line
// unless the camera rolls by 45 degrees or more), with the Y band, is walked with a pointer to
// the label row and one to the Y row, each moved by one row a step: an addition instead of the
// per-pixel multiplications of img.px[y][x] and luma[y * stride + x]. x = fx >> 16 is stepped
// only when the scan line is rolled (kRolled, step_x != 0); unrolled it is the same in every row
// and folded into the Y pointer. A walk never steps past its last pixel, so every row pointer
// formed points into px and every Y pointer into the frame. The search and the run's walk are one
// function: the run's walk goes on from the search's registers (a call of its own cost about 100
// instructions a run in set-up and result). Positions, pixels left and the run's last pixel are
// computed once from the number of steps at the end; the counts stay in registers (a ScanRun
// written every pixel cost 5 stores a pixel on a white wall). The result is that of the general
// walks above bit for bit (tests/vision/test_lines.cpp, ScanIsBitExactAtEveryRoll).
using LabelRow = const std::uint8_t (*)[kMaxWidth];

// Moves a walk on by steps pixels (|steps x step| below 2^26: positions stay below 2^25).
inline void advance_walk(Walk& io, std::int32_t steps) {
  io.fx += steps * io.step_x;
  io.fy += steps * io.step_y;
  io.left -= steps;
}

// io.left > stop_left. The search: the carpet count only matters up to min_green, so it has two
// loops, one gathering min_green carpet pixels in a row (any other label starts it again), and one
// on carpet after them, where a white or unknown pixel or a brighter carpet pixel starts a run and
// any other label goes back to the first. The second is the common case and carries neither the
// count nor its tests.
template <bool kRolled>
inline bool scan_rows(const CarpetTest& ct, Walk& io, std::int32_t stop_left, ScanRun& r) {
  const std::int32_t min_green = ct.min_green;
  const std::int32_t contrast_q4 = ct.contrast_q4, contrast_pct = ct.contrast_pct;
  const std::int32_t n = io.left - stop_left;  // pixels the search walks at most
  const std::int32_t dy = io.step_y > 0 ? 1 : -1;
  const std::int32_t y0 = io.fy >> 16;
  const LabelRow first = &ct.img->px[y0];
  const LabelRow stop = &ct.img->px[y0 + (n - 1) * dy];  // the search's last pixel
  LabelRow row = first;
  const std::int32_t sx = io.step_x;
  std::int32_t fx = io.fx, x = fx >> 16;
  const std::uint8_t* yrow = ct.luma + y0 * ct.stride + (kRolled ? 0 : x);
  const std::int32_t ystep = dy * ct.stride;
  std::int32_t g_q4 = 0;
  const auto step = [&] {
    row += dy;
    yrow += ystep;
    if (kRolled) {
      fx += sx;
      x = fx >> 16;
    }
  };
  const auto luma_q4 = [&] { return yrow[kRolled ? x : 0] * 16; };
  // The run from the current pixel: as walk_general, io moved to its first pixel.
  const auto walk = [&] {
    const std::int32_t left0 = io.left;
    advance_walk(io, static_cast<std::int32_t>(row - first) * dy);
    const LabelRow run_first = row;
    const LabelRow last = &ct.img->px[y0 + (left0 - 1) * dy];  // the scan line's last pixel
    const LabelRow tag_row = &ct.img->px[ct.img->height - 1];
    std::int32_t white = 0, lit = 0;  // lit: unknown or carpet pixels of the run brighter than g
    const auto finish = [&](std::int32_t steps, std::uint8_t beyond) {
      r.white = white;
      r.bright = white + lit;
      r.pixels = steps;
      // The run's last pixel; an empty run's is its first (as the general walk leaves it).
      const std::int32_t back = steps > 0 ? steps - 1 : 0;
      r.last_x = (io.fx + back * io.step_x) >> 16;
      r.last_y = (io.fy + back * io.step_y) >> 16;
      r.beyond = beyond;
      r.green_y_q4 = g_q4;
      r.at = io;
      advance_walk(r.at, steps);
      return true;
    };
    for (;;) {
      std::uint8_t q = (*row)[x];
      // A painted line's or a wall's core: no Y read (white is in the run and bright anyway).
      while (q == kWhite) {
        ++white;
        if (row == last) return finish(io.left, 0xff);
        step();
        q = (*row)[x];
      }
      if (q == kUnknown) {
        if ((row != tag_row || x >= ct.tag_end) &&
            brighter(luma_q4(), g_q4, contrast_q4, contrast_pct))
          ++lit;
      } else if (q == kGreen && brighter(luma_q4(), g_q4, contrast_q4, contrast_pct)) {
        ++lit;
      } else {
        return finish(static_cast<std::int32_t>(row - run_first) * dy, q);
      }
      if (row == last) return finish(io.left, 0xff);
      step();
    }
  };
  const auto not_found = [&] {
    advance_walk(io, n);
    return false;
  };
  for (;;) {
    std::int32_t green = 0;
    while (green < min_green) {
      if ((*row)[x] == kGreen) {
        const std::int32_t y16 = luma_q4();
        // Non-negative sum: the shift is a division by 4.
        g_q4 = green == 0 ? y16 : (3 * g_q4 + y16) >> 2;
        ++green;
      } else {
        green = 0;
      }
      if (row == stop) return not_found();
      step();
    }
    bool found = false;
    for (;;) {
      const std::uint8_t l = (*row)[x];
      if (__builtin_expect(l != kGreen, 0)) {
        found = l == kWhite || l == kUnknown;
        break;
      }
      // brighter(), with d reused by the level's update: (3 g + Y) >> 2 = (4 g + d) >> 2, which
      // is g + (d >> 2) exactly (4 g is a multiple of 4; >> floors): two instructions, not three.
      // Carpet is rarely brighter by the contrast: the expectation keeps the products off the
      // common path.
      const std::int32_t d = luma_q4() - g_q4;
      if (__builtin_expect(d >= contrast_q4, 0) && d * 100 >= g_q4 * contrast_pct) {
        found = true;
        break;
      }
      g_q4 += d >> 2;
      if (__builtin_expect(row == stop, 0)) return not_found();
      step();
    }
    if (found) return walk();
    if (row == stop) return not_found();
    step();
  }
}

// Walks carpet from the walk's position until a run can start (as seek_general), then the run
// (as walk_general, into r). Returns false when the walk reaches stop_left first without a run;
// otherwise the walk stands on the run's first pixel. Out of line: this loop is where the time
// goes and keeps everything in registers.
__attribute__((noinline)) bool scan_run(const CarpetTest& ct, Walk& io, std::int32_t stop_left,
                                        ScanRun& r) {
  if (ct.luma == nullptr || io.left <= stop_left || (io.step_y != 65536 && io.step_y != -65536)) {
    std::int32_t g_q4;
    if (!seek_general(ct, io, stop_left, &g_q4)) return false;
    walk_general(ct, g_q4, io, r);
    return true;
  }
  return io.step_x == 0 ? scan_rows<false>(ct, io, stop_left, r)
                        : scan_rows<true>(ct, io, stop_left, r);
}

// The cross scans' walk: a scan along the horizon whose step moves exactly one pixel in x (every
// cross scan unless the camera rolls by 45 degrees or more), labels only. The search and the run
// are those of seek_general and walk_general without the Y band, bit for bit (Lines.ScanIsBitExact-
// AtEveryRoll), read through a row pointer that moves only when y changes; at small rolls carpet
// past min_green is skipped four labels at a time while they lie in one row. Returns false when
// the walk ends without a run (the walk then stands past its end, as seek_general leaves it).
template <int kDx>
inline bool cross_walk(const CarpetTest& ct, Walk& io, ScanRun& r) {
  const std::int32_t sy = io.step_y, min_green = ct.min_green;
  constexpr std::uint32_t kGreenWord = 0x01010101u * kGreen;
  // Skipping pays only where a row holds many pixels of the scan (a roll below 1/16 rad): at a
  // larger roll the four pixels ahead cross a row too often and the test costs more than it saves.
  const bool skip = sy <= 4096 && sy >= -4096;
  // |step_y| < one pixel: a step moves to the next row (down for sy > 0) or stays in the row.
  const std::int32_t row_step = sy > 0 ? kMaxWidth : -kMaxWidth;
  const std::int32_t left0 = io.left, fy0 = io.fy;
  std::int32_t fy = fy0, y = fy >> 16, left = left0;
  // The current pixel. It moves only while pixels are left, so it always points at a pixel of
  // the walk (inside the image).
  const std::uint8_t* q = &ct.img->px[y][io.fx >> 16];
  // One pixel on; false when the walk has ended (left 0, q stays on its last pixel).
  const auto step = [&] {
    if (--left == 0) return false;
    q += kDx;
    fy += sy;
    if ((fy >> 16) != y) {
      y = fy >> 16;
      q += row_step;
    }
    return true;
  };
  // The walk moved on by the pixels taken (past its end once left is 0, as the general walk).
  const auto moved = [&](Walk& wk, std::int32_t steps) {
    wk.fx = io.fx + steps * io.step_x;
    wk.fy = fy0 + steps * sy;
    wk.left = left0 - steps;
  };
  std::int32_t green = 0;
  for (;;) {
    const std::uint8_t l = *q;
    if (l == kGreen) {
      ++green;
      if (skip && green >= min_green) {
        // The next four pixels, when they lie in this row and are all carpet: as four steps on
        // carpet (left > 4: they are the walk's; |4 sy| < 2^18 keeps fy in range).
        std::uint32_t word;
        while (left > 4 && ((fy + 4 * sy) >> 16) == y &&
               (std::memcpy(&word, kDx > 0 ? q + 1 : q - 4, 4), word == kGreenWord)) {
          q += 4 * kDx;
          fy += 4 * sy;
          left -= 4;
          green += 4;
        }
      }
    } else if ((l == kWhite || l == kUnknown) && green >= min_green) {
      break;
    } else {
      green = 0;
    }
    if (!step()) {
      moved(io, left0);
      return false;
    }
  }
  const std::int32_t first = left0 - left;  // steps to the run's first pixel
  std::int32_t white = 0, pixels = 0;
  r.beyond = 0xff;
  for (;;) {
    const std::uint8_t c = *q;
    if (c != kWhite && c != kUnknown) {
      r.beyond = c;
      break;
    }
    if (c == kWhite) ++white;
    ++pixels;
    if (!step()) break;
  }
  // The run's last pixel (its first when it is empty).
  const std::int32_t last = first + (pixels > 0 ? pixels - 1 : 0);
  r.last_x = (io.fx + last * io.step_x) >> 16;
  r.last_y = (fy0 + last * sy) >> 16;
  r.white = white;
  r.bright = white;
  r.pixels = pixels;
  r.green_y_q4 = 0;
  r.at = io;
  moved(r.at, left0 - left);
  moved(io, first);
  return true;
}

__attribute__((noinline)) bool cross_run(const CarpetTest& ct, Walk& io, ScanRun& r) {
  // A walk that has ended (a run reached the scan's end) may stand outside the image: no pixel.
  if (io.left <= 0) return false;
  return io.step_x > 0 ? cross_walk<1>(ct, io, r) : cross_walk<-1>(ct, io, r);
}

// Whether the floor directions of a and b (their ground end points, mm) meet at an angle whose
// sine squared is at least sin2_q14. The directions are halved until their components are
// below 2^11 (a line of at least 1 m keeps 10 bits, a shorter one its exact millimetres): then
// la2, lb2 < 2^23, cross^2 < 2^46, and both sides of the comparison stay below 2^60.
bool ground_angle_at_least(const FieldLine& a, const FieldLine& b, std::int64_t sin2_q14) {
  std::int64_t ax = static_cast<std::int64_t>(a.ground_x1_mm) - a.ground_x0_mm;
  std::int64_t ay = static_cast<std::int64_t>(a.ground_y1_mm) - a.ground_y0_mm;
  std::int64_t bx = static_cast<std::int64_t>(b.ground_x1_mm) - b.ground_x0_mm;
  std::int64_t by = static_cast<std::int64_t>(b.ground_y1_mm) - b.ground_y0_mm;
  const auto shrink = [](std::int64_t* x, std::int64_t* y) {
    while (*x >= (1 << 11) || *x <= -(1 << 11) || *y >= (1 << 11) || *y <= -(1 << 11)) {
      *x /= 2;
      *y /= 2;
    }
  };
  shrink(&ax, &ay);
  shrink(&bx, &by);
  const std::int64_t la2 = ax * ax + ay * ay, lb2 = bx * bx + by * by;
  if (la2 == 0 || lb2 == 0) return false;
  const std::int64_t cross = ax * by - ay * bx;
  return cross * cross * kOneQ14 >= sin2_q14 * la2 * lb2;
}

// Whether (x, y) (Q4) projects onto the segment of l, extended by margin_q4 at both ends. The
// projections are Q4 * Q14 (below 2^13 * 2^15 * 2: 2^29 after the subtraction, in 64 bits).
bool near_segment(const FieldLine& l, std::int64_t x, std::int64_t y, std::int64_t margin_q4) {
  const std::int64_t t = (x - l.mean_x_q4) * l.dir_x_q14 + (y - l.mean_y_q4) * l.dir_y_q14;
  const std::int64_t t0 = static_cast<std::int64_t>(l.x0_q4 - l.mean_x_q4) * l.dir_x_q14 +
                          static_cast<std::int64_t>(l.y0_q4 - l.mean_y_q4) * l.dir_y_q14;
  const std::int64_t t1 = static_cast<std::int64_t>(l.x1_q4 - l.mean_x_q4) * l.dir_x_q14 +
                          static_cast<std::int64_t>(l.y1_q4 - l.mean_y_q4) * l.dir_y_q14;
  const std::int64_t lo = (t0 < t1 ? t0 : t1) - margin_q4 * kOneQ14;
  const std::int64_t hi = (t0 < t1 ? t1 : t0) + margin_q4 * kOneQ14;
  return t >= lo && t <= hi;
}

}  // namespace

bool fit_line(const std::int32_t* xs, const std::int32_t* ys, std::int32_t n, FieldLine* out) {
  if (n < 2) return false;
  // Image coordinates (|x|, |y| below 2^14, Q4: any image up to 1024 px) and at most 2^15 points
  // (small) keep the sums below 2^29, the centred coordinates below 2^15 and their products below
  // 2^30 in 32 bits: 32-bit additions and multiplications (a 64 x 64-bit product takes three
  // multiplications on the 32-bit CPU) with the same exact values as the general path. The sums
  // are formed unsigned (wrapping is defined) and are exact when small; spread collects the
  // coordinates offset by 2^14, all below 2^15 exactly when every coordinate is in range.
  std::uint32_t usx = 0, usy = 0, spread = 0;
  for (std::int32_t i = 0; i < n; ++i) {
    const auto ux = static_cast<std::uint32_t>(xs[i]), uy = static_cast<std::uint32_t>(ys[i]);
    usx += ux;
    usy += uy;
    spread |= (ux + (1u << 14)) | (uy + (1u << 14));
  }
  const bool small = n <= (1 << 15) && spread < (1u << 15);
  // div_round by n, in 32 bits when the sum fits (always for image coordinates: |sum| < 2^21),
  // which is one divu instead of a 64-bit library division on the 32-bit CPU.
  const auto mean_of = [n](std::int64_t sum) {
    if (sum >= (static_cast<std::int64_t>(1) << 30) || sum <= -(static_cast<std::int64_t>(1) << 30))
      return div_round(sum, n);
    const std::int32_t s32 = static_cast<std::int32_t>(sum);
    const std::int32_t q = ((s32 < 0 ? -s32 : s32) + n / 2) / n;
    return static_cast<std::int64_t>(s32 < 0 ? -q : q);
  };
  std::int64_t mx, my;
  // Second moments of the centred points (Q8); |dx| < 2^13, n <= 136: sums below 2^35.
  std::int64_t sxx = 0, syy = 0, sxy = 0;
  std::int32_t mx32 = 0, my32 = 0;
  if (small) {
    // |sum| < 2^29: its 32-bit value (the unsigned sum's bit pattern, two's complement).
    mx32 = static_cast<std::int32_t>(mean_of(static_cast<std::int32_t>(usx)));
    my32 = static_cast<std::int32_t>(mean_of(static_cast<std::int32_t>(usy)));
    mx = mx32;
    my = my32;
    for (std::int32_t i = 0; i < n; ++i) {
      const std::int32_t dx = xs[i] - mx32, dy = ys[i] - my32;
      sxx += dx * dx;
      syy += dy * dy;
      sxy += dx * dy;
    }
  } else {
    std::int64_t sx = 0, sy = 0;
    for (std::int32_t i = 0; i < n; ++i) {
      sx += xs[i];
      sy += ys[i];
    }
    mx = mean_of(sx);
    my = mean_of(sy);
    for (std::int32_t i = 0; i < n; ++i) {
      const std::int64_t dx = xs[i] - mx, dy = ys[i] - my;
      sxx += dx * dx;
      syy += dy * dy;
      sxy += dx * dy;
    }
  }
  if (sxx + syy == 0) return false;
  out->mean_x_q4 = static_cast<std::int32_t>(mx);
  out->mean_y_q4 = static_cast<std::int32_t>(my);
  // Smallest eigenvalue = ((Sxx + Syy) - sqrt((Sxx - Syy)^2 + 4 Sxy^2)) / 2: the residual energy.
  const std::int64_t d = sxx - syy;
  // Both terms below 2^70 would overflow: scale down first (values below 2^35 => squares < 2^70).
  int shift = 0;
  while (((d < 0 ? -d : d) >> shift) > (static_cast<std::int64_t>(1) << 30) ||
         ((sxy < 0 ? -sxy : sxy) >> shift) > (static_cast<std::int64_t>(1) << 30))
    ++shift;
  // Division by 2^shift truncating towards zero, as shifts of the magnitude (no library call).
  const auto down = [shift](std::int64_t v) { return v < 0 ? -((-v) >> shift) : v >> shift; };
  const std::int64_t ds = down(d);
  const std::int64_t ss = down(sxy);
  // The 32-bit root (exact floor, as isqrt64) when the argument fits.
  const auto root_arg = static_cast<std::uint64_t>(ds * ds + 4 * ss * ss);
  const std::int64_t root =
      static_cast<std::int64_t>(root_arg <= 0xffffffffu
                                    ? fx::isqrt32(static_cast<std::uint32_t>(root_arg))
                                    : isqrt64(root_arg))
      << shift;
  // Principal axis: the eigenvector of the larger eigenvalue lmax = (Sxx + Syy + root) / 2,
  // (lmax - Syy, Sxy) or (Sxy, lmax - Sxx), doubled; the form whose first component carries
  // lmax's root is taken (it cannot vanish unless the points have no direction at all). Its
  // components are below 2^38; they are halved until below 2^15, which keeps 14 significant bits
  // (the Q14 direction's own resolution) and the normalisation in 32 bits. Sign: x > 0, or x = 0
  // and y > 0 (the atan2 convention of theta in (-pi/2, pi/2]).
  {
    std::int64_t vx = d >= 0 ? d + root : 2 * sxy;
    std::int64_t vy = d >= 0 ? 2 * sxy : root - d;
    if (vx < 0 || (vx == 0 && vy < 0)) {
      vx = -vx;
      vy = -vy;
    }
    if (vx == 0 && vy == 0) {
      out->dir_x_q14 = kOneQ14;
      out->dir_y_q14 = 0;
    } else {
      const std::int64_t m = vx > (vy < 0 ? -vy : vy) ? vx : (vy < 0 ? -vy : vy);
      int sh = 0;
      while ((m >> sh) >= (1 << 23)) sh += 8;
      while ((m >> sh) >= (1 << 15)) ++sh;
      // Both below 2^15 (magnitudes shifted: truncation towards zero, no library division): the
      // squared length below 2^31, the scaled components below 2^29.
      const auto ax = static_cast<std::int32_t>(vx >> sh);
      const auto ay = static_cast<std::int32_t>(vy < 0 ? -((-vy) >> sh) : vy >> sh);
      const auto len = static_cast<std::int32_t>(
          fx::isqrt32(static_cast<std::uint32_t>(ax * ax + ay * ay)));
      // len >= the larger component >= 2^14 > 0 (m >> sh >= 2^14 unless m < 2^15, and then
      // m >= 1): rounded quotients, half away from zero.
      const auto q14 = [len](std::int32_t c) {
        const std::int32_t a = (c < 0 ? -c : c) * kOneQ14;
        const std::int32_t q = (a + len / 2) / len;
        return c < 0 ? -q : q;
      };
      out->dir_x_q14 = q14(ax);
      out->dir_y_q14 = q14(ay);
    }
  }
  std::int64_t lmin = (sxx + syy - root) / 2;
  if (lmin < 0) lmin = 0;
  const std::uint64_t per_point =
      lmin <= 0xffffffff ? static_cast<std::uint64_t>(static_cast<std::uint32_t>(lmin) /
                                                      static_cast<std::uint32_t>(n))
                         : static_cast<std::uint64_t>(lmin / n);
  out->residual_q4 = static_cast<std::int32_t>(
      per_point <= 0xffffffffu ? fx::isqrt32(static_cast<std::uint32_t>(per_point))
                               : isqrt64(per_point));
  // End points: extreme projections onto the direction.
  std::int64_t tmin = 0, tmax = 0;
  if (small) {
    // |dx| < 2^15, |dir| <= 2^14: |t| < 2^30.
    const std::int32_t ux = out->dir_x_q14, uy = out->dir_y_q14;
    std::int32_t lo = 0, hi = 0;
    for (std::int32_t i = 0; i < n; ++i) {
      const std::int32_t t = (xs[i] - mx32) * ux + (ys[i] - my32) * uy;
      if (i == 0 || t < lo) lo = t;
      if (i == 0 || t > hi) hi = t;
    }
    tmin = lo;
    tmax = hi;
  } else {
    for (std::int32_t i = 0; i < n; ++i) {
      const std::int64_t t = (xs[i] - mx) * out->dir_x_q14 + (ys[i] - my) * out->dir_y_q14;
      if (i == 0 || t < tmin) tmin = t;
      if (i == 0 || t > tmax) tmax = t;
    }
  }
  out->x0_q4 = static_cast<std::int32_t>(mx + div_round(tmin * out->dir_x_q14, kOneQ14 * kOneQ14));
  out->y0_q4 = static_cast<std::int32_t>(my + div_round(tmin * out->dir_y_q14, kOneQ14 * kOneQ14));
  out->x1_q4 = static_cast<std::int32_t>(mx + div_round(tmax * out->dir_x_q14, kOneQ14 * kOneQ14));
  out->y1_q4 = static_cast<std::int32_t>(my + div_round(tmax * out->dir_y_q14, kOneQ14 * kOneQ14));
  out->points = static_cast<std::uint8_t>(n > 255 ? 255 : n);
  return true;
}

namespace {

// Floor of n / d for d > 0.
std::int32_t floor_div(std::int32_t n, std::int32_t d) {
  return n >= 0 ? n / d : -((-n + d - 1) / d);
}

// Rounded n / d, halves away from zero; d != 0, |n| < 2^30.
std::int32_t div_round32(std::int32_t n, std::int32_t d) {
  const bool neg = (n < 0) != (d < 0);
  const std::int32_t an = n < 0 ? -n : n, ad = d < 0 ? -d : d;
  const std::int32_t q = (an + ad / 2) / ad;
  return neg ? -q : q;
}

// Narrows [lo, hi] to the steps k with 0 <= c0 + k * d <= limit (Q16 positions). The scan line's
// reference point lies within half the image diagonal of the centre (|c0| < 2^26) and |d| <= 2^16,
// so 32-bit division suffices (64-bit division is a library call on the 32-bit CPU).
__attribute__((always_inline)) inline void clip_steps(std::int32_t c0, std::int32_t d, std::int32_t limit, std::int32_t* lo,
                std::int32_t* hi) {
  if (d == 0) {
    if (c0 < 0 || c0 > limit) *hi = *lo - 1;
    return;
  }
  std::int32_t a, b;
  if (d > 0) {
    a = -floor_div(c0, d);
    b = floor_div(limit - c0, d);
  } else {
    a = -floor_div(limit - c0, -d);
    b = floor_div(c0, -d);
  }
  if (a > *lo) *lo = a;
  if (b < *hi) *hi = b;
}

// Chains the edge points out.edges[begin, end) of one family of scan lines (in scan order), walked
// along (ux, uy) (Q14): each point joins the open chain it continues best, or starts one.
void chain_edges(LineResult& out, std::int32_t begin, std::int32_t end, std::int32_t ux,
                 std::int32_t uy, std::int32_t spacing_px, const LineParams& p, Chains& ch) {
  ch.n = 0;
  for (std::int32_t i = begin; i < end; ++i) {
    const EdgePoint& e = out.edges[i];
    int best = -1;
    std::int32_t best_err = 0;
    // Q4 coordinates below 2^13, scan gaps below 2^8, Q14 directions: every product below 2^28.
    for (int k = 0; k < ch.n; ++k) {
      Chain& c = ch.c[k];
      const EdgePoint& last = out.edges[c.last];
      // gap >= 1: a scan line's edges belong to different lines.
      if (c.type != e.type || e.scan == last.scan || e.scan - last.scan > p.max_scan_gap) continue;
      const std::int32_t gap = e.scan - last.scan;
      std::int32_t err;
      // A last step of length 0 (two copies of one point, see fit_chains) gives no direction: the
      // chain is then continued as from a single point.
      if (c.prev >= 0 && (out.edges[c.prev].x_q4 != last.x_q4 || out.edges[c.prev].y_q4 != last.y_q4)) {
        // Predict along the chain's last step, scaled by the scan-line gap.
        const EdgePoint& pv = out.edges[c.prev];
        const std::int32_t steps = last.scan - pv.scan;
        const std::int32_t px = steps == gap ? last.x_q4 - pv.x_q4
                                             : div_round32((last.x_q4 - pv.x_q4) * gap, steps);
        const std::int32_t py = steps == gap ? last.y_q4 - pv.y_q4
                                             : div_round32((last.y_q4 - pv.y_q4) * gap, steps);
        const std::int32_t dx = e.x_q4 - last.x_q4 - px;
        const std::int32_t dy = e.y_q4 - last.y_q4 - py;
        err = (dx < 0 ? -dx : dx) + (dy < 0 ? -dy : dy);
        if (err > p.join_tolerance_q4) {
          // A steep chain (a line running nearly along the scan lines) steps far along the scan
          // direction from one scan line to the next, and where its edge point sits along it
          // (the middle of a long run) varies by pixels: off the prediction but on the line. Such
          // a point joins when it lies within the tolerance of the chain's direction and its
          // step is half to one and a half predicted steps. Q4 steps below 2^13: the products
          // below 2^27, their squares below 2^54.
          const std::int64_t ax = e.x_q4 - last.x_q4, ay = e.y_q4 - last.y_q4;
          const std::int64_t cross = ax * py - ay * px;
          const std::int64_t len2 = static_cast<std::int64_t>(px) * px + static_cast<std::int64_t>(py) * py;
          const std::int64_t dot = ax * px + ay * py;
          const std::int64_t tol = p.join_tolerance_q4;
          if (cross * cross > tol * tol * len2 || 2 * dot < len2 || 2 * dot > 3 * len2) continue;
        }
      } else {
        // A single point fixes no direction: accept slopes up to chain_start_slope (rise per
        // scan spacing).
        const std::int32_t dx = e.x_q4 - last.x_q4, dy = e.y_q4 - last.y_q4;
        const std::int32_t along = (dx * ux + dy * uy) / kOneQ14;
        err = along < 0 ? -along : along;
        if (err > p.chain_start_slope * spacing_px * 16 * gap + p.join_tolerance_q4) continue;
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
    } else {
      // A new chain: a free slot, else one that has ended too short to be fitted (no edge point
      // within max_scan_gap scan lines can extend it any more), else none.
      int slot = ch.n < kMaxChains ? ch.n++ : -1;
      for (int k = 0; slot < 0 && k < ch.n; ++k)
        if (ch.c[k].count < p.min_line_points &&
            e.scan - out.edges[ch.c[k].last].scan > p.max_scan_gap)
          slot = k;
      if (slot < 0) {
        out.chains_truncated = true;
        continue;
      }
      Chain& c = ch.c[slot];
      c.first = c.last = static_cast<std::int16_t>(i);
      c.prev = -1;
      c.count = 1;
      c.type = e.type;
      c.members[0] = static_cast<std::int16_t>(i);
    }
  }
}

// A chain with too few points for min_line_points but min_behind_line_points, whose every skipped
// scan line stopped at a field line nearer than the chain (LineParams::hidden_gap_chains): those
// scan lines could not see it, as for a line behind. stopped_at[s]: the edge at which scan line s
// stopped accepting edges, or -1; ux, uy: the scan direction up (Q14). Q4 coordinates below 2^13:
// the products below 2^28.
bool gaps_hidden_by_nearer(const Chain& c, const LineResult& out, const std::int16_t* stopped_at,
                           std::int32_t ux, std::int32_t uy, std::int32_t tol_q4) {
  if (stopped_at == nullptr) return false;
  bool any = false;
  const auto up = [ux, uy](std::int32_t x, std::int32_t y) { return (x * ux + y * uy) / kOneQ14; };
  for (int m = 0; m + 1 < c.count; ++m) {
    const EdgePoint& a = out.edges[c.members[m]];
    const EdgePoint& b = out.edges[c.members[m + 1]];
    const std::int32_t g = b.scan - a.scan;
    for (std::int32_t k = 1; k < g; ++k) {
      const std::int16_t e = stopped_at[a.scan + k];
      if (e < 0) return false;
      const std::int32_t px = a.x_q4 + div_round32((b.x_q4 - a.x_q4) * k, g);
      const std::int32_t py = a.y_q4 + div_round32((b.y_q4 - a.y_q4) * k, g);
      if (up(px, py) - up(out.edges[e].x_q4, out.edges[e].y_q4) <= tol_q4) return false;
      any = true;
    }
  }
  return any;
}

// The cross scans' filter on a fitted line (LineParams::cross_scan_spacing_px): steeper than 45
// degrees in the image, nearer the scan direction up (ux, uy) than the horizon (hx, hy), and not
// a line the scans up found already (the first up_lines of out): within kCrossDuplicateSinQ14 of
// its direction and kCrossDuplicateQ4 of it. Q14 unit vectors, Q4 image coordinates below 2^13:
// the products below 2^28.
struct CrossKeep {
  std::int32_t ux, uy, hx, hy, up_lines;
};
bool cross_keep(const CrossKeep& k, const LineResult& out, const FieldLine& fl) {
  const std::int32_t along_up = (fl.dir_x_q14 * k.ux + fl.dir_y_q14 * k.uy) / kOneQ14;
  const std::int32_t along_h = (fl.dir_x_q14 * k.hx + fl.dir_y_q14 * k.hy) / kOneQ14;
  if ((along_up < 0 ? -along_up : along_up) < (along_h < 0 ? -along_h : along_h)) return false;
  for (std::int32_t i = 0; i < k.up_lines; ++i) {
    const FieldLine& o = out.lines[i];
    const std::int32_t cr = (o.dir_x_q14 * fl.dir_y_q14 - o.dir_y_q14 * fl.dir_x_q14) / kOneQ14;
    if ((cr < 0 ? -cr : cr) > kCrossDuplicateSinQ14) continue;
    const std::int32_t d = ((fl.mean_x_q4 - o.mean_x_q4) * o.dir_y_q14 -
                            (fl.mean_y_q4 - o.mean_y_q4) * o.dir_x_q14) /
                           kOneQ14;
    if ((d < 0 ? -d : d) <= kCrossDuplicateQ4) return false;
  }
  return true;
}

// A point (Q4) beyond the floor's edge: past one of the first `lines` lines of out that is a
// border, by more than margin_q4 on the side the scan direction up (ux, uy, Q14) points to, and
// along it within its fitted extent or kBorderReachPx beyond an end.
bool beyond_border(const LineResult& out, std::int32_t lines, std::int32_t x, std::int32_t y,
                   std::int32_t ux, std::int32_t uy, std::int32_t margin_q4) {
  for (std::int32_t k = 0; k < lines; ++k) {
    const FieldLine& b = out.lines[k];
    if (b.type != LineType::kBorder) continue;
    // Q4 coordinates below 2^13, Q14 directions: the products stay below 2^28.
    const std::int32_t rx = x - b.x0_q4, ry = y - b.y0_q4;
    std::int32_t t = rx * b.dir_x_q14 + ry * b.dir_y_q14;
    std::int32_t len = (b.x1_q4 - b.x0_q4) * b.dir_x_q14 + (b.y1_q4 - b.y0_q4) * b.dir_y_q14;
    if (len < 0) {
      len = -len;
      t = -t;
    }
    constexpr std::int32_t kReachQ18 = kBorderReachPx * 16 * kOneQ14;
    if (t < -kReachQ18 || t > len + kReachQ18) continue;
    std::int32_t h = ry * b.dir_x_q14 - rx * b.dir_y_q14;  // along the normal (-dy, dx)
    if (uy * b.dir_x_q14 - ux * b.dir_y_q14 < 0) h = -h;    // the normal pointing up
    if (h > margin_q4 * kOneQ14) return true;
  }
  return false;
}

// Fits each chain of at least min_line_points (min_behind_line_points when all its points lie
// behind a field line, or when gaps_hidden_by_nearer) and appends the lines that keep() accepts.
// stopped_at: nullptr for the cross scans (no such evidence there).
// One function for both kinds of chain (cross: the cross scans' filter, nullptr for the scans
// up): a template instance per kind held two copies of this code, both run every frame (2.6 KB
// less code, fetched cold on a sequence's first frame).
void fit_chains(const Chains& ch, const CameraFrame& cam, const LineParams& p, LineResult& out,
                const std::int16_t* stopped_at, std::int32_t ux, std::int32_t uy,
                const CrossKeep* cross) {
  const auto keep = [&](const FieldLine& fl) {
    return cross == nullptr || cross_keep(*cross, out, fl);
  };
  // Fit each long enough chain. A chain that turns a corner (two lines meeting at a small angle
  // in the image, which the join tolerance lets through) fits badly: it is split at the member
  // farthest from the chord between its ends and each part is fitted again (split-and-fit).
  for (int k = 0; k < ch.n; ++k) {
    const Chain& c = ch.c[k];
    bool behind = true;  // every member lies behind a field line
    for (int m = 0; m < c.count && behind; ++m)
      behind = out.edges[c.members[m]].origin == EdgeOrigin::kBehind;
    // Fewer points for field lines only (LineParams::min_behind_line_points).
    const std::int32_t min_points =
        c.type == LineType::kFieldLine &&
                (behind || (p.hidden_gap_chains && c.count >= p.min_behind_line_points &&
                            c.count < p.min_line_points &&
                            gaps_hidden_by_nearer(c, out, stopped_at, ux, uy, p.join_tolerance_q4)))
            ? p.min_behind_line_points
            : p.min_line_points;
    if (c.count < min_points) continue;
    struct Range {
      std::int16_t first, last;  // member indices, inclusive
    };
    Range stack[kMaxSplitRanges];
    int depth = 0;
    {
      // A chain's end point across a skipped scan line (LineParams::drop_gap_ends): the scan line
      // in between found no point there, so the line may well have ended; at a T the point
      // beyond is the bar's, on the stem's extension. (c.count > min_points >= 3: gap(f1 - 2)
      // and gap(f0 + 1) are members of the chain.)
      std::int16_t f0 = 0, f1 = static_cast<std::int16_t>(c.count - 1);
      // Scan lines from member i to member i + 1.
      const auto gap = [&](int i) {
        return out.edges[c.members[i + 1]].scan - out.edges[c.members[i]].scan;
      };
      // The gap must be wider than the chain's next step: a chain of every second scan line (the
      // edges behind a line with further_after_behind off) has gaps of 2 throughout.
      if (p.drop_gap_ends && c.count > min_points) {
        if (gap(f1 - 1) > 1 && gap(f1 - 1) > gap(f1 - 2)) --f1;
        if (f1 - f0 + 1 > min_points && gap(f0) > 1 && gap(f0) > gap(f0 + 1)) ++f0;
      }
      stack[depth++] = Range{f0, f1};
    }
    while (depth > 0) {
      const Range r = stack[--depth];
      const int n = r.last - r.first + 1;
      if (n < min_points) continue;
      std::int32_t xs[kMaxScanLines], ys[kMaxScanLines];
      // Neighbouring scan lines that start in the same cut run (a wide line running off the
      // image's bottom) measure the same chord across and give the same point: a chain needs
      // three distinct points, else two points and copies make a line.
      int distinct = 1;
      for (int m = 0; m < n; ++m) {
        xs[m] = out.edges[c.members[r.first + m]].x_q4;
        ys[m] = out.edges[c.members[r.first + m]].y_q4;
        if (m > 0 && (xs[m] != xs[m - 1] || ys[m] != ys[m - 1])) ++distinct;
      }
      if (distinct < kMinDistinctLinePoints) continue;
      FieldLine fl{};
      const bool fitted = fit_line(xs, ys, n, &fl);
      // The farthest point from the fitted line (Q4): one stray edge point (a blob, the start of
      // another line) can pull a short chain's fit while its RMS stays small.
      std::int32_t worst_q4 = 0;
      if (fitted) {
        for (int m = 0; m < n; ++m) {
          // |dx|, |dy| < 2^13 (Q4), directions Q14: the sum stays below 2^28.
          std::int32_t d = ((xs[m] - fl.mean_x_q4) * fl.dir_y_q14 -
                            (ys[m] - fl.mean_y_q4) * fl.dir_x_q14) / kOneQ14;
          if (d < 0) d = -d;
          if (d > worst_q4) worst_q4 = d;
        }
      }
      // End bend (LineParams::end_bend_q4): a chain that ran on from one line onto another at a
      // small angle (a far line meeting the line along the wall) fits within the limits, but its
      // last two points lie off the line on one side, the outer one farther: the line is fitted
      // again without them (and again, while its end still bends). A fit through a shallow V
      // leaves both ends bent so: the end whose outer point lies farther off is cut (the short
      // arm beyond the turn; the first end cut its start two points at a time). A chain long
      // enough for two lines (LineParams::bend_split) is split at its corner instead, as one that
      // fits badly: both arms of a junction at a small angle are lines.
      // Fewer points than min_line_points (a chain behind a field line, or across hidden gaps):
      // LineParams::max_short_residual_q4.
      const bool fits =
          fitted &&
          fl.residual_q4 <= (n < p.min_line_points ? p.max_short_residual_q4 : p.max_residual_q4) &&
          worst_q4 <= p.max_point_offset_q4;
      int trim_end = -1;
      if (fits) {
        if (!keep(fl)) continue;
        if (p.end_bend_q4 > 0 && n >= min_points + 2) {
          const auto dist = [&](int m) {
            return ((xs[m] - fl.mean_x_q4) * fl.dir_y_q14 -
                    (ys[m] - fl.mean_y_q4) * fl.dir_x_q14) /
                   kOneQ14;
          };
          std::int32_t trim_off = 0;
          for (int end = 0; end < 2; ++end) {
            const int outer = end == 0 ? 0 : n - 1, inner = end == 0 ? 1 : n - 2;
            const std::int32_t d_out = dist(outer), d_in = dist(inner);
            const std::int32_t off = d_out < 0 ? -d_out : d_out;
            if (((d_out > p.end_bend_q4 && d_in > 0 && d_out > d_in) ||
                 (d_out < -p.end_bend_q4 && d_in < 0 && d_out < d_in)) &&
                (trim_end < 0 || off > trim_off)) {
              trim_end = end;
              trim_off = off;
            }
          }
        }
      }
      // The member farthest from the chord between the chain's ends: its corner, if it has one.
      // Q4 coordinates below 2^13: the cross products stay below 2^28.
      const auto corner = [&] {
        const std::int32_t ax = xs[0], ay = ys[0];
        const std::int32_t bx = xs[n - 1] - ax, by = ys[n - 1] - ay;
        int split = -1;
        std::int32_t far = -1;
        for (int m = 1; m < n - 1; ++m) {
          std::int32_t cr = (xs[m] - ax) * by - (ys[m] - ay) * bx;
          if (cr < 0) cr = -cr;
          if (cr > far) {
            far = cr;
            split = m;
          }
        }
        return split;
      };
      // The corner point is dropped from both parts: it may lie on either line (or between them,
      // blurred), and on the wrong one it stretches that line past the corner. A part that would
      // be too short without it keeps it (LineParams::keep_short_corner): it must then fit within
      // the limits with it.
      const auto short_before = [&](int split) {
        return p.keep_short_corner && split < min_points && split + 1 >= min_points;
      };
      const auto short_after = [&](int split) {
        return p.keep_short_corner && n - 1 - split < min_points && n - split >= min_points;
      };
      // The parts of a split at the corner: both long enough to be fitted.
      const auto parts_long_enough = [&](int at) {
        return at - (short_before(at) ? 0 : 1) + 1 >= min_points &&
               n - (at + (short_after(at) ? 0 : 1)) >= min_points;
      };
      int split = -1;
      if (trim_end >= 0 && p.bend_split && n >= 2 * min_points - 1) {
        const int at = corner();
        if (at > 0 && parts_long_enough(at)) split = at;
      }
      if (fits && trim_end < 0 && p.corner_residual_q4 > 0 &&
          fl.residual_q4 >= p.corner_residual_q4 && n >= 2 * min_points - 1) {
        // A straight chain's residual is its points' rounding to half pixels; one that turns a
        // corner too shallow for the limits (a far T seen at a grazing angle: its bar and stem
        // 10-15 degrees apart in the image) leaves more. Split at the corner when both parts fit
        // with at most two thirds of the residual each and turn by corner_min_sin_q14 or more
        // (LineParams::corner_residual_q4).
        const int at = corner();
        FieldLine a{}, b{};
        if (at > 0) {
          const int a_last = at - (short_before(at) ? 0 : 1);
          const int b_first = at + (short_after(at) ? 0 : 1);
          if (parts_long_enough(at) && fit_line(xs, ys, a_last + 1, &a) &&
              fit_line(xs + b_first, ys + b_first, n - b_first, &b) &&
              3 * a.residual_q4 <= 2 * fl.residual_q4 && 3 * b.residual_q4 <= 2 * fl.residual_q4) {
            // Q14 directions: the cross product (Q28) is the sine of the turn, below 2^29.
            std::int32_t turn = a.dir_x_q14 * b.dir_y_q14 - a.dir_y_q14 * b.dir_x_q14;
            if (turn < 0) turn = -turn;
            if (turn >= p.corner_min_sin_q14 * kOneQ14) split = at;
          }
        }
      }
      if (!fits || split >= 0) {
        if (!fitted || n < 2 * min_points - 1) continue;
        if (split < 0) split = corner();
        if (split < 0) continue;
        if (depth + 2 > kMaxSplitRanges) {
          out.lines_truncated = true;
          continue;
        }
        // The later part is pushed first so that lines come out in scan order.
        stack[depth++] =
            Range{static_cast<std::int16_t>(r.first + split + (short_after(split) ? 0 : 1)), r.last};
        stack[depth++] =
            Range{r.first, static_cast<std::int16_t>(r.first + split - (short_before(split) ? 0 : 1))};
        continue;
      }
      if (trim_end >= 0) {
        if (depth + 1 > kMaxSplitRanges) {
          out.lines_truncated = true;
          continue;
        }
        stack[depth++] = trim_end == 0 ? Range{static_cast<std::int16_t>(r.first + 2), r.last}
                                       : Range{r.first, static_cast<std::int16_t>(r.last - 2)};
        continue;
      }
      // Points on three scan lines span two scan spacings along the line, unless they are copies
      // of one cut chord and its rounding (neighbouring scan lines that start in the same cut run
      // of a line along them): a fitted line shorter than one spacing is no line. Q4 coordinates
      // below 2^13: the squares stay below 2^27.
      {
        const std::int32_t lx = fl.x1_q4 - fl.x0_q4, ly = fl.y1_q4 - fl.y0_q4;
        const std::int32_t min_q4 = p.scan_spacing_px * 16;
        if (lx * lx + ly * ly < min_q4 * min_q4) continue;
      }
      if (out.line_count >= kMaxLines) {
        out.lines_truncated = true;
        continue;
      }
      fl.type = c.type;
      fl.on_ground = pixel_to_ground(cam, fl.x0_q4, fl.y0_q4, p.max_ground_range_mm,
                                     &fl.ground_x0_mm, &fl.ground_y0_mm) &&
                     pixel_to_ground(cam, fl.x1_q4, fl.y1_q4, p.max_ground_range_mm,
                                     &fl.ground_x1_mm, &fl.ground_y1_mm);
      if (!fl.on_ground) fl.ground_x0_mm = fl.ground_y0_mm = fl.ground_x1_mm = fl.ground_y1_mm = 0;
      out.lines[out.line_count++] = fl;
    }
  }
}

}  // namespace

LineStatus detect_lines(const LabelImage& img, const CameraFrame& cam, const Horizon& hz,
                        const LineParams& p, LineResult& out) {
  return detect_lines(img, nullptr, cam, hz, p, out);
}

LineStatus detect_lines(const LabelImage& img, const YCbCrFrame* yuv, const CameraFrame& cam,
                        const Horizon& hz, const LineParams& p, LineResult& out) {
  out.edge_count = 0;
  out.scan_lines = 0;
  out.line_count = 0;
  out.intersection_count = 0;
  out.chains_truncated = false;
  out.lines_truncated = false;
  out.edges_truncated = false;
  if (p.scan_spacing_px < kMinScanSpacingPx || p.scan_spacing_px > kMaxScanSpacingPx || p.min_green_px < 1 || p.max_line_width_px < 1 ||
      p.min_border_white_px < 1 || p.min_line_points < 2 || p.max_scan_gap < 1 ||
      p.min_line_points > kMaxScanLines || p.max_edges_per_scan < 1 ||
      p.max_edges_per_scan > kMaxEdgesPerScan || p.max_edges_after_behind < 1 ||
      p.max_edges_after_behind > kMaxEdgesPerScan || p.line_width_mm < 1 || p.line_width_mm > kMaxLineWidthMm ||
      p.min_line_white_px < 0 ||
      p.min_line_contrast_y < 1 || p.min_line_contrast_y > 255 || p.min_line_contrast_pct < 0 ||
      p.min_line_contrast_pct > 1000 || p.max_point_offset_q4 < 0 || p.end_bend_q4 < 0 ||
      p.wall_dip_px < 0 || p.wall_dip_px > kMaxWallDipPx || p.corner_residual_q4 < 0 ||
      p.corner_min_sin_q14 < 0 || p.corner_min_sin_q14 > kOneQ14 ||
      p.max_short_residual_q4 < 0 || p.cross_beyond_border_q4 < 0 ||
      p.cross_beyond_border_q4 > kMaxCrossBeyondBorderQ4 ||
      p.intersection_margin_px < 0 ||
      p.intersection_margin_px > kMaxIntersectionReachPx || p.intersection_reach_px < 0 ||
      p.intersection_reach_px > kMaxIntersectionReachPx || p.intersection_on_px < 0 ||
      p.intersection_on_px > p.intersection_reach_px || p.further_scan_every < 1 ||
      p.min_intersection_points < 0 ||
      p.further_scan_every > kMaxScanLines || p.line_width_factor < 1 ||
      p.line_width_factor > kMaxLineWidthFactor || p.min_ground_intersection_angle_urad < 0 ||
      p.min_ground_intersection_angle_urad > kHalfPiMicroRad || p.further_reach_px < 0 ||
      p.further_reach_px > kMaxIntersectionReachPx ||
      p.min_cross_line_points < 2 || p.min_cross_line_points > kMaxScanLines ||
      p.min_behind_line_points < 2 || p.min_behind_line_points > kMaxScanLines ||
      p.chain_start_slope < 0 || p.chain_start_slope > kMaxChainStartSlope ||
      (p.cross_scan_spacing_px != 0 && (p.cross_scan_spacing_px < kMinScanSpacingPx ||
                                        p.cross_scan_spacing_px > kMaxScanSpacingPx)))
    return LineStatus::kBadParams;
  const std::int32_t w = img.width, h = img.height;
  if (w < 1 || h < 1 || w > kMaxWidth || h > kMaxHeight) return LineStatus::kBadFrame;
  if (yuv != nullptr && (yuv->y == nullptr || yuv->width != w || yuv->height != h ||
                         yuv->row_stride < w))
    return LineStatus::kBadFrame;
  if (!p.enabled) return LineStatus::kOk;  // no field in this world: nothing to look for
  const std::uint8_t* const luma = yuv != nullptr ? yuv->y : nullptr;
  const std::int32_t stride = yuv != nullptr ? yuv->row_stride : 0;
  // Tag bytes (the first kTagPixels of the last row) are no luminance.
  const std::int32_t tag_end = yuv != nullptr && yuv->tag_row ? hal::openr::kTagPixels : 0;
  const RayPlane rays = ray_plane(cam, w, h, p);
  const CarpetTest carpet{&img, luma, stride, p.min_green_px, p.min_line_contrast_y * 16,
                          p.min_line_contrast_pct, tag_end};
  // See the horizon cut below: 2 x (0.5 px + 0.5 px x the horizon's slope), Q4, plus a pixel.
  const std::int32_t slope_q4 =
      hz.valid ? (hz.v_at_right_q4 > hz.v_at_left_q4 ? hz.v_at_right_q4 - hz.v_at_left_q4
                                                     : hz.v_at_left_q4 - hz.v_at_right_q4) / w
               : 0;
  const std::int32_t horizon_margin_q4 = 32 + slope_q4;
  // Heights above the horizon (height_above_horizon_q4) of the scan lines' ends and of every edge
  // point: pixels of the image, so the 32-bit form (camera_geometry.h) in the common case.
  const HorizonHeight hh = horizon_height(hz, w);
  const auto above_q4 = [&hz, &hh, w](std::int32_t u_q4, std::int32_t v_q4) {
    constexpr auto kMax = static_cast<std::uint32_t>(kHorizonFastMaxQ4);
    return hh.fast && static_cast<std::uint32_t>(u_q4) <= kMax &&
                   static_cast<std::uint32_t>(v_q4) <= kMax
               ? horizon_height_fast_q4(hh, u_q4, v_q4)
               : height_above_horizon_q4(hz, w, u_q4, v_q4);
  };
  // Scan direction: up in the world (perpendicular to the horizon); offsets along the horizon.
  const std::int32_t ux = hz.up_x_q14, uy = hz.up_y_q14;
  const std::int32_t hx = -uy, hy = ux;  // along the horizon
  const std::int32_t aux = ux < 0 ? -ux : ux, auy = uy < 0 ? -uy : uy;
  if (aux == 0 && auy == 0) return LineStatus::kBadParams;
  // One step moves exactly one pixel along the major axis of the up vector and a fraction (Q16,
  // at most one pixel) along the other, so no pixel is visited twice and none is skipped.
  const bool major_y = auy >= aux;
  const std::int32_t step_x_q16 =
      major_y ? static_cast<std::int32_t>(div_round(static_cast<std::int64_t>(ux) * 65536, auy))
              : (ux < 0 ? -65536 : 65536);
  const std::int32_t step_y_q16 =
      major_y ? (uy < 0 ? -65536 : 65536)
              : static_cast<std::int32_t>(div_round(static_cast<std::int64_t>(uy) * 65536, aux));
  // Across the scan line, along the horizon (hx, hy) = (-uy, ux): one pixel along its major axis.
  const Across across{
      major_y ? (-uy < 0 ? -65536 : 65536)
              : static_cast<std::int32_t>(div_round(static_cast<std::int64_t>(-uy) * 65536, aux)),
      major_y ? static_cast<std::int32_t>(div_round(static_cast<std::int64_t>(ux) * 65536, auy))
              : (ux < 0 ? -65536 : 65536)};
  const std::int32_t limit_x_q16 = w * 65536 - 1;
  const std::int32_t limit_y_q16 = h * 65536 - 1;
  // Half the diagonal, rounded up, bounds the offsets of scan lines that can meet the image.
  const std::int32_t half =
      static_cast<std::int32_t>(isqrt64(static_cast<std::uint64_t>(w * w + h * h))) / 2 + 2;
  std::int32_t scan = 0;
  // Pixels from the end of its first run to the start of the field line it found behind it, on
  // the scan line before (LineParams::further_after_behind); -1: none found there.
  std::int32_t behind_before = -1;
  // Per scan line, the field-line edge at which it stopped accepting edges (-1: it did not stop
  // at one): see gaps_hidden_by_nearer.
  std::int16_t stopped_at[kMaxScanLines];
  for (std::int32_t s = -half; s <= half && scan < kMaxScanLines; s += p.scan_spacing_px, ++scan) {
    stopped_at[scan] = -1;
    // The scan line's point nearest the image centre (Q16, |.| < 2^25), moved along the scan
    // line to the centre of a pixel on its major axis (a move of at most half a pixel: the
    // product below stays under 2^29).
    const std::int32_t px_q16 = w * 32768 + s * hx * 4;
    const std::int32_t py_q16 = h * 32768 + s * hy * 4;
    std::int32_t x0_q16, y0_q16;
    if (major_y) {
      y0_q16 = floor_div(py_q16, 65536) * 65536 + 32768;
      x0_q16 = px_q16 + div_round32((y0_q16 - py_q16) * ux, uy);
    } else {
      x0_q16 = floor_div(px_q16, 65536) * 65536 + 32768;
      y0_q16 = py_q16 + div_round32((x0_q16 - px_q16) * uy, ux);
    }
    // Steps k (positions p0 + k * step) inside the image: the scan line clipped analytically.
    std::int32_t k_lo = -2 * half, k_hi = 2 * half;
    clip_steps(x0_q16, step_x_q16, limit_x_q16, &k_lo, &k_hi);
    clip_steps(y0_q16, step_y_q16, limit_y_q16, &k_lo, &k_hi);
    if (k_lo > k_hi) continue;
    // From here on every position is inside the image: below 2^24 in Q16.
    const std::int32_t total = k_hi - k_lo + 1;
    std::int32_t fx = x0_q16 + k_lo * step_x_q16, fy = y0_q16 + k_lo * step_y_q16;
    // Edges above the horizon are dropped, so the search for one ends where the scan line passes
    // the horizon (the run of an edge found below it may go on beyond). The height above the
    // horizon is linear along the scan line; the pixel centres stray from the line by half a
    // pixel in x and y, so the cut is made horizon_margin_q4 (twice that error) beyond the crossing and
    // the exact test per edge below decides.
    std::int32_t stop_left = 0;  // the search ends with this many pixels left
    if (hz.valid && total > 1) {
      const std::int32_t h0_q4 = above_q4(fx >> 12, fy >> 12);
      const std::int32_t h1_q4 =
          above_q4((fx + (total - 1) * step_x_q16) >> 12, (fy + (total - 1) * step_y_q16) >> 12);
      if (h1_q4 > h0_q4) {
        // |h| <= 10^6 (clamped), total <= 2^9: the product stays below 2^31. Steps up to count
        // (rounded up) are at most the margin above the horizon.
        const std::int32_t need_q4 = horizon_margin_q4 - h0_q4;
        const std::int32_t count =
            need_q4 < 0 ? 0 : need_q4 * (total - 1) / (h1_q4 - h0_q4) + 1;
        if (count < total) stop_left = total - count;
      }
    }
    Walk wk{fx, fy, step_x_q16, step_y_q16, total};
    std::int32_t accepted = 0;    // edges this scan line has accepted
    // Past the first edge only every further_scan_every-th scan line goes on (the lines behind the
    // nearest are farther, so the wider spacing still crosses them often enough), and with
    // further_after_behind the scan line after one that found a field line there.
    const bool scheduled = scan % p.further_scan_every == 0;
    const bool follows = !scheduled && behind_before >= 0 && p.further_after_behind;
    const std::int32_t edges_here =
        !follows ? (scheduled ? p.max_edges_per_scan : 1)
        : p.max_edges_after_behind > p.max_edges_per_scan ? p.max_edges_after_behind
                                                          : p.max_edges_per_scan;
    // Such a scan line looks for that line's continuation: as far as the line lay on the scan
    // line before, plus the slope a chain may take from one scan line to the next.
    const std::int32_t reach_here =
        follows && (p.further_reach_px == 0 ||
                    behind_before + kFollowReachMarginPx < p.further_reach_px)
            ? behind_before + kFollowReachMarginPx
            : p.further_reach_px;
    behind_before = -1;
    std::int32_t first_end = 0;  // pixels left at the end of the scan line's first run
    // Past a field line the search for the next edge ends reach_here beyond it (or at the horizon
    // cut, whichever comes first).
    std::int32_t search_stop = stop_left;
    const auto further_from_here = [&] {
      first_end = wk.left;
      if (reach_here > 0)
        search_stop = wk.left - reach_here > stop_left ? wk.left - reach_here : stop_left;
    };
    // Filter: edges of interest lie on the floor, below the horizon. false: no room left.
    const auto push_edge = [&](std::int32_t ex, std::int32_t ey, LineType type) {
      if (hz.valid && above_q4(ex, ey) > 0) return true;
      if (out.edge_count >= kMaxEdgePoints) {
        out.edges_truncated = true;
        return false;
      }
      EdgePoint& e = out.edges[out.edge_count++];
      e.x_q4 = ex;
      e.y_q4 = ey;
      e.scan = static_cast<std::int16_t>(scan);
      e.type = type;
      e.origin = accepted > 0 ? EdgeOrigin::kBehind : EdgeOrigin::kNearest;
      return true;
    };
    {
      std::int32_t cut_x_q4, cut_y_q4;
      Walk after;
      bool along = false;
      if (cut_line_at_start(img, rays, across, wk, p, &cut_x_q4, &cut_y_q4, &after, &along)) {
        const std::int32_t stored = out.edge_count;
        if (!push_edge(cut_x_q4, cut_y_q4, LineType::kFieldLine)) continue;
        if (along && out.edge_count > stored) out.edges[stored].origin = EdgeOrigin::kCutAlong;
        if (++accepted >= edges_here) {
          if (out.edge_count > stored) stopped_at[scan] = static_cast<std::int16_t>(stored);
          continue;
        }
        wk = after;
        further_from_here();
      }
    }
    ScanRun r;
    while (scan_run(carpet, wk, search_stop, r)) {
      const std::int32_t x = wk.fx >> 16, y = wk.fy >> 16;
      // The pixel before the run along the scan line (the run's first pixel at the image edge).
      const std::int32_t below_x = wk.left == total ? x : (wk.fx - wk.step_x) >> 16;
      const std::int32_t below_y = wk.left == total ? y : (wk.fy - wk.step_y) >> 16;
      const std::int32_t run_start = wk.left;
      wk = r.at;
      const std::int32_t white = r.white, bright = r.bright, run = r.pixels;
      const std::int32_t last_x = r.last_x, last_y = r.last_y;
      const std::uint8_t beyond = r.beyond;
      LineType type;
      RunFloor floor;
      int width = 0;
      bool at_wall = false;
      if (beyond == kGreen && run <= p.max_line_width_px && bright >= p.min_line_white_px &&
          ((width = run_has_line_width(cam, rays, x, y, last_x, last_y, below_x, below_y, p,
                                       &floor)) == 1 ||
           (width < 0 && crossing_has_line_width(img, luma, stride, r.green_y_q4, rays,
                                                 across, x, y, last_x, last_y, floor, p)))) {
        type = LineType::kFieldLine;
      } else if (p.wall_dip_px > 0 && luma != nullptr && run > 2 &&
                 line_at_wall_dip(carpet, cam, rays, x, y, below_x, below_y, p, r, &floor)) {
        // The line's run ends before the dip (r's last pixel moved there); the wall beyond it
        // ends the scan line (as the border would), so no walk goes on from here.
        type = LineType::kFieldLine;
        at_wall = true;
      } else if (white >= p.min_border_white_px) {
        // White with no green beyond, or far wider on the floor than a painted line (the base of
        // a wall seen with the floor behind or the carpet beyond its top): the border.
        type = LineType::kBorder;
      } else {
        // No edge: go on from the pixel beyond the run, which starts a new stretch of carpet.
        continue;
      }
      // A field line's edge point is the middle of its run (the painted line's centre, which a
      // blurred far line's first pixel can miss by several pixels); a border's is where the
      // floor ends.
      const bool mid = type == LineType::kFieldLine;
      // r's last pixel: the run's, or the line's before a wall dip.
      const std::int32_t ex = mid ? (x + (at_wall ? r.last_x : last_x)) * 8 + 8 : x * 16 + 8;
      const std::int32_t ey = mid ? (y + (at_wall ? r.last_y : last_y)) * 8 + 8 : y * 16 + 8;
      const std::int32_t stored = out.edge_count;
      if (!push_edge(ex, ey, type)) break;
      if (accepted > 0 && type == LineType::kFieldLine && out.edge_count > stored &&
          behind_before < 0)
        behind_before = first_end - run_start;
      // The paper's rule (III-B, max_edges_per_scan 1): the first edge ends the scan line. With
      // more, a field line lets the scan go on from the carpet beyond it (the walk stands on its
      // first pixel, so the next run needs min_green_px of carpet first); the border ends it.
      if (type == LineType::kBorder || at_wall) break;
      if (++accepted >= edges_here) {
        if (out.edge_count > stored) stopped_at[scan] = static_cast<std::int16_t>(stored);
        break;
      }
      further_from_here();
    }
  }
  out.scan_lines = static_cast<std::uint8_t>(scan);

  // Chain edge points of neighbouring scan lines that continue a straight line, and fit them.
  Chains ch;
  chain_edges(out, 0, out.edge_count, ux, uy, p.scan_spacing_px, p, ch);
  fit_chains(ch, cam, p, out, stopped_at, ux, uy, nullptr);

  // Cross scans (LineParams::cross_scan_spacing_px): along the horizon, offset along the scan
  // direction up, each clipped to the image as the scan lines up are; labels only.
  if (p.cross_scan_spacing_px > 0) {
    const std::int32_t first_cross = out.edge_count;
    const std::int32_t up_lines = out.line_count;
    const CarpetTest labels{&img, nullptr, 0, p.min_green_px, 0, 0, 0};
    std::int32_t cross = 0;
    bool full = false;
    for (std::int32_t s = -half; s <= half && cross < kMaxScanLines && !full;
         s += p.cross_scan_spacing_px, ++cross) {
      const std::int32_t px_q16 = w * 32768 + s * ux * 4;
      const std::int32_t py_q16 = h * 32768 + s * uy * 4;
      // Moved along the cross scan to a pixel centre on its major axis (x when the scan lines up
      // are y-major): at most half a pixel, so the products stay below 2^29.
      std::int32_t x0_q16, y0_q16;
      if (major_y) {
        x0_q16 = floor_div(px_q16, 65536) * 65536 + 32768;
        y0_q16 = py_q16 + div_round32((x0_q16 - px_q16) * hy, hx);
      } else {
        y0_q16 = floor_div(py_q16, 65536) * 65536 + 32768;
        x0_q16 = px_q16 + div_round32((y0_q16 - py_q16) * hx, hy);
      }
      std::int32_t k_lo = -2 * half, k_hi = 2 * half;
      clip_steps(x0_q16, across.step_x, limit_x_q16, &k_lo, &k_hi);
      clip_steps(y0_q16, across.step_y, limit_y_q16, &k_lo, &k_hi);
      if (k_lo > k_hi) continue;
      const std::int32_t total = k_hi - k_lo + 1;
      const std::int32_t fx = x0_q16 + k_lo * across.step_x, fy = y0_q16 + k_lo * across.step_y;
      // Parallel to the horizon: a cross scan whose two ends lie above it has no floor.
      if (hz.valid && above_q4(fx >> 12, fy >> 12) > horizon_margin_q4 &&
          above_q4((fx + (total - 1) * across.step_x) >> 12,
                   (fy + (total - 1) * across.step_y) >> 12) > horizon_margin_q4)
        continue;
      Walk wk{fx, fy, across.step_x, across.step_y, total};
      std::int32_t accepted = 0;
      ScanRun r;
      const bool row_walk = across.step_x == 65536 || across.step_x == -65536;
      while (accepted < kMaxEdgesPerCrossScan &&
             (row_walk ? cross_run(labels, wk, r) : scan_run(labels, wk, 0, r))) {
        // The search needs carpet before a run, so the pixel before it is inside the image.
        const std::int32_t x = wk.fx >> 16, y = wk.fy >> 16;
        const std::int32_t before_x = (wk.fx - wk.step_x) >> 16;
        const std::int32_t before_y = (wk.fy - wk.step_y) >> 16;
        wk = r.at;
        RunFloor floor;
        if (r.beyond != kGreen || r.pixels > p.max_line_width_px ||
            r.white < p.min_line_white_px ||
            run_has_line_width(cam, rays, x, y, r.last_x, r.last_y, before_x, before_y, p,
                               &floor) != 1)
          continue;
        const std::int32_t ex = (x + r.last_x) * 8 + 8, ey = (y + r.last_y) * 8 + 8;
        if (hz.valid && above_q4(ex, ey) > 0) continue;
        // Beyond the floor's edge (LineParams::cross_beyond_border_q4): a wall's or a beacon's
        // edge, not paint on the floor.
        if (p.cross_beyond_border_q4 > 0 &&
            beyond_border(out, up_lines, ex, ey, ux, uy, p.cross_beyond_border_q4))
          continue;
        // Steep here: through the run's middle the paint reaches along the scan direction up at
        // least as far as the run is long (less one pixel), as it does where a line at 45 degrees
        // or more is crossed; a shallower line crossed at a glancing angle is only its width thick
        // that way. Each half walked at most the run's length.
        {
          const std::int32_t mx = (x + r.last_x) * 32768 + 32768;
          const std::int32_t my = (y + r.last_y) * 32768 + 32768;
          std::int32_t ax, ay, bx, by;
          walk_across(img, nullptr, 0, 0, p, mx, my, step_x_q16, step_y_q16, r.pixels, &ax,
                      &ay);
          walk_across(img, nullptr, 0, 0, p, mx, my, -step_x_q16, -step_y_q16, r.pixels, &bx,
                      &by);
          const std::int32_t extent = (major_y ? (ay > by ? ay - by : by - ay)
                                               : (ax > bx ? ax - bx : bx - ax)) + 1;
          if (extent < r.pixels - 1) continue;
        }
        if (out.edge_count >= kMaxEdgePoints) {
          out.edges_truncated = true;
          full = true;
          break;
        }
        EdgePoint& e = out.edges[out.edge_count++];
        e.x_q4 = ex;
        e.y_q4 = ey;
        e.scan = static_cast<std::int16_t>(cross);
        e.type = LineType::kFieldLine;
        e.origin = EdgeOrigin::kCross;
        ++accepted;
      }
    }
    chain_edges(out, first_cross, out.edge_count, hx, hy, p.cross_scan_spacing_px, p, ch);
    // Cross scans lie further apart than the scans up, and a steep line spans few rows.
    LineParams pc = p;
    pc.min_line_points = p.min_cross_line_points;
    const CrossKeep cross_filter{ux, uy, hx, hy, up_lines};
    fit_chains(ch, cam, pc, out, nullptr, ux, uy, &cross_filter);
  }

  // Intersections of pairs at a large enough angle, inside the image plus a margin.
  const std::int32_t min_sin = sin_q14(p.min_intersection_angle_urad);
  const std::int64_t ground_sin_q14 = sin_q14(p.min_ground_intersection_angle_urad);
  const std::int64_t min_ground_sin2_q14 = ground_sin_q14 * ground_sin_q14 / kOneQ14;
  const std::int32_t margin_q4 = p.intersection_margin_px * 16;
  const std::int32_t reach_q4 = p.intersection_reach_px * 16;
  const std::int32_t on_q4 = p.intersection_on_px * 16;
  for (int a = 0; a < out.line_count; ++a)
    for (int b = a + 1; b < out.line_count; ++b) {
      const FieldLine& la = out.lines[a];
      const FieldLine& lb = out.lines[b];
      // Short pieces (chords of the centre circle, a few scan lines of a line behind another)
      // give their direction too loosely to cross them.
      if (la.points < p.min_intersection_points || lb.points < p.min_intersection_points) continue;
      // cross = sin of the angle between them (Q14).
      const std::int64_t cross = (static_cast<std::int64_t>(la.dir_x_q14) * lb.dir_y_q14 -
                                  static_cast<std::int64_t>(la.dir_y_q14) * lb.dir_x_q14) /
                                 kOneQ14;
      if ((cross < 0 ? -cross : cross) < min_sin) continue;
      // On the floor the field's lines meet at right angles; chords of the centre circle (a
      // circle's arc is fitted as a chain of straight pieces) meet at the small angle the arc
      // turns by between them, though in the image perspective can open that angle widely.
      if (la.on_ground && lb.on_ground && !ground_angle_at_least(la, lb, min_ground_sin2_q14))
        continue;
      // Solve ma + s da = mb + t db for s: s = ((mb - ma) x db) / (da x db).
      const std::int64_t rx = lb.mean_x_q4 - la.mean_x_q4, ry = lb.mean_y_q4 - la.mean_y_q4;
      const std::int64_t num = rx * lb.dir_y_q14 - ry * lb.dir_x_q14;  // Q4 * Q14
      if (cross == 0) continue;
      const std::int64_t s_q4 = div_round(num, cross);  // Q4 px along la
      const std::int64_t ix = la.mean_x_q4 + div_round(s_q4 * la.dir_x_q14, kOneQ14);
      const std::int64_t iy = la.mean_y_q4 + div_round(s_q4 * la.dir_y_q14, kOneQ14);
      if (ix < -margin_q4 || iy < -margin_q4 || ix > w * 16 + margin_q4 || iy > h * 16 + margin_q4)
        continue;
      // Position: the crossing lies on both fitted segments or within the margin of their ends; two
      // short pieces extrapolated far beyond their points cross anywhere.
      // And it lies on (or next to) at least one of them: a T's bar runs through the junction
      // and an L's two lines both end at it, while two chords of the centre circle from
      // different parts of the arc cross beyond both their ends.
      if (!near_segment(la, ix, iy, reach_q4) || !near_segment(lb, ix, iy, reach_q4)) continue;
      if (!near_segment(la, ix, iy, on_q4) && !near_segment(lb, ix, iy, on_q4)) continue;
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
