#include "firmware/vision/objects.h"

#include "firmware/vision/vision_math.h"

namespace aibo::vision {

namespace {

struct Candidates {
  std::uint16_t idx[kMaxCandidatesPerColour];
  int n;
};

// The largest regions of each label with at least min_pixels (ties: lower index first).
void collect(const RegionList& rl, Label label, std::uint16_t min_pixels, Candidates& c) {
  c.n = 0;
  for (std::uint32_t i = 0; i < rl.count; ++i) {
    const Region& r = rl.regions[i];
    if (r.label != label_index(label) || r.pixels < min_pixels) continue;
    int pos = c.n;
    while (pos > 0 && rl.regions[c.idx[pos - 1]].pixels < r.pixels) --pos;
    if (pos >= kMaxCandidatesPerColour) continue;
    const int last = c.n < kMaxCandidatesPerColour ? c.n : kMaxCandidatesPerColour - 1;
    for (int k = last; k > pos; --k) c.idx[k] = c.idx[k - 1];
    c.idx[pos] = static_cast<std::uint16_t>(i);
    if (c.n < kMaxCandidatesPerColour) ++c.n;
  }
}

std::uint32_t width_of(const Region& r) {
  return static_cast<std::uint32_t>(r.x_max - r.x_min) + 1u;
}
std::uint32_t height_of(const Region& r) {
  return static_cast<std::uint32_t>(r.y_max - r.y_min) + 1u;
}

bool touches_border(std::int32_t x0, std::int32_t y0, std::int32_t x1, std::int32_t y1,
                    std::int32_t w, std::int32_t h) {
  return x0 <= 0 || y0 <= 0 || x1 >= w - 1 || y1 >= h - 1;
}

std::uint16_t mul_p(std::uint32_t a, std::uint32_t b) {
  return static_cast<std::uint16_t>((a * b + 16384u) >> 15);
}

// Density conforms fully at or above the expected value.
std::uint16_t density_conf(std::uint32_t observed_q8, std::uint32_t expected_q8) {
  return observed_q8 >= expected_q8 ? 32768 : conformity_q15(observed_q8, expected_q8);
}

std::uint32_t aspect_q8(std::uint32_t h, std::uint32_t w) { return (h * 256u + w / 2u) / w; }

void place(const CameraFrame& cam, VisionObject& o, std::int32_t x_mm, std::int32_t y_mm) {
  o.x_mm = x_mm;
  o.y_mm = y_mm;
  o.distance_mm = static_cast<std::int32_t>(isqrt64(static_cast<std::uint64_t>(
      static_cast<std::int64_t>(x_mm) * x_mm + static_cast<std::int64_t>(y_mm) * y_mm)));
  o.bearing_urad = atan2_urad(y_mm, x_mm);
  (void)cam;
}

VisionObject from_box(ObjectType t, std::uint16_t p, std::uint16_t r0, std::uint16_t r1,
                      std::int32_t x0, std::int32_t y0, std::int32_t x1, std::int32_t y1,
                      std::uint32_t cx_q4, std::uint32_t cy_q4) {
  VisionObject o{};
  o.type = t;
  o.probability_q15 = p;
  o.region[0] = r0;
  o.region[1] = r1;
  o.x_min = static_cast<std::uint8_t>(x0);
  o.y_min = static_cast<std::uint8_t>(y0);
  o.x_max = static_cast<std::uint8_t>(x1);
  o.y_max = static_cast<std::uint8_t>(y1);
  o.centroid_x_q4 = static_cast<std::uint16_t>(cx_q4);
  o.centroid_y_q4 = static_cast<std::uint16_t>(cy_q4);
  return o;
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
                       ObjectList& out) {
  out.count = 0;
  auto emit = [&out](const VisionObject& o) {
    if (out.count < kMaxObjects) out.objects[out.count++] = o;
  };
  auto above = [&](std::int32_t u_q4, std::int32_t v_q4) {
    return height_above_horizon_q4(hz, width, u_q4, v_q4);
  };
  Candidates orange, pink, yellow, blue, red, dark;
  collect(rl, Label::kOrange, p.min_ball_pixels, orange);
  collect(rl, Label::kPink, p.min_beacon_part_pixels, pink);
  collect(rl, Label::kYellow, p.min_beacon_part_pixels, yellow);
  collect(rl, Label::kBlue, p.min_beacon_part_pixels, blue);
  collect(rl, Label::kRed, p.min_robot_pixels, red);
  collect(rl, Label::kDarkBlue, p.min_robot_pixels, dark);

  // Ball: the most conforming orange candidate on the floor side of the horizon.
  {
    VisionObject best{};
    bool have = false;
    for (int k = 0; k < orange.n; ++k) {
      const Region& r = rl.regions[orange.idx[k]];
      if (above(r.centroid_x_q4, r.centroid_y_q4) > p.horizon_margin_q4) continue;
      std::uint32_t prob = density_conf(r.density_q8, p.ball_density_q8);
      if (!touches_border(r.x_min, r.y_min, r.x_max, r.y_max, width, height))
        prob = mul_p(prob, conformity_q15(aspect_q8(height_of(r), width_of(r)), p.ball_aspect_q8));
      if (prob < p.min_probability_q15 || (have && prob <= best.probability_q15)) continue;
      best = from_box(ObjectType::kBall, static_cast<std::uint16_t>(prob), orange.idx[k], kNoRegion,
                      r.x_min, r.y_min, r.x_max, r.y_max, r.centroid_x_q4, r.centroid_y_q4);
      have = true;
    }
    if (have) {
      const std::uint32_t size_px =
          std::max(width_of(rl.regions[best.region[0]]), height_of(rl.regions[best.region[0]]));
      std::int32_t x = 0, y = 0;
      position_from_size(cam, best.centroid_x_q4, best.centroid_y_q4, p.ball_diameter_mm,
                         static_cast<std::int32_t>(size_px * 16u), &x, &y);
      place(cam, best, x, y);
      emit(best);
    }
  }

  // Beacons: a region of the top colour directly above one of the bottom colour.
  std::uint16_t used[8];
  int n_used = 0;
  struct BeaconKind {
    ObjectType type;
    const Candidates* top;
    const Candidates* bottom;
  };
  const BeaconKind kinds[4] = {{ObjectType::kBeaconPinkOverYellow, &pink, &yellow},
                               {ObjectType::kBeaconYellowOverPink, &yellow, &pink},
                               {ObjectType::kBeaconPinkOverBlue, &pink, &blue},
                               {ObjectType::kBeaconBlueOverPink, &blue, &pink}};
  for (const BeaconKind& kind : kinds) {
    VisionObject best{};
    bool have = false;
    for (int a = 0; a < kind.top->n; ++a)
      for (int b = 0; b < kind.bottom->n; ++b) {
        const Region& t = rl.regions[kind.top->idx[a]];
        const Region& u = rl.regions[kind.bottom->idx[b]];
        // Stacked: the top part ends where the bottom part starts (a small gap or overlap).
        const std::int32_t gap = static_cast<std::int32_t>(u.y_min) - t.y_max - 1;
        const std::int32_t tol =
            std::max<std::int32_t>(3, static_cast<std::int32_t>(height_of(t)) / 3);
        if (gap > tol || gap < -tol) continue;
        const std::int32_t ox0 = std::max(t.x_min, u.x_min), ox1 = std::min(t.x_max, u.x_max);
        const std::int32_t overlap = ox1 - ox0 + 1;
        if (overlap * 2 < static_cast<std::int32_t>(std::min(width_of(t), width_of(u)))) continue;
        const std::int32_t x0 = std::min(t.x_min, u.x_min), x1 = std::max(t.x_max, u.x_max);
        const std::int32_t y0 = t.y_min, y1 = std::max(t.y_max, u.y_max);
        const std::uint32_t cx = (static_cast<std::uint32_t>(t.centroid_x_q4) * t.pixels +
                                  static_cast<std::uint32_t>(u.centroid_x_q4) * u.pixels) /
                                 (static_cast<std::uint32_t>(t.pixels) + u.pixels);
        const std::uint32_t cy = static_cast<std::uint32_t>(y0 + y1 + 1) * 8u;
        if (above(static_cast<std::int32_t>(cx), y0 * 16) < -p.horizon_margin_q4) continue;
        std::uint32_t prob = conformity_q15(width_of(t), width_of(u));
        prob = mul_p(prob, density_conf(std::min(t.density_q8, u.density_q8), p.beacon_density_q8));
        if (!touches_border(x0, y0, x1, y1, width, height))
          prob = mul_p(prob, conformity_q15(aspect_q8(static_cast<std::uint32_t>(y1 - y0 + 1),
                                                      static_cast<std::uint32_t>(x1 - x0 + 1)),
                                            p.beacon_aspect_q8));
        if (prob < p.min_probability_q15 || (have && prob <= best.probability_q15)) continue;
        best = from_box(kind.type, static_cast<std::uint16_t>(prob), kind.top->idx[a],
                        kind.bottom->idx[b], x0, y0, x1, y1, cx, cy);
        have = true;
      }
    if (have) {
      std::int32_t x = 0, y = 0;
      position_from_size(cam, best.centroid_x_q4, best.centroid_y_q4, p.beacon_height_mm,
                         (best.y_max - best.y_min + 1) * 16, &x, &y);
      place(cam, best, x, y);
      emit(best);
      used[n_used++] = best.region[0];
      used[n_used++] = best.region[1];
    }
  }
  auto is_used = [&](std::uint16_t r) {
    for (int i = 0; i < n_used; ++i)
      if (used[i] == r) return true;
    return false;
  };

  // Goals: the largest yellow / blue region not part of a beacon, standing on the floor.
  const struct {
    ObjectType type;
    const Candidates* c;
  } goals[2] = {{ObjectType::kGoalYellow, &yellow}, {ObjectType::kGoalBlue, &blue}};
  for (const auto& g : goals) {
    for (int k = 0; k < g.c->n; ++k) {
      const std::uint16_t ri = g.c->idx[k];
      const Region& r = rl.regions[ri];
      if (is_used(ri) || r.pixels < p.min_goal_pixels) continue;
      if (above(r.centroid_x_q4, r.y_max * 16) > p.horizon_margin_q4) continue;
      std::uint32_t prob = density_conf(r.density_q8, p.goal_density_q8);
      if (!touches_border(r.x_min, r.y_min, r.x_max, r.y_max, width, height))
        prob = mul_p(prob, conformity_q15(aspect_q8(height_of(r), width_of(r)), p.goal_aspect_q8));
      if (prob < p.min_probability_q15) continue;
      VisionObject o = from_box(g.type, static_cast<std::uint16_t>(prob), ri, kNoRegion, r.x_min,
                                r.y_min, r.x_max, r.y_max, r.centroid_x_q4, r.centroid_y_q4);
      std::int32_t x = 0, y = 0;
      // A goal stands on the floor: when its base is in view (not cut by the image's bottom), the
      // floor point under it is far more accurate than its height, which also takes in the
      // inside and top faces seen from above.
      if (r.y_max + 1 >= height ||
          !pixel_to_ground(cam, r.centroid_x_q4, r.y_max * 16 + 8, 20000, &x, &y))
        position_from_size(cam, o.centroid_x_q4, o.centroid_y_q4, p.goal_height_mm,
                           static_cast<std::int32_t>(height_of(r) * 16u), &x, &y);
      place(cam, o, x, y);
      emit(o);
      break;
    }
  }

  // Robots: uniform patches below the horizon, placed at the floor point under the patch.
  const struct {
    ObjectType type;
    const Candidates* c;
  } robots[2] = {{ObjectType::kRobotRed, &red}, {ObjectType::kRobotDarkBlue, &dark}};
  for (const auto& rb : robots) {
    int n = 0;
    for (int k = 0; k < rb.c->n && n < kMaxRobotsPerColour; ++k) {
      const Region& r = rl.regions[rb.c->idx[k]];
      if (above(r.centroid_x_q4, r.centroid_y_q4) > p.horizon_margin_q4) continue;
      const std::uint32_t prob = density_conf(r.density_q8, p.robot_density_q8);
      if (prob < p.min_probability_q15) continue;
      VisionObject o =
          from_box(rb.type, static_cast<std::uint16_t>(prob), rb.c->idx[k], kNoRegion, r.x_min,
                   r.y_min, r.x_max, r.y_max, r.centroid_x_q4, r.centroid_y_q4);
      std::int32_t x = 0, y = 0;
      if (!pixel_to_ground(cam, r.centroid_x_q4, r.y_max * 16 + 8, 20000, &x, &y)) continue;
      place(cam, o, x, y);
      emit(o);
      ++n;
    }
  }
}

}  // namespace aibo::vision
