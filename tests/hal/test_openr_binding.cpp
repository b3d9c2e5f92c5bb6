// Drives the OPEN-R binding (AiboVision) through the shim exactly as OPEN-R would: the object is
// loaded and connected by the project's stub.cfg/connect.cfg, OVirtualRobotComm delivers image
// and sensor vectors, the firmware consumer runs, joint commands come out of the effector.
#include "hal/ers7/aibo_vision.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hal/demo/brightness_seeker.h"
#include "hal/ers7/openr_backend.h"
#include "openr_fixture.h"
#include "openr_shim/kernel.h"
#include "openr_shim/memory_stick.h"
#include "openr_shim/virtual_robot_comm.h"
#include "test_support/alloc_guard.h"
#include "test_support/golden.h"

extern AiboVision Self;

namespace aibo::hal {
namespace {

// The firmware behind the binding in this test: the brightness seeker, plus an optional walk.
class TestConsumer final : public FrameConsumer {
 public:
  MotionCommand on_frame(const FrameView& f, const FrameStamp& st,
                         const SensorSnapshot& s) override {
    last_snapshot = s;
    last_stamp = st;
    ++calls;
    MotionCommand c = seeker.on_frame(f, st, s);
    if (walk_on) {
      c.flags = static_cast<std::uint8_t>(c.flags | kHasWalk);
      c.walk = walk;
    }
    return c;
  }
  demo::BrightnessSeeker seeker;
  SensorSnapshot last_snapshot{};
  FrameStamp last_stamp{};
  int calls = 0;
  bool walk_on = false;
  WalkRequest walk{};
};
TestConsumer g_consumer;

}  // namespace
}  // namespace aibo::hal

aibo::hal::FrameConsumer& aibo::hal::ers7::frame_consumer() { return aibo::hal::g_consumer; }

namespace aibo::hal {
namespace {

using test::SensorSample;

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  std::string l;
  while (std::getline(in, l)) {
    if (!l.empty()) out.push_back(l);
  }
  return out;
}

std::vector<std::uint8_t> right_brighter_frame(std::uint16_t counter) {
  auto f = test::uniform_frame(50, 128, 128);
  for (int y = 0; y < 160; ++y) {
    for (int x = 104; x < 208; ++x) test::set_band(f, openr::kYOffset, x, y, 150);
  }
  const std::uint8_t cdt[8] = {};
  test::write_tag(f, counter, cdt);
  return f;
}

// Walk requests arrive here (no locomotion object exists yet).
struct WalkProbe {
  OObserver observer;
  std::vector<WalkRequest> received;
  static void on_notify(void* self, const ONotifyEvent& e) {
    auto* p = static_cast<WalkProbe*>(self);
    WalkRequest w{};
    if (e.Data(0) != nullptr && e.Size(0) == sizeof(w)) std::memcpy(&w, e.Data(0), sizeof(w));
    p->received.push_back(w);
    p->observer.AssertReady();
  }
};

class Binding : public ::testing::Test {
 protected:
  void SetUp() override {
    openr_shim::reset();
    openr_shim::memory_stick().format();
    g_consumer.calls = 0;
    g_consumer.walk_on = false;
    probe.received.reserve(16);  // the probe is test code; keep it out of the no-alloc check
    ASSERT_EQ(vrc.install(), oSUCCESS);
    aibo_vision_stub::install();
    for (const auto& l : lines_of(std::string(AIBO_HAL_OPENR_DIR) + "/connect.cfg")) {
      std::istringstream in(l);
      std::string s, o;
      ASSERT_TRUE(static_cast<bool>(in >> s >> o)) << l;
      ASSERT_EQ(openr_shim::connect(s.c_str(), o.c_str()), oSUCCESS);
      ++connect_lines;
    }
    ASSERT_EQ(openr_shim::add_observer("WalkProbe.Walk.WalkRequest.O", &probe.observer, 0, &probe,
                                       &WalkProbe::on_notify),
              oSUCCESS);
    ASSERT_EQ(openr_shim::connect("AiboVision.Walk.WalkRequest.S", "WalkProbe.Walk.WalkRequest.O"),
              oSUCCESS);
    ASSERT_EQ(openr_shim::boot(), oSUCCESS);
    probe.observer.AssertReady();
    openr_shim::run_until_idle();
  }
  void TearDown() override { openr_shim::shutdown(); }

  void send_sensors(std::uint32_t first, const SensorSample& s) {
    auto b = test::sensor_vector(first, std::vector<SensorSample>(4, s));
    auto r = b.region();
    OStatus st = oFAIL;
    // The whole binding path, message in to commands out, never allocates.
    AIBO_EXPECT_NO_ALLOC(st = vrc.publish_sensors(r.get()); openr_shim::run_until_idle());
    ASSERT_EQ(st, oSUCCESS);
  }
  void send_image(const std::vector<std::uint8_t>& frame, std::uint32_t n,
                  std::size_t width = 208, std::size_t cut_bytes = 0) {
    auto b = test::image_vector(frame, n, width);
    RCRegion r(1, 0, b.data(), b.size - cut_bytes);
    OStatus st = oFAIL;
    AIBO_EXPECT_NO_ALLOC(st = vrc.publish_image(&r); openr_shim::run_until_idle());
    ASSERT_EQ(st, oSUCCESS);
  }
  // Frame k of joint j of the newest command the effector received.
  std::int32_t command(int j, int k) {
    const OCommandVectorData* c = vrc.last_command();
    EXPECT_NE(c, nullptr);
    if (c == nullptr) return 0;
    OCommandInfo info{};
    std::memcpy(&info, reinterpret_cast<const byte*>(&c->info[0]) + j * sizeof(OCommandInfo),
                sizeof(info));
    OJointCommandValue2 v{};
    std::memcpy(&v, reinterpret_cast<const byte*>(c) + info.dataOffset + k * sizeof(OCommandValue),
                sizeof(v));
    return v.value;
  }

  openr_shim::VirtualRobotComm& vrc = openr_shim::virtual_robot_comm();
  WalkProbe probe;
  int connect_lines = 0;
  const SensorSample level{degrees_to_urad(-20), 0, degrees_to_urad(10), 0, 0, 9806650};
};

TEST(BindingConfig, HandWrittenStubMatchesStubCfg) {
  const auto lines = lines_of(std::string(AIBO_HAL_OPENR_DIR) + "/stub.cfg");
  std::string object;
  int subjects = -1, observers = -1;
  std::vector<std::string> services;
  for (const auto& l : lines) {
    const auto colon = l.find(':');
    ASSERT_NE(colon, std::string::npos) << l;
    std::string key = l.substr(0, colon), value = l.substr(colon + 1);
    key.erase(key.find_last_not_of(' ') + 1);
    value.erase(0, value.find_first_not_of(' '));
    if (key == "ObjectName") object = value;
    if (key == "NumOfOSubject") subjects = std::stoi(value);
    if (key == "NumOfOObserver") observers = std::stoi(value);
    if (key == "Service") services.push_back(value);
  }
  EXPECT_EQ(object, aibo_vision_stub::kObjectName);
  EXPECT_EQ(subjects, numOfSubject);
  EXPECT_EQ(observers, numOfObserver);
  ASSERT_EQ(services.size(), std::size(aibo_vision_stub::kServices));
  int next_subject = 0, next_observer = 0;
  for (std::size_t i = 0; i < services.size(); ++i) {
    const auto& d = aibo_vision_stub::kServices[i];
    // stubgen2 numbers subjects and observers in the order they appear.
    EXPECT_EQ(d.index, d.subject ? next_subject++ : next_observer++) << d.name;
    EXPECT_EQ(services[i], "\"" + std::string(d.name) + "\", null, " + d.entry);
    EXPECT_EQ(std::string(d.name).substr(std::string(d.name).size() - 2), d.subject ? ".S" : ".O");
  }
}

TEST_F(Binding, ConnectCfgResolvesAndTheObjectStarts) {
  EXPECT_EQ(connect_lines, 3);
  EXPECT_EQ(openr_shim::resolved_connections(), connect_lines + 1);  // + the walk probe
  EXPECT_EQ(openr_shim::counters().unresolved, 0u);
  EXPECT_EQ(openr_shim::robot_state().motor_power, opowerON);
  EXPECT_EQ(openr_shim::robot_state().gains_enabled, 3);
  EXPECT_EQ(openr_shim::robot_state().command_vectors, 2);
}

TEST_F(Binding, AFrameRunsTheFirmwareAndJointCommandsComeOut) {
  openr_shim::advance_time_us(1000000);
  send_sensors(100, level);
  EXPECT_EQ(Self.stats().sensor_frames, 4u);
  const auto frame = right_brighter_frame(9);
  send_image(frame, 31);
  ASSERT_EQ(g_consumer.calls, 1);
  EXPECT_EQ(g_consumer.seeker.mean_left_y(), 50);
  EXPECT_EQ(g_consumer.seeker.mean_right_y(), 150);
  EXPECT_EQ(g_consumer.last_stamp.frame_number, 31u);
  EXPECT_EQ(g_consumer.last_stamp.timestamp_us, 1000000u);  // the OPEN-R clock
  EXPECT_EQ(g_consumer.last_snapshot.frame_number, 103u);  // newest of the four
  EXPECT_EQ(g_consumer.last_snapshot.timestamp_us, 103u * 8000u);
  EXPECT_EQ(Self.stats().images, 1u);
  ASSERT_EQ(vrc.commands_received(), 1u);
  // Pan steps from the measured 0 to -50000 urad (right is brighter) in four 8 ms frames.
  for (int k = 0; k < 4; ++k) EXPECT_EQ(command(1, k), -12500 * (k + 1)) << k;
  EXPECT_EQ(command(0, 3), level.tilt);
  EXPECT_EQ(command(2, 3), level.nod);

  // The head got there; the next target is one more step, and the command starts from the last
  // target.
  SensorSample moved = level;
  moved.pan = -50000;
  send_sensors(104, moved);
  send_image(frame, 32);
  ASSERT_EQ(vrc.commands_received(), 2u);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(command(1, k), -50000 - 12500 * (k + 1)) << k;
  EXPECT_EQ(Self.stats().head_commands, 2u);
}

TEST_F(Binding, BadImagesAreRejectedAndTheFlowGoesOn) {
  send_sensors(0, level);
  const auto frame = right_brighter_frame(1);
  send_image(frame, 1, 104);  // wrong width
  EXPECT_EQ(Self.stats().last_image_status, Status::kBadSize);
  send_image(frame, 2, 208, 1000);  // region shorter than the data
  EXPECT_EQ(Self.stats().last_image_status, Status::kBufferTooSmall);
  std::vector<std::uint8_t> three_bands(frame.begin(), frame.begin() + frame.size() / 2);
  send_image(three_bands, 3);
  EXPECT_EQ(Self.stats().last_image_status, Status::kBadStride);
  EXPECT_EQ(Self.stats().images_rejected, 3u);
  EXPECT_EQ(g_consumer.calls, 0);
  EXPECT_EQ(vrc.commands_received(), 0u);
  // Each rejection is logged, and the observer asked for the next image anyway.
  ASSERT_GE(ers7::log().size(), 3);
  const LogRecord* r = ers7::log().at(ers7::log().size() - 1);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->source, LogSource::kOpenrBinding);
  EXPECT_EQ(r->code, static_cast<std::uint16_t>(Status::kBadStride));
  send_image(frame, 4);
  EXPECT_EQ(g_consumer.calls, 1);
  EXPECT_EQ(Self.stats().last_image_status, Status::kOk);
  EXPECT_EQ(vrc.commands_received(), 1u);
}

TEST_F(Binding, OutOfRangeSensorsAndTargetsAreClamped) {
  SensorSample wild = level;
  wild.pan = degrees_to_urad(-95);  // beyond -88 deg
  wild.tilt = degrees_to_urad(-60);
  wild.nod = 0;  // below the 5 deg this tilt allows
  send_sensors(0, wild);
  send_image(right_brighter_frame(1), 1);
  ASSERT_EQ(g_consumer.calls, 1);
  EXPECT_EQ(g_consumer.last_snapshot.head.pan_urad, ers7::kPanMinUrad);
  EXPECT_EQ(g_consumer.last_snapshot.head.nod_urad, degrees_to_urad(5));
  EXPECT_EQ(g_consumer.last_snapshot.clamped_joints, kPanBit | kNodBit);
  // The seeker asks for -88 deg - 50000 urad: the command stops at the limit.
  ASSERT_EQ(vrc.commands_received(), 1u);
  EXPECT_EQ(command(1, 3), ers7::kPanMinUrad);
  EXPECT_EQ(ers7::motion().clamped(), 1u);
}

TEST_F(Binding, InvalidSensorSignalsAreCountedNotUsed) {
  SensorSample bad = level;
  bad.signal = osensorframeINVALID_SIGNAL;
  send_sensors(0, bad);
  EXPECT_EQ(Self.stats().sensor_rejected, 1u);
  EXPECT_EQ(Self.stats().sensor_frames, 0u);
  SensorSnapshot s{};
  EXPECT_EQ(ers7::hal().sensors.latest(&s), Status::kNotReady);
}

TEST_F(Binding, ABusyEffectorDelaysTheCommandUntilItIsReady) {
  send_sensors(0, level);
  vrc.set_effector_auto_ready(false);
  const auto frame = right_brighter_frame(1);
  send_image(frame, 1);
  ASSERT_EQ(vrc.commands_received(), 1u);
  send_image(frame, 2);  // effector has not asserted ready again
  EXPECT_EQ(vrc.commands_received(), 1u);
  EXPECT_EQ(Self.stats().head_busy, 1u);
  vrc.set_effector_auto_ready(true);
  vrc.effector_assert_ready();
  openr_shim::run_until_idle();
  EXPECT_EQ(vrc.commands_received(), 2u);  // sent from the Ready entry
}

TEST_F(Binding, WalkRequestsGoToTheirSubject) {
  send_sensors(0, level);
  g_consumer.walk_on = true;
  g_consumer.walk = {500, 10, -20};
  send_image(right_brighter_frame(1), 1);
  ASSERT_EQ(probe.received.size(), 1u);
  EXPECT_EQ(probe.received[0].forward_mm_s, kMaxForwardMmS);  // clamped
  EXPECT_EQ(probe.received[0].left_mm_s, 10);
  EXPECT_EQ(probe.received[0].turn_mrad_s, -20);
  EXPECT_EQ(Self.stats().walk_requests, 1u);
}

TEST_F(Binding, AfterDoStopNothingIsDelivered) {
  ASSERT_EQ(openr_shim::shutdown(), oSUCCESS);
  const auto before = openr_shim::counters().delivered;
  send_image(right_brighter_frame(1), 1);
  EXPECT_EQ(g_consumer.calls, 0);
  EXPECT_EQ(openr_shim::counters().delivered, before);
  ASSERT_EQ(openr_shim::boot(), oSUCCESS);  // so TearDown's shutdown has an object to stop
}

// The joint commands of a short scripted run, bit-exact on every target.
TEST_F(Binding, GoldenCommandsOfAScriptedRun) {
  std::vector<std::int64_t> values;
  SensorSample s = level;
  for (int n = 0; n < 6; ++n) {
    send_sensors(static_cast<std::uint32_t>(4 * n), s);
    auto f = right_brighter_frame(static_cast<std::uint16_t>(n));
    if (n >= 3) {  // the light moves to the left
      for (int y = 0; y < 160; ++y) {
        for (int x = 0; x < 208; ++x) test::set_band(f, openr::kYOffset, x, y, x < 104 ? 170 : 60);
      }
    }
    send_image(f, static_cast<std::uint32_t>(n));
    for (int j = 0; j < 3; ++j) {
      for (int k = 0; k < 4; ++k) values.push_back(command(j, k));
    }
    s.pan = command(1, 3);  // the head follows the command
  }
  aibo::test::Golden g("hal_openr_binding");
  EXPECT_TRUE(g.values("head_commands_urad", values));
}

}  // namespace
}  // namespace aibo::hal
