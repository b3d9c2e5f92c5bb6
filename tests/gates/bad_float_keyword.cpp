// Deliberately bad firmware source: uses the `float` type. Must not compile (firmware prelude).
#include <cstdint>
std::int32_t half(std::int32_t v) { return static_cast<std::int32_t>(static_cast<float>(v) / 2); }
