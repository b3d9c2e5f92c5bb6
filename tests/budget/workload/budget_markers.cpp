#include "budget_markers.h"

#include <cstring>

extern "C" {

__attribute__((noinline, used)) void aibo_budget_frame_mark(void) {
  __asm__ volatile("" ::: "memory");
}

__attribute__((noinline, used)) void aibo_budget_dma_frame(std::uint8_t* dst,
                                                           const std::uint8_t* src,
                                                           std::size_t bytes) {
  // memcpy inherits this stage in the plugin, so its stores count as the camera's.
  std::memcpy(dst, src, bytes);
  __asm__ volatile("" ::: "memory");
}

}
