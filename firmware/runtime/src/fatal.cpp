#include "firmware/runtime/fatal.h"

namespace aibo {

void fatal(FatalCode code, const char* where) {
  aibo_platform_fatal(static_cast<std::uint32_t>(code), where);
}

}  // namespace aibo
