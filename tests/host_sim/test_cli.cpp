// aibo-sim on the command line (host only): good commands work; bad inputs of every kind exit
// non-zero with exactly one line on stderr.
#include <gtest/gtest.h>

#include "cli_runner.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>

namespace {

const std::string kTmp = AIBO_SIM_TEST_TMP;

using namespace aibo::test::cli;  // NOLINT: run, expect_bad, slurp, line_count

TEST(Cli, HelpForEveryCommand) {
  for (const char* c : {"", "render ", "run ", "world ", "world check ", "convert ", "contact-sheet "}) {
    const Result r = run(std::string(c) + "--help");
    EXPECT_EQ(r.code, 0) << c;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << c << r.out;
  }
}

TEST(Cli, RenderWritesFramesAndTruth) {
  const Result r = run("render --scenario lab --pose 1100,-350,15 --head -14,0,8 --lux 1000 --seed 3 --out " + kTmp + "/f");
  ASSERT_EQ(r.code, 0) << r.err;
  struct stat st {};
  ASSERT_EQ(::stat((kTmp + "/f.openr").c_str(), &st), 0);
  EXPECT_EQ(st.st_size, 199680);
  EXPECT_EQ(::stat((kTmp + "/f.png").c_str(), &st), 0);
  EXPECT_EQ(::stat((kTmp + "/f_labels.png").c_str(), &st), 0);
  const std::string truth = slurp(kTmp + "/f_truth.json");
  EXPECT_NE(truth.find("\"goal_yellow\""), std::string::npos);
  EXPECT_NE(truth.find("\"intersections\""), std::string::npos);
  const Result again = run("render --scenario lab --pose 1100,-350,15 --head -14,0,8 --lux 1000 --seed 3 --out " + kTmp + "/g");
  ASSERT_EQ(again.code, 0);
  EXPECT_EQ(slurp(kTmp + "/f.openr"), slurp(kTmp + "/g.openr"));
}

TEST(Cli, RunAndWorldCheck) {
  const Result r = run("run --scenario corridor-plain --seconds 0.2");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("6 frames"), std::string::npos) << r.out;
  const Result c = run(std::string("world check ") + AIBO_SIM_SCENARIO_DIR + "/lab.json");
  EXPECT_EQ(c.code, 0) << c.err;
  EXPECT_NE(c.out.find("ok"), std::string::npos);
}

TEST(Cli, BadInputsExitNonZeroWithOneLine) {
  expect_bad("", "subcommand");
  expect_bad("dance", "dance");
  expect_bad("render --frobnicate 3", "frobnicate");
  expect_bad("render --pose 9000,0,0", "off the floor");
  expect_bad("render --pose 1,2", "--pose wants");
  expect_bad("render --pose a,b,c", "--pose wants");
  expect_bad("render --head -80,0,10", "tilt");
  expect_bad("render --head 0,100,0", "pan");
  expect_bad("render --head -60,0,0", "coupling");
  expect_bad("render --lux -5", "lux");
  expect_bad("render --shutter 2", "shutter");
  expect_bad("render --scenario /nonexistent.json", "cannot open");
  expect_bad("render --scenario lab --out /nonexistent/dir/f", "cannot");
  expect_bad("run --seconds 0", "seconds");
  expect_bad("run --out /nonexistent/dir", "cannot create");
  expect_bad("world check", "FILE");
  expect_bad("world check /nonexistent.json", "cannot open");
  std::ofstream(kTmp + "/bad.json") << "{\n  \"name\": \"x\",\n  \"materials\": 4\n}\n";
  expect_bad("world check " + kTmp + "/bad.json", "bad.json:3: materials: expected an object");
  std::ofstream(kTmp + "/trunc.json") << "{\n  \"name\": \"x\",\n";
  expect_bad("world check " + kTmp + "/trunc.json", "trunc.json:3:1: syntax");
  expect_bad("convert /nonexistent.png " + kTmp + "/o.png", "not a readable PNG");
  expect_bad("convert " + kTmp + "/bad.json " + kTmp + "/o.png", "unknown file type");
  expect_bad("convert " + kTmp + "/bad.json " + kTmp + "/o.png --in-format raw", "199680");
  expect_bad("convert " + kTmp + "/bad.json " + kTmp + "/o.png --in-format pdf", "--in-format");
}

}  // namespace
