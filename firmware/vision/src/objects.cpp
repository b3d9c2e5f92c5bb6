#include "firmware/vision/objects.h"

#include "firmware/vision/vision_math.h"

namespace aibo::vision {

namespace {

constexpr std::uint16_t kFull = 32768;  // conformity / probability 1.0, Q15
// An open upper bound for ratio_conf (Q8): any ratio above the lower one conforms.
constexpr std::uint32_t kNoUpperQ8 = 0xffffffffu;

// The object colours, each with its bin of candidate regions.
enum Bin : int { kBinOrange = 0, kBinPink, kBinYellow, kBinBlue, kBinRed, kBinDark, kBins };
// Label index -> bin (-1: not an object colour). Label order: colour_label.h.
constexpr std::int8_t kBinOfLabel[kLabelCount] = {-1,        kBinPink, kBinYellow, kBinBlue, kBinOrange,
                                                  kBinRed,   kBinDark, -1,         -1};
static_assert(kBinOfLabel[label_index(Label::kPink)] == kBinPink, "label order");
static_assert(kBinOfLabel[label_index(Label::kOrange)] == kBinOrange, "label order");
static_assert(kBinOfLabel[label_index(Label::kDarkBlue)] == kBinDark, "label order");

// Farther than any field's diagonal (the paper's 4 m x 6 m field, corridors): a ray that meets the
// floor or an object's height only beyond this is taken as not meeting it.
constexpr std::int32_t kMaxRangeMm = 20000;
// A point of known height fixes the distance only when it lies far enough above or below the
// camera: a 1-pixel error moves the estimate by d^2 / (f * dz); below 30 mm that exceeds 60 %
// at 2 m.
constexpr std::int32_t kMinHeightDifferenceMm = 30;

struct Candidates {
  std::uint16_t idx[kMaxCandidatesPerColour];
  bool beacon_band[kMaxCandidatesPerColour];  // used by a beacon, or stacked with pink
  int n;
};

struct Box {
  std::int32_t x0, y0, x1, y1;  // inclusive
  std::int32_t w() const { return x1 - x0 + 1; }
  std::int32_t h() const { return y1 - y0 + 1; }
};
Box box_of(const Region& r) { return Box{r.x_min, r.y_min, r.x_max, r.y_max}; }

// Edges whose extent the image does not show: cut by the border or hidden behind an occluder.
struct Open {
  bool left, top, right, bottom;
  bool any() const { return left || top || right || bottom; }
  bool sides() const { return left || right; }
};
// Within kExtentTolerancePx of the border: the blur can leave the last row or column unlabelled.
Open cut_by_border(const Box& b, std::int32_t w, std::int32_t h) {
  const std::int32_t t = kExtentTolerancePx;
  return Open{b.x0 <= t, b.y0 <= t, b.x1 >= w - 1 - t, b.y1 >= h - 1 - t};
}

bool overlap_x(const Box& a, const Box& b) { return a.x0 <= b.x1 && b.x0 <= a.x1; }
bool overlap_y(const Box& a, const Box& b) { return a.y0 <= b.y1 && b.y0 <= a.y1; }
std::int32_t intersection_area(const Box& a, const Box& b) {
  const std::int32_t w = std::min(a.x1, b.x1) - std::max(a.x0, b.x0) + 1;
  const std::int32_t h = std::min(a.y1, b.y1) - std::max(a.y0, b.y0) + 1;
  return w > 0 && h > 0 ? w * h : 0;
}

// Keeps the kMaxCandidatesPerColour largest regions (ties: lower index first).
void insert(const RegionList& rl, Candidates& c, std::uint16_t i) {
  const std::uint16_t px = rl.regions[i].pixels;
  int pos = c.n;
  while (pos > 0 && rl.regions[c.idx[pos - 1]].pixels < px) --pos;
  if (pos >= kMaxCandidatesPerColour) return;
  const int last = c.n < kMaxCandidatesPerColour ? c.n : kMaxCandidatesPerColour - 1;
  for (int k = last; k > pos; --k) c.idx[k] = c.idx[k - 1];
  c.idx[pos] = i;
  if (c.n < kMaxCandidatesPerColour) ++c.n;
}

// The one pass over the regions: each object-colour region of at least its colour's minimum size
// goes into its bin.
void bin_regions(const RegionList& rl, const ObjectParams& p, Candidates (&bins)[kBins]) {
  const std::uint16_t min_px[kBins] = {p.min_ball_pixels,        p.min_beacon_part_pixels,
                                       p.min_beacon_part_pixels, p.min_beacon_part_pixels,
                                       p.min_robot_pixels,       p.min_robot_pixels};
  for (Candidates& c : bins) {
    c.n = 0;
    for (bool& b : c.beacon_band) b = false;
  }
  const std::uint32_t n = rl.count < kMaxRegions ? rl.count : static_cast<std::uint32_t>(kMaxRegions);
  for (std::uint32_t i = 0; i < n; ++i) {
    const Region& r = rl.regions[i];
    if (r.label >= kLabelCount) continue;
    const int b = kBinOfLabel[r.label];
    if (b < 0 || r.pixels < min_px[b]) continue;
    insert(rl, bins[b], static_cast<std::uint16_t>(i));
  }
}

std::uint16_t mul_p(std::uint32_t a, std::uint32_t b) {
  return static_cast<std::uint16_t>((a * b + 16384u) >> 15);
}

// Conformity of the ratio num / den of two measured extents to the expected range [lo, hi] (Q8),
// each extent uncertain by tol (same unit as num and den).
std::uint16_t ratio_conf(std::int32_t num, std::int32_t den, std::int32_t tol, std::uint32_t lo_q8,
                         std::uint32_t hi_q8) {
  if (den <= 0) return 0;
  const std::int64_t n_lo = num > tol ? num - tol : 0;
  const std::int64_t n_hi = static_cast<std::int64_t>(num < 0 ? 0 : num) + tol;
  const std::int64_t d_lo = den > tol ? den - tol : 1;
  const std::int64_t d_hi = static_cast<std::int64_t>(den) + tol;
  const std::int64_t r_lo = n_lo * 256 / d_hi, r_hi = n_hi * 256 / d_lo;
  const auto u32 = [](std::int64_t v) {
    return static_cast<std::uint32_t>(v > 0x7fffffff ? 0x7fffffff : v);
  };
  if (r_hi < lo_q8) return conformity_q15(u32(r_hi), lo_q8);
  if (r_lo > hi_q8) return conformity_q15(u32(r_lo), hi_q8);
  return kFull;
}

// Two extents that should be equal (beacon band widths), each uncertain by kExtentTolerancePx.
std::uint16_t equal_conf(std::int32_t a, std::int32_t b) {
  const std::int32_t lo = std::min(a, b) + kExtentTolerancePx;
  const std::int32_t hi = std::max(a, b) - kExtentTolerancePx;
  if (lo >= hi) return kFull;
  return conformity_q15(static_cast<std::uint32_t>(lo), static_cast<std::uint32_t>(hi));
}

// Density of pixels in a box whose extents are measured kExtentTolerancePx too large at most;
// conforms fully at or above the expected value.
std::uint16_t density_conf(std::uint32_t pixels, const Box& b, std::uint32_t expected_q8) {
  const std::int64_t w = b.w() > kExtentTolerancePx ? b.w() - kExtentTolerancePx : 1;
  const std::int64_t h = b.h() > kExtentTolerancePx ? b.h() - kExtentTolerancePx : 1;
  const std::int64_t d = static_cast<std::int64_t>(pixels) * 256 / (w * h);
  if (d >= expected_q8) return kFull;
  return conformity_q15(static_cast<std::uint32_t>(d), expected_q8);
}

// Where the ray through pixel (u, v) meets the horizontal plane z = z_mm, ground frame mm; false
// if it does not within kMaxRangeMm, or if the plane lies too close to the camera's height.
bool ray_to_height(const CameraFrame& cam, std::int32_t u_q4, std::int32_t v_q4, std::int32_t z_mm,
                   std::int32_t* x_mm, std::int32_t* y_mm) {
  const std::int64_t dz = static_cast<std::int64_t>(z_mm) * 10 - cam.pos_dmm[2];
  if (dz < kMinHeightDifferenceMm * 10 && dz > -kMinHeightDifferenceMm * 10) return false;
  std::int32_t d[3];
  pixel_ray(cam, u_q4, v_q4, d);
  if (d[2] == 0 || (d[2] > 0) != (dz > 0)) return false;
  const std::int64_t gx = cam.pos_dmm[0] + div_round(dz * d[0], d[2]);
  const std::int64_t gy = cam.pos_dmm[1] + div_round(dz * d[1], d[2]);
  const std::int64_t lim = static_cast<std::int64_t>(kMaxRangeMm) * 10;
  if (gx > lim || gx < -lim || gy > lim || gy < -lim) return false;
  *x_mm = static_cast<std::int32_t>(div_round(gx, 10));
  *y_mm = static_cast<std::int32_t>(div_round(gy, 10));
  return true;
}

void place(VisionObject& o, std::int32_t x_mm, std::int32_t y_mm) {
  o.x_mm = x_mm;
  o.y_mm = y_mm;
  o.distance_mm = static_cast<std::int32_t>(isqrt64(static_cast<std::uint64_t>(
      static_cast<std::int64_t>(x_mm) * x_mm + static_cast<std::int64_t>(y_mm) * y_mm)));
  o.bearing_urad = atan2_urad(y_mm, x_mm);
}

// Moves a floor point `extra_mm` farther along the horizontal line from the camera through it.
void push_away(const CameraFrame& cam, std::int32_t extra_mm, std::int32_t* x_mm,
               std::int32_t* y_mm) {
  const std::int64_t dx = static_cast<std::int64_t>(*x_mm) * 10 - cam.pos_dmm[0];
  const std::int64_t dy = static_cast<std::int64_t>(*y_mm) * 10 - cam.pos_dmm[1];
  const std::int64_t len = isqrt64(static_cast<std::uint64_t>(dx * dx + dy * dy));
  if (len <= 0) return;
  *x_mm += static_cast<std::int32_t>(div_round(dx * extra_mm, len));
  *y_mm += static_cast<std::int32_t>(div_round(dy * extra_mm, len));
}

VisionObject from_box(ObjectType t, std::uint16_t p, std::uint16_t r0, std::uint16_t r1,
                      const Box& b, std::uint32_t cx_q4, std::uint32_t cy_q4) {
  VisionObject o{};
  o.type = t;
  o.probability_q15 = p;
  o.region[0] = r0;
  o.region[1] = r1;
  o.x_min = static_cast<std::uint8_t>(b.x0);
  o.y_min = static_cast<std::uint8_t>(b.y0);
  o.x_max = static_cast<std::uint8_t>(b.x1);
  o.y_max = static_cast<std::uint8_t>(b.y1);
  o.centroid_x_q4 = static_cast<std::uint16_t>(cx_q4);
  o.centroid_y_q4 = static_cast<std::uint16_t>(cy_q4);
  return o;
}

// Conformity of where the horizon crosses an object standing on the floor: at the fraction
// camera height / height_mm of its image height from the bottom. An open top means the object
// reaches higher than seen (the true fraction is at most the observed one), an open bottom that it
// reaches lower (at least the observed one).
// The horizon itself is known to within horizon_tol_q4 (the pose's error), the extents to within
// kExtentTolerancePx.
std::uint16_t horizon_split_conf(const CameraFrame& cam, const Horizon& hz, std::int32_t width,
                                 const Box& b, const Open& open, std::int32_t u_q4,
                                 std::int32_t height_mm, std::int32_t horizon_tol_q4) {
  if (!hz.valid || (open.top && open.bottom) || height_mm <= 0 || cam.pos_dmm[2] <= 0) return kFull;
  const std::int32_t below_q4 = -height_above_horizon_q4(hz, width, u_q4, b.y1 * 16 + 8);
  const std::int32_t total_q4 = b.h() * 16;
  const std::int64_t expect = div_round(static_cast<std::int64_t>(cam.pos_dmm[2]) * 256,
                                        static_cast<std::int64_t>(height_mm) * 10);
  const std::uint32_t e = static_cast<std::uint32_t>(expect < 1 ? 1 : expect > 65535 ? 65535 : expect);
  // ratio_conf widens both extents by one tolerance; the share below by the horizon's as well.
  const std::int32_t tol = kExtentTolerancePx * 16;
  const std::int32_t lo = below_q4 - horizon_tol_q4, hi = below_q4 + horizon_tol_q4;
  auto conf = [&](std::uint32_t lo_q8, std::uint32_t hi_q8) {
    return std::max(ratio_conf(lo, total_q4, tol, lo_q8, hi_q8),
                    ratio_conf(hi, total_q4, tol, lo_q8, hi_q8));
  };
  if (open.top) return conf(e, 0xffffffffu);
  if (open.bottom) return conf(0, e);
  // Expected inside [lo, hi]: conforms fully.
  if (static_cast<std::int64_t>(lo) * 256 <= static_cast<std::int64_t>(e) * total_q4 &&
      static_cast<std::int64_t>(hi) * 256 >= static_cast<std::int64_t>(e) * total_q4)
    return kFull;
  return conf(e, e);
}

// A beacon band's pole: white half a band height and a band height below the band, in two of
// three columns across it. A goal's bottom is carpet there: the 25 mm lines in front of a goal
// are a few pixels high, and the two rows see the floor 0.6 and 0.43 times the goal's distance
// away, which no single line covers.
bool on_white_pole(const LabelImage& labels, const Box& b, std::int32_t width,
                   std::int32_t height) {
  if (labels.width != width || labels.height != height || width > kMaxWidth || height > kMaxHeight)
    return false;
  const std::int32_t rows[2] = {b.y1 + std::max<std::int32_t>(2, b.h() / 2), b.y1 + b.h()};
  const std::int32_t cols[3] = {b.x0 + b.w() / 4, (b.x0 + b.x1) / 2, b.x1 - b.w() / 4};
  int white = 0, seen = 0;
  for (std::int32_t x : cols) {
    bool all = true, any = false;
    for (std::int32_t y : rows) {
      if (y >= height) continue;
      any = true;
      all = all && labels.px[y][x] == label_index(Label::kWhite);
    }
    if (!any) continue;
    ++seen;
    white += all ? 1 : 0;
  }
  return seen == 3 && white >= 2;
}

// The narrowest a goal can look, mm across its line of sight, from a camera distance_mm away on
// the field: seen from its axis it shows its width; from sin t = offset / distance to the side
// its width foreshortened plus its depth, width cos t + depth sin t, which is concave in t, so no
// view in between is narrower than the two ends; within offset_mm of it, any angle up to the side
// view's bare depth.
std::int64_t narrowest_goal_view_mm(const ObjectParams& p, std::int64_t distance_mm) {
  const std::int64_t width = p.goal_width_mm, depth = p.goal_depth_mm;
  const std::int64_t offset = p.goal_view_offset_mm > 0 ? p.goal_view_offset_mm : 0;
  if (distance_mm <= offset) return std::min(width, depth);
  const std::int64_t sin_q14 = offset * kOneQ14 / distance_mm;  // < kOneQ14
  const std::int64_t cos_q14 =
      isqrt64(static_cast<std::uint64_t>(static_cast<std::int64_t>(kOneQ14) * kOneQ14 - sin_q14 * sin_q14));
  return std::min(width, (width * cos_q14 + depth * sin_q14) >> 14);
}

// The roll from the horizon: cos c and |sin| s, Q14, and c^2 - s^2, Q28. A rolled object's
// bounding box W x H has the object's own extents w = (W c - H s) / (c^2 - s^2) and
// h = (H c - W s) / (c^2 - s^2). Not usable beyond 30 degrees (c^2 - s^2 < 1/2 amplifies the pixel
// errors of the box's edges more than twice), nor from anything but a unit vector
// (compute_horizon's).
struct Roll {
  bool usable;
  std::int64_t c, s, det_q28;
};
Roll roll_of(const Horizon& hz) {
  Roll r{false, -static_cast<std::int64_t>(hz.up_y_q14),
         hz.up_x_q14 < 0 ? -static_cast<std::int64_t>(hz.up_x_q14) : hz.up_x_q14, 0};
  if (!hz.valid || r.c <= 0 || r.c > 2 * kOneQ14 || r.s > 2 * kOneQ14) return r;
  r.det_q28 = r.c * r.c - r.s * r.s;
  r.usable = r.det_q28 * 2 >= static_cast<std::int64_t>(kOneQ14) * kOneQ14;
  return r;
}

// A box of goal colour with all four edges seen that is narrower than a goal can look from the
// field: its width in units of its height (known, goal_height_mm) against the narrowest view at the
// nearest distance its height allows. Each of the box's edges may be a pixel off (blur, mixed
// pixels: two per extent here, where a wrong "no" loses a goal). Not judged for an unusable roll
// or size.
bool narrower_than_any_goal_view(const CameraFrame& cam, const Horizon& hz, const Box& b,
                                 const ObjectParams& p) {
  if (p.goal_height_mm <= 0 || p.goal_width_mm <= 0 || p.goal_depth_mm <= 0 ||
      cam.model.fy_q4 <= 0)
    return false;
  const Roll r = roll_of(hz);
  if (!r.usable) return false;
  const std::int64_t c = r.c, s = r.s, det_q28 = r.det_q28;
  const std::int64_t t = 2 * kExtentTolerancePx;
  const std::int64_t bw = b.w(), bh = b.h();
  const auto pos = [](std::int64_t v) { return v > 0 ? v : 0; };
  // Extents times (c^2 - s^2), Q14 px: the widest width, the lowest and the highest height.
  const std::int64_t w_hi = (bw + t) * c - pos(bh - t) * s;
  const std::int64_t h_lo = (bh - t) * c - (bw + t) * s;
  const std::int64_t h_hi = (bh + t) * c - pos(bw - t) * s;
  if (h_lo <= 0 || h_hi <= 0) return false;
  if (w_hi <= 0) return true;
  // Nearest distance: f * height / h at the highest h (Q4 px). An object a angle off the optical
  // axis looks 1 / cos^2 a taller and 1 / cos a wider than f / distance: this is at most its
  // distance, and its width in units of its height at most cos a too small: 6 % at 20 degrees,
  // less than the two pixels' slack of a goal up to 33 px high (farther than 1.9 m; nearer, the
  // narrowest view is the side's anyway).
  const std::int64_t h_hi_q4 = div_round(h_hi * 16 * kOneQ14, det_q28);
  if (h_hi_q4 <= 0) return false;
  const std::int64_t d_lo_mm = static_cast<std::int64_t>(cam.model.fy_q4) * p.goal_height_mm / h_hi_q4;
  // Widest width in mm = w_hi * height / h_lo, against the narrowest view.
  return w_hi * p.goal_height_mm < narrowest_goal_view_mm(p, d_lo_mm) * h_lo;
}

// An extent of size_mm at depth_mm in the image, Q4 px: f size / depth, at most 2^20 (far more
// than any image, which keeps products of two below 2^40; a larger one only judges more mildly).
std::int64_t least_extent_q4(std::int32_t f_q4, std::int64_t size_mm, std::int64_t depth_mm) {
  if (f_q4 <= 0 || size_mm <= 0 || depth_mm <= 0) return 0;
  return std::min<std::int64_t>(static_cast<std::int64_t>(f_q4) * size_mm / depth_mm,
                                std::int64_t{1} << 20);
}

// The farthest a goal can be whose top edge is the box's top: a goal's top lies at
// goal_height_mm, so the pixel ray through the top edge meets that height at the goal's distance.
// The ray through the top edge is moved by two pixels (blur), the horizon's tolerance (the pose's
// error) and the roll across half the box (the top edge at the centre column lies lower than the
// box's top by up to that), each way; the farther of the two is the bound (the distance changes
// monotonically between them). A ray that then misses the height, or meets it beyond kMaxRangeMm,
// leaves the distance unbounded: false. far_mm is the floor distance, depth_mm a bound on the
// depth from the camera (the floor distance plus the height difference), which sizes the goal
// in the image at its smallest.
bool farthest_goal_under_top(const CameraFrame& cam, const Roll& r, const Box& b,
                             std::int32_t u_q4, const ObjectParams& p, std::int64_t* far_mm,
                             std::int64_t* depth_mm) {
  if (!r.usable || p.goal_height_mm <= 0) return false;
  // Q4 px: blur, the horizon's tolerance, the roll over half the box (s / c <= 1 here).
  const std::int64_t slack_q4 = 2 * kExtentTolerancePx * 16 + p.horizon_margin_q4 +
                                div_round(static_cast<std::int64_t>(b.w()) * 8 * r.s, r.c);
  const std::int64_t top_q4 = static_cast<std::int64_t>(b.y0) * 16 - 8;
  std::int64_t far = 0;
  for (const std::int64_t v : {top_q4 - slack_q4, top_q4 + slack_q4}) {
    std::int32_t x = 0, y = 0;
    if (v < -(std::int64_t{1} << 24) || v > (std::int64_t{1} << 24) ||  // far outside the image
        !ray_to_height(cam, u_q4, static_cast<std::int32_t>(v), p.goal_height_mm, &x, &y))
      return false;
    far = std::max<std::int64_t>(far, static_cast<std::int64_t>(isqrt64(static_cast<std::uint64_t>(
        static_cast<std::int64_t>(x) * x + static_cast<std::int64_t>(y) * y))));
  }
  const std::int64_t dz_dmm = static_cast<std::int64_t>(p.goal_height_mm) * 10 - cam.pos_dmm[2];
  *far_mm = far;
  *depth_mm = far + (dz_dmm < 0 ? -dz_dmm : dz_dmm) / 10 + 1;
  return true;
}

// A box of goal colour seen whole across, with its top in view and its bottom hidden or cut by the
// border, that is narrower than a goal can look from as far as its top allows: at that distance
// the goal is at least its narrowest view wide (at its largest depth). The box's own width with
// the roll as in narrower_than_any_goal_view, from the seen height (a taller object looks
// narrower there). A beacon's band over a pole the border or a robot cuts: its top lies 80 mm
// above a goal's, which puts the goal far nearer, and it is 100 mm wide.
bool narrower_than_goal_below_its_top(const CameraFrame& cam, const Roll& r, const Box& b,
                                      std::int64_t far_mm, std::int64_t depth_mm,
                                      const ObjectParams& p) {
  if (p.goal_width_mm <= 0 || p.goal_depth_mm <= 0 || cam.model.fx_q4 <= 0 || !r.usable)
    return false;
  const std::int64_t t = 2 * kExtentTolerancePx;
  const std::int64_t bh = b.h();
  const std::int64_t w_hi = (b.w() + t) * r.c - (bh > t ? bh - t : 0) * r.s;
  if (w_hi <= 0) return true;
  // w_hi / det px (w_hi Q14 px times c, det Q28) against the goal's least width there:
  // below 2^24 * 2^18 and 2^20 * 2^30.
  const std::int64_t least_q4 = least_extent_q4(cam.model.fx_q4, narrowest_goal_view_mm(p, far_mm),
                                                depth_mm);
  return w_hi * kOneQ14 * 16 < least_q4 * r.det_q28;
}

// Too little of a goal in view to tell it from another object of its colour: its box, top edge
// seen, covers less than goal_min_seen_q8 of the least a goal can cover as far as its top allows
// (its narrowest view by its height at its largest depth). A beacon's band whose partner a robot
// hides, in a corner of the image, is a goal's top corner with the rest out of view or behind
// the robot, and a goal's corner is what it would be least often.
bool too_little_of_a_goal_in_view(const CameraFrame& cam, const Box& b, std::int64_t far_mm,
                                  std::int64_t depth_mm, const ObjectParams& p) {
  if (p.goal_width_mm <= 0 || p.goal_depth_mm <= 0 || cam.model.fx_q4 <= 0 ||
      cam.model.fy_q4 <= 0 || depth_mm <= 0)
    return false;
  // Q8 share: the box's area (below 2^16) times 2^16 against the share times both extents.
  const std::int64_t area = static_cast<std::int64_t>(b.w()) * b.h();
  const std::int64_t w_q4 =
      least_extent_q4(cam.model.fx_q4, narrowest_goal_view_mm(p, far_mm), depth_mm);
  const std::int64_t h_q4 = least_extent_q4(cam.model.fy_q4, p.goal_height_mm, depth_mm);
  const std::int64_t share_q8 = std::min<std::uint16_t>(p.goal_min_seen_q8, 256);
  return area * 256 * 256 < share_q8 * w_q4 * h_q4;
}

// A ball is one colour: the square inscribed in its disc (its box's middle, rounded inwards to at
// least a pixel from the edges) shows none of a robot's colours. Orange among red there is a
// robot's red that the light made partly orange, split between the two labels. A box cut by the
// border is a part of the disc whose middle need not lie on the ball: not judged.
bool robot_colour_in_core(const LabelImage& labels, const Box& b, std::int32_t width,
                          std::int32_t height) {
  if (labels.width != width || labels.height != height || width > kMaxWidth ||
      height > kMaxHeight || b.x0 < 0 || b.y0 < 0 || b.x1 >= width || b.y1 >= height)
    return false;
  const std::int32_t mx = (3 * b.w() + 19) / 20, my = (3 * b.h() + 19) / 20;  // ceil(0.15 d)
  for (std::int32_t y = b.y0 + my; y <= b.y1 - my; ++y)
    for (std::int32_t x = b.x0 + mx; x <= b.x1 - mx; ++x) {
      const std::uint8_t l = labels.px[y][x];
      if (l == label_index(Label::kRed) || l == label_index(Label::kDarkBlue)) return true;
    }
  return false;
}

}  // namespace

std::uint16_t conformity_q15(std::uint32_t observed, std::uint32_t expected) {
  if (observed == 0 || expected == 0) return 0;
  const std::uint32_t lo = observed < expected ? observed : expected;
  const std::uint32_t hi = observed < expected ? expected : observed;
  return static_cast<std::uint16_t>((static_cast<std::uint64_t>(lo) * 32768u + hi / 2u) / hi);
}

std::int32_t height_above_horizon_q4(const Horizon& h, std::int32_t width, std::int32_t u_q4,
                                     std::int32_t v_q4) {
  if (!h.valid || width <= 0) return 0;
  const std::int64_t vh =
      h.v_at_left_q4 + div_round(static_cast<std::int64_t>(h.v_at_right_q4 - h.v_at_left_q4) * u_q4,
                                 static_cast<std::int64_t>(width) * 16);
  const std::int64_t d = vh - v_q4;
  return static_cast<std::int32_t>(d > 1000000 ? 1000000 : d < -1000000 ? -1000000 : d);
}

void recognise_objects(const RegionList& rl, std::int32_t width, std::int32_t height,
                       const CameraFrame& cam, const Horizon& hz, const ObjectParams& p,
                       ObjectList& out, const LabelImage* labels) {
  out.count = 0;
  if (width <= 0 || height <= 0) return;
  // Only the types the world contains are reported (ObjectParams::types); the others are
  // recognised as before and dropped here, so the reported ones do not change.
  auto emit = [&out, &p](const VisionObject& o) {
    if ((p.types & object_type_bit(o.type)) == 0) return;
    if (out.count < kMaxObjects) out.objects[out.count++] = o;
  };
  auto above = [&](std::int32_t u_q4, std::int32_t v_q4) {
    return height_above_horizon_q4(hz, width, u_q4, v_q4);
  };
  const Roll roll = roll_of(hz);
  Candidates bins[kBins];
  bin_regions(rl, p, bins);
  const std::int32_t tol = kExtentTolerancePx;

  // Ball: the most conforming orange candidate on the floor side of the horizon.
  {
    const Candidates& orange = bins[kBinOrange];
    VisionObject best{};
    bool have = false;
    for (int k = 0; k < orange.n; ++k) {
      const Region& r = rl.regions[orange.idx[k]];
      const Box b = box_of(r);
      if (above(r.centroid_x_q4, r.centroid_y_q4) > p.horizon_margin_q4) continue;
      std::uint32_t prob = density_conf(r.pixels, b, p.ball_density_q8);
      const Open cut = cut_by_border(b, width, height);
      const bool cut_across = cut.top || cut.bottom;
      if (!cut.any()) {
        prob = mul_p(prob, ratio_conf(b.h(), b.w(), tol, p.ball_aspect_q8, p.ball_aspect_q8));
      } else if (cut.sides() != cut_across) {
        // A disc cut by the left or right edge alone is at least as tall as it is wide (its
        // visible chord is the longer extent), and one cut by the top or bottom alone at least
        // as wide as tall: a strip one pixel high along a robot's red at the image's side is no
        // ball. Cut at a corner, any aspect.
        prob = mul_p(prob, cut_across ? ratio_conf(b.w(), b.h(), tol, p.ball_aspect_q8, kNoUpperQ8)
                                      : ratio_conf(b.h(), b.w(), tol, p.ball_aspect_q8, kNoUpperQ8));
      }
      if (prob < p.min_probability_q15 || (have && prob <= best.probability_q15)) continue;
      if (labels != nullptr && !cut.any() &&
          robot_colour_in_core(*labels, b, width, height))
        continue;
      best = from_box(ObjectType::kBall, static_cast<std::uint16_t>(prob), orange.idx[k], kNoRegion,
                      b, r.centroid_x_q4, r.centroid_y_q4);
      have = true;
    }
    if (have) {
      const Box b{best.x_min, best.y_min, best.x_max, best.y_max};
      const Open cut = cut_by_border(b, width, height);
      const std::int32_t d_px = std::max(b.w(), b.h());
      // The ball's centre: its disc is d_px across; a cut side puts it d_px / 2 from the other.
      std::int32_t cu = best.centroid_x_q4, cv = best.centroid_y_q4;
      // (Pixel centres are at whole coordinates, as in the regions' centroids: edges at +-8 Q4.)
      if (cut.left != cut.right) cu = cut.left ? b.x1 * 16 + 8 - d_px * 8 : b.x0 * 16 - 8 + d_px * 8;
      if (cut.top != cut.bottom) cv = cut.top ? b.y1 * 16 + 8 - d_px * 8 : b.y0 * 16 - 8 + d_px * 8;
      std::int32_t x = 0, y = 0;
      // The centre is a ball radius above the floor, far below the camera: its ray fixes the
      // distance 2.4 times better than the 84 mm diameter does.
      if (!ray_to_height(cam, cu, cv, p.ball_diameter_mm / 2, &x, &y))
        position_from_size(cam, cu, cv, p.ball_diameter_mm, d_px * 16, &x, &y);
      place(best, x, y);
      emit(best);
    }
  }

  // Nearer objects that can hide part of a beacon, a goal or a robot: robots and the ball.
  auto for_each_occluder = [&](auto&& f) {
    for (int bin : {kBinRed, kBinDark, kBinOrange})
      for (int k = 0; k < bins[bin].n; ++k) f(rl.regions[bins[bin].idx[k]]);
  };
  // An occluder across at least half of the box's width, touching its bottom (top) edge and
  // reaching past it, hides that edge.
  auto covers_half = [](const Box& o, const Box& b) {
    return (std::min(o.x1, b.x1) - std::max(o.x0, b.x0) + 1) * 2 >= b.w();
  };
  auto hidden_below = [&](const Box& b) {
    bool hidden = false;
    for_each_occluder([&](const Region& o) {
      const Box bo = box_of(o);
      hidden = hidden || (covers_half(bo, b) && bo.y0 <= b.y1 + 1 && bo.y1 > b.y1);
    });
    return hidden;
  };
  auto hidden_above = [&](const Box& b) {
    bool hidden = false;
    for_each_occluder([&](const Region& o) {
      const Box bo = box_of(o);
      hidden = hidden || (covers_half(bo, b) && bo.y1 >= b.y0 - 1 && bo.y0 < b.y0);
    });
    return hidden;
  };

  // Beacons: a region of the top colour directly above one of the bottom colour.
  struct BeaconKind {
    ObjectType type;
    int top, bottom;
  };
  const BeaconKind kinds[4] = {{ObjectType::kBeaconPinkOverYellow, kBinPink, kBinYellow},
                               {ObjectType::kBeaconYellowOverPink, kBinYellow, kBinPink},
                               {ObjectType::kBeaconPinkOverBlue, kBinPink, kBinBlue},
                               {ObjectType::kBeaconBlueOverPink, kBinBlue, kBinPink}};
  for (const BeaconKind& kind : kinds) {
    VisionObject best{};
    bool have = false;
    int best_a = 0, best_b = 0;
    Candidates& top = bins[kind.top];
    Candidates& bottom = bins[kind.bottom];
    for (int a = 0; a < top.n; ++a)
      for (int b = 0; b < bottom.n; ++b) {
        const Region& t = rl.regions[top.idx[a]];
        const Region& u = rl.regions[bottom.idx[b]];
        const Box bt = box_of(t), bu = box_of(u);
        const std::int32_t w_max = std::max(bt.w(), bu.w());
        // Stacked: the top part ends where the bottom part starts, within a third of the top
        // part's height (which also covers the slope of the boundary under a camera roll: a
        // rolled band is taller by as much as the boundary slopes), plus the boundary's curvature
        // (a circle of the cylinder seen from above or below: an ellipse up to 1/8 of the width
        // high for views within 14 degrees of the horizontal), which matters for a band cut short
        // by the image's border.
        const std::int32_t gap = bu.y0 - bt.y1 - 1;
        const std::int32_t gap_tol = std::max<std::int32_t>(3, bt.h() / 3) + w_max / 8;
        if (gap > gap_tol || gap < -gap_tol) continue;
        const std::int32_t ox0 = std::max(bt.x0, bu.x0), ox1 = std::min(bt.x1, bu.x1);
        if ((ox1 - ox0 + 1) * 2 < std::min(bt.w(), bu.w())) continue;
        const Box bb{std::min(bt.x0, bu.x0), bt.y0, std::max(bt.x1, bu.x1), std::max(bt.y1, bu.y1)};
        // Pink is only on beacons: the other part is a beacon band, whatever the conformity.
        Candidates& other = kind.top == kBinPink ? bottom : top;
        const Box& bo = kind.top == kBinPink ? bu : bt;
        const Box& bp = kind.top == kBinPink ? bt : bu;
        if (bo.w() <= 2 * bp.w() + 2) other.beacon_band[kind.top == kBinPink ? b : a] = true;
        const std::uint32_t cx = (static_cast<std::uint32_t>(t.centroid_x_q4) * t.pixels +
                                  static_cast<std::uint32_t>(u.centroid_x_q4) * u.pixels) /
                                 (static_cast<std::uint32_t>(t.pixels) + u.pixels);
        const std::uint32_t cy = static_cast<std::uint32_t>(bb.y0 + bb.y1) * 8u;
        if (above(static_cast<std::int32_t>(cx), bb.y0 * 16) < -p.horizon_margin_q4) continue;
        const Open ct = cut_by_border(bt, width, height), cu = cut_by_border(bu, width, height);
        std::uint32_t prob = kFull;
        // Band widths: a band cut by the border can only look narrower than it is (a rolled
        // band's width is cut by the top or bottom border too); not judged when both are cut.
        if (!ct.any() || !cu.any()) {
          std::int32_t wt = bt.w(), wu = bu.w();
          if (ct.any() && wt < wu) wt = wu;
          if (cu.any() && wu < wt) wu = wt;
          prob = equal_conf(wt, wu);
        }
        prob = mul_p(prob, std::min(density_conf(t.pixels, bt, p.beacon_density_q8),
                                    density_conf(u.pixels, bu, p.beacon_density_q8)));
        if (!cut_by_border(bb, width, height).any())
          prob = mul_p(prob, ratio_conf(bb.h(), bb.w(), tol, p.beacon_aspect_q8, p.beacon_aspect_q8));
        if (prob < p.min_probability_q15 || (have && prob <= best.probability_q15)) continue;
        best = from_box(kind.type, static_cast<std::uint16_t>(prob), top.idx[a], bottom.idx[b], bb,
                        cx, cy);
        best_a = a;
        best_b = b;
        have = true;
      }
    if (have) {
      const Region& t = rl.regions[best.region[0]];
      const Region& u = rl.regions[best.region[1]];
      const Box bt = box_of(t), bu = box_of(u);
      const Open ot = cut_by_border(bt, width, height), ou = cut_by_border(bu, width, height);
      const bool top_cut = ot.top || hidden_above(bt), bottom_cut = ou.bottom || hidden_below(bu);
      std::int32_t x = 0, y = 0;
      // From the height of both bands, or of the one band the border or an occluder leaves
      // whole, or with both cut from the width (the cylinder's diameter) of the wider band.
      if (top_cut != bottom_cut) {
        const Region& whole = top_cut ? u : t;
        position_from_size(cam, whole.centroid_x_q4, whole.centroid_y_q4, p.beacon_height_mm / 2,
                           box_of(whole).h() * 16, &x, &y);
      } else if (top_cut && !ot.sides() && !ou.sides()) {
        position_from_size(cam, best.centroid_x_q4, best.centroid_y_q4, p.beacon_diameter_mm,
                           std::max(bt.w(), bu.w()) * 16, &x, &y);
      } else {
        position_from_size(cam, best.centroid_x_q4, best.centroid_y_q4, p.beacon_height_mm,
                           (best.y_max - best.y_min + 1) * 16, &x, &y);
      }
      place(best, x, y);
      emit(best);
      top.beacon_band[best_a] = true;
      bottom.beacon_band[best_b] = true;
    }
  }

  // Goals: the largest yellow / blue region that is no beacon band, with its pieces on the other
  // side of an occluder, standing on the floor.
  const struct {
    ObjectType type;
    int bin;
  } goals[2] = {{ObjectType::kGoalYellow, kBinYellow}, {ObjectType::kGoalBlue, kBinBlue}};
  for (const auto& g : goals) {
    const Candidates& c = bins[g.bin];
    for (int k = 0; k < c.n; ++k) {
      const std::uint16_t ri = c.idx[k];
      const Region& seed = rl.regions[ri];
      // min_goal_pixels counts the goal's pieces together (below): a goal behind a robot may
      // show only small pieces on either side of it.
      if (c.beacon_band[k]) continue;
      Box b = box_of(seed);
      std::uint32_t pixels = seed.pixels;
      std::uint64_t sum_cx = static_cast<std::uint64_t>(seed.centroid_x_q4) * seed.pixels;
      // Pieces: same colour, overlapping the goal's rows, with the columns between them inside an
      // occluder that overlaps both.
      for (int m = 0; m < c.n; ++m) {
        if (m == k || c.beacon_band[m]) continue;
        const Region& q = rl.regions[c.idx[m]];
        const Box bq = box_of(q);
        const std::int32_t oy = std::min(b.y1, bq.y1) - std::max(b.y0, bq.y0) + 1;
        if (oy * 2 < std::min(b.h(), bq.h())) continue;
        const std::int32_t g0 = bq.x0 > b.x1 ? b.x1 + 1 : bq.x1 + 1;
        const std::int32_t g1 = bq.x0 > b.x1 ? bq.x0 - 1 : b.x0 - 1;
        if (overlap_x(b, bq)) continue;  // side by side only
        bool bridged = false;
        for_each_occluder([&](const Region& o) {
          const Box bo = box_of(o);
          if (bo.x0 <= g0 && bo.x1 >= g1 && overlap_y(bo, b) && overlap_y(bo, bq)) bridged = true;
        });
        if (!bridged) continue;
        b = Box{std::min(b.x0, bq.x0), std::min(b.y0, bq.y0), std::max(b.x1, bq.x1),
                std::max(b.y1, bq.y1)};
        pixels += q.pixels;
        sum_cx += static_cast<std::uint64_t>(q.centroid_x_q4) * q.pixels;
      }
      if (pixels < p.min_goal_pixels) continue;
      // Occluders: their share of the box counts as goal, and the edges they reach are open.
      Open open = cut_by_border(b, width, height);
      std::uint32_t hidden = 0;
      for_each_occluder([&](const Region& o) {
        const Box bo = box_of(o);
        const std::int32_t area = intersection_area(b, bo);
        if (area == 0) return;
        const std::int64_t share = static_cast<std::int64_t>(o.pixels) * area /
                                   (static_cast<std::int64_t>(bo.w()) * bo.h());
        hidden += static_cast<std::uint32_t>(std::min<std::int64_t>(share, area));
        open.left = open.left || bo.x0 <= b.x0;
        open.right = open.right || bo.x1 >= b.x1;
        open.top = open.top || bo.y0 <= b.y0;
        open.bottom = open.bottom || bo.y1 >= b.y1;
      });
      // An occluder just beside a side edge on the goal's rows hides what lies beyond it: the
      // goal's region ends where the occluder's begins, up to a mixed pixel on either side.
      for_each_occluder([&](const Region& o) {
        const Box bo = box_of(o);
        if (!overlap_y(bo, b)) return;
        open.left = open.left || (bo.x0 < b.x0 && bo.x1 >= b.x0 - 1 - 2 * kExtentTolerancePx);
        open.right = open.right || (bo.x1 > b.x1 && bo.x0 <= b.x1 + 1 + 2 * kExtentTolerancePx);
      });
      const std::uint32_t cx = static_cast<std::uint32_t>(sum_cx / pixels);
      if (!open.bottom && above(static_cast<std::int32_t>(cx), b.y1 * 16) > p.horizon_margin_q4)
        continue;
      if (!open.bottom && labels != nullptr && on_white_pole(*labels, b, width, height)) continue;
      if (!open.any() && narrower_than_any_goal_view(cam, hz, b, p)) continue;
      std::int64_t far_mm = 0, depth_mm = 0;
      if (!open.top && open.any() &&
          farthest_goal_under_top(cam, roll, b, static_cast<std::int32_t>(cx), p, &far_mm,
                                  &depth_mm) &&
          ((open.bottom && !open.sides() &&
            narrower_than_goal_below_its_top(cam, roll, b, far_mm, depth_mm, p)) ||
           too_little_of_a_goal_in_view(cam, b, far_mm, depth_mm, p)))
        continue;
      const std::uint32_t area = static_cast<std::uint32_t>(b.w() * b.h());
      std::uint32_t prob = density_conf(std::min(pixels + hidden, area), b, p.goal_density_q8);
      if (!open.any())
        prob = mul_p(prob, ratio_conf(b.h(), b.w(), tol, p.goal_aspect_min_q8, p.goal_aspect_max_q8));
      prob = mul_p(prob, horizon_split_conf(cam, hz, width, b, open, static_cast<std::int32_t>(cx),
                                            p.goal_height_mm, p.horizon_margin_q4));
      if (prob < p.min_probability_q15) continue;
      const std::uint32_t cy = static_cast<std::uint32_t>(b.y0 + b.y1) * 8u;
      VisionObject o = from_box(g.type, static_cast<std::uint16_t>(prob), ri, kNoRegion, b, cx, cy);
      // A goal stands on the floor: the floor point under its bottom and its height give the
      // distance with about the same error per pixel (d^2 / (f * 244 mm) and d^2 / (f * 320 mm));
      // with both in view, their mean. With the bottom hidden, where the top edge's ray meets the
      // goal's height.
      std::int32_t x = 0, y = 0, xs = 0, ys = 0;
      const bool floor_ok =
          !open.bottom && pixel_to_ground(cam, static_cast<std::int32_t>(cx), b.y1 * 16 + 8,
                                          kMaxRangeMm, &x, &y);
      if (floor_ok && !open.top) {
        position_from_size(cam, static_cast<std::int32_t>(cx), static_cast<std::int32_t>(cy),
                           p.goal_height_mm, b.h() * 16, &xs, &ys);
        x = (x + xs) / 2;
        y = (y + ys) / 2;
      } else if (!floor_ok) {
        if (open.top || !ray_to_height(cam, static_cast<std::int32_t>(cx), b.y0 * 16 - 8,
                                       p.goal_height_mm, &x, &y))
          position_from_size(cam, static_cast<std::int32_t>(cx), static_cast<std::int32_t>(cy),
                             p.goal_height_mm, b.h() * 16, &x, &y);
      }
      place(o, x, y);
      emit(o);
      break;
    }
  }

  // Robots: uniform patches standing on the floor, placed beyond the floor point under the patch.
  const struct {
    ObjectType type;
    int bin;
  } robots[2] = {{ObjectType::kRobotRed, kBinRed}, {ObjectType::kRobotDarkBlue, kBinDark}};
  for (const auto& rb : robots) {
    const Candidates& c = bins[rb.bin];
    int n = 0;
    Box accepted[kMaxRobotsPerColour];
    for (int k = 0; k < c.n && n < kMaxRobotsPerColour; ++k) {
      const Region& r = rl.regions[c.idx[k]];
      const Box b = box_of(r);
      const Open cut = cut_by_border(b, width, height);
      // A piece mostly inside a larger robot of its colour (a leg, a patch the blur cut off) is
      // part of that robot.
      bool part = false;
      for (int m = 0; m < n; ++m) part = part || intersection_area(b, accepted[m]) * 2 >= b.w() * b.h();
      if (part) continue;
      // Its feet are on the floor, below the horizon; its head may reach above (280 mm).
      if (!cut.bottom && above(r.centroid_x_q4, b.y1 * 16) > p.horizon_margin_q4) continue;
      std::uint32_t prob = density_conf(r.pixels, b, p.robot_density_q8);
      // No taller than a robot: at least camera height / robot height of it below the horizon.
      if (!cut.top && !cut.bottom && hz.valid && cam.pos_dmm[2] > 0 && p.robot_height_mm > 0) {
        const std::int64_t e = div_round(static_cast<std::int64_t>(cam.pos_dmm[2]) * 256,
                                         static_cast<std::int64_t>(p.robot_height_mm) * 10);
        const std::int32_t below_q4 = -above(r.centroid_x_q4, b.y1 * 16 + 8) + p.horizon_margin_q4;
        prob = mul_p(prob, ratio_conf(below_q4, b.h() * 16, tol * 16,
                                      static_cast<std::uint32_t>(e < 1 ? 1 : e), 0xffffffffu));
      }
      if (prob < p.min_probability_q15) continue;
      VisionObject o = from_box(rb.type, static_cast<std::uint16_t>(prob), c.idx[k], kNoRegion, b,
                                r.centroid_x_q4, r.centroid_y_q4);
      std::int32_t x = 0, y = 0;
      if (!cut.bottom && pixel_to_ground(cam, r.centroid_x_q4, b.y1 * 16 + 8, kMaxRangeMm, &x, &y)) {
        push_away(cam, p.robot_centre_behind_mm, &x, &y);
      } else if (cut.top || !ray_to_height(cam, r.centroid_x_q4, b.y0 * 16 - 8, p.robot_height_mm,
                                           &x, &y)) {
        // Feet and head out of view: nearer than the floor point under the image's bottom row.
        if (!pixel_to_ground(cam, r.centroid_x_q4, b.y1 * 16 + 8, kMaxRangeMm, &x, &y))
          position_from_size(cam, r.centroid_x_q4, r.centroid_y_q4, p.robot_height_mm,
                             b.h() * 16, &x, &y);
      }
      place(o, x, y);
      emit(o);
      accepted[n++] = b;
    }
  }
}

}  // namespace aibo::vision
