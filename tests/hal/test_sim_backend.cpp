#include "hal/sim/sim_backend.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "frame_fixture.h"
#include "hal/demo/brightness_seeker.h"
#include "test_support/alloc_guard.h"

namespace aibo::hal::sim {
namespace {

std::string fresh_dir(const char* tag) {
  const std::string d = ::testing::TempDir() + "aibo_hal_" + tag + "_" + std::to_string(::getpid());
  std::filesystem::remove_all(d);
  return d;
}

std::vector<std::uint8_t> bytes_of(const std::string& s) { return {s.begin(), s.end()}; }

std::string read_all(Storage& st, const char* name, Status* status) {
  std::vector<std::uint8_t> buf(4096);
  std::size_t n = 0;
  *status = st.read(name, buf.data(), buf.size(), &n);
  return std::string(buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(n));
}

TEST(SimClock, AdvancesOnlyWhenTheSimulatorSteps) {
  SimClock c;
  const Clock& firmware_view = c;
  EXPECT_EQ(firmware_view.now_us(), 0u);
  EXPECT_EQ(firmware_view.now_us(), 0u);  // reading does not move time
  c.advance_us(8000);
  c.advance_us(25333);
  EXPECT_EQ(firmware_view.now_us(), 33333u);
}

TEST(SimCamera, ChecksFramesAndHandsEachOutOnce) {
  SimClock clock;
  SimCamera cam(clock);
  FrameView v;
  FrameStamp st{};
  EXPECT_EQ(cam.read_frame(&v, &st), Status::kNotReady);
  const auto f = hal::test::generated_frame(7);
  FrameGeometry bad = openr_high_layer_geometry();
  bad.row_stride_bytes = 208 * 3;
  EXPECT_EQ(cam.set_frame(f.data(), f.size(), bad, 1), Status::kBadStride);
  EXPECT_EQ(cam.set_frame(f.data(), 1000, openr_high_layer_geometry(), 1), Status::kBufferTooSmall);
  bad = openr_high_layer_geometry();
  bad.data_type = 19;
  EXPECT_EQ(cam.set_frame(f.data(), f.size(), bad, 1), Status::kBadType);
  EXPECT_EQ(cam.rejected(), 3u);
  EXPECT_EQ(cam.read_frame(&v, &st), Status::kNotReady);
  clock.advance_us(33333);
  ASSERT_EQ(cam.set_frame(f.data(), f.size(), openr_high_layer_geometry(), 42), Status::kOk);
  Status s = Status::kCount;
  AIBO_EXPECT_NO_ALLOC(s = cam.read_frame(&v, &st));
  ASSERT_EQ(s, Status::kOk);
  EXPECT_EQ(st.frame_number, 42u);
  EXPECT_EQ(st.timestamp_us, 33333u);
  EXPECT_EQ(v.frame_counter(), 7);
  EXPECT_EQ(cam.read_frame(&v, &st), Status::kNotReady);
  EXPECT_FALSE(v.valid());
}

TEST(SimMotion, SanitisesAndKeepsTheNewest) {
  SimMotion m;
  MotionCommand c{};
  c.flags = kHasHead;
  c.head = {0, degrees_to_urad(120), 0};
  EXPECT_EQ(m.send(c), Status::kClamped);
  c.head.pan_urad = 5;
  EXPECT_EQ(m.send(c), Status::kOk);
  MotionCommand out{};
  ASSERT_TRUE(m.take(&out));
  EXPECT_EQ(out.head.pan_urad, 5);
  EXPECT_FALSE(m.take(&out));
  EXPECT_EQ(m.sent(), 2u);
  EXPECT_EQ(m.clamped(), 1u);
  EXPECT_EQ(m.replaced(), 1u);
}

TEST(HostDirStorage, ReadWriteReplace) {
  HostDirStorage st(fresh_dir("rw"));
  const auto a = bytes_of("colour cube v1");
  const auto b = bytes_of("colour cube v2, longer");
  Status s;
  EXPECT_EQ(st.write("CUBE.DAT", a.data(), a.size()), Status::kOk);
  EXPECT_EQ(read_all(st, "CUBE.DAT", &s), "colour cube v1");
  EXPECT_EQ(s, Status::kOk);
  EXPECT_EQ(st.write("CUBE.DAT", b.data(), b.size()), Status::kExists);
  EXPECT_EQ(st.replace("CUBE.DAT", b.data(), b.size()), Status::kOk);
  EXPECT_EQ(read_all(st, "CUBE.DAT", &s), "colour cube v2, longer");
  EXPECT_EQ(st.replace("NEW", a.data(), a.size()), Status::kOk);  // replace also creates
  EXPECT_EQ(st.write("EMPTY", nullptr, 0), Status::kOk);
  EXPECT_EQ(read_all(st, "EMPTY", &s), "");
  EXPECT_EQ(s, Status::kOk);
}

TEST(HostDirStorage, ErrorsHaveStatuses) {
  HostDirStorage st(fresh_dir("err"));
  const auto a = bytes_of("0123456789");
  std::uint8_t buf[4] = {9, 9, 9, 9};
  std::size_t n = 77;
  EXPECT_EQ(st.read("NOFILE", buf, sizeof(buf), &n), Status::kNotFound);
  EXPECT_EQ(n, 0u);
  ASSERT_EQ(st.write("TEN", a.data(), a.size()), Status::kOk);
  // A read buffer shorter than the file: status, needed size, buffer untouched.
  EXPECT_EQ(st.read("TEN", buf, sizeof(buf), &n), Status::kBufferTooSmall);
  EXPECT_EQ(n, 10u);
  EXPECT_EQ(buf[0], 9);
  for (const char* bad : {"ten", "../TEN", "TOOLONGNAME", "", "A.LONG"}) {
    EXPECT_EQ(st.read(bad, buf, sizeof(buf), &n), Status::kBadName) << bad;
    EXPECT_EQ(st.write(bad, a.data(), a.size()), Status::kBadName) << bad;
    EXPECT_EQ(st.replace(bad, a.data(), a.size()), Status::kBadName) << bad;
  }
  EXPECT_EQ(st.read(nullptr, buf, sizeof(buf), &n), Status::kNullArgument);
  EXPECT_EQ(st.read("TEN", buf, sizeof(buf), nullptr), Status::kNullArgument);
  EXPECT_EQ(st.write("X", nullptr, 3), Status::kNullArgument);
}

TEST(HostDirStorage, FullMediumKeepsTheOldFile) {
  HostDirStorage st(fresh_dir("full"));
  st.set_capacity_bytes(16);
  const auto small = bytes_of("0123456789");
  const auto big = bytes_of("0123456789abcdefg");
  Status s;
  ASSERT_EQ(st.write("A", small.data(), small.size()), Status::kOk);
  EXPECT_EQ(st.replace("A", big.data(), big.size()), Status::kNoSpace);
  EXPECT_EQ(read_all(st, "A", &s), "0123456789");
  EXPECT_EQ(st.write("B", small.data(), small.size()), Status::kNoSpace);  // 10 + 10 > 16
  EXPECT_EQ(read_all(st, "B", &s), "");
  EXPECT_EQ(s, Status::kNotFound);
}

TEST(HostDirStorage, APowerCutDuringReplaceNeverLosesTheOldFile) {
  HostDirStorage st(fresh_dir("cut"));
  const auto old_bytes = bytes_of("the old file, complete");
  const auto new_bytes = bytes_of("the new file, also complete and longer");
  Status s;
  ASSERT_EQ(st.write("MAP", old_bytes.data(), old_bytes.size()), Status::kOk);
  for (std::uint64_t cut = 0; cut < new_bytes.size(); cut += 5) {
    st.cut_power_after(cut);
    EXPECT_EQ(st.replace("MAP", new_bytes.data(), new_bytes.size()), Status::kIoError);
    EXPECT_EQ(read_all(st, "MAP", &s), "the old file, complete") << cut;
    EXPECT_EQ(s, Status::kOk);
  }
  st.cut_power_after(3);
  EXPECT_EQ(st.write("FRESH", new_bytes.data(), new_bytes.size()), Status::kIoError);
  read_all(st, "FRESH", &s);
  EXPECT_EQ(s, Status::kNotFound);  // an interrupted create leaves no half file
  EXPECT_EQ(st.replace("MAP", new_bytes.data(), new_bytes.size()), Status::kOk);
  EXPECT_EQ(read_all(st, "MAP", &s), "the new file, also complete and longer");
}

TEST(SimLog, KeepsFixedSizeRecordsAndCountsDrops) {
  SimLog log;
  LogRecord r{};
  r.code = 5;
  r.values[3] = -7;
  log.write(r);
  ASSERT_EQ(log.records().size(), 1u);
  EXPECT_EQ(log.records()[0].values[3], -7);
  EXPECT_EQ(log.dropped(), 0u);
}

// The firmware's side of the loop, written only against the Hal: what host_sim will drive.
void firmware_step(const Hal& hal, FrameConsumer& consumer) {
  FrameView v;
  FrameStamp st{};
  if (hal.camera.read_frame(&v, &st) != Status::kOk) return;
  SensorSnapshot s{};
  static_cast<void>(hal.sensors.latest(&s));
  hal.motion.send(consumer.on_frame(v, st, s));
}

TEST(SimBackend, DrivesAFirmwareLoopThroughTheHal) {
  SimBackend sim(fresh_dir("loop"));
  demo::BrightnessSeeker seeker;
  auto frame = hal::test::uniform_frame(40, 128, 128);
  for (int y = 0; y < 160; ++y) {
    for (int x = 104; x < 208; ++x) hal::test::set_band(frame, openr::kYOffset, x, y, 200);
  }
  std::int32_t pan = 0;
  for (int step = 0; step < 5; ++step) {
    for (int k = 0; k < kSensorFramesPerBuffer; ++k) {
      SensorFrame f{};
      f.timestamp_us = sim.clock.now_us();
      f.head = {degrees_to_urad(-10), pan, 0};
      ASSERT_EQ(sim.sensors.push(f), Status::kOk);
      sim.clock.advance_us(kSensorFramePeriodUs);
    }
    ASSERT_EQ(sim.camera.set_frame(frame.data(), frame.size(), openr_high_layer_geometry(),
                                   static_cast<std::uint32_t>(step)),
              Status::kOk);
    AIBO_EXPECT_NO_ALLOC(firmware_step(sim.hal(), seeker));
    MotionCommand cmd{};
    ASSERT_TRUE(sim.motion.take(&cmd));
    EXPECT_EQ(cmd.head.pan_urad, pan - demo::kMaxPanStepUrad);  // right is brighter: pan right
    pan = cmd.head.pan_urad;
  }
  EXPECT_EQ(sim.clock.now_us(), 5u * 4u * kSensorFramePeriodUs);
}

}  // namespace
}  // namespace aibo::hal::sim
