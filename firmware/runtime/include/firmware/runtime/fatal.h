// Fatal errors and compile-time memory budgets: the two things every firmware module needs.
//
// aibo::fatal() is for broken invariants only (a state the code can not reach unless memory is
// corrupt); bad input is never fatal, it gets an error status. The handler is a link-time seam:
// the firmware only declares aibo_platform_fatal(), and each platform defines it (the OPEN-R
// backend stops the robot's firmware, the simulator backend reports and aborts, tests may
// replace it). Memory: none.
#ifndef AIBO_FIRMWARE_RUNTIME_FATAL_H
#define AIBO_FIRMWARE_RUNTIME_FATAL_H

#include <cstdint>

namespace aibo {

enum class FatalCode : std::uint32_t {
  kPureVirtualCall = 1,   // a pure virtual function was called (object used after its end)
  kInvariantBroken = 2,   // an internal consistency check failed
};

// Never returns. `where` is a static string naming the check (no formatting, no allocation).
[[noreturn]] void fatal(FatalCode code, const char* where);

}  // namespace aibo

// Defined by exactly one platform backend (hal/); see above.
extern "C" [[noreturn]] void aibo_platform_fatal(std::uint32_t code, const char* where);

// Pins a firmware type's size on the robot: checked by the ERS-7 compiler only, because the host
// and the big-endian check build may lay types out differently (pointer size, padding).
#if defined(AIBO_TARGET_ERS7)
#define AIBO_ERS7_SIZE(type, bytes) \
  static_assert(sizeof(type) == (bytes), "ERS-7 memory budget of " #type " changed")
#else
#define AIBO_ERS7_SIZE(type, bytes) static_assert(sizeof(type) > 0, "")
#endif

#endif
