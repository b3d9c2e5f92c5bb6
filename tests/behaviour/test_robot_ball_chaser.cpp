// The robot's default entry (firmware/behaviour/robot_ball_chaser.h): the cube comes from storage
// at the first frame (then the chaser sees and tracks the ball); a missing or corrupt file leaves
// the reason in load_result() and the chaser searching without a map. Storage is the simulator
// backend's host directory, which behaves like the memory stick (tests/vision/test_cube_store.cpp).
#include "firmware/behaviour/robot_ball_chaser.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <string>

#include <unistd.h>

#include "behaviour_fixture.h"
#include "hal/sim/sim_backend.h"
#include "test_support/alloc_guard.h"

namespace aibo::behaviour {
namespace {

hal::sim::HostDirStorage* g_storage = nullptr;
hal::Storage& storage() { return *g_storage; }

std::string fresh_dir(const char* tag) {
  const std::string d =
      ::testing::TempDir() + "aibo_behaviour_" + tag + "_" + std::to_string(::getpid());
  std::filesystem::remove_all(d);
  return d;
}

hal::SensorSnapshot standing() {
  hal::SensorSnapshot s{};
  s.body_accel = hal::Acceleration{0, 0, kGravityUmS2};
  return s;
}

// Saves the synthetic scene's cube as CUBE<bank>.BIN.
void save_cube(hal::Storage& st, int bank) {
  auto active = std::make_unique<vision::DefaultCube>(test_fixture::synthetic_cube());
  auto staging = std::make_unique<vision::DefaultCube>();
  std::vector<std::uint8_t> buf(vision::cube_file_capacity_bytes<vision::DefaultCube>());
  vision::CubeStore<vision::DefaultCube> store(st, *active, *staging, buf.data(), buf.size());
  ASSERT_TRUE(store.save_bank(bank).ok());
}

TEST(RobotBallChaser, LoadsTheCubeAtTheFirstFrameAndTracksTheBall) {
  hal::sim::HostDirStorage st(fresh_dir("load"));
  g_storage = &st;
  save_cube(st, 2);
  auto robot = std::make_unique<RobotBallChaser>(&storage, 2);
  EXPECT_FALSE(robot->load_attempted());
  EXPECT_FALSE(robot->cube_loaded());
  const auto frame = test_fixture::synthetic_frame(7);
  robot->on_frame(frame.view, hal::FrameStamp{0, 0}, standing());
  ASSERT_TRUE(robot->cube_loaded()) << vision::cube_store_reason(robot->load_result());
  EXPECT_TRUE(robot->chaser().ball_seen());
  EXPECT_EQ(robot->chaser().phase(), ChasePhase::kTrack);
  // Later frames do not touch the storage again (and do not allocate).
  g_storage = nullptr;
  hal::MotionCommand c{};
  AIBO_EXPECT_NO_ALLOC(c = robot->on_frame(frame.view, hal::FrameStamp{33333, 1}, standing()));
  EXPECT_TRUE(robot->chaser().ball_seen());
  EXPECT_EQ(robot->chaser().frames_refused(), 0u);
  EXPECT_EQ(c.flags, hal::kHasHead | hal::kHasWalk);
}

TEST(RobotBallChaser, WithoutAMapItSearchesAndSaysWhy) {
  hal::sim::HostDirStorage st(fresh_dir("missing"));
  g_storage = &st;
  auto robot = std::make_unique<RobotBallChaser>(&storage, 0);
  const auto frame = test_fixture::synthetic_frame(7);
  for (int i = 0; i < 3; ++i) robot->on_frame(frame.view, hal::FrameStamp{0, 0}, standing());
  EXPECT_TRUE(robot->load_attempted());
  EXPECT_FALSE(robot->cube_loaded());
  EXPECT_EQ(robot->load_result().status, vision::CubeStoreStatus::kNotFound);
  EXPECT_FALSE(robot->chaser().ball_seen());
  EXPECT_EQ(robot->chaser().phase(), ChasePhase::kSearchHead);
  EXPECT_EQ(robot->chaser().frames_refused(), 3u);

  // A corrupt file: refused by the store's verification, same outcome.
  ASSERT_EQ(st.replace("CUBE1.BIN", reinterpret_cast<const std::uint8_t*>("not a cube"), 10),
            hal::Status::kOk);
  auto corrupt = std::make_unique<RobotBallChaser>(&storage, 1);
  corrupt->on_frame(frame.view, hal::FrameStamp{0, 0}, standing());
  EXPECT_EQ(corrupt->load_result().status, vision::CubeStoreStatus::kBadFile);
  EXPECT_FALSE(corrupt->cube_loaded());
  // No storage getter, or a bank outside the eight.
  auto none = std::make_unique<RobotBallChaser>(nullptr);
  none->on_frame(frame.view, hal::FrameStamp{0, 0}, standing());
  EXPECT_EQ(none->load_result().status, vision::CubeStoreStatus::kBadSetup);
  auto bad_bank = std::make_unique<RobotBallChaser>(&storage, vision::kCubeBankSize);
  bad_bank->on_frame(frame.view, hal::FrameStamp{0, 0}, standing());
  EXPECT_EQ(bad_bank->load_result().status, vision::CubeStoreStatus::kBadName);
  g_storage = nullptr;
}

}  // namespace
}  // namespace aibo::behaviour
