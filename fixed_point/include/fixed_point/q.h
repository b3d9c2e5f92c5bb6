// Q-format fixed-point numbers: the value of a Q<Storage, F> is raw / 2^F.
//
// What: a typed wrapper over an 8/16/32-bit integer with F fraction bits, and the arithmetic the
// firmware needs on it (saturating add/subtract, correctly rounded multiply and divide, format
// conversion, 32x32->64 multiply-accumulate). Memory: exactly sizeof(Storage), no heap.
//
// Rounding (one rule everywhere in aibo::fx): round to nearest, ties AWAY FROM ZERO. It is
// symmetric (f(-x) == -f(x)), so it is applied to magnitudes and the sign is put back after.
// Overflow (one rule everywhere): SATURATE to the nearest representable value. No operation has
// undefined behaviour on any input; wrapping is never implicit. The *_checked forms return the
// same value plus a Status saying whether it saturated, divided by zero or left its domain.
// Conversions are explicit only: from_raw, from_int, from_ratio, q_cast, to_int_*.
//
// Intermediates are 64-bit; every product of two 32-bit raws is exact before rounding. Division
// uses the libgcc 64-bit helpers (__udivdi3/__umoddi3, about 100 cycles on the RM7000): keep it
// out of per-pixel loops (multiply by a reciprocal() there instead).
#ifndef AIBO_FIXED_POINT_Q_H
#define AIBO_FIXED_POINT_Q_H

#include <cstdint>
#include <limits>
#include <type_traits>

namespace aibo::fx {

// Outcome of a checked operation. The value returned alongside is always defined.
enum class Status : std::uint8_t {
  kOk = 0,
  kSaturated,            // the exact result was outside the format; the nearest bound returned
  kDivideByZero,         // x/0: +max or -max by the sign of x, 0/0 gives 0
  kDomain,               // input outside the function's domain (log of 0, sqrt of a negative...)
  kNotPositiveDefinite,  // a 3x3 matrix had no Cholesky factor
  kIllConditioned,       // a result of a matrix operation did not fit its format
  kFull,                 // a fixed-capacity accumulator refused a sample
};

template <typename T>
struct Result {
  T value;
  Status status;
};

namespace detail {

// A signed number as sign + 64-bit magnitude: every intermediate of this library fits, and the
// ties-away rounding rule is a plain operation on the magnitude.
struct Mag {
  bool neg;
  std::uint64_t mag;
};

constexpr Mag to_mag(std::int64_t v) {
  return v < 0 ? Mag{true, 0u - static_cast<std::uint64_t>(v)} : Mag{false, static_cast<std::uint64_t>(v)};
}

// round(m / 2^s), ties away from zero (m is a magnitude). Defined for every s >= 0.
constexpr std::uint64_t round_shift(std::uint64_t m, int s) {
  if (s <= 0) return m;
  if (s > 64) return 0;
  if (s == 64) return m >> 63;
  return (m >> s) + ((m >> (s - 1)) & 1u);
}

// m * 2^s, saturated to UINT64_MAX (which every later saturation maps to the format bound).
constexpr std::uint64_t shift_left_sat(std::uint64_t m, int s, bool& sat) {
  if (s <= 0 || m == 0) return m;
  if (s >= 64 || m > (UINT64_MAX >> s)) {
    sat = true;
    return UINT64_MAX;
  }
  return m << s;
}

// round(n / d) for magnitudes, ties away from zero; d != 0.
constexpr std::uint64_t div_round(std::uint64_t n, std::uint64_t d) {
  const std::uint64_t q = n / d;
  const std::uint64_t r = n % d;
  return (r >= d - r) ? q + 1 : q;
}

// Sign + magnitude to a storage type, saturating.
template <typename S>
constexpr S from_mag(Mag m, bool& sat) {
  using L = std::numeric_limits<S>;
  if constexpr (std::is_signed_v<S>) {
    const std::uint64_t max_pos = static_cast<std::uint64_t>(L::max());
    if (!m.neg) {
      if (m.mag > max_pos) {
        sat = true;
        return L::max();
      }
      return static_cast<S>(m.mag);
    }
    if (m.mag > max_pos + 1u) {
      sat = true;
      return L::min();
    }
    // -mag computed in 64 bits, where it is representable.
    return static_cast<S>(-static_cast<std::int64_t>(m.mag));
  } else {
    if (m.neg && m.mag != 0) {
      sat = true;
      return 0;
    }
    if (m.mag > static_cast<std::uint64_t>(L::max())) {
      sat = true;
      return L::max();
    }
    return static_cast<S>(m.mag);
  }
}

template <typename S>
constexpr S sat_from_i64(std::int64_t v, bool& sat) {
  return from_mag<S>(to_mag(v), sat);
}

template <typename S>
constexpr Mag raw_mag(S raw) {
  if constexpr (std::is_signed_v<S>) {
    return to_mag(static_cast<std::int64_t>(raw));
  } else {
    return Mag{false, static_cast<std::uint64_t>(raw)};
  }
}

constexpr Status status_of(bool sat) { return sat ? Status::kSaturated : Status::kOk; }

}  // namespace detail

template <typename Storage, int FracBits>
class Q {
  static_assert(std::is_integral_v<Storage> && !std::is_same_v<Storage, bool>,
                "Q storage must be an integer type");
  static_assert(sizeof(Storage) <= 4, "Q storage is at most 32 bits: products must fit 64 bits");
  static_assert(FracBits >= 0 && FracBits <= std::numeric_limits<Storage>::digits,
                "fraction bits must fit the storage's value bits");

 public:
  using storage_type = Storage;
  static constexpr int kFracBits = FracBits;
  static constexpr bool kSigned = std::is_signed_v<Storage>;

  constexpr Q() = default;

  static constexpr Q from_raw(Storage raw) {
    Q q;
    q.raw_ = raw;
    return q;
  }
  // n saturated to the format's range.
  static constexpr Q from_int(std::int64_t n) {
    bool sat = false;
    detail::Mag m = detail::to_mag(n);
    m.mag = detail::shift_left_sat(m.mag, FracBits, sat);
    return from_raw(detail::from_mag<Storage>(m, sat));
  }
  // round(num / den) in this format, ties away; den == 0 saturates by the sign of num (0/0 -> 0).
  static constexpr Q from_ratio(std::int64_t num, std::int64_t den) {
    bool sat = false;
    const detail::Mag n = detail::to_mag(num);
    const detail::Mag d = detail::to_mag(den);
    const bool neg = n.neg != d.neg;
    if (d.mag == 0) return n.mag == 0 ? Q() : (n.neg ? min() : max());
    // n * 2^F / d without overflowing: the integer part first, then the fraction.
    const std::uint64_t q = n.mag / d.mag;
    const std::uint64_t r = n.mag % d.mag;
    std::uint64_t whole = detail::shift_left_sat(q, FracBits, sat);
    std::uint64_t frac = 0;
    if (FracBits > 0) {
      // r < d <= 2^63: scale r in steps so that r*2^k never overflows.
      std::uint64_t rem = r;
      for (int i = 0; i < FracBits; ++i) {
        const bool carry = rem >= d.mag - rem;  // 2*rem >= d
        frac = (frac << 1) | (carry ? 1u : 0u);
        rem = carry ? rem - (d.mag - rem) : rem * 2u;
      }
      if (rem >= d.mag - rem) ++frac;  // ties away
    } else if (r >= d.mag - r) {
      frac = 1;
    }
    if (whole > UINT64_MAX - frac) {
      sat = true;
      whole = UINT64_MAX;
    } else {
      whole += frac;
    }
    return from_raw(detail::from_mag<Storage>(detail::Mag{neg, whole}, sat));
  }
  static constexpr Q max() { return from_raw(std::numeric_limits<Storage>::max()); }
  static constexpr Q min() { return from_raw(std::numeric_limits<Storage>::min()); }
  static constexpr Q lsb() { return from_raw(1); }
  // 1.0, or max() when 1.0 is not representable (e.g. Q1_15).
  static constexpr Q one() { return from_int(1); }

  constexpr Storage raw() const { return raw_; }
  // Integer part rounded to nearest (ties away) or towards minus infinity.
  constexpr std::int64_t to_int_round() const {
    const detail::Mag m = detail::raw_mag(raw_);
    const auto v = static_cast<std::int64_t>(detail::round_shift(m.mag, FracBits));
    return m.neg ? -v : v;
  }
  constexpr std::int64_t to_int_floor() const {
    // Arithmetic on the 64-bit value: floor division by 2^F without shifting a negative.
    const std::int64_t v = static_cast<std::int64_t>(raw_);
    const std::int64_t d = std::int64_t{1} << FracBits;
    const std::int64_t q = v / d;
    return (v % d < 0) ? q - 1 : q;
  }

  friend constexpr bool operator==(Q a, Q b) { return a.raw_ == b.raw_; }
  friend constexpr bool operator!=(Q a, Q b) { return a.raw_ != b.raw_; }
  friend constexpr bool operator<(Q a, Q b) { return a.raw_ < b.raw_; }
  friend constexpr bool operator<=(Q a, Q b) { return a.raw_ <= b.raw_; }
  friend constexpr bool operator>(Q a, Q b) { return a.raw_ > b.raw_; }
  friend constexpr bool operator>=(Q a, Q b) { return a.raw_ >= b.raw_; }

 private:
  Storage raw_ = 0;
};

// Named formats: Qm_n has m integer bits (sign included for signed storage) and n fraction bits.
using Q1_7 = Q<std::int8_t, 7>;
using Q8_8 = Q<std::int16_t, 8>;
using Q4_12 = Q<std::int16_t, 12>;
using Q1_15 = Q<std::int16_t, 15>;
using Q16_16 = Q<std::int32_t, 16>;
using Q8_24 = Q<std::int32_t, 24>;
using Q2_30 = Q<std::int32_t, 30>;
using Q1_31 = Q<std::int32_t, 31>;
using UQ8_8 = Q<std::uint16_t, 8>;
using UQ0_16 = Q<std::uint16_t, 16>;
using UQ16_16 = Q<std::uint32_t, 16>;
using UQ0_32 = Q<std::uint32_t, 32>;

template <typename T>
struct is_q : std::false_type {};
template <typename S, int F>
struct is_q<Q<S, F>> : std::true_type {};
template <typename T>
inline constexpr bool is_q_v = is_q<T>::value;

// ---- conversion ---------------------------------------------------------------------------------

// x in format To: rounded (ties away) when fraction bits are dropped, saturated when out of range.
template <typename To, typename S, int F>
constexpr Result<To> q_cast_checked(Q<S, F> x) {
  static_assert(is_q_v<To>, "q_cast target must be a Q type");
  bool sat = false;
  detail::Mag m = detail::raw_mag(x.raw());
  const int s = F - To::kFracBits;
  m.mag = s >= 0 ? detail::round_shift(m.mag, s) : detail::shift_left_sat(m.mag, -s, sat);
  const auto raw = detail::from_mag<typename To::storage_type>(m, sat);
  return {To::from_raw(raw), detail::status_of(sat)};
}
template <typename To, typename S, int F>
constexpr To q_cast(Q<S, F> x) {
  return q_cast_checked<To>(x).value;
}

// ---- add / subtract / negate (saturating) ---------------------------------------------------------

template <typename S, int F>
constexpr Result<Q<S, F>> add_checked(Q<S, F> a, Q<S, F> b) {
  bool sat = false;
  const std::int64_t v = static_cast<std::int64_t>(a.raw()) + static_cast<std::int64_t>(b.raw());
  return {Q<S, F>::from_raw(detail::sat_from_i64<S>(v, sat)), detail::status_of(sat)};
}
template <typename S, int F>
constexpr Result<Q<S, F>> sub_checked(Q<S, F> a, Q<S, F> b) {
  bool sat = false;
  const std::int64_t v = static_cast<std::int64_t>(a.raw()) - static_cast<std::int64_t>(b.raw());
  return {Q<S, F>::from_raw(detail::sat_from_i64<S>(v, sat)), detail::status_of(sat)};
}
template <typename S, int F>
constexpr Q<S, F> operator+(Q<S, F> a, Q<S, F> b) {
  return add_checked(a, b).value;
}
template <typename S, int F>
constexpr Q<S, F> operator-(Q<S, F> a, Q<S, F> b) {
  return sub_checked(a, b).value;
}
// -min() saturates to max(); unsigned formats negate to 0 (saturated) unless zero.
template <typename S, int F>
constexpr Q<S, F> operator-(Q<S, F> a) {
  return sub_checked(Q<S, F>(), a).value;
}
template <typename S, int F>
constexpr Q<S, F>& operator+=(Q<S, F>& a, Q<S, F> b) {
  return a = a + b;
}
template <typename S, int F>
constexpr Q<S, F>& operator-=(Q<S, F>& a, Q<S, F> b) {
  return a = a - b;
}
// |a|, saturating (|min()| is max()).
template <typename S, int F>
constexpr Q<S, F> abs(Q<S, F> a) {
  return a.raw() < 0 ? -a : a;
}

// ---- multiply (rounded, saturating) ----------------------------------------------------------------

// a*b in format R: the exact 64-bit product (Fa+Fb fraction bits) rounded once, ties away.
template <typename R, typename Sa, int Fa, typename Sb, int Fb>
constexpr Result<R> mul_checked(Q<Sa, Fa> a, Q<Sb, Fb> b) {
  static_assert(is_q_v<R>, "mul result must be a Q type");
  bool sat = false;
  const detail::Mag ma = detail::raw_mag(a.raw());
  const detail::Mag mb = detail::raw_mag(b.raw());
  detail::Mag p{ma.neg != mb.neg, ma.mag * mb.mag};  // < 2^64: both magnitudes <= 2^32 - 1
  const int s = Fa + Fb - R::kFracBits;
  p.mag = s >= 0 ? detail::round_shift(p.mag, s) : detail::shift_left_sat(p.mag, -s, sat);
  const auto raw = detail::from_mag<typename R::storage_type>(p, sat);
  return {R::from_raw(raw), detail::status_of(sat)};
}
template <typename R, typename Sa, int Fa, typename Sb, int Fb>
constexpr R mul(Q<Sa, Fa> a, Q<Sb, Fb> b) {
  return mul_checked<R>(a, b).value;
}
template <typename S, int F>
constexpr Q<S, F> operator*(Q<S, F> a, Q<S, F> b) {
  return mul_checked<Q<S, F>>(a, b).value;
}
template <typename S, int F>
constexpr Q<S, F>& operator*=(Q<S, F>& a, Q<S, F> b) {
  return a = a * b;
}

// ---- divide (rounded, saturating) ------------------------------------------------------------------

// round(a / b) in the same format, ties away. b == 0: Status::kDivideByZero with max() or min()
// by the sign of a (0/0 gives 0). Cost: one 64-by-64 libgcc division.
template <typename S, int F>
constexpr Result<Q<S, F>> div_checked(Q<S, F> a, Q<S, F> b) {
  using T = Q<S, F>;
  const detail::Mag ma = detail::raw_mag(a.raw());
  const detail::Mag mb = detail::raw_mag(b.raw());
  if (mb.mag == 0) {
    if (ma.mag == 0) return {T(), Status::kDivideByZero};
    return {ma.neg ? T::min() : T::max(), Status::kDivideByZero};
  }
  bool sat = false;
  // |a| < 2^digits and F <= digits, so |a| * 2^F < 2^(2 * digits) <= 2^64: exact.
  const std::uint64_t n = ma.mag << F;
  const detail::Mag q{ma.neg != mb.neg, detail::div_round(n, mb.mag)};
  return {T::from_raw(detail::from_mag<S>(q, sat)), detail::status_of(sat)};
}
template <typename S, int F>
constexpr Q<S, F> operator/(Q<S, F> a, Q<S, F> b) {
  return div_checked(a, b).value;
}
template <typename S, int F>
constexpr Q<S, F>& operator/=(Q<S, F>& a, Q<S, F> b) {
  return a = a / b;
}

// ---- multiply-accumulate ---------------------------------------------------------------------------

// acc + a*b with the exact 32x32->64 product; the sum saturates at the int64 bounds (flagged).
constexpr std::int64_t mac_sat(std::int64_t acc, std::int32_t a, std::int32_t b, bool& saturated) {
  const std::int64_t p = static_cast<std::int64_t>(a) * static_cast<std::int64_t>(b);  // |p| <= 2^62
  std::int64_t r = 0;
  if (__builtin_add_overflow(acc, p, &r)) {
    saturated = true;
    return p > 0 ? INT64_MAX : INT64_MIN;
  }
  return r;
}

// Sum of products of two signed Q formats, exact in 64 bits with (Fa + Fb) fraction bits.
// Every product is at most 2^62 in magnitude, so any sum of products whose total stays below 2^63
// is exact (e.g. 3-term dot products of Q16_16 values below 2^30 raw); beyond that the sum
// saturates, stays saturated and is reported.
template <typename A, typename B>
class MulAcc {
  static_assert(is_q_v<A> && is_q_v<B> && A::kSigned && B::kSigned,
                "MulAcc takes signed Q formats of at most 32 bits");

 public:
  static constexpr int kFracBits = A::kFracBits + B::kFracBits;
  constexpr void add(A a, B b) { sum_ = mac_sat(sum_, a.raw(), b.raw(), saturated_); }
  constexpr void sub(A a, B b) {
    // The product is at most 2^62 in magnitude, so its negation is exact.
    const std::int64_t p = -(static_cast<std::int64_t>(a.raw()) * static_cast<std::int64_t>(b.raw()));
    std::int64_t r = 0;
    if (__builtin_add_overflow(sum_, p, &r)) {
      saturated_ = true;
      r = p > 0 ? INT64_MAX : INT64_MIN;
    }
    sum_ = r;
  }
  constexpr std::int64_t raw_sum() const { return sum_; }
  constexpr bool saturated() const { return saturated_; }
  // The sum rounded (ties away) and saturated to format R.
  template <typename R>
  constexpr Result<R> result() const {
    bool sat = saturated_;
    detail::Mag m = detail::to_mag(sum_);
    const int s = kFracBits - R::kFracBits;
    m.mag = s >= 0 ? detail::round_shift(m.mag, s) : detail::shift_left_sat(m.mag, -s, sat);
    const auto raw = detail::from_mag<typename R::storage_type>(m, sat);
    return {R::from_raw(raw), detail::status_of(sat)};
  }

 private:
  std::int64_t sum_ = 0;
  bool saturated_ = false;
};

}  // namespace aibo::fx

#endif
