// Deterministic random numbers for the simulator: splitmix64 and normal deviates by Box-Muller
// with the deterministic log/sincos, so every target draws the same sequence for the same seed.
#ifndef AIBO_HOST_SIM_RNG_H
#define AIBO_HOST_SIM_RNG_H

#include <cstdint>

#include "host_sim/det_math.h"

namespace aibo::sim {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed ^ 0x6a09e667f3bcc909ULL) {}
  std::uint64_t next_u64() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  // Uniform in [0, 1).
  double uniform() { return static_cast<double>(next_u64() >> 11) * (1.0 / 9007199254740992.0); }
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = (static_cast<double>(next_u64() >> 11) + 1.0) * (1.0 / 9007199254740993.0);
    const double u2 = uniform();
    const double r = dm::sqrt(-2.0 * dm::log(u1));
    double s = 0, c = 0;
    dm::sincos(dm::kTwoPi * u2, &s, &c);
    spare_ = r * s;
    has_spare_ = true;
    return r * c;
  }

 private:
  std::uint64_t state_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace aibo::sim

#endif
