// Deliberately bad firmware source: allocates with operator new[], which the compiler accepts.
// The firmware gate must reject the archive and name the symbol and this object.
#include <cstdint>
std::int32_t* make_buffer(std::uint32_t n) { return new std::int32_t[n]; }
