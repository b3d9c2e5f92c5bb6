// Deliberately bad firmware source: calls the C heap. Must not compile (firmware prelude).
#include <cstddef>
void* grab(std::size_t n) { return malloc(n); }
