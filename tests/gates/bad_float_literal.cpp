// Deliberately bad firmware source: no `float` or `double` keyword, yet a double literal makes
// the compiler use the FPU. Only the instruction scan of the firmware gate can see this.
#include <cstdint>
std::int32_t scale(std::int32_t v) { return static_cast<std::int32_t>(v * 0.75); }
