// Body tilt and roll from the accelerometer (firmware/behaviour/body_attitude.h) against a double
// reference over the standing range and beyond, bad readings (zero vector, too weak, too strong,
// overflow-sized, fallen over) and a golden digest.
#include "firmware/behaviour/body_attitude.h"

#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <cstdio>
#include <random>

#include "test_support/golden.h"

namespace aibo::behaviour {
namespace {

constexpr double kG = 9806650.0;  // um/s^2
constexpr double kPi = 3.14159265358979323846;

// The accelerometer reading (um/s^2, rounded) of a body at tilt t, roll r (camera_geometry's
// Rx(roll) Ry(tilt)) under specific force of magnitude m.
hal::Acceleration reading(double t, double r, double m) {
  return hal::Acceleration{static_cast<std::int32_t>(std::lround(-m * std::cos(r) * std::sin(t))),
                           static_cast<std::int32_t>(std::lround(m * std::sin(r))),
                           static_cast<std::int32_t>(std::lround(m * std::cos(r) * std::cos(t)))};
}

// Double reference from the same integers the firmware sees.
void reference(const hal::Acceleration& a, double* t, double* r) {
  const double x = a.x_um_s2, y = a.y_um_s2, z = a.z_um_s2;
  *t = std::atan2(-x, z);
  *r = std::atan2(y, std::sqrt(x * x + z * z));
}

TEST(BodyAttitude, LevelIsExactlyZero) {
  const BodyAttitude a = attitude_from_accel(hal::Acceleration{0, 0, kGravityUmS2});
  EXPECT_EQ(a.status, AttitudeStatus::kOk);
  EXPECT_EQ(a.tilt_urad, 0);
  EXPECT_EQ(a.roll_urad, 0);
}

TEST(BodyAttitude, MatchesADoubleReferenceOverTheStandingRange) {
  double max_ref_urad = 0, max_true_urad = 0;
  int n = 0;
  for (int ti = -44; ti <= 44; ti += 2) {
    for (int ri = -44; ri <= 44; ri += 2) {
      for (double m : {0.55 * kG, kG, 1.45 * kG}) {
        const double t = ti * kPi / 180.0 + 1e-4 * ri, r = ri * kPi / 180.0 - 1e-4 * ti;
        const hal::Acceleration acc = reading(t, r, m);
        const BodyAttitude a = attitude_from_accel(acc);
        ASSERT_EQ(a.status, AttitudeStatus::kOk) << ti << " " << ri << " " << m;
        double rt = 0, rr = 0;
        reference(acc, &rt, &rr);
        max_ref_urad = std::fmax(max_ref_urad, std::fabs(a.tilt_urad - rt * 1e6));
        max_ref_urad = std::fmax(max_ref_urad, std::fabs(a.roll_urad - rr * 1e6));
        max_true_urad = std::fmax(max_true_urad, std::fabs(a.tilt_urad - t * 1e6));
        max_true_urad = std::fmax(max_true_urad, std::fabs(a.roll_urad - r * 1e6));
        ++n;
      }
    }
  }
  std::printf("attitude: %d readings, max error %.3f urad against the double reference, %.3f urad "
              "against the true angles (input rounded to 1 um/s^2)\n",
              n, max_ref_urad, max_true_urad);
  // Rounding to 1 urad (0.5) plus CORDIC (0.035) plus the floor root (< 0.2).
  EXPECT_LE(max_ref_urad, 1.0);
  EXPECT_LE(max_true_urad, 1.5);
}

// The simulator rotates the body as Ry(pitch) Rx(roll): same gravity direction, so the angles in
// camera_geometry's order are atan2(sin p, cos p cos r) and asin(cos p sin r).
TEST(BodyAttitude, SimulatorOrderGivesTheSameGravityDirection) {
  for (double p : {-0.05, 0.02, 0.3}) {
    for (double r : {-0.03, 0.0, 0.2}) {
      const double g = 9.81e6;
      const hal::Acceleration acc{
          static_cast<std::int32_t>(std::lround(-g * std::sin(p))),
          static_cast<std::int32_t>(std::lround(g * std::cos(p) * std::sin(r))),
          static_cast<std::int32_t>(std::lround(g * std::cos(p) * std::cos(r)))};
      const BodyAttitude a = attitude_from_accel(acc);
      ASSERT_EQ(a.status, AttitudeStatus::kOk);
      EXPECT_NEAR(a.tilt_urad, std::atan2(std::sin(p), std::cos(p) * std::cos(r)) * 1e6, 1.5);
      EXPECT_NEAR(a.roll_urad, std::asin(std::cos(p) * std::sin(r)) * 1e6, 1.5);
      // And within pitch * roll of the simulator's own angles.
      EXPECT_NEAR(a.tilt_urad, p * 1e6, std::fabs(p * r * r) * 1e6 + 2);
      EXPECT_NEAR(a.roll_urad, r * 1e6, std::fabs(p * p * r) * 1e6 + 2);
    }
  }
}

TEST(BodyAttitude, SignsFollowTheCameraGeometry) {
  // Nose down: gravity's "up" leans backwards (-x), tilt positive.
  EXPECT_GT(attitude_from_accel(reading(0.1, 0, kG)).tilt_urad, 0);
  EXPECT_GT(attitude_from_accel(hal::Acceleration{-1000000, 0, kGravityUmS2}).tilt_urad, 0);
  // Right side down: "up" leans to the left (+y), roll positive.
  EXPECT_GT(attitude_from_accel(hal::Acceleration{0, 1000000, kGravityUmS2}).roll_urad, 0);
}

TEST(BodyAttitude, BadReadingsHaveADefinedOutcome) {
  struct Case {
    hal::Acceleration a;
    AttitudeStatus want;
  };
  const Case cases[] = {
      {{0, 0, 0}, AttitudeStatus::kNoGravity},  // a backend before its first sensor frame
      {{0, 0, kMinGravityUmS2 - 1}, AttitudeStatus::kNoGravity},
      {{0, 0, kMinGravityUmS2}, AttitudeStatus::kOk},
      {{0, 0, kMaxGravityUmS2}, AttitudeStatus::kOk},
      {{0, 0, kMaxGravityUmS2 + 1}, AttitudeStatus::kTooStrong},
      {{1, 1, kMaxGravityUmS2}, AttitudeStatus::kTooStrong},
      {{INT_MIN, INT_MIN, INT_MIN}, AttitudeStatus::kTooStrong},
      {{INT_MAX, INT_MAX, INT_MAX}, AttitudeStatus::kTooStrong},
      {{INT_MIN, 0, 0}, AttitudeStatus::kTooStrong},
      {{0, 0, INT_MIN}, AttitudeStatus::kTooStrong},
      {{0, INT_MAX, INT_MIN}, AttitudeStatus::kTooStrong},
      {{0, 0, -kGravityUmS2}, AttitudeStatus::kNotStanding},  // upside down
      {{kGravityUmS2, 0, 0}, AttitudeStatus::kNotStanding},   // sitting on its tail
      {{0, -kGravityUmS2, 0}, AttitudeStatus::kNotStanding},  // on its left side
  };
  for (const Case& c : cases) {
    const BodyAttitude a = attitude_from_accel(c.a);
    EXPECT_EQ(a.status, c.want) << c.a.x_um_s2 << " " << c.a.y_um_s2 << " " << c.a.z_um_s2 << ": "
                                << attitude_status_name(a.status);
    if (c.want == AttitudeStatus::kNoGravity || c.want == AttitudeStatus::kTooStrong) {
      EXPECT_EQ(a.tilt_urad, 0);
      EXPECT_EQ(a.roll_urad, 0);
    }
  }
  // Fallen over, the measured angles are still reported.
  EXPECT_NEAR(attitude_from_accel(hal::Acceleration{0, 0, -kGravityUmS2}).tilt_urad, 3141593, 1);
  EXPECT_NEAR(attitude_from_accel(hal::Acceleration{kGravityUmS2, 0, 0}).tilt_urad, -1570796, 1);
  EXPECT_NEAR(attitude_from_accel(hal::Acceleration{0, -kGravityUmS2, 0}).roll_urad, -1570796, 1);
  // 46 deg is not standing, 44 deg is.
  EXPECT_EQ(attitude_from_accel(reading(46 * kPi / 180, 0, kG)).status, AttitudeStatus::kNotStanding);
  EXPECT_EQ(attitude_from_accel(reading(0, -46 * kPi / 180, kG)).status, AttitudeStatus::kNotStanding);
  EXPECT_EQ(attitude_from_accel(reading(44 * kPi / 180, -44 * kPi / 180, kG)).status,
            AttitudeStatus::kOk);
}

// Any int32 triple: a status consistent with the magnitude (computed in long double), angles only
// for plausible gravity, and never a crash (the sanitizer build checks for UB).
TEST(BodyAttitude, RandomTriplesAreClassifiedByMagnitude) {
  std::mt19937 rng(42);
  std::uniform_int_distribution<std::int32_t> wide(INT_MIN, INT_MAX);
  std::uniform_int_distribution<std::int32_t> near_g(-16000000, 16000000);
  for (int i = 0; i < 20000; ++i) {
    std::uniform_int_distribution<std::int32_t>& d = (i % 2 == 0) ? wide : near_g;
    const hal::Acceleration a{d(rng), d(rng), d(rng)};
    const long double x = a.x_um_s2, y = a.y_um_s2, z = a.z_um_s2;
    const long double m = std::sqrt(x * x + y * y + z * z);
    const BodyAttitude r = attitude_from_accel(a);
    if (m < kMinGravityUmS2) {
      EXPECT_EQ(r.status, AttitudeStatus::kNoGravity);
    } else if (m > kMaxGravityUmS2) {
      EXPECT_EQ(r.status, AttitudeStatus::kTooStrong);
    } else {
      ASSERT_TRUE(r.status == AttitudeStatus::kOk || r.status == AttitudeStatus::kNotStanding);
      double rt = 0, rr = 0;
      reference(a, &rt, &rr);
      EXPECT_NEAR(r.tilt_urad, rt * 1e6, 1.0);
      EXPECT_NEAR(r.roll_urad, rr * 1e6, 1.0);
    }
  }
}

TEST(BodyAttitude, Golden) {
  // Integer inputs only (no libm), so every target digests the same readings.
  test::Digest d;
  for (std::int32_t x = -12000000; x <= 12000000; x += 1500001) {
    for (std::int32_t y = -12000000; y <= 12000000; y += 2000003) {
      for (std::int32_t z = -15000000; z <= 15000000; z += 2500007) {
        const BodyAttitude a = attitude_from_accel(hal::Acceleration{x, y, z});
        d.add_i32(a.tilt_urad).add_i32(a.roll_urad).add_u8(static_cast<std::uint8_t>(a.status));
      }
    }
  }
  test::Golden g("behaviour_attitude");
  EXPECT_TRUE(g.digest("grid", d));
}

}  // namespace
}  // namespace aibo::behaviour
