// The HAL clock: microseconds since the backend started, monotonic, 64 bits (no wrap in a
// robot's lifetime). In simulation the simulator owns it: time advances only when the simulator
// steps, so a run is reproducible exactly however fast the host is. On the robot it reads
// OPEN-R's system time. Memory: none.
#ifndef AIBO_HAL_CLOCK_H
#define AIBO_HAL_CLOCK_H

#include <cstdint>

namespace aibo::hal {

class Clock {
 public:
  Clock(const Clock&) = delete;
  Clock& operator=(const Clock&) = delete;
  virtual std::uint64_t now_us() const = 0;

 protected:
  constexpr Clock() = default;
  ~Clock() = default;
};

}  // namespace aibo::hal

#endif
