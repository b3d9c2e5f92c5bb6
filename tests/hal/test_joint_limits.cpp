#include <gtest/gtest.h>

#include <cmath>

#include "frame_fixture.h"
#include "hal/demo/brightness_seeker.h"
#include "hal/joint_limits.h"
#include "hal/motion.h"
#include "hal/sensors.h"
#include "hal/storage.h"
#include "test_support/alloc_guard.h"

namespace aibo::hal {
namespace {

namespace E = ers7;

TEST(JointLimits, DegreesConvertToTheNearestMicroRadian) {
  for (int deg = -360; deg <= 360; ++deg) {
    const double ref = std::round(deg * 3.14159265358979323846 / 180.0 * 1e6);
    EXPECT_EQ(degrees_to_urad(deg), static_cast<std::int32_t>(ref)) << deg;
  }
  static_assert(degrees_to_urad(-75) == -1308997, "tilt min");
  static_assert(degrees_to_urad(88) == 1535890, "pan max");
  static_assert(degrees_to_urad(45) == 785398, "nod max");
}

TEST(JointLimits, RangesAndTheTiltNodCoupling) {
  const auto deg = degrees_to_urad;
  EXPECT_EQ(check_head_angles({deg(-75), deg(-88), deg(45)}), Status::kOk);
  EXPECT_EQ(check_head_angles({deg(0), deg(88), deg(-5)}), Status::kOk);
  EXPECT_EQ(check_head_angles({deg(-75) - 1, 0, deg(10)}), Status::kOutOfRange);
  EXPECT_EQ(check_head_angles({1, 0, 0}), Status::kOutOfRange);
  EXPECT_EQ(check_head_angles({0, deg(88) + 1, 0}), Status::kOutOfRange);
  EXPECT_EQ(check_head_angles({0, 0, deg(45) + 1}), Status::kOutOfRange);
  // Low tilt: nod must be >= 5 deg; high tilt: >= -5 deg; nod's own -15 never binds.
  EXPECT_EQ(check_head_angles({deg(-60), 0, deg(5)}), Status::kOk);
  EXPECT_EQ(check_head_angles({deg(-60), 0, deg(5) - 1}), Status::kOutOfRange);
  EXPECT_EQ(check_head_angles({deg(-20), 0, deg(-5)}), Status::kOk);
  EXPECT_EQ(check_head_angles({deg(-20), 0, deg(-5) - 1}), Status::kOutOfRange);
  EXPECT_EQ(check_head_angles({deg(-20), 0, deg(-15)}), Status::kOutOfRange);
  // The overlap -40..-39: both statements hold, so the stricter (5 deg) applies up to -39.
  EXPECT_EQ(nod_min_for_tilt(deg(-40)), deg(5));
  EXPECT_EQ(nod_min_for_tilt(deg(-39)), deg(5));
  EXPECT_EQ(nod_min_for_tilt(deg(-39) + 1), deg(-5));
}

TEST(JointLimits, ClampHasADefinedOutcome) {
  const auto deg = degrees_to_urad;
  HeadAngles out{};
  std::uint8_t moved = 0xff;
  EXPECT_EQ(clamp_head_angles({deg(-30), deg(10), deg(20)}, &out, &moved), Status::kOk);
  EXPECT_EQ(moved, 0);
  EXPECT_EQ(out, (HeadAngles{deg(-30), deg(10), deg(20)}));

  EXPECT_EQ(clamp_head_angles({INT32_MIN, INT32_MAX, INT32_MIN}, &out, &moved), Status::kClamped);
  EXPECT_EQ(out, (HeadAngles{E::kTiltMinUrad, E::kPanMaxUrad, deg(5)}));
  EXPECT_EQ(moved, kTiltBit | kPanBit | kNodBit);

  // Nod is clamped against the tilt it ends up with, not the one asked for.
  EXPECT_EQ(clamp_head_angles({deg(10), 0, deg(-10)}, &out, &moved), Status::kClamped);
  EXPECT_EQ(out, (HeadAngles{0, 0, deg(-5)}));
  EXPECT_EQ(moved, kTiltBit | kNodBit);
  EXPECT_EQ(clamp_head_angles({deg(-50), 0, 0}, &out, &moved), Status::kClamped);
  EXPECT_EQ(out.nod_urad, deg(5));
  EXPECT_EQ(moved, kNodBit);
  EXPECT_EQ(clamp_head_angles({0, 0, 0}, nullptr), Status::kNullArgument);
}

TEST(JointLimits, ClampedAnglesAreAlwaysLegal) {
  // A sweep over and beyond every range, coarse enough for qemu.
  int checked = 0;
  for (std::int64_t t = -2000000; t <= 500000; t += 37813) {
    for (std::int64_t n = -1000000; n <= 1000000; n += 29717) {
      for (std::int64_t p : {-3000000LL, -1535890LL, 0LL, 1535891LL}) {
        HeadAngles out{};
        const HeadAngles in{static_cast<std::int32_t>(t), static_cast<std::int32_t>(p),
                            static_cast<std::int32_t>(n)};
        const Status s = clamp_head_angles(in, &out);
        ASSERT_EQ(check_head_angles(out), Status::kOk);
        ASSERT_EQ(s == Status::kOk, check_head_angles(in) == Status::kOk);
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST(Motion, SanitizeClampsAndZeroesUnflaggedParts) {
  MotionCommand in{};
  in.flags = kHasWalk | 0x80;
  in.walk = {1000, -1000, 5};
  in.head = {123, 456, 789};
  MotionCommand out{};
  EXPECT_EQ(sanitize_motion(in, &out), Status::kClamped);
  EXPECT_EQ(out.flags, kHasWalk);
  EXPECT_EQ(out.walk.forward_mm_s, kMaxForwardMmS);
  EXPECT_EQ(out.walk.left_mm_s, -kMaxLeftMmS);
  EXPECT_EQ(out.walk.turn_mrad_s, 5);
  EXPECT_EQ(out.head, (HeadAngles{0, 0, 0}));
  in.flags = kHasHead;
  in.head = {0, 0, 0};
  EXPECT_EQ(sanitize_motion(in, &out), Status::kOk);
  WalkRequest w{};
  EXPECT_EQ(clamp_walk({INT32_MIN, INT32_MAX, INT32_MIN}, &w), Status::kClamped);
  EXPECT_EQ(w.turn_mrad_s, -kMaxTurnMradS);
}

TEST(SensorQueue, ClampsOnEntryAndDropsTheOldestWhenFull) {
  SensorFrameQueue q;
  SensorSnapshot s{};
  EXPECT_EQ(q.latest(&s), Status::kNotReady);
  EXPECT_EQ(q.pop(&s), Status::kNotReady);
  for (int i = 0; i < kSensorQueueFrames + 5; ++i) {
    SensorFrame f{};
    f.frame_number = static_cast<std::uint32_t>(i);
    f.head = {0, i == 3 ? degrees_to_urad(100) : 0, 0};
    Status st = Status::kCount;
    AIBO_EXPECT_NO_ALLOC(st = q.push(f));
    EXPECT_EQ(st, i == 3 ? Status::kClamped : Status::kOk);
  }
  EXPECT_EQ(q.size(), kSensorQueueFrames);
  EXPECT_EQ(q.overruns(), 5u);
  ASSERT_EQ(q.latest(&s), Status::kOk);
  EXPECT_EQ(s.frame_number, static_cast<std::uint32_t>(kSensorQueueFrames + 4));
  for (int i = 0; i < kSensorQueueFrames; ++i) {
    ASSERT_EQ(q.pop(&s), Status::kOk);
    EXPECT_EQ(s.frame_number, static_cast<std::uint32_t>(i + 5));
  }
  EXPECT_EQ(q.pop(&s), Status::kNotReady);
}

TEST(Storage, FileNamesFollowTheMemoryStickRule) {
  for (const char* good : {"A", "CUBE", "MAP_01", "CUBE.DAT", "X.Y", "ABCDEF.123", "_"}) {
    EXPECT_EQ(check_file_name(good), Status::kOk) << good;
  }
  for (const char* bad : {"", "ABCDEFG", "cube.dat", "CUBE.", ".DAT", "CUBE.DATA", "A.B.C",
                          "A/B", "../ETC", "CUBE~N", "A B", "CUBE.D~T"}) {
    EXPECT_EQ(check_file_name(bad), Status::kBadName) << bad;
  }
  EXPECT_EQ(check_file_name(nullptr), Status::kNullArgument);
  // An unterminated name: the check stops reading after kMaxFileNameChars + 1 characters.
  const char unterminated[7] = {'A', 'B', 'C', 'D', 'E', 'F', 'G'};
  EXPECT_EQ(check_file_name(unterminated), Status::kBadName);
}

TEST(BrightnessSeeker, TurnsTowardsTheBrighterHalf) {
  auto f = test::uniform_frame(60, 128, 128);
  for (int y = 0; y < 160; ++y) {
    for (int x = 0; x < 104; ++x) test::set_band(f, openr::kYOffset, x, y, 160);
  }
  FrameView v;
  ASSERT_EQ(FrameView::make(f.data(), f.size(), openr_high_layer_geometry(), &v), Status::kOk);
  demo::BrightnessSeeker seeker;
  SensorSnapshot s{};
  s.head = {degrees_to_urad(-20), 1000, degrees_to_urad(10)};
  MotionCommand cmd{};
  AIBO_EXPECT_NO_ALLOC(cmd = seeker.on_frame(v, FrameStamp{}, s));
  EXPECT_EQ(seeker.mean_left_y(), 160);
  EXPECT_EQ(seeker.mean_right_y(), 60);
  // 100 levels * 2000 urad > the 50000 urad step limit.
  EXPECT_EQ(cmd.flags, kHasHead);
  EXPECT_EQ(cmd.head.pan_urad, 1000 + demo::kMaxPanStepUrad);
  EXPECT_EQ(cmd.head.tilt_urad, s.head.tilt_urad);
  // Mean over image pixels only (16 tag pixels of the left half excluded).
  const std::int64_t left = 104 * 160 - 16, right = 104 * 160;
  EXPECT_EQ(seeker.mean_y(), static_cast<std::int32_t>((left * 160 + right * 60) / (left + right)));
  const auto dark_left = test::uniform_frame(100, 128, 128);
  ASSERT_EQ(FrameView::make(dark_left.data(), dark_left.size(), openr_high_layer_geometry(), &v),
            Status::kOk);
  cmd = seeker.on_frame(v, FrameStamp{}, s);
  EXPECT_EQ(cmd.head.pan_urad, 1000);  // balanced: no step
}

}  // namespace
}  // namespace aibo::hal
