// Deterministic elementary functions for the simulator core.
//
// The simulator must give byte-identical frames on the host (x86-64, SSE2), the ERS-7 build
// (mipsel) and the big-endian MIPS build. IEEE-754 guarantees correctly rounded + - * / and
// sqrt, but libm's sin/cos/exp/log/pow differ between C libraries, so the core never calls them:
// these versions use only + - * / and sqrt (and exact integer conversions), evaluated in a fixed
// order. -std=c++17 keeps -ffp-contract=off, so no fused multiply-add changes a rounding.
// Accuracy is about 1e-15 relative, far more than rendering needs; what matters is that every
// target computes the same bits.
#ifndef AIBO_HOST_SIM_DET_MATH_H
#define AIBO_HOST_SIM_DET_MATH_H

#include <cstdint>

namespace aibo::sim::dm {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTwoPi = 6.28318530717958647692;
inline constexpr double kHalfPi = 1.57079632679489661923;
inline constexpr double kLn2 = 0.69314718055994530942;

inline double deg_to_rad(double deg) { return deg * (kPi / 180.0); }
inline double rad_to_deg(double rad) { return rad * (180.0 / kPi); }

// Round half away from zero to an integer; |x| must be below 2^62.
std::int64_t round_to_i64(double x);
// Largest integer <= x; |x| must be below 2^62.
double floor(double x);
// IEEE sqrt (correctly rounded on every target); 0 for x <= 0.
inline double sqrt(double x) { return x > 0.0 ? __builtin_sqrt(x) : 0.0; }
double sin(double x);
double cos(double x);
void sincos(double x, double* s, double* c);
double atan2(double y, double x);  // in (-pi, pi]; 0 for (0, 0)
double exp(double x);              // clamps to [0, 1e300] outside about [-700, 690]
double log(double x);              // natural log; -1e300 for x <= 0
double pow(double base, double e); // base > 0 (0 for base <= 0)
// Angle wrapped into (-pi, pi].
double wrap_angle(double a);

}  // namespace aibo::sim::dm

#endif
