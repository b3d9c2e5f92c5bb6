#include "host_sim/det_math.h"

namespace aibo::sim::dm {
namespace {

// Cody-Waite split of pi/2 so that x - k*pi/2 stays accurate for the angles the simulator sees
// (|x| below a few thousand radians).
constexpr double kHalfPiHi = 1.57079632673412561417e+00;
constexpr double kHalfPiLo = 6.07710050650619224932e-11;

// Taylor polynomials on |x| <= pi/4 (truncation below 1e-17), Horner order fixed.
double sin_kernel(double x) {
  const double x2 = x * x;
  double p = 1.0 / 355687428096000.0;       // 1/17!
  p = p * x2 - 1.0 / 1307674368000.0;       // 1/15!
  p = p * x2 + 1.0 / 6227020800.0;          // 1/13!
  p = p * x2 - 1.0 / 39916800.0;            // 1/11!
  p = p * x2 + 1.0 / 362880.0;              // 1/9!
  p = p * x2 - 1.0 / 5040.0;                // 1/7!
  p = p * x2 + 1.0 / 120.0;                 // 1/5!
  p = p * x2 - 1.0 / 6.0;
  return x + x * x2 * p;
}

double cos_kernel(double x) {
  const double x2 = x * x;
  double p = 1.0 / 6402373705728000.0;      // 1/18!
  p = p * x2 - 1.0 / 20922789888000.0;      // 1/16!
  p = p * x2 + 1.0 / 87178291200.0;         // 1/14!
  p = p * x2 - 1.0 / 479001600.0;           // 1/12!
  p = p * x2 + 1.0 / 3628800.0;             // 1/10!
  p = p * x2 - 1.0 / 40320.0;               // 1/8!
  p = p * x2 + 1.0 / 720.0;                 // 1/6!
  p = p * x2 - 1.0 / 24.0;
  p = p * x2 + 0.5;
  return 1.0 - x2 * p;
}

// atan on [0, 1] after reduction to |t| <= tan(pi/12).
double atan_unit(double x) {
  // atan(x) = pi/6 + atan((x - 1/sqrt3) / (1 + x/sqrt3)) for x > tan(pi/12).
  constexpr double kTan15 = 0.26794919243112270647;
  constexpr double kInvSqrt3 = 0.57735026918962576451;
  double offset = 0.0;
  if (x > kTan15) {
    x = (x - kInvSqrt3) / (1.0 + x * kInvSqrt3);
    offset = kPi / 6.0;
  }
  const double x2 = x * x;
  // Series to x^29: |x| <= 0.268 so the tail is below 1e-17.
  double p = 0.0;
  for (int k = 14; k >= 1; --k) {
    const double term = 1.0 / static_cast<double>(2 * k + 1);
    p = (k % 2 == 1 ? -term : term) + x2 * p;
  }
  return offset + x + x * x2 * p;
}

}  // namespace

std::int64_t round_to_i64(double x) {
  if (x >= 0.0) return static_cast<std::int64_t>(x + 0.5);
  return -static_cast<std::int64_t>(-x + 0.5);
}

double floor(double x) {
  const double t = static_cast<double>(static_cast<std::int64_t>(x));
  return t > x ? t - 1.0 : t;
}

void sincos(double x, double* s, double* c) {
  const double kd = floor(x * (2.0 / kPi) + 0.5);
  const double r = (x - kd * kHalfPiHi) - kd * kHalfPiLo;
  const std::int64_t k = static_cast<std::int64_t>(kd);
  const double sr = sin_kernel(r);
  const double cr = cos_kernel(r);
  switch (static_cast<int>(k & 3)) {
    case 0: *s = sr; *c = cr; break;
    case 1: *s = cr; *c = -sr; break;
    case 2: *s = -sr; *c = -cr; break;
    default: *s = -cr; *c = sr; break;
  }
}

double sin(double x) {
  double s = 0.0, c = 0.0;
  sincos(x, &s, &c);
  return s;
}

double cos(double x) {
  double s = 0.0, c = 0.0;
  sincos(x, &s, &c);
  return c;
}

double atan2(double y, double x) {
  if (x == 0.0 && y == 0.0) return 0.0;
  const double ax = x < 0.0 ? -x : x;
  const double ay = y < 0.0 ? -y : y;
  double a = 0.0;
  if (ay <= ax) {
    a = atan_unit(ay / ax);
  } else {
    a = kHalfPi - atan_unit(ax / ay);
  }
  if (x < 0.0) a = kPi - a;
  return y < 0.0 ? -a : a;
}

double exp(double x) {
  if (x > 690.0) return 1e300;
  if (x < -700.0) return 0.0;
  // x = k ln2 + r, |r| <= ln2/2; exp(r) by Taylor to r^18 (error below 1e-17).
  const double kd = floor(x / kLn2 + 0.5);
  const double r = x - kd * kLn2;
  double p = 1.0;
  for (int n = 18; n >= 1; --n) p = 1.0 + p * r / static_cast<double>(n);
  // Scale by 2^k with exact multiplications.
  std::int64_t k = static_cast<std::int64_t>(kd);
  double scale = 1.0;
  const double step = k >= 0 ? 2.0 : 0.5;
  if (k < 0) k = -k;
  double pw = step;
  while (k > 0) {
    if (k & 1) scale *= pw;
    pw *= pw;
    k >>= 1;
  }
  return p * scale;
}

double log(double x) {
  if (!(x > 0.0)) return -1e300;
  // Bring x into [sqrt(1/2), sqrt(2)) with exact scalings by 2, then the atanh series.
  int e = 0;
  while (x >= 1.41421356237309504880) { x *= 0.5; ++e; }
  while (x < 0.70710678118654752440) { x *= 2.0; --e; }
  const double s = (x - 1.0) / (x + 1.0);  // |s| <= 0.1716
  const double s2 = s * s;
  double p = 0.0;
  for (int k = 20; k >= 1; --k) p = 1.0 / static_cast<double>(2 * k + 1) + s2 * p;
  const double lnx = 2.0 * s + 2.0 * s * s2 * p;
  return static_cast<double>(e) * kLn2 + lnx;
}

double pow(double base, double e) {
  if (!(base > 0.0)) return 0.0;
  return exp(e * log(base));
}

double wrap_angle(double a) {
  const double k = floor((a + kPi) / kTwoPi);
  double r = a - k * kTwoPi;
  if (r <= -kPi) r += kTwoPi;
  if (r > kPi) r -= kTwoPi;
  return r;
}

}  // namespace aibo::sim::dm
