// Cost model of the ERS-7's CPU: turns counted events into estimated time at 576 MHz.
//
//   cycles = instructions x CPI + (L1 I + L1 D misses) x L2 latency + L2 misses x memory latency
//            + (prefetch fills - stalled prefetches) x bus transfer of a 32-byte line
//            + stalled prefetches x memory latency
//
// Three parameter sets, never one number (docs/budget.md, "Cost model"):
//   low      CPI 0.8, L2 4 cycles, memory  50 cycles  dual issue pays off, misses overlap
//   central  CPI 1.1, L2 6 cycles, memory 100 cycles  calibrated on Tekkotsu's ERS-7 profile
//   high     CPI 1.4, L2 8 cycles, memory 150 cycles  load-use and branch stalls, slow SDRAM
// Sources: ../shared/docs/ers7-target.md (RM7000: in-order dual issue, load latency 2, L2 3-cycle
// penalty then 64 bits per cycle, DRAM latency unknown, assumed 50-100 cycles; calibration
// cycles ~= 1.1 x insns + 6 x L1D misses + 100 x L2 misses against the measured 4.01 ms).
// Software prefetch (docs/budget.md, "Software prefetch"): a prefetch fill from memory overlaps
// its latency with execution and costs only its bus transfer, 32 bytes at 1000 / 900 / 800 MB/s
// (the bus's 800-1000 MB/s peak, ers7-target.md) times a contention factor 1.0 / 1.25 / 1.5 for
// the low / central / high sets: 18.4 / 25.6 / 34.6 cycles. A late prefetch (demanded too soon)
// is counted as a demand L2 miss by the cache model and so costs a full latency on top of its
// bus transfer; a prefetch that found both miss slots busy costs a full latency.
// Not charged: dirty write-backs (the write buffer drains them while the CPU runs), TLB misses,
// interrupts and the OPEN-R scheduler; the low..high range is meant to cover those.
//
// Host tool code (double is fine here): used by tools/budget and its tests, never by firmware.
#ifndef AIBO_TOOLS_BUDGET_COST_MODEL_H
#define AIBO_TOOLS_BUDGET_COST_MODEL_H

#include <array>
#include <cstdint>

namespace aibo::budget {

// Counted events of one stage in one frame (the plugin's "count" record).
struct Counts {
  std::uint64_t insns = 0;
  std::uint64_t loads = 0;
  std::uint64_t stores = 0;
  std::uint64_t l1i_misses = 0;
  std::uint64_t l1d_misses = 0;
  std::uint64_t l2_misses = 0;
  std::uint64_t l2_writebacks = 0;
  // Software prefetch (cache_model.h): credited prefs, prefs not modelled, lines they brought
  // from memory, of those demanded too soon (also in l2_misses), and stalled on busy miss slots.
  std::uint64_t prefs = 0;
  std::uint64_t pref_uncredited = 0;
  std::uint64_t pref_fills = 0;
  std::uint64_t pref_late = 0;
  std::uint64_t pref_stalled = 0;

  Counts& operator+=(const Counts& o) {
    insns += o.insns;
    loads += o.loads;
    stores += o.stores;
    l1i_misses += o.l1i_misses;
    l1d_misses += o.l1d_misses;
    l2_misses += o.l2_misses;
    l2_writebacks += o.l2_writebacks;
    prefs += o.prefs;
    pref_uncredited += o.pref_uncredited;
    pref_fills += o.pref_fills;
    pref_late += o.pref_late;
    pref_stalled += o.pref_stalled;
    return *this;
  }
};

struct CostParams {
  const char* name;
  double cpi;             // cycles per executed instruction, no cache misses
  double l2_hit_cycles;   // cost of an L1 miss served by L2
  double memory_cycles;   // cost of an L2 miss served by SDRAM
  double bus_line_cycles; // bus transfer of one 32-byte line (a timely prefetch fill)
};

inline constexpr double kCpuHz = 576e6;  // ERS-7 CPU clock (ers7-target.md)
inline constexpr double kFrameMs = 1000.0 / 30.0;  // camera frame period, 33.3 ms

inline constexpr double kLineBytes = 32.0;  // RM7000 L1 and L2 line
// CPU cycles to move one line over the bus at `mb_per_s` (10^6 bytes/s), times `contention`
// (the bus is shared with the write buffer's write-backs and, on the robot, other masters).
constexpr double bus_line_cycles(double mb_per_s, double contention) {
  return kLineBytes / (mb_per_s * 1e6) * kCpuHz * contention;
}

// The cache model's timeliness threshold for prefetches (tools/qemu_plugin/cache_model.h,
// CM_PREF_TIMELY_INSNS, repeated here for the report): N instructions at the lowest CPI must
// cover the highest memory latency; test_budget_models checks both.
inline constexpr unsigned kPrefTimelyInsns = 188;

inline constexpr CostParams kLow{"low", 0.8, 4.0, 50.0, bus_line_cycles(1000.0, 1.0)};
inline constexpr CostParams kCentral{"central", 1.1, 6.0, 100.0, bus_line_cycles(900.0, 1.25)};
inline constexpr CostParams kHigh{"high", 1.4, 8.0, 150.0, bus_line_cycles(800.0, 1.5)};
inline constexpr std::array<CostParams, 3> kModels{kLow, kCentral, kHigh};

inline double cycles(const Counts& c, const CostParams& p) {
  // Without a pref both prefetch terms are exactly 0: the figures are those of the plain model.
  const std::uint64_t overlapped =
      c.pref_fills >= c.pref_stalled ? c.pref_fills - c.pref_stalled : 0;
  return static_cast<double>(c.insns) * p.cpi +
         static_cast<double>(c.l1i_misses + c.l1d_misses) * p.l2_hit_cycles +
         static_cast<double>(c.l2_misses) * p.memory_cycles +
         static_cast<double>(overlapped) * p.bus_line_cycles +
         static_cast<double>(c.pref_stalled) * p.memory_cycles;
}

inline double milliseconds(const Counts& c, const CostParams& p) {
  return cycles(c, p) / kCpuHz * 1000.0;
}

// low, central, high
struct Estimate {
  double low_ms = 0;
  double central_ms = 0;
  double high_ms = 0;
};

inline Estimate estimate(const Counts& c) {
  return Estimate{milliseconds(c, kLow), milliseconds(c, kCentral), milliseconds(c, kHigh)};
}

}  // namespace aibo::budget

#endif
