#include "host_sim/renderer.h"

#include <cstring>
#include <sstream>

#include "hal/openr_image_layout.h"
#include "host_sim/det_math.h"
#include "host_sim/lighting.h"

namespace aibo::sim {
namespace {

namespace openr = aibo::hal::openr;

static_assert(openr::kWidth == kImageWidth && openr::kHeight == kImageHeight,
              "the renderer writes the OPEN-R H layer");

constexpr double kEps = 1e-6;
constexpr double kFarT = 1e9;
constexpr int kTile = 16;  // screen tiles for culling: 13 x 10 tiles of 16 x 16 pixels
constexpr int kTilesX = (kImageWidth + kTile - 1) / kTile;
constexpr int kTilesY = (kImageHeight + kTile - 1) / kTile;
constexpr double kFloorCellMm = 100.0;  // floor-line lookup grid
constexpr double kLightCellMm = 50.0;   // floor light-map grid (shadow detail)
constexpr double kLightMarginMm = 500.0;
constexpr int kNoiseTableBits = 16;     // 65,536 standard normal deviates
constexpr int kGammaLutSize = 65536;    // linear 0..1 -> encoded 8.8 fixed point
constexpr int kMaxBlurTaps = 32;        // longest motion blur (pixels) rendered exactly

struct Vec3 {
  double x, y, z;
};
inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(Vec3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
inline double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

struct PrimData {
  ShapeKind shape;
  double px, py, pz, c, s, hx, hy, sz, r;
  double min[3], max[3];  // world AABB
  int object;
  const Primitive* src;
};

// The floor area one pixel covers, for anti-aliased painted lines: a pixel at ray parameter t sees
// about t*|d|/f mm across the view and that divided by cos(incidence) along it.
struct Footprint {
  double vx = 1, vy = 0;       // horizontal view direction (unit)
  double across_mm = 1, along_mm = 1, max_mm = 1;
  // Fraction of the footprint covered by a band of half-width hw at distance dist along the
  // band normal (nx, ny): a box filter of the footprint's extent along that normal.
  double coverage(double dist, double hw, double nx, double ny) const {
    const double a = nx * vx + ny * vy;
    const double b = -nx * vy + ny * vx;
    const double ext = dm::sqrt(a * a * along_mm * along_mm + b * b * across_mm * across_mm);
    const double lo = dist - ext * 0.5, hi = dist + ext * 0.5;
    if (hi <= hw) return 1.0;
    if (lo >= hw) return 0.0;
    return (hw - lo) / ext;
  }
};

struct Hit {
  double t = kFarT;
  int prim = -1;
  Vec3 n{0, 0, 1};
  double local_z = 0;  // height above the primitive's base (band lookup)
};

bool intersect(const PrimData& p, Vec3 o, Vec3 d, double tmax, Hit* hit) {
  if (p.shape == ShapeKind::kBox) {
    const double ox = o.x - p.px, oy = o.y - p.py;
    const double lo[3] = {-p.hx, -p.hy, 0.0};
    const double hi[3] = {p.hx, p.hy, p.sz};
    const double lo_o[3] = {p.c * ox + p.s * oy, -p.s * ox + p.c * oy, o.z - p.pz};
    const double ld[3] = {p.c * d.x + p.s * d.y, -p.s * d.x + p.c * d.y, d.z};
    double t0 = -kFarT, t1 = kFarT;
    int axis = -1;
    double sign = 1.0;
    for (int a = 0; a < 3; ++a) {
      if (ld[a] > -1e-12 && ld[a] < 1e-12) {
        if (lo_o[a] < lo[a] || lo_o[a] > hi[a]) return false;
        continue;
      }
      const double inv = 1.0 / ld[a];
      double ta = (lo[a] - lo_o[a]) * inv;
      double tb = (hi[a] - lo_o[a]) * inv;
      double sgn = -1.0;
      if (ta > tb) {
        const double tmp = ta;
        ta = tb;
        tb = tmp;
        sgn = 1.0;
      }
      if (ta > t0) {
        t0 = ta;
        axis = a;
        sign = sgn;
      }
      if (tb < t1) t1 = tb;
      if (t0 > t1) return false;
    }
    if (axis < 0 || t0 <= kEps || t0 >= tmax || t0 >= hit->t) return false;
    hit->t = t0;
    if (axis == 0) {
      hit->n = Vec3{sign * p.c, sign * p.s, 0.0};
    } else if (axis == 1) {
      hit->n = Vec3{-sign * p.s, sign * p.c, 0.0};
    } else {
      hit->n = Vec3{0.0, 0.0, sign};
    }
    hit->local_z = lo_o[2] + t0 * ld[2];
    return true;
  }
  if (p.shape == ShapeKind::kSphere) {
    const Vec3 oc{o.x - p.px, o.y - p.py, o.z - p.pz};
    const double a = dot(d, d);
    const double b = dot(oc, d);
    const double c = dot(oc, oc) - p.r * p.r;
    const double disc = b * b - a * c;
    if (disc < 0.0) return false;
    const double t = (-b - dm::sqrt(disc)) / a;
    if (t <= kEps || t >= tmax || t >= hit->t) return false;
    hit->t = t;
    const Vec3 q = oc + d * t;
    hit->n = q * (1.0 / p.r);
    hit->local_z = q.z + p.r;
    return true;
  }
  // Vertical cylinder: side, then the caps.
  const double ox = o.x - p.px, oy = o.y - p.py;
  const double top = p.pz + p.sz;
  bool found = false;
  const double a = d.x * d.x + d.y * d.y;
  if (a > 1e-18) {
    const double b = ox * d.x + oy * d.y;
    const double c = ox * ox + oy * oy - p.r * p.r;
    const double disc = b * b - a * c;
    if (disc >= 0.0) {
      const double t = (-b - dm::sqrt(disc)) / a;
      if (t > kEps && t < tmax && t < hit->t) {
        const double z = o.z + t * d.z;
        if (z >= p.pz && z <= top) {
          hit->t = t;
          hit->n = Vec3{(ox + t * d.x) / p.r, (oy + t * d.y) / p.r, 0.0};
          hit->local_z = z - p.pz;
          found = true;
        }
      }
    }
  }
  if (d.z < -1e-12 && o.z > top) {
    const double t = (top - o.z) / d.z;
    const double x = ox + t * d.x, y = oy + t * d.y;
    if (t > kEps && t < tmax && t < hit->t && x * x + y * y <= p.r * p.r) {
      hit->t = t;
      hit->n = Vec3{0, 0, 1};
      hit->local_z = p.sz;
      found = true;
    }
  }
  if (d.z > 1e-12 && o.z < p.pz) {
    const double t = (p.pz - o.z) / d.z;
    const double x = ox + t * d.x, y = oy + t * d.y;
    if (t > kEps && t < tmax && t < hit->t && x * x + y * y <= p.r * p.r) {
      hit->t = t;
      hit->n = Vec3{0, 0, -1};
      hit->local_z = 0.0;
      found = true;
    }
  }
  return found;
}

int band_material(const Primitive& p, double z) {
  for (const Band& b : p.bands) {
    if (z < b.z1_mm) return b.material;
  }
  return p.bands.back().material;
}

double ipow(double x, int e) {
  double r = 1.0;
  while (e > 0) {
    if (e & 1) r *= x;
    x *= x;
    e >>= 1;
  }
  return r;
}

std::uint32_t hash32(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}

std::uint64_t splitmix64(std::uint64_t* s) {
  std::uint64_t z = (*s += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

const std::vector<float>& noise_table() {
  static const std::vector<float> table = [] {
    std::vector<float> t(std::size_t{1} << kNoiseTableBits);
    std::uint64_t s = 0x5eedULL;
    for (std::size_t i = 0; i < t.size(); i += 2) {
      // Box-Muller with the deterministic log/sincos.
      const double u1 = (static_cast<double>(splitmix64(&s) >> 11) + 1.0) * (1.0 / 9007199254740993.0);
      const double u2 = static_cast<double>(splitmix64(&s) >> 11) * (1.0 / 9007199254740992.0);
      const double r = dm::sqrt(-2.0 * dm::log(u1));
      double sn = 0, cs = 0;
      dm::sincos(dm::kTwoPi * u2, &sn, &cs);
      t[i] = static_cast<float>(r * cs);
      t[i + 1] = static_cast<float>(r * sn);
    }
    return t;
  }();
  return table;
}

const std::vector<std::uint16_t>& gamma_lut(double gamma) {
  static double built_for = 0.0;
  static std::vector<std::uint16_t> lut;
  if (built_for != gamma) {
    lut.assign(kGammaLutSize, 0);
    for (int i = 0; i < kGammaLutSize; ++i) {
      const double x = static_cast<double>(i) / (kGammaLutSize - 1);
      const double e = i == 0 ? 0.0 : dm::pow(x, 1.0 / gamma);
      lut[static_cast<std::size_t>(i)] = static_cast<std::uint16_t>(dm::round_to_i64(e * 255.0 * 256.0));
    }
    built_for = gamma;
  }
  return lut;
}

}  // namespace

SensorModel default_sensor_model() {
  SensorModel m;
  return m;
}

struct Renderer::Impl {
  World world;
  SensorModel sensor;
  Intrinsics k;
  std::vector<PrimData> prims;
  std::vector<LampSample> samples;   // every lamp's samples, in order
  std::vector<int> sample_lamp;      // lamp of each sample
  std::vector<Rgb> lamp_tint;
  Rgb ambient_tint;
  Rgb background{0.0, 0.0, 0.0};

  // Per-pixel camera tables.
  std::vector<double> ray;  // xn, yn per pixel
  std::vector<double> cast; // r, g, b gain per pixel (corner cast)
  double tile_bounds[kTilesY][kTilesX][4];

  // Floor line grid.
  double fg_x0 = 0, fg_y0 = 0;
  int fg_nx = 0, fg_ny = 0;
  std::vector<int> fg_start, fg_items;  // features: segments 0..S-1, circles S..
  std::vector<LineSegment> segs;        // segments, then circle chords (for the ground truth)
  std::vector<int> seg_feature;

  // Light maps.
  double lm_x0 = 0, lm_y0 = 0;
  int lm_nx = 0, lm_ny = 0;
  std::vector<float> lamp_maps;  // [lamp][cell] unit-scale shadowed lux
  std::vector<double> combined;  // [cell][3] for the cached scales
  std::vector<double> cached_scales;

  std::vector<double> electrons, blurred;
  std::vector<std::uint8_t> labels, ids;
  std::vector<std::vector<std::uint16_t>> tile_lists;

  struct Junction {
    int a, b;
    char kind;
    double x, y;
  };
  std::vector<Junction> junctions;

  void build();
  void build_light_maps();
  void combine(const std::vector<double>& scales, double gain);
  int floor_material(double x, double y, const Footprint& fp, double* coverage) const;
  int floor_base_material(double x, double y) const;
  void trace(const RenderInput& in, const CameraPose& cam, const std::vector<double>& scales,
             double gain);
  void sensor_pass(const RenderInput& in, const CameraPose& cam, std::uint8_t* openr);
  void fill_truth(const RenderInput& in, const CameraPose& cam, GroundTruth* t) const;
};

void Renderer::Impl::build() {
  for (const Primitive& p : world.primitives) {
    PrimData d{};
    d.shape = p.shape;
    d.px = p.x_mm;
    d.py = p.y_mm;
    d.pz = p.z_mm;
    dm::sincos(p.yaw_rad, &d.s, &d.c);
    d.hx = p.sx_mm * 0.5;
    d.hy = p.sy_mm * 0.5;
    d.sz = p.sz_mm;
    d.r = p.radius_mm;
    d.object = p.object;
    d.src = &p;
    if (p.shape == ShapeKind::kBox) {
      const double ex = (d.c < 0 ? -d.c : d.c) * d.hx + (d.s < 0 ? -d.s : d.s) * d.hy;
      const double ey = (d.s < 0 ? -d.s : d.s) * d.hx + (d.c < 0 ? -d.c : d.c) * d.hy;
      d.min[0] = d.px - ex; d.max[0] = d.px + ex;
      d.min[1] = d.py - ey; d.max[1] = d.py + ey;
      d.min[2] = d.pz; d.max[2] = d.pz + d.sz;
    } else if (p.shape == ShapeKind::kSphere) {
      d.min[0] = d.px - d.r; d.max[0] = d.px + d.r;
      d.min[1] = d.py - d.r; d.max[1] = d.py + d.r;
      d.min[2] = d.pz - d.r; d.max[2] = d.pz + d.r;
    } else {
      d.min[0] = d.px - d.r; d.max[0] = d.px + d.r;
      d.min[1] = d.py - d.r; d.max[1] = d.py + d.r;
      d.min[2] = d.pz; d.max[2] = d.pz + d.sz;
    }
    prims.push_back(d);
  }
  for (std::size_t l = 0; l < world.lighting.lamps.size(); ++l) {
    LampSample s[kTubeSamples];
    int n = 0;
    lamp_samples(world.lighting.lamps[l], s, &n);
    for (int i = 0; i < n; ++i) {
      samples.push_back(s[i]);
      sample_lamp.push_back(static_cast<int>(l));
    }
    lamp_tint.push_back(light_tint(world.lighting.lamps[l].temperature_k));
  }
  ambient_tint = light_tint(world.lighting.ambient_temperature_k);

  // Camera tables.
  ray.resize(2 * kImagePixels);
  cast.resize(3 * kImagePixels);
  const double half_diag2 = (kImageWidth * 0.5) * (kImageWidth * 0.5) + (kImageHeight * 0.5) * (kImageHeight * 0.5);
  for (int y = 0; y < kImageHeight; ++y) {
    for (int x = 0; x < kImageWidth; ++x) {
      const int i = y * kImageWidth + x;
      undistort(k, x, y, &ray[2 * i], &ray[2 * i + 1]);
      const double dx = x - (kImageWidth - 1) * 0.5, dy = y - (kImageHeight - 1) * 0.5;
      const double r2 = (dx * dx + dy * dy) / half_diag2;
      cast[3 * i] = 1.0 + sensor.corner_gain.r * r2 * r2;
      cast[3 * i + 1] = 1.0 + sensor.corner_gain.g * r2 * r2;
      cast[3 * i + 2] = 1.0 + sensor.corner_gain.b * r2 * r2;
    }
  }
  for (int ty = 0; ty < kTilesY; ++ty) {
    for (int tx = 0; tx < kTilesX; ++tx) {
      double b[4] = {1e9, -1e9, 1e9, -1e9};
      for (int y = ty * kTile; y < (ty + 1) * kTile && y < kImageHeight; ++y) {
        for (int x = tx * kTile; x < (tx + 1) * kTile && x < kImageWidth; ++x) {
          const int i = y * kImageWidth + x;
          b[0] = ray[2 * i] < b[0] ? ray[2 * i] : b[0];
          b[1] = ray[2 * i] > b[1] ? ray[2 * i] : b[1];
          b[2] = ray[2 * i + 1] < b[2] ? ray[2 * i + 1] : b[2];
          b[3] = ray[2 * i + 1] > b[3] ? ray[2 * i + 1] : b[3];
        }
      }
      // Half a pixel of margin: pixels are sampled at their centres only.
      tile_bounds[ty][tx][0] = b[0] - 0.01;
      tile_bounds[ty][tx][1] = b[1] + 0.01;
      tile_bounds[ty][tx][2] = b[2] - 0.01;
      tile_bounds[ty][tx][3] = b[3] + 0.01;
    }
  }
  tile_lists.resize(kTilesX * kTilesY);

  // Line features: segments, then each circle as chords.
  for (std::size_t i = 0; i < world.lines.segments.size(); ++i) {
    segs.push_back(world.lines.segments[i]);
    seg_feature.push_back(static_cast<int>(i));
  }
  for (std::size_t c = 0; c < world.lines.circles.size(); ++c) {
    const LineCircle& ci = world.lines.circles[c];
    for (int j = 0; j < kCircleChords; ++j) {
      double s0, c0, s1, c1;
      dm::sincos(dm::kTwoPi * j / kCircleChords, &s0, &c0);
      dm::sincos(dm::kTwoPi * (j + 1) / kCircleChords, &s1, &c1);
      segs.push_back(LineSegment{ci.cx_mm + ci.radius_mm * c0, ci.cy_mm + ci.radius_mm * s0,
                                 ci.cx_mm + ci.radius_mm * c1, ci.cy_mm + ci.radius_mm * s1});
      seg_feature.push_back(static_cast<int>(world.lines.segments.size() + c * kCircleChords) + j);
    }
  }
  // Floor grid over the floor extent plus a margin.
  fg_x0 = -world.floor.length_mm * 0.5 - 1000.0;
  fg_y0 = -world.floor.width_mm * 0.5 - 1000.0;
  fg_nx = static_cast<int>((world.floor.length_mm + 2000.0) / kFloorCellMm) + 1;
  fg_ny = static_cast<int>((world.floor.width_mm + 2000.0) / kFloorCellMm) + 1;
  std::vector<std::vector<int>> cells(static_cast<std::size_t>(fg_nx * fg_ny));
  // Cells within the line's half width plus a far pixel's footprint (anti-aliasing).
  const double hw = world.lines.width_mm * 0.5 + 50.0;
  auto add_range = [&](int f, double x0, double y0, double x1, double y1) {
    int ix0 = static_cast<int>(dm::floor((x0 - hw - fg_x0) / kFloorCellMm));
    int ix1 = static_cast<int>(dm::floor((x1 + hw - fg_x0) / kFloorCellMm));
    int iy0 = static_cast<int>(dm::floor((y0 - hw - fg_y0) / kFloorCellMm));
    int iy1 = static_cast<int>(dm::floor((y1 + hw - fg_y0) / kFloorCellMm));
    ix0 = ix0 < 0 ? 0 : ix0;
    iy0 = iy0 < 0 ? 0 : iy0;
    ix1 = ix1 >= fg_nx ? fg_nx - 1 : ix1;
    iy1 = iy1 >= fg_ny ? fg_ny - 1 : iy1;
    for (int iy = iy0; iy <= iy1; ++iy) {
      for (int ix = ix0; ix <= ix1; ++ix) cells[static_cast<std::size_t>(iy * fg_nx + ix)].push_back(f);
    }
  };
  const int nseg = static_cast<int>(world.lines.segments.size());
  for (int i = 0; i < nseg; ++i) {
    const LineSegment& s = world.lines.segments[static_cast<std::size_t>(i)];
    add_range(i, s.x0_mm < s.x1_mm ? s.x0_mm : s.x1_mm, s.y0_mm < s.y1_mm ? s.y0_mm : s.y1_mm,
              s.x0_mm > s.x1_mm ? s.x0_mm : s.x1_mm, s.y0_mm > s.y1_mm ? s.y0_mm : s.y1_mm);
  }
  for (std::size_t c = 0; c < world.lines.circles.size(); ++c) {
    const LineCircle& ci = world.lines.circles[c];
    add_range(nseg + static_cast<int>(c), ci.cx_mm - ci.radius_mm, ci.cy_mm - ci.radius_mm,
              ci.cx_mm + ci.radius_mm, ci.cy_mm + ci.radius_mm);
  }
  fg_start.assign(cells.size() + 1, 0);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    fg_start[i + 1] = fg_start[i] + static_cast<int>(cells[i].size());
    fg_items.insert(fg_items.end(), cells[i].begin(), cells[i].end());
  }

  // Junctions of the field lines (world ground truth), computed once.
  const int nf = static_cast<int>(segs.size());
  const double tol = world.lines.width_mm;
  for (int a = 0; a < nf; ++a) {
    for (int b = a + 1; b < nf; ++b) {
      // Chords of one circle meet their neighbours: not junctions.
      if (seg_feature[static_cast<std::size_t>(a)] >= nseg && seg_feature[static_cast<std::size_t>(b)] >= nseg) continue;
      const LineSegment& s = segs[static_cast<std::size_t>(a)];
      const LineSegment& t = segs[static_cast<std::size_t>(b)];
      const double dx1 = s.x1_mm - s.x0_mm, dy1 = s.y1_mm - s.y0_mm;
      const double dx2 = t.x1_mm - t.x0_mm, dy2 = t.y1_mm - t.y0_mm;
      const double den = dx1 * dy2 - dy1 * dx2;
      if (den > -1e-9 && den < 1e-9) continue;
      const double ua = ((t.x0_mm - s.x0_mm) * dy2 - (t.y0_mm - s.y0_mm) * dx2) / den;
      const double ub = ((t.x0_mm - s.x0_mm) * dy1 - (t.y0_mm - s.y0_mm) * dx1) / den;
      const double la = dm::sqrt(dx1 * dx1 + dy1 * dy1), lb = dm::sqrt(dx2 * dx2 + dy2 * dy2);
      const double ta = tol / la, tb = tol / lb;
      if (ua < -ta || ua > 1.0 + ta || ub < -tb || ub > 1.0 + tb) continue;
      const bool end_a = ua < ta || ua > 1.0 - ta;
      const bool end_b = ub < tb || ub > 1.0 - tb;
      // A circle chord crossing at its own end point is still an X with the straight line.
      const bool chord_b = seg_feature[static_cast<std::size_t>(b)] >= nseg;
      char kind = 'X';
      if (!chord_b) kind = end_a && end_b ? 'L' : (end_a || end_b ? 'T' : 'X');
      if (chord_b && (ub > 1.0 - 1e-9 || ub < -1e-9)) continue;  // count each crossing once
      junctions.push_back(Junction{seg_feature[static_cast<std::size_t>(a)],
                                   seg_feature[static_cast<std::size_t>(b)], kind,
                                   s.x0_mm + ua * dx1, s.y0_mm + ua * dy1});
    }
  }

  const double bg = 0.05;
  background = Rgb{bg, bg, bg};
  build_light_maps();
  electrons.assign(3 * kImagePixels, 0.0);
  blurred.assign(3 * kImagePixels, 0.0);
  labels.assign(kImagePixels, 0);
  ids.assign(kImagePixels, 0);
}

void Renderer::Impl::build_light_maps() {
  lm_x0 = -world.floor.length_mm * 0.5 - kLightMarginMm;
  lm_y0 = -world.floor.width_mm * 0.5 - kLightMarginMm;
  lm_nx = static_cast<int>((world.floor.length_mm + 2.0 * kLightMarginMm) / kLightCellMm) + 2;
  lm_ny = static_cast<int>((world.floor.width_mm + 2.0 * kLightMarginMm) / kLightCellMm) + 2;
  const std::size_t cells = static_cast<std::size_t>(lm_nx * lm_ny);
  const std::size_t nl = world.lighting.lamps.size();
  lamp_maps.assign(nl * cells, 0.0f);
  // Per lamp sample: the unshadowed light of every cell, minus the cells inside some object's
  // shadow. Only cells inside the floor footprint of an object's box as seen from the sample
  // need a shadow ray, which keeps this cheap enough for the cross-target tests.
  std::vector<std::uint8_t> shadow(cells);
  for (std::size_t si = 0; si < samples.size(); ++si) {
    const LampSample& s = samples[si];
    const Vec3 l{s.x_mm, s.y_mm, s.z_mm};
    std::fill(shadow.begin(), shadow.end(), 0);
    for (const PrimData& q : prims) {
      if (q.max[2] >= s.z_mm) continue;  // reaches the lamp: no bounded footprint (walls end below)
      double lo[2] = {1e18, 1e18}, hi[2] = {-1e18, -1e18};
      for (int c = 0; c < 8; ++c) {
        const double cx = (c & 1) ? q.max[0] : q.min[0], cy = (c & 2) ? q.max[1] : q.min[1];
        const double cz = (c & 4) ? q.max[2] : q.min[2];
        // Ray from the lamp through the corner, down to the floor.
        const double f = s.z_mm / (s.z_mm - cz);
        const double fx = s.x_mm + (cx - s.x_mm) * f, fy = s.y_mm + (cy - s.y_mm) * f;
        lo[0] = fx < lo[0] ? fx : lo[0];
        hi[0] = fx > hi[0] ? fx : hi[0];
        lo[1] = fy < lo[1] ? fy : lo[1];
        hi[1] = fy > hi[1] ? fy : hi[1];
      }
      int ix0 = static_cast<int>(dm::floor((lo[0] - lm_x0) / kLightCellMm));
      int ix1 = static_cast<int>(dm::floor((hi[0] - lm_x0) / kLightCellMm)) + 1;
      int iy0 = static_cast<int>(dm::floor((lo[1] - lm_y0) / kLightCellMm));
      int iy1 = static_cast<int>(dm::floor((hi[1] - lm_y0) / kLightCellMm)) + 1;
      ix0 = ix0 < 0 ? 0 : ix0;
      iy0 = iy0 < 0 ? 0 : iy0;
      ix1 = ix1 >= lm_nx ? lm_nx - 1 : ix1;
      iy1 = iy1 >= lm_ny ? lm_ny - 1 : iy1;
      for (int iy = iy0; iy <= iy1; ++iy) {
        for (int ix = ix0; ix <= ix1; ++ix) {
          const std::size_t cell = static_cast<std::size_t>(iy * lm_nx + ix);
          if (shadow[cell]) continue;
          const Vec3 p{lm_x0 + ix * kLightCellMm, lm_y0 + iy * kLightCellMm, 0.0};
          Hit h;
          if (intersect(q, p, l - p, 1.0, &h)) shadow[cell] = 1;
        }
      }
    }
    float* map = &lamp_maps[static_cast<std::size_t>(sample_lamp[si]) * cells];
    for (int iy = 0; iy < lm_ny; ++iy) {
      for (int ix = 0; ix < lm_nx; ++ix) {
        const std::size_t cell = static_cast<std::size_t>(iy * lm_nx + ix);
        if (shadow[cell]) continue;
        const double dx = s.x_mm - (lm_x0 + ix * kLightCellMm);
        const double dy = s.y_mm - (lm_y0 + iy * kLightCellMm);
        const double r2 = dx * dx + dy * dy + s.z_mm * s.z_mm;
        const double e = s.intensity * s.z_mm * s.z_mm / (r2 * r2);
        map[cell] = static_cast<float>(static_cast<double>(map[cell]) + e);
      }
    }
  }
  combined.assign(3 * cells, 0.0);
  cached_scales.clear();
}

void Renderer::Impl::combine(const std::vector<double>& scales, double gain) {
  std::vector<double> key = scales;
  key.push_back(gain);
  if (key == cached_scales) return;
  cached_scales = key;
  const std::size_t cells = static_cast<std::size_t>(lm_nx * lm_ny);
  const double amb = world.lighting.ambient_lux * scales.back() * gain;
  for (std::size_t c = 0; c < cells; ++c) {
    double r = amb * ambient_tint.r, g = amb * ambient_tint.g, b = amb * ambient_tint.b;
    for (std::size_t l = 0; l < lamp_tint.size(); ++l) {
      const double e = static_cast<double>(lamp_maps[l * cells + c]) * scales[l] * gain;
      r += e * lamp_tint[l].r;
      g += e * lamp_tint[l].g;
      b += e * lamp_tint[l].b;
    }
    combined[3 * c] = r;
    combined[3 * c + 1] = g;
    combined[3 * c + 2] = b;
  }
}

int Renderer::Impl::floor_material(double x, double y, const Footprint& fp, double* coverage) const {
  *coverage = 0.0;
  const int ix = static_cast<int>(dm::floor((x - fg_x0) / kFloorCellMm));
  const int iy = static_cast<int>(dm::floor((y - fg_y0) / kFloorCellMm));
  if (ix >= 0 && iy >= 0 && ix < fg_nx && iy < fg_ny) {
    const int cell = iy * fg_nx + ix;
    const double hw = world.lines.width_mm * 0.5;
    const int nseg = static_cast<int>(world.lines.segments.size());
    for (int k2 = fg_start[static_cast<std::size_t>(cell)]; k2 < fg_start[static_cast<std::size_t>(cell) + 1]; ++k2) {
      const int f = fg_items[static_cast<std::size_t>(k2)];
      if (f < nseg) {
        const LineSegment& s = world.lines.segments[static_cast<std::size_t>(f)];
        const double dx = s.x1_mm - s.x0_mm, dy = s.y1_mm - s.y0_mm;
        double u = ((x - s.x0_mm) * dx + (y - s.y0_mm) * dy) / (dx * dx + dy * dy);
        u = u < 0 ? 0 : (u > 1 ? 1 : u);
        const double ex = s.x0_mm + u * dx - x, ey = s.y0_mm + u * dy - y;
        const double dist = dm::sqrt(ex * ex + ey * ey);
        const double len = dm::sqrt(dx * dx + dy * dy);
        const double cov = fp.coverage(dist, hw, -dy / len, dx / len);
        if (cov > *coverage) *coverage = cov;
      } else {
        const LineCircle& c = world.lines.circles[static_cast<std::size_t>(f - nseg)];
        const double dx = x - c.cx_mm, dy = y - c.cy_mm;
        const double d2 = dx * dx + dy * dy;
        const double dc = dm::sqrt(d2);
        const double dist = dc > c.radius_mm ? dc - c.radius_mm : c.radius_mm - dc;
        if (dist < hw + fp.max_mm) {
          const double cov = dc > 0.0 ? fp.coverage(dist, hw, dx / dc, dy / dc) : 0.0;
          if (cov > *coverage) *coverage = cov;
        }
      }
    }
  }
  return floor_base_material(x, y);
}

int Renderer::Impl::floor_base_material(double x, double y) const {
  const Floor& f = world.floor;
  if (x < -f.length_mm * 0.5 || x > f.length_mm * 0.5 || y < -f.width_mm * 0.5 || y > f.width_mm * 0.5) {
    return f.outside_material;
  }
  if (!f.pattern.enabled) return f.material;
  const double tile = f.pattern.tile_mm;
  const double fx = dm::floor(x / tile), fy = dm::floor(y / tile);
  const double u = x / tile - fx - 0.5, v = y / tile - fy - 0.5;
  const std::uint32_t h = hash32(static_cast<std::uint32_t>(static_cast<std::int32_t>(fx)) * 73856093U ^
                                 static_cast<std::uint32_t>(static_cast<std::int32_t>(fy)) * 19349663U);
  const std::size_t n = f.pattern.shade_materials.size();
  std::size_t shade = h % n;
  const double au = u < 0 ? -u : u, av = v < 0 ? -v : v;
  if (au + av < 0.3) shade = (shade + 1 + (h >> 8) % (n - 1)) % n;  // diamond motif
  return f.pattern.shade_materials[shade];
}

void Renderer::Impl::trace(const RenderInput& in, const CameraPose& cam,
                           const std::vector<double>& scales, double gain) {
  combine(scales, gain);
  const Vec3 o{cam.pos_mm[0], cam.pos_mm[1], cam.pos_mm[2]};
  const Vec3 ax{cam.axis[0][0], cam.axis[0][1], cam.axis[0][2]};
  const Vec3 ay{cam.axis[1][0], cam.axis[1][1], cam.axis[1][2]};
  const Vec3 az{cam.axis[2][0], cam.axis[2][1], cam.axis[2][2]};

  // Per-frame culling of primitives into screen tiles (normalised-coordinate boxes).
  for (auto& l : tile_lists) l.clear();
  for (std::size_t pi = 0; pi < prims.size(); ++pi) {
    const PrimData& p = prims[pi];
    double b[4] = {1e9, -1e9, 1e9, -1e9};
    bool any_front = false;
    constexpr double kNear = 1.0;  // mm: the bounds of the box clipped to z_cam >= kNear
    double cc[8][3];
    for (int c = 0; c < 8; ++c) {
      const Vec3 q{(c & 1) ? p.max[0] : p.min[0], (c & 2) ? p.max[1] : p.min[1],
                   (c & 4) ? p.max[2] : p.min[2]};
      const Vec3 d = q - o;
      cc[c][0] = dot(d, ax);
      cc[c][1] = dot(d, ay);
      cc[c][2] = dot(d, az);
    }
    auto add = [&](double xc, double yc, double zc) {
      const double xn = xc / zc, yn = yc / zc;
      b[0] = xn < b[0] ? xn : b[0];
      b[1] = xn > b[1] ? xn : b[1];
      b[2] = yn < b[2] ? yn : b[2];
      b[3] = yn > b[3] ? yn : b[3];
      any_front = true;
    };
    for (int c = 0; c < 8; ++c) {
      if (cc[c][2] >= kNear) add(cc[c][0], cc[c][1], cc[c][2]);
    }
    // Box edges join corners that differ in one bit; where one crosses the near plane, the
    // crossing point bounds the clipped box too.
    for (int c = 0; c < 8; ++c) {
      for (int bit = 1; bit < 8; bit <<= 1) {
        const int e = c | bit;
        if (e == c) continue;
        const double za = cc[c][2], zb = cc[e][2];
        if ((za < kNear) == (zb < kNear)) continue;
        const double f = (kNear - za) / (zb - za);
        add(cc[c][0] + f * (cc[e][0] - cc[c][0]), cc[c][1] + f * (cc[e][1] - cc[c][1]), kNear);
      }
    }
    if (!any_front) continue;
    for (int ty = 0; ty < kTilesY; ++ty) {
      for (int tx = 0; tx < kTilesX; ++tx) {
        const double* t = tile_bounds[ty][tx];
        if (b[1] < t[0] || b[0] > t[1] || b[3] < t[2] || b[2] > t[3]) continue;
        tile_lists[static_cast<std::size_t>(ty * kTilesX + tx)].push_back(static_cast<std::uint16_t>(pi));
      }
    }
  }

  const SensorModel& sm = sensor;
  const double exposure = sm.electrons_per_lux_s * in.camera.shutter_s / dm::kPi;
  const double fr = exposure * sm.sensitivity.r, fg = exposure * sm.sensitivity.g,
               fb = exposure * sm.sensitivity.b;
  const double amb = world.lighting.ambient_lux * scales.back() * gain;
  const Rgb amb_rgb{amb * ambient_tint.r, amb * ambient_tint.g, amb * ambient_tint.b};
  const std::size_t lm_cells = static_cast<std::size_t>(lm_nx * lm_ny);
  (void)lm_cells;

  for (int ty = 0; ty < kTilesY; ++ty) {
    for (int tx = 0; tx < kTilesX; ++tx) {
      const std::vector<std::uint16_t>& list = tile_lists[static_cast<std::size_t>(ty * kTilesX + tx)];
      for (int y = ty * kTile; y < (ty + 1) * kTile && y < kImageHeight; ++y) {
        for (int x = tx * kTile; x < (tx + 1) * kTile && x < kImageWidth; ++x) {
          const int i = y * kImageWidth + x;
          const double xn = ray[2 * i], yn = ray[2 * i + 1];
          const Vec3 d{az.x + ax.x * xn + ay.x * yn, az.y + ax.y * xn + ay.y * yn,
                       az.z + ax.z * xn + ay.z * yn};
          Hit hit;
          const bool floor_hit = d.z < -1e-12;
          if (floor_hit) hit.t = -o.z / d.z;
          for (std::uint16_t pi : list) {
            if (intersect(prims[pi], o, d, kFarT, &hit)) hit.prim = pi;
          }
          Rgb e{0, 0, 0};
          Rgb rho{0, 0, 0};
          Rgb spec{0, 0, 0};
          const Material* mat = nullptr;
          std::uint8_t id = kTruthNothing;
          Rgb line_mix{0, 0, 0};
          bool has_mix = false;
          if (hit.prim >= 0 || floor_hit) {
            const Vec3 p = o + d * hit.t;
            Vec3 n{0, 0, 1};
            if (hit.prim >= 0) {
              const PrimData& pd = prims[static_cast<std::size_t>(hit.prim)];
              mat = &world.materials[static_cast<std::size_t>(band_material(*pd.src, hit.local_z))];
              id = static_cast<std::uint8_t>(pd.object + 1);
              n = hit.n;
              e = amb_rgb;
              for (std::size_t si = 0; si < samples.size(); ++si) {
                const LampSample& s = samples[si];
                const Vec3 l{s.x_mm - p.x, s.y_mm - p.y, s.z_mm - p.z};
                const double ndl = dot(n, l);
                if (ndl <= 0.0 || l.z <= 0.0) continue;
                const double r2 = dot(l, l);
                // cos_emit * cos_recv / r^2 = (l.z / r) (n.l / r) / r^2.
                const double v = s.intensity * l.z * ndl / (r2 * r2) *
                                 scales[static_cast<std::size_t>(sample_lamp[si])] * gain;
                const Rgb& tn = lamp_tint[static_cast<std::size_t>(sample_lamp[si])];
                e.r += v * tn.r;
                e.g += v * tn.g;
                e.b += v * tn.b;
              }
            } else {
              Footprint fp;
              const double dl = dm::sqrt(dot(d, d));
              const double dh = dm::sqrt(d.x * d.x + d.y * d.y);
              if (dh > 1e-9) {
                fp.vx = d.x / dh;
                fp.vy = d.y / dh;
              }
              fp.across_mm = hit.t * dl / k.fx;
              fp.along_mm = fp.across_mm * dl / -d.z;
              fp.max_mm = fp.along_mm;
              double cov = 0.0;
              mat = &world.materials[static_cast<std::size_t>(floor_material(p.x, p.y, fp, &cov))];
              id = kTruthFloor;
              if (cov > 0.0) {
                const Material& lm = world.materials[static_cast<std::size_t>(world.lines.material)];
                // Painted lines blend with the floor under them by coverage; the label says line
                // where it covers at least half the pixel.
                line_mix = Rgb{lm.reflectance.r * cov + mat->reflectance.r * (1.0 - cov),
                               lm.reflectance.g * cov + mat->reflectance.g * (1.0 - cov),
                               lm.reflectance.b * cov + mat->reflectance.b * (1.0 - cov)};
                has_mix = true;
                if (cov >= 0.5) {
                  mat = &lm;
                  id = kTruthLine;
                }
              }
              double gx = (p.x - lm_x0) / kLightCellMm, gy = (p.y - lm_y0) / kLightCellMm;
              gx = gx < 0 ? 0 : (gx > lm_nx - 1.001 ? lm_nx - 1.001 : gx);
              gy = gy < 0 ? 0 : (gy > lm_ny - 1.001 ? lm_ny - 1.001 : gy);
              const int cx = static_cast<int>(gx), cy = static_cast<int>(gy);
              const double wx = gx - cx, wy = gy - cy;
              const std::size_t c00 = static_cast<std::size_t>(cy * lm_nx + cx);
              const std::size_t c10 = c00 + 1, c01 = c00 + static_cast<std::size_t>(lm_nx), c11 = c01 + 1;
              const double w00 = (1 - wx) * (1 - wy), w10 = wx * (1 - wy), w01 = (1 - wx) * wy, w11 = wx * wy;
              e.r = combined[3 * c00] * w00 + combined[3 * c10] * w10 + combined[3 * c01] * w01 + combined[3 * c11] * w11;
              e.g = combined[3 * c00 + 1] * w00 + combined[3 * c10 + 1] * w10 + combined[3 * c01 + 1] * w01 + combined[3 * c11 + 1] * w11;
              e.b = combined[3 * c00 + 2] * w00 + combined[3 * c10 + 2] * w10 + combined[3 * c01 + 2] * w01 + combined[3 * c11 + 2] * w11;
            }
            rho = has_mix ? line_mix : mat->reflectance;
            if (mat->gloss > 0.0) {
              const Vec3 vdir = (o - p) * (1.0 / dm::sqrt(dot(o - p, o - p)));
              const double norm = mat->gloss * (mat->shininess + 8) / (8.0 * dm::kPi) * dm::kPi;
              for (std::size_t si = 0; si < samples.size(); ++si) {
                const LampSample& s = samples[si];
                const Vec3 l{s.x_mm - p.x, s.y_mm - p.y, s.z_mm - p.z};
                const double ndl = dot(n, l);
                if (ndl <= 0.0 || l.z <= 0.0) continue;
                const double r2 = dot(l, l);
                const double rl = dm::sqrt(r2);
                const Vec3 h = l * (1.0 / rl) + vdir;
                const double hl = dm::sqrt(dot(h, h));
                const double ndh = dot(n, h) / hl;
                if (ndh <= 0.0) continue;
                const double v = s.intensity * l.z * ndl / (r2 * r2) *
                                 scales[static_cast<std::size_t>(sample_lamp[si])] * gain *
                                 norm * ipow(ndh, mat->shininess);
                const Rgb& tn = lamp_tint[static_cast<std::size_t>(sample_lamp[si])];
                spec.r += v * tn.r;
                spec.g += v * tn.g;
                spec.b += v * tn.b;
              }
            }
          } else {
            e = amb_rgb;
            rho = background;
          }
          electrons[3 * i] = fr * cast[3 * i] * (rho.r * e.r + spec.r);
          electrons[3 * i + 1] = fg * cast[3 * i + 1] * (rho.g * e.g + spec.g);
          electrons[3 * i + 2] = fb * cast[3 * i + 2] * (rho.b * e.b + spec.b);
          labels[static_cast<std::size_t>(i)] = mat != nullptr ? static_cast<std::uint8_t>(mat->label) : 0;
          ids[static_cast<std::size_t>(i)] = id;
        }
      }
    }
  }
}

void Renderer::Impl::sensor_pass(const RenderInput& in, const CameraPose& cam, std::uint8_t* openr) {
  // Optics: [1 2 1]/4 horizontally then vertically (edges repeat).
  for (int y = 0; y < kImageHeight; ++y) {
    for (int x = 0; x < kImageWidth; ++x) {
      const int xl = x > 0 ? x - 1 : x, xr = x + 1 < kImageWidth ? x + 1 : x;
      for (int c = 0; c < 3; ++c) {
        blurred[static_cast<std::size_t>(3 * (y * kImageWidth + x) + c)] =
            0.25 * electrons[static_cast<std::size_t>(3 * (y * kImageWidth + xl) + c)] +
            0.5 * electrons[static_cast<std::size_t>(3 * (y * kImageWidth + x) + c)] +
            0.25 * electrons[static_cast<std::size_t>(3 * (y * kImageWidth + xr) + c)];
      }
    }
  }
  std::vector<double>& a = blurred;
  std::vector<double>& b = electrons;  // reused as the output of the vertical pass
  for (int y = 0; y < kImageHeight; ++y) {
    const int yu = y > 0 ? y - 1 : y, yd = y + 1 < kImageHeight ? y + 1 : y;
    for (int x = 0; x < kImageWidth; ++x) {
      for (int c = 0; c < 3; ++c) {
        b[static_cast<std::size_t>(3 * (y * kImageWidth + x) + c)] =
            0.25 * a[static_cast<std::size_t>(3 * (yu * kImageWidth + x) + c)] +
            0.5 * a[static_cast<std::size_t>(3 * (y * kImageWidth + x) + c)] +
            0.25 * a[static_cast<std::size_t>(3 * (yd * kImageWidth + x) + c)];
      }
    }
  }
  // Motion blur: the image displacement of the optical centre over the exposure, from the
  // camera pose half an exposure before and after (rotation dominates at these distances).
  {
    const double half = in.camera.shutter_s * 0.5;
    BodyPose b0 = in.body, b1 = in.body;
    b0.yaw_rad -= in.body_yaw_rate * half;
    b1.yaw_rad += in.body_yaw_rate * half;
    HeadAngles h0 = in.head, h1 = in.head;
    h0.tilt_rad -= in.head_rate.tilt_rad * half;
    h0.pan_rad -= in.head_rate.pan_rad * half;
    h0.nod_rad -= in.head_rate.nod_rad * half;
    h1.tilt_rad += in.head_rate.tilt_rad * half;
    h1.pan_rad += in.head_rate.pan_rad * half;
    h1.nod_rad += in.head_rate.nod_rad * half;
    const CameraPose c0 = camera_pose(b0, h0), c1 = camera_pose(b1, h1);
    // A point 2 m along the optical axis at the start, seen at the end.
    double p[3];
    for (int i = 0; i < 3; ++i) p[i] = c0.pos_mm[i] + 2000.0 * c0.axis[2][i];
    double u1 = 0, v1 = 0;
    double mx = 0, my = 0;
    if (project_point(k, c1, p, &u1, &v1)) {
      double u0 = 0, v0 = 0;
      project_point(k, c0, p, &u0, &v0);
      mx = u1 - u0;
      my = v1 - v0;
    }
    (void)cam;
    const double len = dm::sqrt(mx * mx + my * my);
    if (len >= 0.5) {
      int taps = static_cast<int>(len) + 2;
      taps = taps > kMaxBlurTaps ? kMaxBlurTaps : taps;
      int ox[kMaxBlurTaps], oy[kMaxBlurTaps];
      for (int t = 0; t < taps; ++t) {
        const double f = static_cast<double>(t) / (taps - 1) - 0.5;
        ox[t] = static_cast<int>(dm::round_to_i64(f * mx));
        oy[t] = static_cast<int>(dm::round_to_i64(f * my));
      }
      const double inv = 1.0 / taps;
      for (int y = 0; y < kImageHeight; ++y) {
        for (int x = 0; x < kImageWidth; ++x) {
          double s[3] = {0, 0, 0};
          for (int t = 0; t < taps; ++t) {
            int xx = x + ox[t], yy = y + oy[t];
            xx = xx < 0 ? 0 : (xx >= kImageWidth ? kImageWidth - 1 : xx);
            yy = yy < 0 ? 0 : (yy >= kImageHeight ? kImageHeight - 1 : yy);
            const std::size_t j = static_cast<std::size_t>(3 * (yy * kImageWidth + xx));
            s[0] += b[j];
            s[1] += b[j + 1];
            s[2] += b[j + 2];
          }
          const std::size_t o = static_cast<std::size_t>(3 * (y * kImageWidth + x));
          a[o] = s[0] * inv;
          a[o + 1] = s[1] * inv;
          a[o + 2] = s[2] * inv;
        }
      }
      b.swap(a);
    }
  }
  // Now `electrons` holds the expected electrons after optics and motion.

  const std::vector<float>& noise = noise_table();
  const std::vector<std::uint16_t>& lut = gamma_lut(sensor.gamma);
  std::uint64_t s = in.seed * 0x9e3779b97f4a7c15ULL ^ (static_cast<std::uint64_t>(in.frame_counter) + 1);
  std::uint32_t rng = static_cast<std::uint32_t>(splitmix64(&s) >> 32) | 1U;
  const Rgb wb_tint = light_tint(in.camera.white_balance_k);
  // Analogue gain in dB: 10^(dB/20).
  const double gain = dm::exp(in.camera.gain_db * (dm::log(10.0) / 20.0));
  const double fw = sensor.full_well_e;
  const double read2 = sensor.read_noise_e * sensor.read_noise_e;
  const double out_scale[3] = {gain / fw / wb_tint.r * (kGammaLutSize - 1),
                               gain / fw / wb_tint.g * (kGammaLutSize - 1),
                               gain / fw / wb_tint.b * (kGammaLutSize - 1)};
  const double max_index = kGammaLutSize - 1;
  const double ngain[3] = {sensor.noise_gain.r, sensor.noise_gain.g, sensor.noise_gain.b};
  std::memset(openr, 0, static_cast<std::size_t>(openr::kFrameBytes));
  for (int y = 0; y < kImageHeight; ++y) {
    std::uint8_t* row = openr + static_cast<std::ptrdiff_t>(y) * openr::kRowStride;
    std::memset(row + openr::kHighFreqOffset, openr::kHighFreqBias, 3 * kImageWidth);
    for (int x = 0; x < kImageWidth; ++x) {
      const std::size_t i = static_cast<std::size_t>(y * kImageWidth + x);
      std::int64_t enc[3];
      for (int c = 0; c < 3; ++c) {
        const double ne = electrons[3 * i + static_cast<std::size_t>(c)];
        rng ^= rng << 13;
        rng ^= rng >> 17;
        rng ^= rng << 5;
        const double g = static_cast<double>(noise[rng >> (32 - kNoiseTableBits)]);
        double v = ne + dm::sqrt(ne + read2) * g * ngain[c];
        v = v < 0.0 ? 0.0 : (v > fw ? fw : v);
        double idx = v * out_scale[c];
        idx = idx > max_index ? max_index : idx;
        enc[c] = lut[static_cast<std::size_t>(static_cast<int>(idx + 0.5))];
      }
      const std::int64_t yy = (19595 * enc[0] + 38470 * enc[1] + 7471 * enc[2] + (1 << 23)) >> 24;
      const std::int64_t cb = (-11059 * enc[0] - 21709 * enc[1] + 32768 * enc[2] + (128LL << 24) + (1 << 23)) >> 24;
      const std::int64_t cr = (32768 * enc[0] - 27439 * enc[1] - 5329 * enc[2] + (128LL << 24) + (1 << 23)) >> 24;
      row[openr::kYOffset + x] = static_cast<std::uint8_t>(yy > 255 ? 255 : yy);
      row[openr::kCbOffset + x] = static_cast<std::uint8_t>(cb < 0 ? 0 : (cb > 255 ? 255 : cb));
      row[openr::kCrOffset + x] = static_cast<std::uint8_t>(cr < 0 ? 0 : (cr > 255 ? 255 : cr));
    }
  }
  // Tag row: frame counter (little-endian) in bytes 0-1, CDT frequencies (none) in 4-11.
  std::uint8_t* tag = openr + static_cast<std::ptrdiff_t>(openr::kTagRow) * openr::kRowStride;
  std::memset(tag, 0, openr::kTagPixels);
  tag[openr::kFrameCounterByte] = static_cast<std::uint8_t>(in.frame_counter & 0xff);
  tag[openr::kFrameCounterByte + 1] = static_cast<std::uint8_t>((in.frame_counter >> 8) & 0xff);
}

void Renderer::Impl::fill_truth(const RenderInput& in, const CameraPose& cam, GroundTruth* t) const {
  t->time_us = in.time_us;
  t->frame_counter = in.frame_counter;
  t->body = in.body;
  t->head = in.head;
  t->camera = cam;
  t->labels = labels;
  t->object_ids = ids;
  t->objects.clear();
  t->lines.clear();
  t->intersections.clear();
  std::vector<VisibleObject> acc(world.objects.size());
  for (std::size_t i = 0; i < acc.size(); ++i) {
    acc[i].object = static_cast<int>(i);
    acc[i].min_x = kImageWidth;
    acc[i].min_y = kImageHeight;
    acc[i].max_x = -1;
    acc[i].max_y = -1;
  }
  for (int y = 0; y < kImageHeight; ++y) {
    for (int x = 0; x < kImageWidth; ++x) {
      const std::uint8_t id = ids[static_cast<std::size_t>(y * kImageWidth + x)];
      if (id == kTruthNothing || id == kTruthFloor || id == kTruthLine) continue;
      VisibleObject& v = acc[static_cast<std::size_t>(id - 1)];
      ++v.pixels;
      v.min_x = x < v.min_x ? x : v.min_x;
      v.min_y = y < v.min_y ? y : v.min_y;
      v.max_x = x > v.max_x ? x : v.max_x;
      v.max_y = y > v.max_y ? y : v.max_y;
    }
  }
  for (VisibleObject& v : acc) {
    if (v.pixels == 0) continue;
    const Object& o = world.objects[static_cast<std::size_t>(v.object)];
    const double dx = o.x_mm - in.body.x_mm, dy = o.y_mm - in.body.y_mm;
    v.distance_mm = dm::sqrt(dx * dx + dy * dy);
    v.bearing_rad = dm::wrap_angle(dm::atan2(dy, dx) - in.body.yaw_rad);
    const double p[3] = {o.x_mm, o.y_mm, o.z_mm};
    const double cx = p[0] - cam.pos_mm[0], cy = p[1] - cam.pos_mm[1], cz = p[2] - cam.pos_mm[2];
    v.camera_distance_mm = dm::sqrt(cx * cx + cy * cy + cz * cz);
    v.centre_projects = project_point(k, cam, p, &v.centre_u, &v.centre_v);
    t->objects.push_back(v);
  }
  // Line pieces: sample every 20 mm; a sample is visible when it projects into the image onto a
  // pixel whose ground truth is floor or line (nothing in front of it).
  auto visible = [&](double x, double y, double* u, double* v) {
    const double p[3] = {x, y, 0.0};
    if (!project_point(k, cam, p, u, v)) return false;
    const int iu = static_cast<int>(dm::round_to_i64(*u)), iv = static_cast<int>(dm::round_to_i64(*v));
    if (iu < 0 || iv < 0 || iu >= kImageWidth || iv >= kImageHeight) return false;
    if (iv == kImageHeight - 1 && iu < 16) return false;  // tag bytes, not image
    const std::uint8_t id = ids[static_cast<std::size_t>(iv * kImageWidth + iu)];
    return id == kTruthLine || id == kTruthFloor;
  };
  // A sample's view: 0 not in view; 1 its centre in view; 2 its centre off the image while the
  // paint beside it, half a line width across, is in view (a line along the image's edge).
  const double line_hw = world.lines.width_mm * 0.5;
  auto sample_view = [&](double x, double y, double nx, double ny, double* u, double* v) {
    if (visible(x, y, u, v)) return 1;
    const double p[3] = {x, y, 0.0};
    if (!project_point(k, cam, p, u, v)) return 0;
    const long iu = static_cast<long>(dm::round_to_i64(*u));
    const long iv = static_cast<long>(dm::round_to_i64(*v));
    if (iu >= 0 && iv >= 0 && iu < kImageWidth && iv < kImageHeight) return 0;  // hidden
    double eu = 0, ev = 0;
    return visible(x + nx * line_hw, y + ny * line_hw, &eu, &ev) ||
                   visible(x - nx * line_hw, y - ny * line_hw, &eu, &ev)
               ? 2
               : 0;
  };
  for (std::size_t si = 0; si < segs.size(); ++si) {
    const LineSegment& s = segs[si];
    const double dx = s.x1_mm - s.x0_mm, dy = s.y1_mm - s.y0_mm;
    const double len = dm::sqrt(dx * dx + dy * dy);
    if (len <= 0) continue;
    const double nx = -dy / len, ny = dx / len;
    int n = static_cast<int>(len / 20.0) + 1;
    n = n > 1000 ? 1000 : n;
    // A piece is a run of samples of one view (1 or 2).
    int run_view = 0, run_last = -1;
    VisibleLine cur{};
    const auto close_run = [&] {
      // A run of one sample (a line's end, or a line across an image corner, seen over less
      // than 20 mm): its extent is found at 2 mm steps, up to the samples beside it.
      if (cur.x0_mm == cur.x1_mm && cur.y0_mm == cur.y1_mm) {
        const double fs = static_cast<double>(run_last) / n;
        const int steps = static_cast<int>(len / n / 2.0);
        cur.end_step_mm = 2.0;
        for (int dir = -1; dir <= 1; dir += 2) {
          for (int q = 1; q < steps; ++q) {
            const double g = fs + dir * q * 2.0 / len;
            if (g < 0.0 || g > 1.0) break;
            const double gx = s.x0_mm + g * dx, gy = s.y0_mm + g * dy;
            double gu = 0, gv = 0;
            if (sample_view(gx, gy, nx, ny, &gu, &gv) != run_view) break;
            if (dir < 0) {
              cur.x0_mm = gx;
              cur.y0_mm = gy;
              cur.u0 = gu;
              cur.v0 = gv;
            } else {
              cur.x1_mm = gx;
              cur.y1_mm = gy;
              cur.u1 = gu;
              cur.v1 = gv;
            }
          }
        }
      }
      cur.centre_in_view = run_view == 1;
      if (cur.x0_mm != cur.x1_mm || cur.y0_mm != cur.y1_mm) t->lines.push_back(cur);
    };
    for (int j = 0; j <= n + 1; ++j) {  // j = n + 1 closes the last run
      double x = 0, y = 0, u = 0, v = 0;
      int view = 0;
      if (j <= n) {
        const double f = static_cast<double>(j) / n;
        x = s.x0_mm + f * dx;
        y = s.y0_mm + f * dy;
        view = sample_view(x, y, nx, ny, &u, &v);
      }
      if (view != run_view) {
        if (run_view != 0) close_run();
        if (view != 0) cur = VisibleLine{seg_feature[si], x, y, x, y, u, v, u, v};
        run_view = view;
      }
      if (view != 0) {
        cur.x1_mm = x;
        cur.y1_mm = y;
        cur.u1 = u;
        cur.v1 = v;
        run_last = j;
      }
    }
  }
  for (const Junction& j : junctions) {
    double u = 0, v = 0;
    if (visible(j.x, j.y, &u, &v)) {
      t->intersections.push_back(VisibleIntersection{j.a, j.b, j.kind, j.x, j.y, u, v});
    }
  }
}

Renderer::Renderer(const World& world, SensorModel sensor, Intrinsics intrinsics)
    : impl_(new Impl()) {
  impl_->world = world;
  impl_->sensor = sensor;
  impl_->k = intrinsics;
  impl_->build();
}

Renderer::~Renderer() { delete impl_; }

void Renderer::render(const RenderInput& in, std::uint8_t* openr, GroundTruth* truth) {
  std::vector<double> scales = in.light_scales;
  if (scales.size() != impl_->world.lighting.lamps.size() + 1) {
    scales.assign(impl_->world.lighting.lamps.size() + 1, 1.0);
  }
  const CameraPose cam = camera_pose(in.body, in.head);
  impl_->trace(in, cam, scales, in.light_gain);
  if (truth != nullptr) {
    impl_->fill_truth(in, cam, truth);
    std::vector<double> s2 = scales;
    for (double& v : s2) v *= in.light_gain;
    truth->lux_at_reference = floor_lux_at(impl_->world.lighting, s2,
                                           impl_->world.lighting.reference_x_mm,
                                           impl_->world.lighting.reference_y_mm);
  }
  impl_->sensor_pass(in, cam, openr);
}

const std::vector<double>& Renderer::last_expected_electrons() const { return impl_->electrons; }
const World& Renderer::world() const { return impl_->world; }
const Intrinsics& Renderer::intrinsics() const { return impl_->k; }

double Renderer::light_gain_for_lux(double lux) const {
  const std::vector<double> ones(impl_->world.lighting.lamps.size() + 1, 1.0);
  const double e = floor_lux_at(impl_->world.lighting, ones, impl_->world.lighting.reference_x_mm,
                                impl_->world.lighting.reference_y_mm);
  return e > 0.0 ? lux / e : 0.0;
}

namespace {
void put_num(std::ostringstream& o, double v) {
  // Fixed 3 decimals through integers, so the text is the same on every target.
  const std::int64_t m = dm::round_to_i64(v * 1000.0);
  const std::int64_t a = m < 0 ? -m : m;
  o << (m < 0 ? "-" : "") << a / 1000 << "." << (a % 1000 < 100 ? "0" : "")
    << (a % 1000 < 10 ? "0" : "") << a % 1000;
}
}  // namespace

std::string truth_to_json(const World& world, const GroundTruth& t) {
  std::ostringstream o;
  o << "{\n  \"time_us\": " << t.time_us << ",\n  \"frame\": " << t.frame_counter;
  o << ",\n  \"robot\": {\"x_mm\": ";
  put_num(o, t.body.x_mm);
  o << ", \"y_mm\": ";
  put_num(o, t.body.y_mm);
  o << ", \"yaw_deg\": ";
  put_num(o, dm::rad_to_deg(t.body.yaw_rad));
  o << ", \"height_mm\": ";
  put_num(o, t.body.height_mm);
  o << ", \"pitch_deg\": ";
  put_num(o, dm::rad_to_deg(t.body.pitch_rad));
  o << ", \"roll_deg\": ";
  put_num(o, dm::rad_to_deg(t.body.roll_rad));
  o << "},\n  \"head_deg\": {\"tilt\": ";
  put_num(o, dm::rad_to_deg(t.head.tilt_rad));
  o << ", \"pan\": ";
  put_num(o, dm::rad_to_deg(t.head.pan_rad));
  o << ", \"nod\": ";
  put_num(o, dm::rad_to_deg(t.head.nod_rad));
  o << "},\n  \"camera_mm\": [";
  put_num(o, t.camera.pos_mm[0]);
  o << ", ";
  put_num(o, t.camera.pos_mm[1]);
  o << ", ";
  put_num(o, t.camera.pos_mm[2]);
  o << "],\n  \"lux_at_reference\": ";
  put_num(o, t.lux_at_reference);
  o << ",\n  \"objects\": [";
  for (std::size_t i = 0; i < t.objects.size(); ++i) {
    const VisibleObject& v = t.objects[i];
    const Object& ob = world.objects[static_cast<std::size_t>(v.object)];
    o << (i ? "," : "") << "\n    {\"name\": \"" << ob.name << "\", \"kind\": \""
      << object_kind_name(ob.kind) << "\", \"id\": " << v.object + 1 << ", \"pixels\": " << v.pixels
      << ", \"bbox\": [" << v.min_x << ", " << v.min_y << ", " << v.max_x << ", " << v.max_y
      << "], \"distance_mm\": ";
    put_num(o, v.distance_mm);
    o << ", \"bearing_deg\": ";
    put_num(o, dm::rad_to_deg(v.bearing_rad));
    o << ", \"camera_distance_mm\": ";
    put_num(o, v.camera_distance_mm);
    if (v.centre_projects) {
      o << ", \"centre_px\": [";
      put_num(o, v.centre_u);
      o << ", ";
      put_num(o, v.centre_v);
      o << "]";
    }
    o << "}";
  }
  o << "\n  ],\n  \"lines\": [";
  for (std::size_t i = 0; i < t.lines.size(); ++i) {
    const VisibleLine& l = t.lines[i];
    o << (i ? "," : "") << "\n    {\"feature\": " << l.feature << ", \"world_mm\": [";
    put_num(o, l.x0_mm); o << ", "; put_num(o, l.y0_mm); o << ", ";
    put_num(o, l.x1_mm); o << ", "; put_num(o, l.y1_mm);
    o << "], \"image_px\": [";
    put_num(o, l.u0); o << ", "; put_num(o, l.v0); o << ", ";
    put_num(o, l.u1); o << ", "; put_num(o, l.v1);
    o << "]" << (l.centre_in_view ? "" : ", \"centre_in_view\": false") << "}";
  }
  o << "\n  ],\n  \"intersections\": [";
  for (std::size_t i = 0; i < t.intersections.size(); ++i) {
    const VisibleIntersection& x = t.intersections[i];
    o << (i ? "," : "") << "\n    {\"features\": [" << x.feature_a << ", " << x.feature_b
      << "], \"kind\": \"" << x.kind << "\", \"world_mm\": [";
    put_num(o, x.x_mm); o << ", "; put_num(o, x.y_mm);
    o << "], \"image_px\": [";
    put_num(o, x.u); o << ", "; put_num(o, x.v);
    o << "]}";
  }
  o << "\n  ]\n}\n";
  return o.str();
}

}  // namespace aibo::sim
