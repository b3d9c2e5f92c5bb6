// 3x3 symmetric matrices: covariance sums exact for a full frame and at capacity, Cholesky,
// whitening and Mahalanobis distance against double precision, every error status.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "fixed_point/random.h"
#include "fixed_point/sym3.h"
#include "fx_test_util.h"
#include "test_support/alloc_guard.h"

namespace aibo::fx {
namespace {

using test::hex;
using test::MaxError;
using test::to_double;

constexpr double kCholMaxAbs = 2e-5;  // Q16_16 Cholesky factor, absolute (0.5 LSB = 7.6e-6)
constexpr double kMahalMaxRel = 2e-5;  // d^2, relative, plus 2 LSB

constexpr int kFramePixels = 208 * 160;
static_assert(kFramePixels < static_cast<int>(CovarianceAccumulator::kMaxSamples));
static_assert(sizeof(CovarianceAccumulator) == 44);

struct Px {
  std::uint8_t y, cb, cr;
};

// Double-precision mean and ML covariance.
void reference(const std::vector<Px>& px, double mean[3], double cov[3][3]) {
  for (int i = 0; i < 3; ++i) {
    mean[i] = 0;
    for (int j = 0; j < 3; ++j) cov[i][j] = 0;
  }
  for (const Px& p : px) {
    const double v[3] = {double(p.y), double(p.cb), double(p.cr)};
    for (int i = 0; i < 3; ++i) mean[i] += v[i];
  }
  for (int i = 0; i < 3; ++i) mean[i] /= double(px.size());
  for (const Px& p : px) {
    const double v[3] = {p.y - mean[0], p.cb - mean[1], p.cr - mean[2]};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) cov[i][j] += v[i] * v[j];
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) cov[i][j] /= double(px.size());
}

// A correlated colour patch: Y, Cb, Cr around a mean with a shared component.
std::vector<Px> patch(std::uint32_t seed, int n, int my, int mcb, int mcr, int spread) {
  Xorshift32 r(seed);
  std::vector<Px> v;
  const auto clamp = [](int x) { return static_cast<std::uint8_t>(x < 0 ? 0 : (x > 255 ? 255 : x)); };
  for (int i = 0; i < n; ++i) {
    const int common = static_cast<int>(uniform_below(r, static_cast<std::uint32_t>(2 * spread + 1))) - spread;
    const int a = static_cast<int>(uniform_below(r, 7)) - 3;
    const int b = static_cast<int>(uniform_below(r, 5)) - 2;
    v.push_back({clamp(my + common + a), clamp(mcb - common / 2 + b), clamp(mcr + common / 3 - a)});
  }
  return v;
}

TEST(FixedPointSym3, CovarianceOfAFullFrameIsExactlyRounded) {
  // Worst cases for the sums: extreme alternating samples, then a realistic patch.
  std::vector<Px> extreme;
  for (int i = 0; i < kFramePixels; ++i) {
    const std::uint8_t a = (i % 2) ? 255 : 0, b = (i % 3) ? 0 : 255;
    extreme.push_back({a, b, static_cast<std::uint8_t>(255 - a)});
  }
  for (const auto& px : {extreme, patch(7, kFramePixels, 53, 123, 100, 20)}) {
    CovarianceAccumulator acc;
    for (const Px& p : px) ASSERT_EQ(acc.add(p.y, p.cb, p.cr), Status::kOk);
    Vec3Q16 m{};
    Sym3Q16 c{};
    AIBO_EXPECT_NO_ALLOC(EXPECT_EQ(acc.mean(m), Status::kOk));
    AIBO_EXPECT_NO_ALLOC(EXPECT_EQ(acc.covariance(c), Status::kOk));
    double rm[3], rc[3][3];
    reference(px, rm, rc);
    for (int i = 0; i < 3; ++i) EXPECT_LE(std::fabs(to_double(m.c[i]) - rm[i]), 0.5 / 65536 + 1e-9) << i;
    const Q16_16 got[6] = {c.m00, c.m01, c.m02, c.m11, c.m12, c.m22};
    const double want[6] = {rc[0][0], rc[0][1], rc[0][2], rc[1][1], rc[1][2], rc[2][2]};
    for (int i = 0; i < 6; ++i) {
      EXPECT_LE(std::fabs(to_double(got[i]) - want[i]), 0.5 / 65536 + 1e-7) << "entry " << i << " got " << hex(got[i].raw());
    }
  }
}

TEST(FixedPointSym3, AccumulatorCapacityAndEdges) {
  CovarianceAccumulator acc;
  Vec3Q16 m{};
  Sym3Q16 c{};
  EXPECT_EQ(acc.mean(m), Status::kDomain);
  EXPECT_EQ(acc.covariance(c), Status::kDomain);
  ASSERT_EQ(acc.add(0, 255, 128), Status::kOk);
  EXPECT_EQ(acc.covariance(c, Normalization::kUnbiased), Status::kDomain) << "n - 1 == 0";
  EXPECT_EQ(acc.covariance(c), Status::kOk);
  EXPECT_EQ(c.m00.raw(), 0);
  // Fill to capacity with the sample that maximises every sum (all -128), then one more.
  acc.clear();
  for (std::uint32_t i = 0; i < CovarianceAccumulator::kMaxSamples; ++i) acc.add(0, 0, 0);
  EXPECT_EQ(acc.add(0, 0, 0), Status::kFull);
  EXPECT_EQ(acc.add(1, 1, 1), Status::kFull);
  EXPECT_EQ(acc.count(), CovarianceAccumulator::kMaxSamples);
  EXPECT_EQ(acc.rejected(), 2u);
  EXPECT_EQ(acc.mean(m), Status::kOk);
  EXPECT_EQ(m.c[0].raw(), 0);
  EXPECT_EQ(acc.covariance(c), Status::kOk);
  EXPECT_EQ(c.m01.raw(), 0);
  // Two samples 0 and 255: ML variance 127.5^2, unbiased twice that.
  acc.clear();
  acc.add(0, 0, 0);
  acc.add(255, 255, 255);
  acc.covariance(c);
  EXPECT_EQ(c.m00.raw(), 16256 * 65536 + 16384);  // 16256.25
  acc.covariance(c, Normalization::kUnbiased);
  EXPECT_EQ(c.m12.raw(), 32512 * 65536 + 32768);
}

// Double-precision Cholesky of a 3x3 symmetric positive definite matrix.
bool ref_chol(const double a[3][3], double l[3][3]) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) l[i][j] = 0;
  for (int j = 0; j < 3; ++j) {
    double d = a[j][j];
    for (int k = 0; k < j; ++k) d -= l[j][k] * l[j][k];
    if (d <= 0) return false;
    l[j][j] = std::sqrt(d);
    for (int i = j + 1; i < 3; ++i) {
      double s = a[i][j];
      for (int k = 0; k < j; ++k) s -= l[i][k] * l[j][k];
      l[i][j] = s / l[j][j];
    }
  }
  return true;
}

TEST(FixedPointSym3, CholeskyWhiteningAndMahalanobisAgainstDouble) {
  MaxError ec, ed;
  int matrices = 0;
  for (std::uint32_t seed = 1; seed <= (test::kHost ? 300u : 60u); ++seed) {
    Xorshift32 r(seed);
    const int spread = 2 + static_cast<int>(uniform_below(r, 60));
    const auto px = patch(seed * 7919u, 400, 30 + static_cast<int>(uniform_below(r, 190)),
                          30 + static_cast<int>(uniform_below(r, 190)), 30 + static_cast<int>(uniform_below(r, 190)), spread);
    CovarianceAccumulator acc;
    for (const Px& p : px) acc.add(p.y, p.cb, p.cr);
    Vec3Q16 mean{};
    Sym3Q16 s{};
    acc.mean(mean);
    acc.covariance(s);
    // Add the quantisation variance 1/12 to the diagonal, as the API asks.
    const Q16_16 q12 = Q16_16::from_ratio(1, 12);
    s.m00 += q12;
    s.m11 += q12;
    s.m22 += q12;
    const double a[3][3] = {{to_double(s.m00), to_double(s.m01), to_double(s.m02)},
                            {to_double(s.m01), to_double(s.m11), to_double(s.m12)},
                            {to_double(s.m02), to_double(s.m12), to_double(s.m22)}};
    double l[3][3];
    ASSERT_TRUE(ref_chol(a, l));
    Lower3<Q16_16> lq{};
    Lower3<Q8_24> w{};
    ASSERT_EQ(cholesky(s, lq), Status::kOk) << seed;
    ASSERT_EQ(whitening(s, w), Status::kOk) << seed;
    ++matrices;
    const Q16_16 lg[6] = {lq.m00, lq.m10, lq.m11, lq.m20, lq.m21, lq.m22};
    const double lw[6] = {l[0][0], l[1][0], l[1][1], l[2][0], l[2][1], l[2][2]};
    for (int i = 0; i < 6; ++i) ec.add(to_double(lg[i]) - lw[i], "seed " + std::to_string(seed));
    // d^2 at points around the mean, from double: solve L u = v, d^2 = |u|^2.
    for (int k = 0; k < 50; ++k) {
      Vec3Q16 x{};
      double v[3];
      for (int i = 0; i < 3; ++i) {
        const int off = static_cast<int>(uniform_below(r, static_cast<std::uint32_t>(6 * spread + 1))) - 3 * spread;
        x.c[i] = Q16_16::from_int(std::max<std::int64_t>(0, std::min<std::int64_t>(255, mean.c[i].to_int_round() + off)));
        v[i] = to_double(x.c[i]) - to_double(mean.c[i]);
      }
      const double u0 = v[0] / l[0][0];
      const double u1 = (v[1] - l[1][0] * u0) / l[1][1];
      const double u2 = (v[2] - l[2][0] * u0 - l[2][1] * u1) / l[2][2];
      const double want = u0 * u0 + u1 * u1 + u2 * u2;
      Q16_16 got;
      AIBO_EXPECT_NO_ALLOC(got = mahalanobis_sq(w, mean, x));
      if (want < 32000) {
        const double err = std::fabs(to_double(got) - want);
        ASSERT_LE(err, kMahalMaxRel * want + 2.0 / 65536) << "seed " << seed << " got " << hex(got.raw()) << " want " << want;
        ed.add(err / std::max(want, 1.0), "seed " + std::to_string(seed));
      } else if (want > 32800) {
        ASSERT_EQ(got, Q16_16::max());
      }
    }
  }
  std::printf("%d matrices: cholesky max |err| %.3g (%s); mahalanobis max rel err %.3g (%s)\n", matrices, ec.max,
              ec.where.c_str(), ed.max, ed.where.c_str());
  EXPECT_LE(ec.max, kCholMaxAbs) << ec.where;
}

TEST(FixedPointSym3, ErrorStatuses) {
  Lower3<Q16_16> l{};
  Lower3<Q8_24> w{};
  const Q16_16 one = Q16_16::one();
  EXPECT_EQ(cholesky(Sym3Q16{}, l), Status::kNotPositiveDefinite);
  EXPECT_EQ(cholesky(Sym3Q16{-one, {}, {}, one, {}, one}, l), Status::kNotPositiveDefinite);
  // Rank 2: perfectly correlated first two channels.
  EXPECT_EQ(cholesky(Sym3Q16{one, one, {}, one, {}, one}, l), Status::kNotPositiveDefinite);
  EXPECT_EQ(whitening(Sym3Q16{one, one, {}, one, {}, one}, w), Status::kNotPositiveDefinite);
  EXPECT_EQ(l.m00.raw(), 0) << "zeroed on error";
  // |off-diagonal| far beyond sqrt(a00 a11).
  EXPECT_EQ(cholesky(Sym3Q16{Q16_16::lsb(), Q16_16::max(), {}, Q16_16::max(), {}, one}, l),
            Status::kNotPositiveDefinite);
  EXPECT_EQ(cholesky(Sym3Q16{one, {}, Q16_16::min(), one, Q16_16::max(), Q16_16::max()}, l),
            Status::kNotPositiveDefinite);
  // A standard deviation of 2^-8 pixel: W = 256 does not fit Q8_24.
  const Q16_16 tiny = Q16_16::from_raw(1);
  EXPECT_EQ(cholesky(Sym3Q16{tiny, {}, {}, one, {}, one}, l), Status::kOk);
  EXPECT_EQ(l.m00.raw(), 256);
  EXPECT_EQ(whitening(Sym3Q16{tiny, {}, {}, one, {}, one}, w), Status::kIllConditioned);
  // Identity and the largest representable diagonal work exactly.
  EXPECT_EQ(whitening(Sym3Q16{one, {}, {}, one, {}, one}, w), Status::kOk);
  EXPECT_EQ(w.m00.raw(), 1 << 24);
  EXPECT_EQ(w.m10.raw(), 0);
  EXPECT_EQ(cholesky(Sym3Q16{Q16_16::max(), {}, {}, Q16_16::max(), {}, Q16_16::max()}, l), Status::kOk);
  EXPECT_EQ(l.m22.raw(), 11863283);
  // Mahalanobis saturates far away and is 0 at the mean.
  const Vec3Q16 mean{{Q16_16::from_int(100), Q16_16::from_int(100), Q16_16::from_int(100)}};
  EXPECT_EQ(whitening(Sym3Q16{one, {}, {}, one, {}, one}, w), Status::kOk);
  EXPECT_EQ(mahalanobis_sq(w, mean, mean).raw(), 0);
  EXPECT_EQ(mahalanobis_sq(w, mean, Vec3Q16{{Q16_16::from_int(103), Q16_16::from_int(96), Q16_16::from_int(100)}}),
            Q16_16::from_int(25));
  EXPECT_EQ(mahalanobis_sq(w, mean, Vec3Q16{{Q16_16::min(), Q16_16::max(), Q16_16::min()}}), Q16_16::max());
  // correlate: mean + L z.
  const Lower3<Q16_16> lc{Q16_16::from_int(2), Q16_16::from_int(1), Q16_16::from_int(3), {}, {}, one};
  const Vec3Q16 x = correlate(lc, mean, Vec3Q16{{one, -one, Q16_16::from_ratio(1, 2)}});
  EXPECT_EQ(x.c[0], Q16_16::from_int(102));
  EXPECT_EQ(x.c[1], Q16_16::from_int(98));
  EXPECT_EQ(x.c[2], Q16_16::from_ratio(201, 2));
}

}  // namespace
}  // namespace aibo::fx
