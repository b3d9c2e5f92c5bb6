// Markers the budget plugin recognises by symbol name (tools/budget/stages.rules), for workload
// programs that run firmware stages under qemu with tools/qemu_plugin/budget_plugin.so.
//
// They live in the measuring harness, never in firmware, so the robot build pays nothing:
//  - aibo_budget_frame_mark(): entering it starts the next frame in the plugin's counts;
//  - aibo_budget_dma_frame(): copies a camera frame into the buffer the pipeline reads; the
//    plugin treats its stores as a device writing behind the caches (lines invalidated, work not
//    counted), so the pipeline meets the frame cold, as after the ERS-7's camera DMA.
// Both are noinline with an empty asm barrier so the compiler keeps the call and the symbol.
#ifndef AIBO_TESTS_BUDGET_MARKERS_H
#define AIBO_TESTS_BUDGET_MARKERS_H

#include <cstddef>
#include <cstdint>

extern "C" {
void aibo_budget_frame_mark(void);
void aibo_budget_dma_frame(std::uint8_t* dst, const std::uint8_t* src, std::size_t bytes);
}

#endif
