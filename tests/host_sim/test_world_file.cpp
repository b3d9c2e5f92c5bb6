// World files: the shipped scenarios load; every kind of malformed file is reported with file,
// line and field and never crashes.
#include <gtest/gtest.h>

#include <string>

#include "host_sim/world_file.h"

namespace aibo::sim {
namespace {

const std::string kDir = AIBO_SIM_SCENARIO_DIR;

TEST(WorldFile, ShippedScenariosLoad) {
  for (const char* name : {"lab", "corridor-plain", "corridor-carpet"}) {
    World w;
    std::string err;
    ASSERT_TRUE(load_world_file(scenario_path(kDir, name), &w, &err)) << err;
    EXPECT_EQ(w.name, name);
    EXPECT_FALSE(w.lighting.lamps.empty());
    EXPECT_FALSE(w.objects.empty());
  }
  World lab;
  std::string err;
  ASSERT_TRUE(load_world_file(scenario_path(kDir, "lab"), &lab, &err));
  // The paper's field: about 6 m x 4 m, four two-colour beacons, two goals, a ball, lines.
  EXPECT_NEAR(lab.floor.length_mm, 6000, 400);
  EXPECT_NEAR(lab.floor.width_mm, 4000, 400);
  int beacons = 0, goals = 0, balls = 0, robots = 0;
  for (const Object& o : lab.objects) {
    beacons += o.kind == ObjectKind::kBeacon;
    goals += o.kind == ObjectKind::kGoal;
    balls += o.kind == ObjectKind::kBall;
    robots += o.kind == ObjectKind::kRobot;
  }
  EXPECT_EQ(beacons, 4);
  EXPECT_EQ(goals, 2);
  EXPECT_EQ(balls, 1);
  EXPECT_EQ(robots, 2);
  EXPECT_GE(lab.lines.segments.size(), 5u);
}

struct BadCase {
  const char* text;
  const char* expect;  // substring of the error
};

const char* kMinimal =
    "{\n"
    "  \"name\": \"t\",\n"
    "  \"materials\": {\"g\": {\"rgb\": [0.1, 0.5, 0.1], \"label\": \"green\"}},\n"
    "  \"floor\": {\"size_mm\": [1000, 1000], \"material\": \"g\"},\n"
    "  \"lighting\": {\"ambient_lux\": 100, \"lamps\": []}\n"
    "}\n";

TEST(WorldFile, MinimalWorldIsAccepted) {
  World w;
  std::string err;
  EXPECT_TRUE(load_world_text(kMinimal, "m.json", &w, &err)) << err;
}

TEST(WorldFile, BadFilesNameFileLineAndField) {
  const BadCase cases[] = {
      {"", "bad.json:1:1: syntax: unexpected end of file"},
      {"{\n  \"name\": \"t\",\n  \"materials\": {\n", "bad.json:4:1: syntax"},
      {"{\"name\": \"t\" \"x\": 1}", "expected ',' or '}'"},
      {"[1, 2,]", "syntax"},
      {"{\"name\": \"t\", \"name\": \"u\"}", "duplicate field 'name'"},
      {"{\"name\": 3}", "bad.json:1: name: expected a string"},
      {"{\"name\": \"t\", \"colour\": 1}", "bad.json:1: colour: unknown field"},
      {"{\"name\": \"t\"}", "materials: missing"},
      {"{\"name\": \"t\",\n \"materials\": {\"g\": {\"rgb\": [0.1, 1.5, 0.1], \"label\": \"green\"}}}",
       "bad.json:2: materials.g.rgb[1]: out of range [0, 1]: 1.5"},
      {"{\"name\": \"t\",\n \"materials\": {\"g\": {\"rgb\": [0.1, 0.5], \"label\": \"green\"}}}",
       "materials.g.rgb: expected an array of 3 numbers"},
      {"{\"name\": \"t\",\n \"materials\": {\"g\": {\"rgb\": [0.1, 0.5, 0.1], \"label\": \"mauve\"}}}",
       "materials.g.label: unknown label 'mauve'"},
      {"{\"name\": \"t\", \"materials\": {\"g\": {\"rgb\": [0.1, 0.5, 0.1], \"label\": \"green\"}},\n"
       " \"floor\": {\"size_mm\": [1000, 1000], \"material\": \"h\"}}",
       "bad.json:2: floor.material: no material named 'h'"},
      {"{\"name\": \"t\", \"materials\": {\"g\": {\"rgb\": [0.1, 0.5, 0.1], \"label\": \"green\"}},\n"
       " \"floor\": {\"size_mm\": [1000, 1000], \"material\": \"g\"},\n"
       " \"objects\": [\n  {\"type\": \"ball\", \"name\": \"b\", \"pos_mm\": [0, 0], \"radius_mm\": -4, \"material\": \"g\"}]}",
       "bad.json:4: objects[0].radius_mm: out of range"},
      {"{\"name\": \"t\", \"materials\": {\"g\": {\"rgb\": [0.1, 0.5, 0.1], \"label\": \"green\"}},\n"
       " \"floor\": {\"size_mm\": [1000, 1000], \"material\": \"g\"},\n"
       " \"objects\": [{\"type\": \"pyramid\", \"name\": \"p\"}]}",
       "bad.json:3: objects[0].type: unknown object type 'pyramid'"},
      {"{\"name\": \"t\", \"materials\": {\"g\": {\"rgb\": [0.1, 0.5, 0.1], \"label\": \"green\"}},\n"
       " \"floor\": {\"size_mm\": [1000, 1000], \"material\": \"g\"},\n"
       " \"lighting\": {\"ambient_lux\": 100, \"lamps\": [{\"name\": \"a\", \"pos_mm\": [0, 0, 2000], \"lux\": 100}],\n"
       "   \"script\": [{\"t_ms\": 5, \"type\": \"step\", \"lamp\": \"b\", \"scale\": 1}]}}",
       "bad.json:4: lighting.script[0].lamp: no lamp named 'b'"},
      {"{\"name\": \"t\", \"materials\": {\"g\": {\"rgb\": [0.1, 0.5, 0.1], \"label\": \"green\"}},\n"
       " \"floor\": {\"size_mm\": [1000, 1000], \"material\": \"g\"},\n"
       " \"lighting\": {\"ambient_lux\": 100, \"lamps\": [],\n"
       "   \"script\": [{\"t_ms\": 5, \"type\": \"ramp\", \"scale\": 1}]}}",
       "lighting.script[0].duration_ms: missing"},
      {"{\"name\": \"t\", \"materials\": {\"g\": {\"rgb\": [1e999, 0.5, 0.1], \"label\": \"green\"}}}",
       "number out of range"},
      {"{\"name\": \"t\u0001\"}", "materials: missing"},
      {"{\"name\": \"unterminated}", "unterminated string"},
  };
  for (const BadCase& c : cases) {
    World w;
    std::string err;
    EXPECT_FALSE(load_world_text(c.text, "bad.json", &w, &err)) << c.text;
    EXPECT_NE(err.find(c.expect), std::string::npos) << "got: " << err << "\nwant: " << c.expect;
    EXPECT_EQ(err.find('\n'), std::string::npos) << "one line: " << err;
  }
}

TEST(WorldFile, HostileInputsDoNotCrash) {
  World w;
  std::string err;
  EXPECT_FALSE(load_world_text(std::string(100000, '['), "deep.json", &w, &err));
  EXPECT_NE(err.find("nesting too deep"), std::string::npos) << err;
  EXPECT_FALSE(load_world_text(std::string("{\"name\": \"a\\"), "esc.json", &w, &err));
  std::string junk;
  for (int i = 0; i < 4096; ++i) junk.push_back(static_cast<char>((i * 7919) & 0xff));
  EXPECT_FALSE(load_world_text(junk, "junk.json", &w, &err));
  // Every prefix of a valid file is rejected cleanly.
  const std::string good = kMinimal;
  for (std::size_t n = 0; n + 2 < good.size(); n += 3) {
    EXPECT_FALSE(load_world_text(good.substr(0, n), "cut.json", &w, &err)) << n;
  }
  EXPECT_FALSE(load_world_file("/nonexistent/world.json", &w, &err));
  EXPECT_NE(err.find("cannot open"), std::string::npos);
  EXPECT_FALSE(load_world_file(kDir, &w, &err));  // a folder
  EXPECT_FALSE(err.empty());
}

}  // namespace
}  // namespace aibo::sim
