// Lookup tables of the elementary functions, generated at compile time by integer arithmetic.
//
// No table is typed in by hand and none comes from a floating-point tool: each entry is computed
// here with 64-bit integers at 61/62 fraction bits (about 30 guard bits over the stored width) and
// rounded once, ties away. The tables are `inline constexpr`, so they are constant-initialised
// (no static-initialisation order), live in read-only data, and the generators never run on the
// robot. tests/fixed_point checks every entry against double-precision references.
//
// Memory: log2 513 x 4 B, exp2 513 x 4 B, sine 257 x 4 B, CORDIC arctangent 31 x 4 B: 5.3 KB
// of .rodata in total, each table only in the programs that use it.
#ifndef AIBO_FIXED_POINT_DETAIL_TABLES_H
#define AIBO_FIXED_POINT_DETAIL_TABLES_H

#include <array>
#include <cstdint>

namespace aibo::fx::detail {

// ln 2, pi and 1/(2 pi) at 62/61/64 fraction bits (rounded to nearest from 80-digit decimals).
inline constexpr std::uint64_t kLn2Q62 = 3196577161300663915u;
inline constexpr std::uint64_t kPiQ61 = 7244019458077122842u;
inline constexpr std::uint64_t kInv2PiQ64 = 2935890503282001226u;

struct U128 {
  std::uint64_t hi;
  std::uint64_t lo;
};

// Full 64x64 -> 128-bit product from 32-bit halves (no __int128: the MIPS o32 compiler lacks it).
constexpr U128 mul_wide(std::uint64_t a, std::uint64_t b) {
  const std::uint64_t al = a & 0xffffffffu, ah = a >> 32;
  const std::uint64_t bl = b & 0xffffffffu, bh = b >> 32;
  const std::uint64_t ll = al * bl, lh = al * bh, hl = ah * bl, hh = ah * bh;
  const std::uint64_t mid = (ll >> 32) + (lh & 0xffffffffu) + (hl & 0xffffffffu);
  return {hh + (lh >> 32) + (hl >> 32) + (mid >> 32), (mid << 32) | (ll & 0xffffffffu)};
}

// (a * b) >> s for 1 <= s <= 127, truncated.
constexpr std::uint64_t mul_shift(std::uint64_t a, std::uint64_t b, int s) {
  const U128 p = mul_wide(a, b);
  if (s >= 64) return p.hi >> (s - 64);
  return (p.hi << (64 - s)) | (p.lo >> s);
}

// Round a value with `from` fraction bits to `to` bits (ties away; value non-negative).
constexpr std::uint64_t round_bits(std::uint64_t v, int from, int to) {
  const int s = from - to;
  return (v >> s) + ((v >> (s - 1)) & 1u);
}

// log2(v) for v in [1, 2) given at 61 fraction bits; result at 61 fraction bits (bit by bit:
// squaring doubles the logarithm, each overflow past 2 is one result bit).
constexpr std::uint64_t log2_q61(std::uint64_t v) {
  std::uint64_t r = 0;
  for (int bit = 60; bit >= 0; --bit) {
    v = mul_shift(v, v, 61);  // v^2 in [1, 4): fits 63 bits at 61 fraction bits
    if (v >= (std::uint64_t{2} << 61)) {
      v >>= 1;
      r |= std::uint64_t{1} << bit;
    }
  }
  return r;
}

// e^x for x in [0, 1) at 62 fraction bits, by its Taylor series (terms shrink by x/n < 1).
constexpr std::uint64_t exp_q62(std::uint64_t x) {
  std::uint64_t sum = std::uint64_t{1} << 62, term = std::uint64_t{1} << 62;
  for (std::uint64_t n = 1; term != 0; ++n) {
    term = mul_shift(term, x, 62) / n;
    sum += term;
  }
  return sum;
}

// sin x for x in [0, pi/2] at 61 fraction bits (alternating Taylor series, terms decreasing).
constexpr std::uint64_t sin_q61(std::uint64_t x) {
  const std::uint64_t x2 = mul_shift(x, x, 61);
  std::uint64_t term = x, sum = x;
  bool minus = true;
  for (std::uint64_t k = 1; term != 0; ++k, minus = !minus) {
    term = mul_shift(term, x2, 61) / ((2 * k) * (2 * k + 1));
    sum = minus ? sum - term : sum + term;
  }
  return sum;
}

// atan x for x in (0, 1/2] at 61 fraction bits (alternating series in x^2 <= 1/4).
constexpr std::uint64_t atan_q61(std::uint64_t x) {
  const std::uint64_t x2 = mul_shift(x, x, 61);
  std::uint64_t power = x, sum = x;
  bool minus = true;
  for (std::uint64_t k = 1; power != 0; ++k, minus = !minus) {
    power = mul_shift(power, x2, 61);
    const std::uint64_t term = power / (2 * k + 1);
    sum = minus ? sum - term : sum + term;
  }
  return sum;
}

// log2(1 + i/512), i = 0..512, at 31 fraction bits. 512 intervals keep the linear-interpolation
// error (max |f''| h^2 / 8 = 1.4427 / (8 * 512^2) = 6.9e-7 in log2) well under the 2e-6 bound
// the KL divergence needs on ln.
inline constexpr int kLog2TableBits = 9;
inline constexpr std::array<std::uint32_t, (1 << kLog2TableBits) + 1> kLog2Table = [] {
  std::array<std::uint32_t, (1 << kLog2TableBits) + 1> t{};
  for (std::size_t i = 0; i < t.size(); ++i) {
    const std::uint64_t u = i;
    const std::uint64_t v = (std::uint64_t{1} << 61) + (u << (61 - kLog2TableBits));
    t[i] = i == t.size() - 1 ? (std::uint32_t{1} << 31)
                             : static_cast<std::uint32_t>(round_bits(log2_q61(v), 61, 31));
  }
  return t;
}();

// 2^(i/512), i = 0..512, at 30 fraction bits (values in [1, 2]). Linear interpolation error is at
// most ln(2)^2 h^2 / 8 = 2.3e-7 relative.
inline constexpr int kExp2TableBits = 9;
inline constexpr std::array<std::uint32_t, (1 << kExp2TableBits) + 1> kExp2Table = [] {
  std::array<std::uint32_t, (1 << kExp2TableBits) + 1> t{};
  for (std::size_t i = 0; i < t.size(); ++i) {
    const std::uint64_t u = i;
    // x = ln2 * i / 512 at 62 fraction bits.
    const std::uint64_t x = (kLn2Q62 >> kExp2TableBits) * u +
                            (((kLn2Q62 & ((1u << kExp2TableBits) - 1)) * u) >> kExp2TableBits);
    t[i] = static_cast<std::uint32_t>(round_bits(exp_q62(x), 62, 30));
  }
  return t;
}();

// sin(i * (pi/2) / 256), i = 0..256, at 31 fraction bits (1.0 is 2^31, fits uint32). Used with a
// second-order correction (sin(a+d) = S cos d + C sin d), not plain interpolation.
inline constexpr int kSinTableBits = 8;
inline constexpr std::array<std::uint32_t, (1 << kSinTableBits) + 1> kSinTable = [] {
  std::array<std::uint32_t, (1 << kSinTableBits) + 1> t{};
  for (std::size_t i = 0; i < t.size(); ++i) {
    const std::uint64_t u = i;
    // x = (pi/2) * i / 256 = pi * i / 512 at 61 fraction bits.
    const std::uint64_t x = (kPiQ61 >> 9) * u + (((kPiQ61 & 511u) * u) >> 9);
    t[i] = i == t.size() - 1 ? (std::uint32_t{1} << 31)
                             : static_cast<std::uint32_t>(round_bits(sin_q61(x), 61, 31));
  }
  return t;
}();

// atan(2^-i) for the CORDIC iterations, in binary-angle units (2^32 per turn). atan(1) is exactly
// 2^29 units (an eighth of a turn); the others come from the series.
inline constexpr int kCordicSteps = 31;
inline constexpr std::array<std::uint32_t, kCordicSteps> kAtanTurnsTable = [] {
  std::array<std::uint32_t, kCordicSteps> t{};
  t[0] = std::uint32_t{1} << 29;
  for (int i = 1; i < kCordicSteps; ++i) {
    const std::uint64_t rad_q61 = atan_q61(std::uint64_t{1} << (61 - i));
    // turns * 2^32 = rad / (2 pi) * 2^32 = rad_q61 * inv2pi_q64 / 2^(61 + 64 - 32)
    const U128 p = mul_wide(rad_q61, kInv2PiQ64);
    const std::uint64_t v = p.hi >> 28;  // 93 - 64 = 29 bits, keep one more for rounding
    t[static_cast<std::size_t>(i)] = static_cast<std::uint32_t>((v >> 1) + (v & 1u));
  }
  return t;
}();

}  // namespace aibo::fx::detail

#endif
