// `aibo-sim run` on the command line (host only): the closed loop runs and prints its summary,
// the same seed gives the same command digest, frames are written with --out/--every, and bad
// inputs exit non-zero with exactly one line on stderr naming the reason.
#include <gtest/gtest.h>

#include "cli_runner.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>

namespace {

const std::string kTmp = AIBO_SIM_TEST_TMP;

using namespace aibo::test::cli;  // NOLINT: run, expect_bad, slurp, line_count

std::string digest_of(const std::string& out) {
  const auto p = out.find("command digest ");
  return p == std::string::npos ? std::string() : out.substr(p + 15, 16);
}

TEST(ClosedLoopCli, RunPrintsTheSummaryAndRepeatsItself) {
  const Result a = run("run --scenario lab --time 1 --seed 3");
  ASSERT_EQ(a.code, 0) << a.err;
  EXPECT_NE(a.out.find("lab: 1.0 s simulated, 30 frames, consumer ball"), std::string::npos) << a.out;
  EXPECT_NE(a.out.find("30 images processed (0 rejected)"), std::string::npos) << a.out;
  EXPECT_NE(a.out.find("applied 30 head commands (120 frames, 0 clamped), 30 walk requests"),
            std::string::npos) << a.out;
  EXPECT_NE(a.out.find("true pose"), std::string::npos) << a.out;
  EXPECT_NE(a.out.find("ball 'ball': distance"), std::string::npos) << a.out;
  const Result b = run("run --scenario lab --time 1 --seed 3");
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_EQ(digest_of(a.out).size(), 16u);
  EXPECT_EQ(digest_of(a.out), digest_of(b.out));
  const Result c = run("run --scenario lab --time 1 --consumer brightness");
  ASSERT_EQ(c.code, 0) << c.err;
  EXPECT_NE(c.out.find("consumer brightness"), std::string::npos) << c.out;
  EXPECT_NE(c.out.find("0 walk requests"), std::string::npos) << c.out;
}

TEST(ClosedLoopCli, OutWritesTruthAndEveryNthFrame) {
  const std::string dir = kTmp + "/loop_out";
  ::mkdir(kTmp.c_str(), 0755);
  ::mkdir(dir.c_str(), 0755);
  const Result r = run("run --time 0.2 --out " + dir + " --every 3");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(line_count(slurp(dir + "/truth.jsonl")), 6);
  for (const char* f : {"/frame00000.png", "/frame00000_labels.png", "/frame00003.png"}) {
    EXPECT_FALSE(slurp(dir + f).empty()) << f;
  }
  EXPECT_EQ(slurp(dir + "/frame00003.openr").size(), 199680u);
}

TEST(ClosedLoopCli, BadInputsExitNonZeroWithOneLine) {
  expect_bad("run --scenario nowhere", "unknown scenario 'nowhere'");
  expect_bad("run --scenario /nonexistent/world.json", "unknown scenario");
  expect_bad("run --time -1", "--time/--seconds must be in (0, 3600] s, got -1");
  expect_bad("run --time 0", "--time");
  expect_bad("run --time 5000", "--time");
  expect_bad("run --time abc", "time");
  expect_bad("run --consumer dance", "unknown consumer 'dance'");
  expect_bad("run --pose 1,2", "--pose wants");
  expect_bad("run --pose 9000,0,0", "off the floor");
  expect_bad("run --lux -3", "--lux");
  expect_bad("run --every -2", "--every");
  expect_bad("run --out /nonexistent/dir", "cannot create");
  expect_bad("run --frobnicate", "frobnicate");
}

}  // namespace
