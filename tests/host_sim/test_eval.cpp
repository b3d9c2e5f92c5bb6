// aibo-sim eval and demo (host only): the scoring rules of eval_metrics.h on hand-made cases, the
// evaluation on a tiny configuration, the demo's files, and bad arguments.
#include <gtest/gtest.h>

#include "cli_runner.h"

#include <sys/stat.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "eval_core.h"
#include "eval_metrics.h"

namespace {

using namespace aibo::eval;

constexpr int kW = 208, kH = 160;

std::vector<std::uint8_t> stripes() {
  std::vector<std::uint8_t> t(static_cast<std::size_t>(kW * kH));
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) t[static_cast<std::size_t>(y * kW + x)] = static_cast<std::uint8_t>((x / 10) % 9);
  return t;
}

TEST(EvalPixels, PerfectPredictionScoresOneHundredPercent) {
  const std::vector<std::uint8_t> t = stripes();
  const PixelScore s = score_pixels(t.data(), t.data(), kW, kH);
  EXPECT_EQ(s.pixels, static_cast<std::uint64_t>(kW * kH - 16));  // tag pixels skipped
  EXPECT_EQ(s.hits, s.pixels);
  EXPECT_DOUBLE_EQ(s.accuracy(), 1.0);
  for (int l = 0; l < kLabels; ++l) EXPECT_EQ(s.correct[static_cast<std::size_t>(l)], s.truth[static_cast<std::size_t>(l)]);
}

TEST(EvalPixels, EmptyPredictionScoresZero) {
  std::vector<std::uint8_t> t(static_cast<std::size_t>(kW * kH), 8);  // all green
  const std::vector<std::uint8_t> none(t.size(), 0);                 // all unknown
  const PixelScore s = score_pixels(t.data(), none.data(), kW, kH);
  EXPECT_EQ(s.hits, 0u);
  EXPECT_DOUBLE_EQ(s.accuracy(), 0.0);
  EXPECT_EQ(s.truth[8], s.pixels);
}

TEST(EvalPixels, HalfRightIsFiftyPercentAndPerLabel) {
  std::vector<std::uint8_t> t(static_cast<std::size_t>(kW * kH), 8), p = t;
  for (int y = 0; y < kH - 1; ++y)
    for (int x = 0; x < kW / 2; ++x) {
      t[static_cast<std::size_t>(y * kW + x)] = 7;
      p[static_cast<std::size_t>(y * kW + x)] = 8;
    }
  const PixelScore s = score_pixels(t.data(), p.data(), kW, kH);
  EXPECT_EQ(s.correct[7], 0u);
  EXPECT_EQ(s.correct[8], s.truth[8]);
  EXPECT_EQ(s.truth[7], static_cast<std::uint64_t>((kH - 1) * kW / 2));
}

TruthObject obj(int type, Box b, bool visible) {
  TruthObject t;
  t.type = type;
  t.box = b;
  t.coloured_px = 100;
  t.visible = visible;
  t.distance_mm = 1000;
  return t;
}
ReportedObject rep(int type, Box b) {
  ReportedObject r;
  r.type = type;
  r.box = b;
  return r;
}

TEST(EvalObjects, PerfectEmptyAndSpurious) {
  const std::vector<TruthObject> truth = {obj(0, {10, 10, 20, 20}, true), obj(5, {50, 40, 120, 70}, true)};
  const ObjectScore perfect = score_objects(truth, {rep(0, {11, 11, 19, 19}), rep(5, {50, 40, 120, 70})});
  EXPECT_EQ(perfect.total_visible(), 2);
  EXPECT_EQ(perfect.total_detected(), 2);
  EXPECT_EQ(perfect.total_false_pos(), 0);

  const ObjectScore empty = score_objects(truth, {});
  EXPECT_EQ(empty.total_detected(), 0);
  EXPECT_EQ(empty.total_false_pos(), 0);

  // A ball where there is none, and a goal of the wrong colour over the yellow goal.
  const ObjectScore spurious = score_objects(truth, {rep(0, {150, 100, 160, 110}), rep(6, {50, 40, 120, 70})});
  EXPECT_EQ(spurious.total_detected(), 0);
  EXPECT_EQ(spurious.total_false_pos(), 2);
  EXPECT_EQ(spurious.false_pos[0], 1);
  EXPECT_EQ(spurious.false_pos[6], 1);
  ASSERT_EQ(spurious.false_pos_reports.size(), 2u);
}

TEST(EvalObjects, DuplicatesAndFaintObjectsAreNotFalsePositives) {
  const std::vector<TruthObject> truth = {obj(7, {10, 10, 60, 60}, true), obj(8, {100, 10, 104, 14}, false)};
  const ObjectScore s = score_objects(truth, {rep(7, {10, 10, 30, 30}), rep(7, {40, 40, 60, 60}), rep(8, {100, 10, 104, 14})});
  EXPECT_EQ(s.detected[7], 1);
  EXPECT_EQ(s.duplicates[7], 1);
  EXPECT_EQ(s.ignored[8], 1);
  EXPECT_EQ(s.visible[8], 0);
  EXPECT_EQ(s.total_false_pos(), 0);
}

TruthLinePiece piece(int feature, double u0, double v0, double u1, double v1, double hw) {
  TruthLinePiece p;
  p.feature = feature;
  for (int i = 0; i <= 20; ++i) {
    const double f = i / 20.0;
    p.pts.push_back(Pt{u0 + f * (u1 - u0), v0 + f * (v1 - v0)});
    p.half_width_px.push_back(hw);
  }
  p.white_fraction = 1.0;
  return p;
}
ReportedLine line(double x0, double y0, double x1, double y1) {
  ReportedLine l;
  l.x0 = x0;
  l.y0 = y0;
  l.x1 = x1;
  l.y1 = y1;
  return l;
}

TEST(EvalLines, PerfectEmptySpuriousAndTolerance) {
  const std::vector<TruthLinePiece> truth = {piece(0, 10, 120, 200, 110, 2), piece(1, 100, 150, 120, 60, 1)};
  EXPECT_TRUE(truth[0].detectable());
  const LineScore perfect = score_lines(truth, {line(20, 119.5, 180, 111), line(102, 141, 118, 69)}, {}, {}, kW, kH);
  EXPECT_EQ(perfect.detectable, 2);
  EXPECT_EQ(perfect.detected, 2);
  EXPECT_EQ(perfect.false_pos, 0);

  const LineScore empty = score_lines(truth, {}, {}, {}, kW, kH);
  EXPECT_EQ(empty.detected, 0);
  EXPECT_EQ(empty.missed_pieces.size(), 2u);

  // 10 px off the first line (tolerance 3 + 2 px) and a line where there is none.
  const LineScore spurious = score_lines(truth, {line(20, 109, 180, 101), line(10, 20, 200, 30)}, {}, {}, kW, kH);
  EXPECT_EQ(spurious.detected, 0);
  EXPECT_EQ(spurious.false_pos, 2);

  // A border along the floor edge is not a false positive; one elsewhere is.
  ReportedLine b = line(10, 20, 200, 30);
  b.border = true;
  b.on_floor_edge = true;
  EXPECT_EQ(score_lines(truth, {b}, {}, {}, kW, kH).false_pos, 0);
  b.on_floor_edge = false;
  EXPECT_EQ(score_lines(truth, {b}, {}, {}, kW, kH).false_pos, 1);
}

TEST(EvalLines, ShortThinCircleAndOffImageLinesAreNotRequired) {
  TruthLinePiece shortp = piece(0, 10, 100, 25, 100, 1);
  TruthLinePiece thin = piece(1, 10, 50, 200, 50, 0.2);
  thin.white_fraction = 0.1;
  TruthLinePiece circle = piece(20, 50, 80, 90, 80, 1);
  circle.circle = true;
  EXPECT_FALSE(shortp.detectable());
  EXPECT_FALSE(thin.detectable());
  EXPECT_FALSE(circle.detectable());
  // A line whose centre lies just below the image, its paint in view along the bottom edge.
  TruthLinePiece below = piece(2, 10, 163, 200, 163, 6);
  below.centre_in_view = false;
  EXPECT_FALSE(below.detectable());
  below.centre_in_view = true;
  EXPECT_TRUE(below.detectable());
  below.centre_in_view = false;
  // A report on any of them counts as neither a detection nor a false positive.
  const LineScore s = score_lines({shortp, thin, circle, below},
                                  {line(50, 80, 90, 80), line(20, 50, 190, 50), line(10, 157, 190, 158)},
                                  {}, {}, kW, kH);
  EXPECT_EQ(s.detectable, 0);
  EXPECT_EQ(s.false_pos, 0);
}

TEST(EvalLines, APieceMayRunOnIntoItsPaintsCapButItsLengthDoesNotCountIt) {
  // A piece ending at its segment's end, at (100, 100), with the cap's point 4 px beyond it.
  TruthLinePiece p = piece(0, 10, 100, 100, 100, 1);
  const double core = p.length_px();
  p.pts.push_back(Pt{104, 100});
  p.half_width_px.push_back(1);
  p.cap_back = true;
  EXPECT_DOUBLE_EQ(p.length_px(), core);
  // A report running 4 px on past the end (into the other line's paint at a corner) is the
  // piece: detected, no false positive. Without the cap it is neither (more than 3 px + the half
  // width beyond the end).
  const LineScore with_cap = score_lines({p}, {line(20, 100, 104.5, 100)}, {}, {}, kW, kH);
  EXPECT_EQ(with_cap.detected, 1);
  EXPECT_EQ(with_cap.false_pos, 0);
  const LineScore without = score_lines({piece(0, 10, 100, 100, 100, 1)}, {line(20, 100, 104.5, 100)}, {}, {}, kW, kH);
  EXPECT_EQ(without.detected, 0);
  EXPECT_EQ(without.false_pos, 1);
  // 8 px past the end is past the cap as well.
  EXPECT_EQ(score_lines({p}, {line(20, 100, 112, 100)}, {}, {}, kW, kH).false_pos, 1);
}

TEST(EvalLines, TruthPiecesAtASegmentsEndCarryTheCap) {
  // Looking into the field's corner at (-2700, -1800) from 700 mm: the two lines' pieces that
  // reach the corner end half a line width beyond it on the floor, and only those ends.
  Scene s;
  std::string err;
  ASSERT_TRUE(load_scene("lab", AIBO_SIM_SCENARIO_DIR, &s, &err)) << err;
  aibo::sim::RenderInput in;
  in.body.x_mm = -2200;
  in.body.y_mm = -1300;
  in.body.yaw_rad = -2.356;
  in.head = aibo::sim::HeadAngles{-0.35, 0, 0};
  std::vector<std::uint8_t> f(aibo::hal::openr::kFrameBytes);
  aibo::sim::GroundTruth t;
  s.renderer->render(in, f.data(), &t);
  std::vector<TruthLinePiece> pieces;
  std::vector<TruthJunction> junctions;
  truth_lines(s, t, &pieces, &junctions);
  int capped = 0;
  for (const TruthLinePiece& p : pieces) {
    if (p.circle) {
      EXPECT_FALSE(p.cap_front || p.cap_back);
      continue;
    }
    const aibo::sim::LineSegment& sg = s.world.lines.segments[static_cast<std::size_t>(p.feature)];
    for (int end = 0; end < 2; ++end) {
      if (!(end == 0 ? p.cap_front : p.cap_back)) continue;
      ++capped;
      // The cap's point projects from a floor point half a width beyond one of the segment's
      // ends: the world corner (-2700, -1800) for both lines here.
      const Pt c = end == 0 ? p.pts.front() : p.pts.back();
      const Pt q = end == 0 ? p.pts[1] : p.pts[p.pts.size() - 2];
      EXPECT_GT(std::hypot(c.u - q.u, c.v - q.v), 0.0);
      EXPECT_TRUE((sg.x0_mm == -2700 && sg.y0_mm == -1800) || (sg.x1_mm == -2700 && sg.y1_mm == -1800))
          << p.feature;
    }
  }
  EXPECT_EQ(capped, 2);
}

TEST(EvalLines, Intersections) {
  const std::vector<TruthLinePiece> truth = {piece(0, 10, 100, 200, 100, 1), piece(1, 100, 150, 100, 40, 1)};
  TruthJunction j;
  j.feature_a = 0;
  j.feature_b = 1;
  j.p = Pt{100, 100};
  j.in_view = true;
  ReportedJunction near{Pt{103, 98}, false}, far{Pt{30, 30}, false}, border{Pt{5, 5}, true};
  const LineScore s = score_lines(truth, {}, {j}, {near, far, border}, kW, kH);
  EXPECT_EQ(s.junctions_detectable, 1);
  EXPECT_EQ(s.junctions_detected, 1);
  EXPECT_EQ(s.junctions_reported, 2);
  EXPECT_EQ(s.junctions_false_pos, 1);
  EXPECT_EQ(s.junctions_with_border, 1);
  EXPECT_EQ(score_lines(truth, {}, {j}, {}, kW, kH).junctions_detected, 0);
}

TEST(EvalRun, TinyConfigurationHasSaneStructure) {
  EvalConfig c;
  c.scenario_dir = AIBO_SIM_SCENARIO_DIR;
  c.train_frames = 3;
  c.test_frames = 3;
  c.walk_frames = 3;
  EvalReport r;
  std::string err;
  ASSERT_TRUE(run_eval(c, &r, &err)) << err;
  EXPECT_EQ(r.standing.frames, 3);
  EXPECT_EQ(r.walking.frames, 3);
  EXPECT_EQ(r.standing.frame_accuracy.size(), 3u);
  EXPECT_GT(r.seg_lab.labelled_cells, 0u);
  EXPECT_GT(r.seg_ycbcr.labelled_cells, 0u);
  for (const SegStats* s : {&r.seg_lab, &r.seg_ycbcr}) {
    EXPECT_EQ(s->total.pixels, 3u * (kW * kH - 16));
    EXPECT_GE(s->mean, 0.0);
    EXPECT_LE(s->mean, 1.0);
    EXPECT_GE(s->std, 0.0);
  }
  // The lab is mostly carpet: a trained cube gets most of it right.
  EXPECT_GT(r.seg_lab.total.correct[8], r.seg_lab.total.truth[8] / 2);
  for (const ConditionStats* s : {&r.standing, &r.walking})
    for (int k = 0; k < kObjectTypes; ++k) {
      const auto i = static_cast<std::size_t>(k);
      EXPECT_LE(s->detected[i], s->visible[i]);
      EXPECT_EQ(s->miss_cause[i][0] + s->miss_cause[i][1], s->visible[i] - s->detected[i]);
    }
  EXPECT_LE(r.standing.lines.detected, r.standing.lines.detectable);
  const std::string js = report_json(r);
  for (const char* key : {"\"segmentation\"", "\"standing\"", "\"walking\"", "\"paper\"", "\"targets\""})
    EXPECT_NE(js.find(key), std::string::npos) << key;
  // The same configuration gives the same figures.
  EvalReport again;
  ASSERT_TRUE(run_eval(c, &again, &err));
  EXPECT_EQ(report_json(again), js);
}

// ---- the command line ----

const std::string kTmp = AIBO_SIM_TEST_TMP;

using namespace aibo::test::cli;  // NOLINT: run, slurp, line_count

bool exists(const std::string& p) {
  struct stat st {};
  return stat(p.c_str(), &st) == 0 && st.st_size > 0;
}

TEST(EvalCli, DemoWritesTheExpectedFiles) {
  const std::string dir = kTmp + "/demo_out/nested";
  const Result r = run("demo --out " + dir + " --frames 1 --train-frames 3 --repeats 1 --scale 1");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"/frame_01.png", "/frame_02_walking.png", "/summary.md", "/summary.json"})
    EXPECT_TRUE(exists(dir + f)) << f;
  const std::string md = slurp(dir + "/summary.md");
  EXPECT_NE(md.find("Per-stage cost"), std::string::npos);
  EXPECT_NE(md.find("docs/budget.md"), std::string::npos);
  EXPECT_NE(r.out.find(dir), std::string::npos);
}

TEST(EvalCli, EvalJsonOnATinyRun) {
  const Result r = run("eval --train-frames 2 --test-frames 2 --walk-frames 2 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.front(), '{');
  EXPECT_NE(r.out.find("\"objects_visible\""), std::string::npos);
}

TEST(EvalCli, BadArgumentsExitNonZeroWithOneLine) {
  for (const char* args : {"eval --space rgb", "eval --train-frames 0", "eval --scenario nosuch",
                           "eval --test-frames x", "demo", "demo --out " AIBO_SIM_TEST_TMP "/d --frames 0",
                           "demo --out /proc/nope/demo", "eval --bogus"}) {
    const Result r = run(args);
    EXPECT_NE(r.code, 0) << args;
    EXPECT_EQ(line_count(r.err), 1) << args << "\n" << r.err;
  }
}

}  // namespace
