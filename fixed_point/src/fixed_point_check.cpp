// Firmware-flag instantiation of the whole fixed_point library (see fixed_point/CMakeLists.txt).
//
// Each function below is an out-of-line instance of a header function, so the archive holds real
// code for the firmware gate to inspect on the MIPS builds (header-only code is otherwise only
// compiled into whichever library includes it). The static_asserts are compile-time goldens:
// exact values of representable results, evaluated by every target's compiler.
#include "fixed_point/fixed_point.h"

namespace aibo::fx::check {

// ---- compile-time goldens ------------------------------------------------------------------------

static_assert(Q16_16::one().raw() == 0x10000);
static_assert(Q1_15::one() == Q1_15::max(), "1.0 is not representable in Q1_15: saturates");
static_assert((Q16_16::from_int(3) * Q16_16::from_int(-5)).raw() == -15 * 0x10000);
static_assert((Q16_16::max() + Q16_16::lsb()) == Q16_16::max(), "add saturates");
static_assert((Q16_16::min() - Q16_16::lsb()) == Q16_16::min(), "sub saturates");
static_assert((-Q16_16::min()) == Q16_16::max(), "negating min saturates");
static_assert((UQ16_16::from_int(1) - UQ16_16::from_int(2)).raw() == 0, "unsigned floor is 0");
// 1.5 LSB products round away from zero: 3 * 0.5 LSB.
static_assert((Q16_16::from_raw(3) * Q16_16::from_raw(0x8000)).raw() == 2);
static_assert((Q16_16::from_raw(-3) * Q16_16::from_raw(0x8000)).raw() == -2);
static_assert((Q16_16::from_int(1) / Q16_16::from_int(3)).raw() == 21845);
static_assert((Q16_16::from_int(2) / Q16_16::from_int(3)).raw() == 43691);
static_assert((Q16_16::from_int(-2) / Q16_16::from_int(3)).raw() == -43691);
static_assert(div_checked(Q16_16::from_int(1), Q16_16()).status == Status::kDivideByZero);
static_assert(Q16_16::from_ratio(1, 3).raw() == 21845);
static_assert(Q16_16::from_ratio(-1, 2).raw() == -0x8000);
static_assert(q_cast<Q1_15>(Q16_16::from_ratio(1, 2)).raw() == 0x4000);
static_assert(q_cast<Q8_8>(Q16_16::from_int(200)) == Q8_8::max(), "q_cast saturates");
static_assert(Q16_16::from_raw(0x18000).to_int_round() == 2);
static_assert(Q16_16::from_raw(-0x18000).to_int_round() == -2);
static_assert(Q16_16::from_raw(-0x18000).to_int_floor() == -2);
static_assert(Q16_16::from_raw(-0x10001).to_int_floor() == -2);

static_assert(isqrt32(0) == 0 && isqrt32(15) == 3 && isqrt32(16) == 4 && isqrt32(0xffffffffu) == 65535);
static_assert(isqrt64(0xffffffffffffffffu) == 0xffffffffu);
static_assert(isqrt64_round(0xffffffffffffffffu) == 0x100000000u);
static_assert(sqrt(Q16_16::from_int(4)) == Q16_16::from_int(2));
static_assert(sqrt(Q16_16::from_int(2)).raw() == 92682);  // round(sqrt(2) * 2^16)
static_assert(reciprocal(Q16_16::from_int(4)).raw() == 0x4000);
static_assert(reciprocal(Q16_16::from_int(3)).raw() == 21845);
static_assert(reciprocal(Q16_16::from_int(-3)).raw() == -21845);
static_assert(reciprocal(Q16_16::from_raw(1)) == Q16_16::max(), "1/LSB saturates");

static_assert(log2(8, 0) == Q8_24::from_int(3), "exact at powers of two");
static_assert(log2(1, 24) == Q8_24::from_int(-24));
static_assert(log2(std::uint64_t{1} << 48, 24) == Q8_24::from_int(24));
static_assert(log2_checked(0, 0).status == Status::kDomain);
static_assert(ln(1, 0).raw() == 0);
static_assert(ln(2, 0).raw() == 11629080, "round(ln 2 * 2^24)");
static_assert(exp2(Q16_16::from_int(3)) == Q16_16::from_int(8));
static_assert(exp2(Q16_16::from_int(-16)) == Q16_16::lsb());
static_assert(exp2(Q16_16::from_int(15)) == Q16_16::max(), "2^15 saturates Q16_16");
static_assert(exp(Q16_16()) == Q16_16::one());
static_assert(exp(Q16_16::from_int(1)).raw() == 178145, "round(e * 2^16)");

static_assert(sin_turns(0).raw() == 0 && sin_turns(kQuarterTurn).raw() == (1 << 30));
static_assert(sin_turns(kHalfTurn).raw() == 0 && cos_turns(kHalfTurn).raw() == -(1 << 30));
static_assert(atan2(0, -1) == kPiQ16 && atan2(1, 0).raw() == 102944 && atan2(-1, 0).raw() == -102944);
static_assert(atan2_turns(1, 1) == (1u << 29));

static_assert(Xorshift32(1).next() == 270369u, "xorshift32(13,17,5) of 1");
static_assert(Xorshift32(0).state() == Xorshift32::kDefaultSeed);

// ---- out-of-line instances for the gate ----------------------------------------------------------

Q16_16 add_q16(Q16_16 a, Q16_16 b) { return a + b; }
Q16_16 sub_q16(Q16_16 a, Q16_16 b) { return a - b; }
Q16_16 mul_q16(Q16_16 a, Q16_16 b) { return a * b; }
Q16_16 div_q16(Q16_16 a, Q16_16 b) { return a / b; }
Q1_15 mul_q15(Q1_15 a, Q1_15 b) { return a * b; }
Q1_15 div_q15(Q1_15 a, Q1_15 b) { return a / b; }
UQ16_16 mul_uq16(UQ16_16 a, UQ16_16 b) { return a * b; }
UQ16_16 div_uq16(UQ16_16 a, UQ16_16 b) { return a / b; }
Q1_15 cast_q16_to_q15(Q16_16 a) { return q_cast<Q1_15>(a); }
Q16_16 from_ratio_q16(std::int64_t n, std::int64_t d) { return Q16_16::from_ratio(n, d); }
std::int64_t mac(std::int64_t acc, std::int32_t a, std::int32_t b, bool& sat) { return mac_sat(acc, a, b, sat); }
Q16_16 dot3(const Q16_16* a, const Q16_16* b) {
  MulAcc<Q16_16, Q16_16> acc;
  for (int i = 0; i < 3; ++i) acc.add(a[i], b[i]);
  return acc.result<Q16_16>().value;
}

std::uint32_t isqrt_32(std::uint32_t x) { return isqrt32(x); }
std::uint32_t isqrt_64(std::uint64_t x) { return isqrt64(x); }
Q16_16 sqrt_q16(Q16_16 x) { return sqrt(x); }
Q16_16 reciprocal_q16(Q16_16 x) { return reciprocal(x); }
Q1_15 reciprocal_q15(Q1_15 x) { return reciprocal(x); }
Q8_24 log2_u64(std::uint64_t x, int frac_bits) { return log2(x, frac_bits); }
Q8_24 ln_u64(std::uint64_t x, int frac_bits) { return ln(x, frac_bits); }
Q8_24 ln_q16(Q16_16 x) { return ln(x); }
Q16_16 exp2_q16(Q16_16 x) { return exp2(x); }
Q16_16 exp_q16(Q16_16 x) { return exp(x); }
Q8_24 exp_q24(Q8_24 x) { return exp(x); }

Q2_30 sin_q16(Q16_16 a) { return sin(a); }
Q2_30 cos_q16(Q16_16 a) { return cos(a); }
Q16_16 atan2_i32(std::int32_t y, std::int32_t x) { return atan2(y, x); }

Status cov_add(CovarianceAccumulator& acc, std::uint8_t y, std::uint8_t cb, std::uint8_t cr) {
  return acc.add(y, cb, cr);
}
Status cov_mean(const CovarianceAccumulator& acc, Vec3Q16& m) { return acc.mean(m); }
Status cov_cov(const CovarianceAccumulator& acc, Sym3Q16& s) { return acc.covariance(s); }
Status chol(const Sym3Q16& s, Lower3<Q16_16>& l) { return cholesky(s, l); }
Status whiten(const Sym3Q16& s, Lower3<Q8_24>& w) { return whitening(s, w); }
Q16_16 mahalanobis(const Lower3<Q8_24>& w, const Vec3Q16& m, const Vec3Q16& x) {
  return mahalanobis_sq(w, m, x);
}
Vec3Q16 correlate3(const Lower3<Q16_16>& l, const Vec3Q16& m, const Vec3Q16& z) { return correlate(l, m, z); }

std::uint32_t draw_below(Xorshift32& rng, std::uint32_t bound) { return uniform_below(rng, bound); }
Q16_16 gaussian(GaussianSampler& g) { return g.next(); }

}  // namespace aibo::fx::check
