// Elementary functions in fixed point: bit counting, integer square roots, reciprocal, log2/ln,
// exp2/exp, and sqrt of a Q number.
//
// Units and formats are in each function's paragraph; all follow q.h's rules (ties away from
// zero, saturate, never undefined). Memory: the 513-entry log2 and exp2 tables of
// detail/tables.h (2 KB each, .rodata); no heap, no state.
//
// The logarithms exist for the paper's KL divergence (Section V-A, eq. 10/13: sum A ln(A/B) over
// histogram bins). They take a raw unsigned integer with a stated number of fraction bits, so a
// bin count, a probability in UQ0_32 or a ratio in any Q format goes in without conversion, and
// they return Q8_24: ln of every ratio from 2^-63 to 2^64 fits (|ln| < 44.4 < 128) with 6e-8
// resolution, well inside the 2e-6 absolute error the divergence needs.
//
// Hot-path costs on the RM7000 (no CLZ instruction, DIV 36 cycles): clz is the libgcc helper;
// log2/ln are one clz, one table lookup and one 32x32 multiply; reciprocal uses multiplies only
// (Newton-Raphson) plus an exact remainder correction; only Q division (q.h) divides.
#ifndef AIBO_FIXED_POINT_ELEMENTARY_H
#define AIBO_FIXED_POINT_ELEMENTARY_H

#include <cstdint>

#include "fixed_point/detail/tables.h"
#include "fixed_point/q.h"

namespace aibo::fx {

// ---- bit counting ---------------------------------------------------------------------------------

// Leading zero bits; 32 (64) for zero. On the RM7000 this calls libgcc's __clzsi2 (__clzdi2).
constexpr int clz32(std::uint32_t x) { return x == 0 ? 32 : __builtin_clz(x); }
constexpr int clz64(std::uint64_t x) {
  // Two 32-bit counts: cheaper than __clzdi2 on a 32-bit CPU and the same result.
  const auto hi = static_cast<std::uint32_t>(x >> 32);
  return hi != 0 ? clz32(hi) : 32 + clz32(static_cast<std::uint32_t>(x));
}

// ---- integer square root ----------------------------------------------------------------------------

// floor(sqrt(x)) for every 32-bit x (result <= 65535). Exact; shifts and adds only, 16 steps.
constexpr std::uint32_t isqrt32(std::uint32_t x) {
  std::uint32_t root = 0;
  std::uint32_t bit = std::uint32_t{1} << 30;
  while (bit > x) bit >>= 2;
  while (bit != 0) {
    if (x >= root + bit) {
      x -= root + bit;
      root = (root >> 1) + bit;
    } else {
      root >>= 1;
    }
    bit >>= 2;
  }
  return root;
}

namespace detail {
// floor(sqrt(x)) and the remainder x - root^2, for every 64-bit x.
struct SqrtRem {
  std::uint64_t root;
  std::uint64_t rem;
};
constexpr SqrtRem isqrt64_rem(std::uint64_t x) {
  std::uint64_t root = 0;
  std::uint64_t bit = std::uint64_t{1} << 62;
  while (bit > x) bit >>= 2;
  while (bit != 0) {
    // Branch-free step (the test is data dependent, so a branch would mispredict half the time).
    const std::uint64_t t = root + bit;
    const std::uint64_t take = 0u - static_cast<std::uint64_t>(x >= t);
    x -= t & take;
    root = (root >> 1) + (bit & take);
    bit >>= 2;
  }
  return {root, x};
}
}  // namespace detail

// floor(sqrt(x)) for every 64-bit x (result <= 2^32 - 1). Exact; 32 shift-and-add steps.
constexpr std::uint32_t isqrt64(std::uint64_t x) {
  return static_cast<std::uint32_t>(detail::isqrt64_rem(x).root);
}
// sqrt(x) rounded to nearest (never a tie: (r + 1/2)^2 is not an integer). Up to 2^32.
constexpr std::uint64_t isqrt64_round(std::uint64_t x) {
  const detail::SqrtRem s = detail::isqrt64_rem(x);
  return s.rem > s.root ? s.root + 1 : s.root;
}

// sqrt of a Q number, same format, correctly rounded (|error| <= 0.5 LSB, exhaustive for 16-bit
// formats). Negative input: 0 with Status::kDomain. sqrt(x) > x only below 1, so the result
// saturates only where 1.0 itself is not representable.
template <typename S, int F>
constexpr Result<Q<S, F>> sqrt_checked(Q<S, F> x) {
  if (x.raw() < 0) return {Q<S, F>(), Status::kDomain};
  // raw * 2^F < 2^64 (see div_checked); sqrt(raw / 2^F) * 2^F = sqrt(raw * 2^F).
  const std::uint64_t r = isqrt64_round(static_cast<std::uint64_t>(x.raw()) << F);
  bool sat = false;
  const S out = detail::from_mag<S>(detail::Mag{false, r}, sat);
  return {Q<S, F>::from_raw(out), detail::status_of(sat)};
}
template <typename S, int F>
constexpr Q<S, F> sqrt(Q<S, F> x) {
  return sqrt_checked(x).value;
}

// ---- reciprocal -------------------------------------------------------------------------------------

namespace detail {

// round(2^e / r) for r >= 1, 0 <= e <= 62, as a magnitude saturated at 2^40 (enough to saturate
// every 32-bit format). Newton-Raphson on the normalised divisor gives an estimate within a few
// units; the exact remainder then fixes it, so the result is exactly what division would give.
// `steps` (optional) receives the number of correction steps taken (measured: at most 6 over
// the tests' sweeps, usually 0 or 1).
constexpr std::uint64_t recip_round(std::uint32_t r, int e, int* steps = nullptr) {
  const int k = clz32(r);
  const std::uint32_t d = r << k;  // [2^31, 2^32): D = d / 2^32 in [1/2, 1)
  // 2^e / r = 2^(e + k) / d >= 2^(e + k - 32): beyond 2^40 every format saturates.
  if (e + k - 32 > 40) return std::uint64_t{1} << 40;
  // X ~ 1/D at 30 fraction bits. Start: the minimax line 48/17 - 32/17 D (error <= 1/17);
  // three iterations X <- X (2 - D X) square the error each time: 1/17 -> 1.5e-10.
  std::uint32_t x = 3031741621u - static_cast<std::uint32_t>((std::uint64_t{2021161080u} * d) >> 32);
  for (int i = 0; i < 3; ++i) {
    // 2 - D X at 62 fraction bits; D X < 2, so the difference is positive and below 2^63.
    const std::uint64_t two_minus = (std::uint64_t{1} << 63) - std::uint64_t{d} * x;
    x = static_cast<std::uint32_t>((std::uint64_t{x} * (two_minus >> 30)) >> 32);
  }
  // 2^e / r = X * 2^(e + k - 62).
  const int s = 62 - e - k;
  std::uint64_t q = s >= 0 ? (std::uint64_t{x} >> s) : (std::uint64_t{x} << -s);
  if (q > (std::uint64_t{1} << 34)) return std::uint64_t{1} << 40;  // saturates every format
  // Exact remainder 2^e - q r (|q r - 2^e| is a few r, far from 2^63).
  const std::int64_t n = std::int64_t{1} << e;
  std::int64_t rem = n - static_cast<std::int64_t>(q * r);
  int n_steps = 0;
  while (rem < 0) {
    --q;
    rem += r;
    ++n_steps;
  }
  while (rem >= static_cast<std::int64_t>(r)) {
    ++q;
    rem -= r;
    ++n_steps;
  }
  if (steps != nullptr) *steps = n_steps;
  const auto urem = static_cast<std::uint64_t>(rem);
  return urem >= r - urem ? q + 1 : q;  // ties away
}

}  // namespace detail

// 1/x in format R (default: x's format), correctly rounded: exactly round(2^(F + Fr) / raw),
// ties away. Needs F + Fr <= 62. x == 0: max() with Status::kDivideByZero; results beyond R's
// range saturate (e.g. Q16_16 inputs with |raw| <= 2). Multiplies and shifts only.
template <typename R, typename S, int F>
constexpr Result<R> reciprocal_checked(Q<S, F> x) {
  static_assert(is_q_v<R>, "reciprocal result must be a Q type");
  static_assert(F + R::kFracBits <= 62, "reciprocal needs F + Fr <= 62");
  const detail::Mag m = detail::raw_mag(x.raw());
  if (m.mag == 0) return {R::max(), Status::kDivideByZero};
  bool sat = false;
  // |raw| <= 2^32 - 1, except int32 min (2^31) which also fits.
  const std::uint64_t q = detail::recip_round(static_cast<std::uint32_t>(m.mag), F + R::kFracBits);
  const auto raw = detail::from_mag<typename R::storage_type>(detail::Mag{m.neg, q}, sat);
  return {R::from_raw(raw), detail::status_of(sat)};
}
template <typename S, int F>
constexpr Q<S, F> reciprocal(Q<S, F> x) {
  return reciprocal_checked<Q<S, F>>(x).value;
}

// ---- logarithms -------------------------------------------------------------------------------------

namespace detail {

// log2(x / 2^f) = whole + frac / 2^31 with frac in [0, 2^31]. x != 0.
struct Log2Parts {
  std::int32_t whole;
  std::uint32_t frac_q31;
};
constexpr Log2Parts log2_parts(std::uint64_t x, int frac_bits) {
  const int msb = 63 - clz64(x);
  const std::uint64_t m = x << (63 - msb);  // leading one at bit 63; the fraction below it
  const auto idx = static_cast<std::uint32_t>((m >> (63 - kLog2TableBits)) & ((1u << kLog2TableBits) - 1));
  // The next 32 bits are the position between table nodes, t / 2^32.
  const auto t = static_cast<std::uint32_t>(m >> (63 - kLog2TableBits - 32));
  const std::uint32_t lo = kLog2Table[idx];
  const std::uint32_t step = kLog2Table[idx + 1] - lo;  // < 2^23, so step * t < 2^55
  const auto frac = lo + static_cast<std::uint32_t>((std::uint64_t{step} * t + (std::uint64_t{1} << 31)) >> 32);
  return {msb - frac_bits, frac};
}

constexpr std::int32_t round_shift_signed(std::int64_t v, int s) {
  const Mag m = to_mag(v);
  const auto r = static_cast<std::int64_t>(round_shift(m.mag, s));
  return static_cast<std::int32_t>(m.neg ? -r : r);
}

}  // namespace detail

// Returned for log of 0 (and of negatives): the most negative Q8_24, i.e. "minus infinity".
inline constexpr Q8_24 kLogOfZero = Q8_24::min();

// log2(x / 2^frac_bits) in Q8_24, for every x and 0 <= frac_bits <= 63.
// Error: |err| <= 7.5e-7 (table interpolation 6.9e-7 + final rounding 3e-8), measured over
// 2^-24..2^24 (see docs/fixed_point.md). Exact (0 error) at powers of two. x == 0 (or frac_bits out of
// range): kLogOfZero, Status::kDomain. The result range is [-63, 64], always representable.
constexpr Result<Q8_24> log2_checked(std::uint64_t x, int frac_bits) {
  if (x == 0 || frac_bits < 0 || frac_bits > 63) return {kLogOfZero, Status::kDomain};
  const detail::Log2Parts p = detail::log2_parts(x, frac_bits);
  const std::int64_t v = static_cast<std::int64_t>(p.whole) * (std::int64_t{1} << 24) +
                         static_cast<std::int64_t>((p.frac_q31 + 64u) >> 7);
  return {Q8_24::from_raw(static_cast<std::int32_t>(v)), Status::kOk};
}
constexpr Q8_24 log2(std::uint64_t x, int frac_bits) { return log2_checked(x, frac_bits).value; }

// ln(x / 2^frac_bits) in Q8_24, for every x and 0 <= frac_bits <= 63. ln = log2 * ln 2, formed at
// 56 fraction bits and rounded once. Error: |err| <= 5.5e-7 absolute over 2^-24..2^24 (the
// KL-divergence range; measured), below 6e-7 everywhere. x == 0: kLogOfZero, Status::kDomain.
constexpr Result<Q8_24> ln_checked(std::uint64_t x, int frac_bits) {
  if (x == 0 || frac_bits < 0 || frac_bits > 63) return {kLogOfZero, Status::kDomain};
  constexpr std::int64_t kLn2Q56 = 49946518145322874;
  constexpr std::uint64_t kLn2Q32 = 2977044472u;
  const detail::Log2Parts p = detail::log2_parts(x, frac_bits);
  // |whole| <= 64: whole * ln2 < 2^62. frac * ln2 at 63 bits < 2^63, then to 56 bits.
  const std::int64_t v = static_cast<std::int64_t>(p.whole) * kLn2Q56 +
                         static_cast<std::int64_t>((std::uint64_t{p.frac_q31} * kLn2Q32) >> 7);
  return {Q8_24::from_raw(detail::round_shift_signed(v, 32)), Status::kOk};
}
constexpr Q8_24 ln(std::uint64_t x, int frac_bits) { return ln_checked(x, frac_bits).value; }

// log2 and ln of a Q number (its raw with its F). Non-positive input: kLogOfZero, kDomain.
template <typename S, int F>
constexpr Result<Q8_24> log2_checked(Q<S, F> x) {
  if (x.raw() <= 0) return {kLogOfZero, Status::kDomain};
  return log2_checked(static_cast<std::uint64_t>(x.raw()), F);
}
template <typename S, int F>
constexpr Q8_24 log2(Q<S, F> x) {
  return log2_checked(x).value;
}
template <typename S, int F>
constexpr Result<Q8_24> ln_checked(Q<S, F> x) {
  if (x.raw() <= 0) return {kLogOfZero, Status::kDomain};
  return ln_checked(static_cast<std::uint64_t>(x.raw()), F);
}
template <typename S, int F>
constexpr Q8_24 ln(Q<S, F> x) {
  return ln_checked(x).value;
}

// ---- exponentials -----------------------------------------------------------------------------------

namespace detail {

// 2^(v / 2^fb) as a raw magnitude with out_frac fraction bits, saturated at 2^40.
constexpr std::uint64_t exp2_raw(std::int64_t v, int fb, int out_frac, bool& sat) {
  // Floor division by 2^fb without shifting a negative value.
  const std::int64_t one = std::int64_t{1} << fb;
  std::int64_t whole = v / one;
  std::int64_t rest = v % one;
  if (rest < 0) {
    rest += one;
    --whole;
  }
  // Fraction at 32 bits.
  const auto f = static_cast<std::uint32_t>(fb >= 32 ? static_cast<std::uint64_t>(rest) >> (fb - 32)
                                                     : static_cast<std::uint64_t>(rest) << (32 - fb));
  const std::uint32_t idx = f >> (32 - kExp2TableBits);
  const std::uint32_t t = f & ((std::uint32_t{1} << (32 - kExp2TableBits)) - 1);
  const std::uint32_t lo = kExp2Table[idx];
  const std::uint32_t step = kExp2Table[idx + 1] - lo;  // < 2^22
  const std::uint64_t p =
      lo + ((std::uint64_t{step} * t + (std::uint64_t{1} << (31 - kExp2TableBits))) >> (32 - kExp2TableBits));
  // value = p * 2^(whole - 30); raw = p * 2^(whole - 30 + out_frac).
  const std::int64_t s = whole - 30 + out_frac;
  if (s > 8) {  // p >= 2^30, so the magnitude is already beyond 2^40
    sat = true;
    return std::uint64_t{1} << 40;
  }
  if (s >= 0) return p << s;
  if (s < -64) return 0;
  return round_shift(p, static_cast<int>(-s));
}

}  // namespace detail

// 2^x in format R (default: x's format), for a signed Q input with F <= 31. Rounded once (ties
// away), saturated above R's range, 0 below half an LSB. Error: relative 2.3e-7 (interpolation)
// plus 0.5 LSB of R; exact at integer x.
template <typename R, typename S, int F>
constexpr Result<R> exp2_checked(Q<S, F> x) {
  static_assert(std::is_signed_v<S> && F <= 31, "exp2 takes a signed Q with F <= 31");
  bool sat = false;
  const std::uint64_t m = detail::exp2_raw(x.raw(), F, R::kFracBits, sat);
  const auto raw = detail::from_mag<typename R::storage_type>(detail::Mag{false, m}, sat);
  return {R::from_raw(raw), detail::status_of(sat)};
}
template <typename S, int F>
constexpr Q<S, F> exp2(Q<S, F> x) {
  return exp2_checked<Q<S, F>>(x).value;
}

// e^x in format R (default: x's format): 2^(x log2 e) with x log2 e formed exactly from log2 e at
// 30 fraction bits (exponent error <= |x| 2^-31). Error: relative 2.5e-7 plus 0.5 LSB of R.
// Q16_16: saturates to max() from x >= 10.3972 (ln 32768), gives 0 below -11.78.
template <typename R, typename S, int F>
constexpr Result<R> exp_checked(Q<S, F> x) {
  static_assert(std::is_signed_v<S> && F <= 31, "exp takes a signed Q with F <= 31");
  constexpr std::int64_t kLog2eQ30 = 1549082005;
  bool sat = false;
  const std::uint64_t m = detail::exp2_raw(static_cast<std::int64_t>(x.raw()) * kLog2eQ30, F + 30,
                                           R::kFracBits, sat);
  const auto raw = detail::from_mag<typename R::storage_type>(detail::Mag{false, m}, sat);
  return {R::from_raw(raw), detail::status_of(sat)};
}
template <typename S, int F>
constexpr Q<S, F> exp(Q<S, F> x) {
  return exp_checked<Q<S, F>>(x).value;
}

}  // namespace aibo::fx

#endif
