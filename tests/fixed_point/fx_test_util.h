// Test helpers for fixed_point: raw hex in failure messages, Q to double, error trackers.
#ifndef AIBO_TESTS_FIXED_POINT_FX_TEST_UTIL_H
#define AIBO_TESTS_FIXED_POINT_FX_TEST_UTIL_H

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "fixed_point/q.h"

namespace aibo::fx::test {

inline std::string hex(std::int64_t v) {
  char buf[32];
  if (v < 0) {
    std::snprintf(buf, sizeof buf, "-0x%llx", static_cast<unsigned long long>(0u - static_cast<std::uint64_t>(v)));
  } else {
    std::snprintf(buf, sizeof buf, "0x%llx", static_cast<unsigned long long>(v));
  }
  return buf;
}
inline std::string uhex(std::uint64_t v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "0x%llx", static_cast<unsigned long long>(v));
  return buf;
}

template <typename S, int F>
double to_double(Q<S, F> q) {
  return std::ldexp(static_cast<double>(q.raw()), -F);
}

// Largest error seen and the input (raw hex) where it happened.
struct MaxError {
  double max = 0.0;
  std::string where;
  void add(double err, const std::string& input) {
    if (std::fabs(err) > max) {
      max = std::fabs(err);
      where = input;
    }
  }
};

// True on the plain host build, where bigger sweeps are cheap (qemu runs 5-20x slower).
#if defined(AIBO_TARGET_HOST)
inline constexpr bool kHost = true;
#else
inline constexpr bool kHost = false;
#endif

}  // namespace aibo::fx::test

#endif
