// The renderer: golden digests of frames and ground truth (the same on every target), the OPEN-R
// layout (a pure-Cr stimulus lands in the Cr band), the ERS-7 colour statistics of the lab,
// light levels, the corner cast, shadows, highlights, motion blur, and ground-truth consistency.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>

#include "hal/openr_image_layout.h"
#include "host_sim/det_math.h"
#include "host_sim/lighting.h"
#include "host_sim/renderer.h"
#include "host_sim/world_file.h"
#include "test_support/golden.h"

namespace aibo::sim {
namespace {

namespace openr = aibo::hal::openr;

World load(const char* name) {
  World w;
  std::string err;
  EXPECT_TRUE(load_world_file(scenario_path(AIBO_SIM_SCENARIO_DIR, name), &w, &err)) << err;
  return w;
}

RenderInput view(double x, double y, double yaw_deg, double tilt, double pan, double nod) {
  RenderInput in;
  in.body.x_mm = x;
  in.body.y_mm = y;
  in.body.yaw_rad = dm::deg_to_rad(yaw_deg);
  in.head = HeadAngles{dm::deg_to_rad(tilt), dm::deg_to_rad(pan), dm::deg_to_rad(nod)};
  return in;
}

int px(const std::vector<std::uint8_t>& f, int band_offset, int x, int y) {
  return f[static_cast<std::size_t>(y * openr::kRowStride + band_offset + x)];
}

struct Stats {
  double mean[3] = {0, 0, 0};
  double stdev[3] = {0, 0, 0};
  int n = 0;
};

// Y, Cb, Cr statistics of the interior pixels (2 px from any other id or label) of one label
// (and object id, when id >= 0).
[[maybe_unused]] Stats patch_stats(const std::vector<std::uint8_t>& f, const GroundTruth& t, Label label,
                                   int id) {
  Stats s;
  std::vector<double> v[3];
  for (int y = 2; y < kImageHeight - 3; ++y) {
    for (int x = 2; x < kImageWidth - 2; ++x) {
      const std::size_t i = static_cast<std::size_t>(y * kImageWidth + x);
      if (t.labels[i] != static_cast<std::uint8_t>(label)) continue;
      if (id >= 0 && t.object_ids[i] != id) continue;
      bool inner = true;
      for (int dy = -2; dy <= 2 && inner; ++dy) {
        for (int dx = -2; dx <= 2; ++dx) {
          const std::size_t j = static_cast<std::size_t>((y + dy) * kImageWidth + x + dx);
          if (t.labels[j] != t.labels[i] || t.object_ids[j] != t.object_ids[i]) inner = false;
        }
      }
      if (!inner) continue;
      v[0].push_back(px(f, openr::kYOffset, x, y));
      v[1].push_back(px(f, openr::kCbOffset, x, y));
      v[2].push_back(px(f, openr::kCrOffset, x, y));
    }
  }
  s.n = static_cast<int>(v[0].size());
  for (int c = 0; c < 3 && s.n > 0; ++c) {
    double m = 0;
    for (double a : v[c]) m += a;
    m /= s.n;
    double q = 0;
    for (double a : v[c]) q += (a - m) * (a - m);
    s.mean[c] = m;
    s.stdev[c] = std::sqrt(q / s.n);
  }
  return s;
}

std::vector<std::uint8_t> frame() { return std::vector<std::uint8_t>(openr::kFrameBytes, 0xEE); }

void digest_truth(test::Digest& d, const GroundTruth& t) {
  d.add_bytes(t.labels.data(), t.labels.size());
  d.add_bytes(t.object_ids.data(), t.object_ids.size());
  auto q = [&](double v) { d.add_i64(dm::round_to_i64(v * 1000.0)); };
  for (const VisibleObject& o : t.objects) {
    d.add_i32(o.object).add_i32(o.pixels).add_i32(o.min_x).add_i32(o.max_y);
    q(o.distance_mm);
    q(o.bearing_rad);
    q(o.centre_u);
  }
  for (const VisibleLine& l : t.lines) {
    d.add_i32(l.feature);
    q(l.u0);
    q(l.v0);
    q(l.u1);
    q(l.v1);
  }
  for (const VisibleIntersection& x : t.intersections) {
    d.add_i32(x.feature_a).add_i32(x.feature_b).add_u8(static_cast<std::uint8_t>(x.kind));
    q(x.u);
    q(x.v);
  }
  q(t.camera.pos_mm[0]);
  q(t.camera.pos_mm[2]);
}

TEST(Renderer, GoldenFramesOfEveryScenario) {
  test::Golden g("host_sim_frames");
  struct Case {
    const char* scenario;
    RenderInput in;
  };
  Case cases[] = {
      {"lab", view(1100, -350, 15, -14, 0, 8)},
      {"corridor-plain", view(-3000, -300, 3, -5, 0, 0)},
      {"corridor-carpet", view(-2500, 200, -4, -12, 0, 0)},
  };
  cases[1].in.head_rate.pan_rad = 2.0;  // motion blur in one golden
  cases[2].in.light_scales = light_scales_at(load("corridor-carpet").lighting, 7500.0);
  for (Case& c : cases) {
    const World w = load(c.scenario);
    Renderer r(w);
    c.in.seed = 11;
    c.in.frame_counter = 3;
    std::vector<std::uint8_t> f = frame();
    GroundTruth t;
    r.render(c.in, f.data(), &t);
    EXPECT_TRUE(g.blocks(std::string(c.scenario) + "_frame", f.data(), f.size(),
                         static_cast<std::size_t>(openr::kRowStride) * 16));
    test::Digest d;
    digest_truth(d, t);
    EXPECT_TRUE(g.digest(std::string(c.scenario) + "_truth", d));
  }
}

TEST(Renderer, DeterministicAndSeeded) {
  const World w = load("lab");
  Renderer r(w);
  RenderInput in = view(0, 0, 0, -15, 10, 5);
  std::vector<std::uint8_t> a = frame(), b = frame(), c = frame();
  GroundTruth ta, tb;
  r.render(in, a.data(), &ta);
  r.render(in, b.data(), &tb);
  EXPECT_EQ(a, b);
  EXPECT_EQ(ta.labels, tb.labels);
  in.seed = 2;
  r.render(in, c.data(), nullptr);
  EXPECT_NE(a, c);
  // Tag row: frame counter; high-frequency bands at their bias.
  in.frame_counter = 0x1234;
  r.render(in, c.data(), nullptr);
  EXPECT_EQ(c[openr::kTagRow * openr::kRowStride + 0], 0x34);
  EXPECT_EQ(c[openr::kTagRow * openr::kRowStride + 1], 0x12);
  EXPECT_EQ(c[5 * openr::kRowStride + openr::kHighFreqOffset + 7], 128);
}

// A world with one uniform material, lit flat from the ambient, for stimulus tests.
World uniform_world(Rgb rho) {
  World w;
  const int m = add_material(&w, "m", rho, Label::kUnknown);
  w.floor.material = m;
  w.floor.outside_material = m;
  w.floor.length_mm = 20000;
  w.floor.width_mm = 20000;
  w.lighting.ambient_lux = 1000;
  w.lighting.ambient_temperature_k = 5000;
  return w;
}

TEST(Renderer, PureCrStimulusLandsInTheCrBand) {
  // A red surface under white-balanced light: Cr far above 128, Cb below; a blue one the opposite.
  World red = uniform_world(Rgb{0.6, 0.02, 0.02});
  Renderer r(red);
  RenderInput in = view(0, 0, 0, -60, 0, 20);
  std::vector<std::uint8_t> f = frame();
  r.render(in, f.data(), nullptr);
  const int cx = 104, cy = 80;
  EXPECT_GT(px(f, openr::kCrOffset, cx, cy), 190);
  EXPECT_LT(px(f, openr::kCbOffset, cx, cy), 110);
  EXPECT_EQ(openr::kCrOffset, openr::kWidth);  // Cr at +w, Cb at +2w
  World blue = uniform_world(Rgb{0.02, 0.05, 0.8});
  Renderer rb(blue);
  rb.render(in, f.data(), nullptr);
  EXPECT_GT(px(f, openr::kCbOffset, cx, cy), 170);
  EXPECT_LT(px(f, openr::kCrOffset, cx, cy), 120);
}

// The behavioural tests below render many frames; bit-exactness on the MIPS targets is covered
// by the goldens above, so under qemu they are skipped to keep the suite fast.
#if defined(AIBO_TARGET_HOST)
TEST(Renderer, CornersAreBluerAndBrighter) {
  World grey = uniform_world(Rgb{0.3, 0.3, 0.3});
  Renderer r(grey);
  RenderInput in = view(0, 0, 0, -60, 0, 20);
  std::vector<std::uint8_t> f = frame();
  r.render(in, f.data(), nullptr);
  double cy_ = 0, cb_ = 0, ky = 0, kb = 0;
  for (int y = 0; y < 6; ++y) {
    for (int x = 0; x < 6; ++x) {
      cy_ += px(f, openr::kYOffset, 101 + x, 77 + y);
      cb_ += px(f, openr::kCbOffset, 101 + x, 77 + y);
      ky += px(f, openr::kYOffset, 201 + x, 2 + y);
      kb += px(f, openr::kCbOffset, 201 + x, 2 + y);
    }
  }
  EXPECT_GT(ky, cy_ + 36 * 2);
  EXPECT_GT(kb, cb_ + 36 * 4);
}

TEST(Renderer, LabPatchesMatchTheErs7Statistics) {
  // ers7-target.md: mean Y, Cb, Cr of real ERS-7 patches. The lab at 1000 lux, default camera
  // settings, must land within the spread seen across robots and sessions (about +-8).
  const World w = load("lab");
  Renderer r(w);
  struct Want {
    Label label;
    const char* object;
    double y, cb, cr;
  };
  const Want wants[] = {
      {Label::kGreen, nullptr, 53, 123, 100},   {Label::kWhite, "wall_west", 150, 104, 141},
      {Label::kBlue, "goal_blue", 78, 151, 92}, {Label::kDarkBlue, "robot_blue_1", 21, 130, 127},
      {Label::kRed, "robot_red_1", 47, 113, 178}, {Label::kYellow, "goal_yellow", 142, 57, 162},
  };
  const RenderInput views[3] = {view(-300, 200, 160, -10, 0, 0), view(1100, -350, 15, -14, 0, 8),
                                view(-1900, -400, 12, -18, 0, 5)};
  std::map<int, Stats> found;
  for (const RenderInput& v0 : views) {
    RenderInput v = v0;
    v.light_gain = r.light_gain_for_lux(1000);
    std::vector<std::uint8_t> f = frame();
    GroundTruth t;
    r.render(v, f.data(), &t);
    for (int i = 0; i < 6; ++i) {
      int id = -1;
      if (wants[i].object != nullptr) {
        for (std::size_t k = 0; k < w.objects.size(); ++k) {
          if (w.objects[k].name == wants[i].object) id = static_cast<int>(k) + 1;
        }
      }
      const Stats s = patch_stats(f, t, wants[i].label, id);
      if (s.n > found[i].n) found[i] = s;
    }
  }
  for (int i = 0; i < 6; ++i) {
    const Stats& s = found[i];
    ASSERT_GT(s.n, 30) << label_name(wants[i].label);
    EXPECT_NEAR(s.mean[0], wants[i].y, 8) << label_name(wants[i].label);
    EXPECT_NEAR(s.mean[1], wants[i].cb, 8) << label_name(wants[i].label);
    EXPECT_NEAR(s.mean[2], wants[i].cr, 8) << label_name(wants[i].label);
    for (int c = 0; c < 3; ++c) {
      EXPECT_GT(s.stdev[c], 0.5) << label_name(wants[i].label) << " channel " << c;
      EXPECT_LT(s.stdev[c], 7.0) << label_name(wants[i].label) << " channel " << c;
    }
  }
}

TEST(Renderer, LightLevelsShadowsAndHighlights) {
  const World w = load("lab");
  Renderer r(w);
  double last = 0;
  for (double lux : {450.0, 1000.0, 1600.0}) {
    RenderInput in = view(0, 0, 0, -40, 0, 10);
    in.light_gain = r.light_gain_for_lux(lux);
    std::vector<std::uint8_t> f = frame();
    GroundTruth t;
    r.render(in, f.data(), &t);
    EXPECT_NEAR(t.lux_at_reference, lux, 1e-6 * lux);
    const Stats s = patch_stats(f, t, Label::kGreen, -1);
    EXPECT_GT(s.mean[0], last + 5) << lux;
    last = s.mean[0];
  }
  // Corridor: a lamp switched off by the script darkens the floor below it; the glossy floor
  // shows lamp highlights (pixels far brighter than the diffuse floor around them).
  const World c = load("corridor-plain");
  Renderer rc(c);
  const Lamp& lamp = c.lighting.lamps[3];
  RenderInput in = view(lamp.x_mm - 700, 0, 0, -30, 0, 5);
  std::vector<std::uint8_t> on = frame(), off = frame();
  GroundTruth t;
  in.light_scales = light_scales_at(c.lighting, 0.0);
  rc.render(in, on.data(), &t);
  in.light_scales = light_scales_at(c.lighting, 5000.0);
  rc.render(in, off.data(), nullptr);
  const Stats s_on = patch_stats(on, t, Label::kGreen, -1);
  const Stats s_off = patch_stats(off, t, Label::kGreen, -1);
  EXPECT_GT(s_on.mean[0], s_off.mean[0] + 10);
  // Highlights: the same view with the floor made matte differs by lamp reflections.
  World matte = c;
  for (Material& m : matte.materials) {
    if (m.label == Label::kGreen) m.gloss = 0.0;
  }
  Renderer rm(matte);
  RenderInput far = view(-3000, 0, 0, -10, 0, 0);
  std::vector<std::uint8_t> glossy = frame(), flat = frame();
  GroundTruth tf;
  rc.render(far, glossy.data(), &tf);
  rm.render(far, flat.data(), nullptr);
  int highlight = 0;
  for (int y = 0; y < kImageHeight - 1; ++y) {
    for (int x = 0; x < kImageWidth; ++x) {
      if (tf.labels[static_cast<std::size_t>(y * kImageWidth + x)] == static_cast<std::uint8_t>(Label::kGreen) &&
          px(glossy, openr::kYOffset, x, y) > px(flat, openr::kYOffset, x, y) + 12) {
        ++highlight;
      }
    }
  }
  EXPECT_GT(highlight, 200) << "lamp highlights on the glossy floor";
}

TEST(Renderer, MotionBlurSmearsEdges) {
  const World w = load("lab");
  Renderer r(w);
  RenderInput in = view(1100, -350, 15, -14, 0, 8);
  std::vector<std::uint8_t> f = frame(), f2 = frame();
  // Sum of horizontal gradients of the expected (noise-free) signal drops under horizontal blur,
  // vertical gradients much less.
  auto grad = [](const std::vector<double>& e, int dx, int dy) {
    double s = 0;
    for (int y = dy; y < kImageHeight; ++y) {
      for (int x = dx; x < kImageWidth; ++x) {
        const double d = e[static_cast<std::size_t>(3 * (y * kImageWidth + x) + 1)] -
                         e[static_cast<std::size_t>(3 * ((y - dy) * kImageWidth + x - dx) + 1)];
        s += d < 0 ? -d : d;
      }
    }
    return s;
  };
  r.render(in, f.data(), nullptr);
  const double still_h = grad(r.last_expected_electrons(), 1, 0);
  const double still_v = grad(r.last_expected_electrons(), 0, 1);
  in.head_rate.pan_rad = 3.0;  // 3 rad/s over 10 ms: about 6 px
  r.render(in, f2.data(), nullptr);
  EXPECT_LT(grad(r.last_expected_electrons(), 1, 0), 0.85 * still_h);
  EXPECT_GT(grad(r.last_expected_electrons(), 0, 1), 0.9 * still_v);
  EXPECT_NE(f, f2);
}

TEST(Renderer, ALineAlongTheImageEdgeIsListedWithItsCentreOffTheImage) {
  // Coming nearer the halfway line (x = 0, across the view): first its centre line is in view
  // at the image's bottom; a few millimetres nearer, only the paint beside it is, and the piece
  // is listed with centre_in_view false and its ends below the image. Every listed piece's ends
  // lie inside the image exactly when its centre is in view.
  const World w = load("lab");
  Renderer r(w);
  std::vector<std::uint8_t> f = frame();
  GroundTruth t;
  int centre = 0, paint = 0;
  for (double d = 200; d <= 700; d += 5) {
    r.render(view(-d, 300, 0, -20, 0, 0), f.data(), &t);
    for (const VisibleLine& l : t.lines) {
      const bool in0 = l.v0 < kImageHeight - 0.5 && l.v0 > -0.5 && l.u0 > -0.5 && l.u0 < kImageWidth - 0.5;
      const bool in1 = l.v1 < kImageHeight - 0.5 && l.v1 > -0.5 && l.u1 > -0.5 && l.u1 < kImageWidth - 0.5;
      EXPECT_EQ(in0, l.centre_in_view) << d;
      EXPECT_EQ(in1, l.centre_in_view) << d;
      if (l.feature != 4) continue;
      if (l.centre_in_view) {
        ++centre;
        continue;
      }
      // Off the image at its bottom (others leave by its sides): the paint in view is white
      // pixels in the bottom rows.
      if (l.v0 < kImageHeight - 0.5 || l.v1 < kImageHeight - 0.5) continue;
      ++paint;
      int white = 0;
      for (int y = kImageHeight - 4; y < kImageHeight; ++y)
        for (int x = 16; x < kImageWidth; ++x)
          white += t.labels[static_cast<std::size_t>(y * kImageWidth + x)] ==
                   static_cast<std::uint8_t>(Label::kWhite);
      EXPECT_GT(white, 50) << d;
    }
  }
  EXPECT_GE(centre, 10);
  EXPECT_GE(paint, 1);
}

TEST(Renderer, GroundTruthMatchesTheFrame) {
  const World w = load("lab");
  Renderer r(w);
  // Looking at the ball from 600 mm.
  const Object* ball = nullptr;
  for (const Object& o : w.objects) {
    if (o.kind == ObjectKind::kBall) ball = &o;
  }
  ASSERT_NE(ball, nullptr);
  RenderInput in = view(ball->x_mm - 600, ball->y_mm - 100, 10, -20, 0, 0);
  std::vector<std::uint8_t> f = frame();
  GroundTruth t;
  r.render(in, f.data(), &t);
  const VisibleObject* vb = nullptr;
  for (const VisibleObject& v : t.objects) {
    if (w.objects[static_cast<std::size_t>(v.object)].kind == ObjectKind::kBall) vb = &v;
  }
  ASSERT_NE(vb, nullptr);
  EXPECT_NEAR(vb->distance_mm, std::sqrt(600.0 * 600 + 100 * 100), 1e-6);
  EXPECT_NEAR(vb->bearing_rad, std::atan2(100.0, 600.0) - dm::deg_to_rad(10), 1e-9);
  ASSERT_TRUE(vb->centre_projects);
  // The ball's centre pixel is labelled orange and reads orange (Cr high, Cb low).
  const int u = static_cast<int>(vb->centre_u + 0.5), v = static_cast<int>(vb->centre_v + 0.5);
  EXPECT_EQ(t.labels[static_cast<std::size_t>(v * kImageWidth + u)], static_cast<std::uint8_t>(Label::kOrange));
  EXPECT_GT(px(f, openr::kCrOffset, u, v), 160);
  EXPECT_LT(px(f, openr::kCbOffset, u, v), 110);
  EXPECT_GE(u, vb->min_x);
  EXPECT_LE(u, vb->max_x);
  // Visible line pieces lie on pixels labelled white (within a pixel), and intersections too.
  RenderInput lines = view(1100, -350, 15, -14, 0, 8);
  r.render(lines, f.data(), &t);
  ASSERT_FALSE(t.lines.empty());
  ASSERT_FALSE(t.intersections.empty());
  int on_white = 0, total = 0;
  for (const VisibleLine& l : t.lines) {
    for (double s = 0; s <= 1.0; s += 0.25) {
      const int x = static_cast<int>(l.u0 + s * (l.u1 - l.u0) + 0.5);
      const int y = static_cast<int>(l.v0 + s * (l.v1 - l.v0) + 0.5);
      bool white = false;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int xx = x + dx, yy = y + dy;
          if (xx >= 0 && yy >= 0 && xx < kImageWidth && yy < kImageHeight &&
              t.labels[static_cast<std::size_t>(yy * kImageWidth + xx)] == static_cast<std::uint8_t>(Label::kWhite)) {
            white = true;
          }
        }
      }
      on_white += white;
      ++total;
    }
  }
  // Far lines thinner than half a pixel are listed but not labelled white; most are.
  EXPECT_GE(on_white, total * 3 / 4);
  // Reported pose is the input pose.
  EXPECT_EQ(t.body.x_mm, 1100);
  EXPECT_EQ(t.head.nod_rad, dm::deg_to_rad(8));
}

#endif  // AIBO_TARGET_HOST

}  // namespace
}  // namespace aibo::sim
