// ERS-7 backend of the fatal-error seam (firmware/runtime/fatal.h). On the robot there is no one
// to print to: the reason is kept where a debugger or a memory-stick dump can find it, and the
// firmware stops here; OPEN-R's watchdog then shuts the robot's motors down.
#include <cstdint>

#include "firmware/runtime/fatal.h"

namespace {
volatile std::uint32_t g_fatal_code = 0;
const char* volatile g_fatal_where = nullptr;
}  // namespace

extern "C" void aibo_platform_fatal(std::uint32_t code, const char* where) {
  g_fatal_code = code;
  g_fatal_where = where;
  // Spin on a volatile read (an endless loop without side effects would be undefined): a fatal
  // error must never fall through into code that assumed the check passed.
  for (;;) {
    static_cast<void>(g_fatal_code);
  }
}
