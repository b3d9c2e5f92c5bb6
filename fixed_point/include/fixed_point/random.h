// Deterministic random numbers for the paper's bootstrap test (Algorithm 2, Appendix II): a
// xorshift32 generator, an unbiased bounded draw without division, uniforms in (0, 1) and a
// standard-normal sampler (Box-Muller with this library's ln, sqrt, sin and cos).
//
// Same seed, same sequence, bit for bit on every target (integer only). Memory: 4 bytes per
// generator, 12 bytes per Gaussian sampler; no heap, no global state.
#ifndef AIBO_FIXED_POINT_RANDOM_H
#define AIBO_FIXED_POINT_RANDOM_H

#include <cstdint>

#include "fixed_point/elementary.h"
#include "fixed_point/q.h"
#include "fixed_point/trig.h"

namespace aibo::fx {

// Marsaglia's xorshift32 (shifts 13, 17, 5): period 2^32 - 1 over the non-zero states. Zero is
// a fixed point of the recurrence, so a zero seed is replaced by kDefaultSeed.
class Xorshift32 {
 public:
  static constexpr std::uint32_t kDefaultSeed = 2463534242u;  // Marsaglia's example seed
  constexpr explicit Xorshift32(std::uint32_t seed = kDefaultSeed)
      : state_(seed == 0 ? kDefaultSeed : seed) {}
  // The next state, in [1, 2^32 - 1].
  constexpr std::uint32_t next() {
    state_ ^= state_ << 13;
    state_ ^= state_ >> 17;
    state_ ^= state_ << 5;
    return state_;
  }
  constexpr std::uint32_t state() const { return state_; }

 private:
  std::uint32_t state_;
};

// Uniform integer in [0, bound), exactly unbiased: the top ceil(log2 bound) bits of a draw are
// taken and values >= bound rejected (fewer than 2 draws on average, no division). bound <= 1
// returns 0 without drawing. Every draw is a fresh generator output, so the number of draws is
// deterministic for a given state.
constexpr std::uint32_t uniform_below(Xorshift32& rng, std::uint32_t bound) {
  if (bound <= 1) return 0;
  const int shift = clz32(bound - 1);  // keep 32 - shift bits: 2^(bits-1) < bound <= 2^bits
  for (;;) {
    const std::uint32_t v = rng.next() >> shift;
    if (v < bound) return v;
  }
}

// Uniform in (0, 1) as UQ0_32: the raw draw itself (never 0, so ln of it is always finite).
constexpr UQ0_32 uniform_open01(Xorshift32& rng) { return UQ0_32::from_raw(rng.next()); }

// Standard normal samples in Q16_16 by Box-Muller: r = sqrt(-2 ln u1), z = r cos(2 pi u2) and
// r sin(2 pi u2), two per pair of draws (the second is returned by the next call). ln(u1) with
// u1 = draw / 2^32 >= 2^-32 bounds |z| by sqrt(64 ln 2) = 6.66, i.e. tails beyond 6.66 sigma are
// missing (probability 2.7e-11). Against double-precision Box-Muller on the same draws:
// |error| <= 2 LSB except where r is below 1e-3 (probability 1e-6), where the 5.5e-7 error of ln
// grows to at most 8e-4 in r; measured (docs/fixed_point.md).
class GaussianSampler {
 public:
  constexpr explicit GaussianSampler(std::uint32_t seed = Xorshift32::kDefaultSeed) : rng_(seed) {}
  constexpr Q16_16 next() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const std::uint32_t u1 = rng_.next();
    const Turns u2 = rng_.next();
    // -2 ln u1 at 24 fraction bits: in [0, 44.4], raw < 2^30.
    const auto minus_2ln = static_cast<std::uint64_t>(-2 * static_cast<std::int64_t>(ln(u1, 32).raw()));
    const auto r_q24 = static_cast<std::int64_t>(isqrt64_round(minus_2ln << 24));  // <= 6.67 * 2^24
    // Q24 * Q30 = Q54 -> Q16.
    const auto z = [r_q24](Q2_30 c) {
      return Q16_16::from_raw(detail::round_shift_signed(r_q24 * c.raw(), 38));
    };
    spare_ = z(sin_turns(u2));
    has_spare_ = true;
    return z(cos_turns(u2));
  }
  Xorshift32& rng() { return rng_; }

 private:
  Xorshift32 rng_;
  Q16_16 spare_{};
  bool has_spare_ = false;
};

}  // namespace aibo::fx

#endif
