// Microbenchmarks of the fixed_point hot functions (host). Each benchmark walks a precomputed
// array of inputs so the compiler cannot fold the call; results go through DoNotOptimize.
// Run: build/<preset>/bench/fixed_point/bench_fixed_point [--benchmark_format=json]
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "fixed_point/fixed_point.h"

namespace aibo::fx {
namespace {

constexpr std::size_t kInputs = 4096;  // a power of two: the index wraps with a mask

std::vector<std::int32_t> inputs(std::uint32_t seed, int max_shift) {
  Xorshift32 r(seed);
  std::vector<std::int32_t> v(kInputs);
  for (auto& x : v) x = static_cast<std::int32_t>(r.next()) >> (r.next() % static_cast<std::uint32_t>(max_shift + 1));
  return v;
}

template <typename F>
void run(benchmark::State& state, const std::vector<std::int32_t>& in, F f) {
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f(in[i & (kInputs - 1)], in[(i + 1) & (kInputs - 1)]));
    ++i;
  }
}

void BM_MulQ16(benchmark::State& s) {
  run(s, inputs(1, 24), [](std::int32_t a, std::int32_t b) { return (Q16_16::from_raw(a) * Q16_16::from_raw(b)).raw(); });
}
void BM_DivQ16(benchmark::State& s) {
  run(s, inputs(2, 24), [](std::int32_t a, std::int32_t b) { return (Q16_16::from_raw(a) / Q16_16::from_raw(b)).raw(); });
}
void BM_AddQ16(benchmark::State& s) {
  run(s, inputs(3, 4), [](std::int32_t a, std::int32_t b) { return (Q16_16::from_raw(a) + Q16_16::from_raw(b)).raw(); });
}
void BM_ReciprocalQ16(benchmark::State& s) {
  run(s, inputs(4, 24), [](std::int32_t a, std::int32_t) { return reciprocal(Q16_16::from_raw(a)).raw(); });
}
void BM_Isqrt64(benchmark::State& s) {
  run(s, inputs(5, 0), [](std::int32_t a, std::int32_t b) {
    return isqrt64(static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32 | static_cast<std::uint32_t>(b));
  });
}
void BM_Ln(benchmark::State& s) {
  run(s, inputs(6, 0), [](std::int32_t a, std::int32_t) { return ln(static_cast<std::uint32_t>(a) | 1u, 24).raw(); });
}
void BM_Log2(benchmark::State& s) {
  run(s, inputs(7, 0), [](std::int32_t a, std::int32_t) { return log2(static_cast<std::uint32_t>(a) | 1u, 24).raw(); });
}
void BM_StdLog(benchmark::State& s) {  // for scale: the host's double-precision log
  run(s, inputs(6, 0), [](std::int32_t a, std::int32_t) {
    return std::log(static_cast<double>(static_cast<std::uint32_t>(a) | 1u));
  });
}
void BM_ExpQ16(benchmark::State& s) {
  run(s, inputs(8, 12), [](std::int32_t a, std::int32_t) { return exp(Q16_16::from_raw(a % (10 << 16))).raw(); });
}
void BM_SinQ16(benchmark::State& s) {
  run(s, inputs(9, 8), [](std::int32_t a, std::int32_t) { return sin(Q16_16::from_raw(a)).raw(); });
}
void BM_Atan2(benchmark::State& s) {
  run(s, inputs(10, 8), [](std::int32_t a, std::int32_t b) { return atan2(a, b).raw(); });
}
void BM_Mahalanobis(benchmark::State& s) {
  CovarianceAccumulator acc;
  Xorshift32 r(11);
  for (int i = 0; i < 1000; ++i) {
    const std::uint32_t c = uniform_below(r, 20);
    acc.add(static_cast<std::uint8_t>(50 + c), static_cast<std::uint8_t>(120 - c / 2), static_cast<std::uint8_t>(100 + uniform_below(r, 5)));
  }
  Vec3Q16 m{};
  Sym3Q16 sg{};
  Lower3<Q8_24> w{};
  acc.mean(m);
  acc.covariance(sg);
  whitening(sg, w);
  run(s, inputs(12, 0), [&](std::int32_t a, std::int32_t b) {
    const Vec3Q16 x{{Q16_16::from_int(a & 255), Q16_16::from_int((a >> 8) & 255), Q16_16::from_int(b & 255)}};
    return mahalanobis_sq(w, m, x).raw();
  });
}
void BM_CovarianceAdd(benchmark::State& s) {
  CovarianceAccumulator acc;
  run(s, inputs(13, 0), [&](std::int32_t a, std::int32_t) {
    if (acc.count() == CovarianceAccumulator::kMaxSamples) acc.clear();
    return acc.add(static_cast<std::uint8_t>(a), static_cast<std::uint8_t>(a >> 8), static_cast<std::uint8_t>(a >> 16));
  });
}
void BM_UniformBelow(benchmark::State& s) {
  Xorshift32 r(14);
  for (auto _ : s) benchmark::DoNotOptimize(uniform_below(r, 33280));
}
void BM_Gaussian(benchmark::State& s) {
  GaussianSampler g(15);
  for (auto _ : s) benchmark::DoNotOptimize(g.next().raw());
}

BENCHMARK(BM_AddQ16);
BENCHMARK(BM_MulQ16);
BENCHMARK(BM_DivQ16);
BENCHMARK(BM_ReciprocalQ16);
BENCHMARK(BM_Isqrt64);
BENCHMARK(BM_Log2);
BENCHMARK(BM_Ln);
BENCHMARK(BM_StdLog);
BENCHMARK(BM_ExpQ16);
BENCHMARK(BM_SinQ16);
BENCHMARK(BM_Atan2);
BENCHMARK(BM_Mahalanobis);
BENCHMARK(BM_CovarianceAdd);
BENCHMARK(BM_UniformBelow);
BENCHMARK(BM_Gaussian);

}  // namespace
}  // namespace aibo::fx
