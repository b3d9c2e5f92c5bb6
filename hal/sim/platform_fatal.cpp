// Host-simulator backend of the fatal-error seam: report and abort, so a test or a simulator run
// that reaches a broken invariant stops loudly at the place it happened.
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "firmware/runtime/fatal.h"

extern "C" void aibo_platform_fatal(std::uint32_t code, const char* where) {
  std::fprintf(stderr, "aibo: fatal error %u at %s\n", static_cast<unsigned>(code),
               where != nullptr ? where : "?");
  std::abort();
}
