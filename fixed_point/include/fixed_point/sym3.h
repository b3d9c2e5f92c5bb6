// 3x3 symmetric matrices for colour statistics: covariance of (Y, Cb, Cr) samples from shifted
// integer sums, the Cholesky factor, the whitening matrix (Cholesky factor of the inverse) and
// the Mahalanobis distance in whitened form.
//
// Paper: Section IV-B models a colour as a 3D Gaussian N(mu, Sigma) (eq. 1-2), Algorithm 2 fits
// it by maximum likelihood and draws samples from it, and a map cell gets a colour only when its
// distance from the mean is within a multiple of the covariance. Here d^2 = |W (x - mu)|^2 with
// W = L^-1, Sigma = L L^T: three dot products per cell, no division.
//
// Formats: means, covariances and the Cholesky factor are Q16_16 (pixel units and their squares;
// variances of 8-bit data are at most 127.5^2 = 16256); the whitening matrix is Q8_24 (inverse
// standard deviations, 6e-8 resolution, up to 128 = 1/(1/128 pixel)); d^2 is Q16_16, saturated
// at 32768. Channel order is always Y, Cb, Cr. Memory: the accumulator is 40 bytes, no heap.
#ifndef AIBO_FIXED_POINT_SYM3_H
#define AIBO_FIXED_POINT_SYM3_H

#include <cstdint>

#include "fixed_point/elementary.h"
#include "fixed_point/q.h"

namespace aibo::fx {

struct Vec3Q16 {
  Q16_16 c[3];  // Y, Cb, Cr
};

// Upper triangle of a symmetric matrix: m01 = m10 and so on.
struct Sym3Q16 {
  Q16_16 m00, m01, m02, m11, m12, m22;
};

// Lower-triangular matrix (zeros above the diagonal are not stored).
template <typename QT>
struct Lower3 {
  QT m00, m10, m11, m20, m21, m22;
};

enum class Normalization : std::uint8_t {
  kMaxLikelihood,  // divide by n (Algorithm 2's maximum-likelihood fit)
  kUnbiased,       // divide by n - 1
};

// Sums of (sample - 128) and of their pairwise products, in int32. Why 128: samples are 8-bit,
// so every shifted value is in [-128, 127] and every product at most 16384 = 2^14 in magnitude.
// Integer sums are exact, so the shift is for range only (no cancellation to fear).
class CovarianceAccumulator {
 public:
  static constexpr std::int32_t kShift = 128;
  // Why: 16384 * 131071 < 2^31, so no int32 sum can overflow: 3.9 full 208x160 frames (33,280
  // samples each) fit. add() refuses samples beyond it with Status::kFull and counts them.
  static constexpr std::uint32_t kMaxSamples = 131071;

  constexpr Status add(std::uint8_t y, std::uint8_t cb, std::uint8_t cr) {
    if (n_ == kMaxSamples) {
      ++rejected_;
      return Status::kFull;
    }
    const std::int32_t d[3] = {y - kShift, cb - kShift, cr - kShift};
    for (int i = 0; i < 3; ++i) s_[i] += d[i];
    s_[3] += d[0] * d[0];
    s_[4] += d[0] * d[1];
    s_[5] += d[0] * d[2];
    s_[6] += d[1] * d[1];
    s_[7] += d[1] * d[2];
    s_[8] += d[2] * d[2];
    ++n_;
    return Status::kOk;
  }
  constexpr void clear() { *this = CovarianceAccumulator(); }
  constexpr std::uint32_t count() const { return n_; }
  constexpr std::uint32_t rejected() const { return rejected_; }

  // Mean per channel, rounded (ties away). No samples: zeros and Status::kDomain.
  constexpr Status mean(Vec3Q16& out) const {
    if (n_ == 0) {
      out = Vec3Q16{};
      return Status::kDomain;
    }
    for (int i = 0; i < 3; ++i) {
      // 128 + S / n; |S| * 2^16 < 2^41.
      const detail::Mag m = detail::to_mag(s_[i]);
      const std::uint64_t q = detail::div_round(m.mag << 16, n_);
      const std::int64_t v = (std::int64_t{kShift} << 16) + (m.neg ? -static_cast<std::int64_t>(q)
                                                                    : static_cast<std::int64_t>(q));
      out.c[i] = Q16_16::from_raw(static_cast<std::int32_t>(v));  // in [0, 255] * 2^16
    }
    return Status::kOk;
  }

  // Covariance (n S_ij - S_i S_j) / (n * den), den = n or n - 1, rounded once (ties away).
  // Too few samples (n == 0, or n == 1 unbiased): zeros and Status::kDomain. Never saturates
  // for kMaxLikelihood (<= 16256); kUnbiased can reach 32512 for n = 2 and still fits.
  constexpr Status covariance(Sym3Q16& out, Normalization norm = Normalization::kMaxLikelihood) const {
    const std::uint32_t den = norm == Normalization::kUnbiased ? n_ - 1 : n_;
    if (n_ == 0 || den == 0) {
      out = Sym3Q16{};
      return Status::kDomain;
    }
    const std::int64_t n = n_;
    const std::uint64_t nn = static_cast<std::uint64_t>(n_) * den;  // <= 2^34
    const auto entry = [&](int i, int j, int ij) {
      // n S_ij <= 2^17 * 2^31 and S_i S_j <= (2^24)^2: t fits easily in 64 bits.
      const std::int64_t t = n * s_[ij] - static_cast<std::int64_t>(s_[i]) * s_[j];
      const detail::Mag m = detail::to_mag(t);
      // t * 2^16 could reach 2^64, so divide the whole part and the remainder separately.
      const std::uint64_t q = m.mag / nn;
      const std::uint64_t r = m.mag % nn;
      const std::uint64_t raw = (q << 16) + detail::div_round(r << 16, nn);
      bool sat = false;
      return Q16_16::from_raw(detail::from_mag<std::int32_t>(detail::Mag{m.neg, raw}, sat));
    };
    out = Sym3Q16{entry(0, 0, 3), entry(0, 1, 4), entry(0, 2, 5),
                  entry(1, 1, 6), entry(1, 2, 7), entry(2, 2, 8)};
    return Status::kOk;
  }

 private:
  // S_y, S_cb, S_cr, then S_yy, S_ycb, S_ycr, S_cbcb, S_cbcr, S_crcr.
  std::int32_t s_[9] = {};
  std::uint32_t n_ = 0;
  std::uint32_t rejected_ = 0;
};

namespace detail {

// round(n / d), ties away, d > 0.
constexpr std::int64_t div_round_signed(std::int64_t n, std::int64_t d) {
  const Mag m = to_mag(n);
  const auto q = static_cast<std::int64_t>(div_round(m.mag, static_cast<std::uint64_t>(d)));
  return m.neg ? -q : q;
}

constexpr std::int64_t abs64(std::int64_t v) { return v < 0 ? -v : v; }  // |v| < 2^63 here

// Cholesky factor at 24 fraction bits (int64), every step bounded so that nothing overflows:
// diagonal entries of Sigma are < 2^31 raw, so scaled to 48 fraction bits they stay < 2^63;
// for a positive definite matrix every |L_ij| <= sqrt(Sigma_ii) * 2^24 < 2^31.5, and anything
// larger (or a non-positive pivot) means "not positive definite".
struct Chol24 {
  std::int64_t l00, l10, l11, l20, l21, l22;
};
inline constexpr std::int64_t kMaxChol24 = 3037000499;  // floor(sqrt(2^63 - 1)): squares fit

constexpr Status cholesky24(const Sym3Q16& a, Chol24& l) {
  constexpr std::int64_t k32 = std::int64_t{1} << 32;  // Q16 -> Q48
  if (a.m00.raw() <= 0 || a.m11.raw() <= 0 || a.m22.raw() <= 0) return Status::kNotPositiveDefinite;
  l.l00 = static_cast<std::int64_t>(isqrt64_round(static_cast<std::uint64_t>(a.m00.raw()) << 32));
  l.l10 = div_round_signed(a.m01.raw() * k32, l.l00);
  l.l20 = div_round_signed(a.m02.raw() * k32, l.l00);
  if (abs64(l.l10) > kMaxChol24 || abs64(l.l20) > kMaxChol24) return Status::kNotPositiveDefinite;
  const std::int64_t r11 = a.m11.raw() * k32 - l.l10 * l.l10;
  if (r11 <= 0) return Status::kNotPositiveDefinite;
  l.l11 = static_cast<std::int64_t>(isqrt64_round(static_cast<std::uint64_t>(r11)));
  std::int64_t num = 0;
  if (__builtin_sub_overflow(a.m12.raw() * k32, l.l20 * l.l10, &num)) return Status::kNotPositiveDefinite;
  l.l21 = div_round_signed(num, l.l11);
  if (abs64(l.l21) > kMaxChol24) return Status::kNotPositiveDefinite;
  std::int64_t r22 = a.m22.raw() * k32 - l.l20 * l.l20;
  if (r22 <= 0) return Status::kNotPositiveDefinite;
  r22 -= l.l21 * l.l21;
  if (r22 <= 0) return Status::kNotPositiveDefinite;
  l.l22 = static_cast<std::int64_t>(isqrt64_round(static_cast<std::uint64_t>(r22)));
  return Status::kOk;
}

}  // namespace detail

// Sigma = L L^T with L lower triangular, positive diagonal, Q16_16 (rounded once from 24 fraction
// bits). Not positive definite (within the 2^-24 resolution): Status::kNotPositiveDefinite and
// L zeroed. |error| <= 1e-6 relative to sqrt(max Sigma_ii), measured. Cost: 3 square roots and
// 3 divisions (once per colour model, not per pixel).
constexpr Status cholesky(const Sym3Q16& sigma, Lower3<Q16_16>& l) {
  detail::Chol24 c{};
  const Status s = detail::cholesky24(sigma, c);
  if (s != Status::kOk) {
    l = Lower3<Q16_16>{};
    return s;
  }
  const auto to_q16 = [](std::int64_t v) {
    return Q16_16::from_raw(detail::round_shift_signed(v, 8));  // < 2^23.5: fits
  };
  l = Lower3<Q16_16>{to_q16(c.l00), to_q16(c.l10), to_q16(c.l11),
                     to_q16(c.l20), to_q16(c.l21), to_q16(c.l22)};
  return Status::kOk;
}

// The whitening matrix W = L^-1 (so W Sigma W^T = I and W^T W = Sigma^-1), Q8_24. Errors:
// kNotPositiveDefinite as cholesky(); kIllConditioned when an entry of W is beyond Q8_24's
// +-128 (a standard deviation below 1/128 pixel, or a near-singular correlation). Callers
// should add the quantisation variance 1/12 to the diagonal of a covariance of 8-bit samples,
// which bounds W's diagonal by
// sqrt(12). W is zeroed on error. Cost: 6 divisions, once per model.
constexpr Status whitening(const Sym3Q16& sigma, Lower3<Q8_24>& w) {
  w = Lower3<Q8_24>{};
  detail::Chol24 l{};
  const Status s = detail::cholesky24(sigma, l);
  if (s != Status::kOk) return s;
  constexpr std::int64_t k48 = std::int64_t{1} << 48;
  // L_ii >= 1 (2^-24), so 2^48 / L_ii <= 2^48: no overflow; too big is checked below.
  const std::int64_t w00 = detail::div_round_signed(k48, l.l00);
  const std::int64_t w11 = detail::div_round_signed(k48, l.l11);
  const std::int64_t w22 = detail::div_round_signed(k48, l.l22);
  const auto fits = [](std::int64_t v) { return v >= INT32_MIN && v <= INT32_MAX; };
  if (!fits(w00) || !fits(w11) || !fits(w22)) return Status::kIllConditioned;
  // |L_ij| < 2^31.5 and |W_ii| < 2^31: the Q48 products stay below 2^62.5.
  const std::int64_t w10 = -detail::div_round_signed(l.l10 * w00, l.l11);
  const std::int64_t w21 = -detail::div_round_signed(l.l21 * w11, l.l22);
  if (!fits(w10) || !fits(w21)) return Status::kIllConditioned;
  std::int64_t num = 0;
  if (__builtin_add_overflow(l.l20 * w00, l.l21 * w10, &num)) return Status::kIllConditioned;
  const std::int64_t w20 = -detail::div_round_signed(num, l.l22);
  if (!fits(w20)) return Status::kIllConditioned;
  const auto q = [](std::int64_t v) { return Q8_24::from_raw(static_cast<std::int32_t>(v)); };
  w = Lower3<Q8_24>{q(w00), q(w10), q(w11), q(w20), q(w21), q(w22)};
  return Status::kOk;
}

// d^2 = |W (x - mu)|^2 in Q16_16, saturated at max() (32768: far beyond any useful threshold).
// Products W_ij v_j are exact (Q8_24 x Q16_16 in 64 bits); each whitened component is rounded to
// Q16_16 once and clamped at 256 (any larger one saturates d^2 anyway). |error| <= 2e-5
// relative + 1 LSB, measured. Cost: 9 32x32->64 multiplies, no division: the per-cell kernel.
constexpr Q16_16 mahalanobis_sq(const Lower3<Q8_24>& w, const Vec3Q16& mean, const Vec3Q16& x) {
  const Q16_16 v0 = x.c[0] - mean.c[0];  // saturating: a |difference| >= 32768 saturates d^2
  const Q16_16 v1 = x.c[1] - mean.c[1];
  const Q16_16 v2 = x.c[2] - mean.c[2];
  bool sat = false;
  const std::int64_t a0 = mac_sat(0, w.m00.raw(), v0.raw(), sat);
  const std::int64_t a1 = mac_sat(mac_sat(0, w.m10.raw(), v0.raw(), sat), w.m11.raw(), v1.raw(), sat);
  const std::int64_t a2 = mac_sat(mac_sat(mac_sat(0, w.m20.raw(), v0.raw(), sat), w.m21.raw(), v1.raw(), sat),
                            w.m22.raw(), v2.raw(), sat);
  constexpr std::int64_t kClamp = std::int64_t{1} << 24;  // 256 in Q16_16
  const auto comp = [](std::int64_t a) {
    const detail::Mag m = detail::to_mag(a);
    const std::uint64_t r = detail::round_shift(m.mag, 24);  // Q40 -> Q16, magnitude
    return static_cast<std::int64_t>(r > static_cast<std::uint64_t>(kClamp) ? kClamp : r);
  };
  const std::int64_t c0 = comp(a0), c1 = comp(a1), c2 = comp(a2);
  // Each square <= 2^48 (Q32); the sum fits, then back to Q16.
  const std::uint64_t sum = static_cast<std::uint64_t>(c0 * c0 + c1 * c1 + c2 * c2);
  bool sat2 = false;
  return Q16_16::from_raw(detail::from_mag<std::int32_t>(detail::Mag{false, detail::round_shift(sum, 16)}, sat2));
}

// mean + L z: turns a standard-normal vector z (e.g. from GaussianSampler) into a sample of
// N(mean, L L^T) for Algorithm 2's "draw N samples from the estimated Gaussian". Q16_16,
// products exact, each component rounded once and saturated.
constexpr Vec3Q16 correlate(const Lower3<Q16_16>& l, const Vec3Q16& mean, const Vec3Q16& z) {
  MulAcc<Q16_16, Q16_16> r0, r1, r2;
  r0.add(l.m00, z.c[0]);
  r1.add(l.m10, z.c[0]);
  r1.add(l.m11, z.c[1]);
  r2.add(l.m20, z.c[0]);
  r2.add(l.m21, z.c[1]);
  r2.add(l.m22, z.c[2]);
  return Vec3Q16{{mean.c[0] + r0.result<Q16_16>().value, mean.c[1] + r1.result<Q16_16>().value,
                  mean.c[2] + r2.result<Q16_16>().value}};
}

}  // namespace aibo::fx

#endif
