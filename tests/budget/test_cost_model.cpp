// Cost model (tools/budget/cost_model.h): arithmetic, ordering of the estimates, and the
// calibration point of ers7-target.md.
#include <gtest/gtest.h>

#include <algorithm>

#include "cache_model.h"
#include "cost_model.h"

namespace {

using aibo::budget::Counts;

TEST(CostModel, CyclesAreTheDocumentedSum) {
  Counts c;
  c.insns = 1000;
  c.l1i_misses = 3;
  c.l1d_misses = 7;
  c.l2_misses = 2;
  const auto& p = aibo::budget::kCentral;
  EXPECT_DOUBLE_EQ(aibo::budget::cycles(c, p), 1000 * 1.1 + 10 * 6.0 + 2 * 100.0);
  EXPECT_DOUBLE_EQ(aibo::budget::milliseconds(c, p), aibo::budget::cycles(c, p) / 576e3);
}

TEST(CostModel, LowCentralHighAreOrderedForAnyCounts) {
  for (std::uint64_t insns : {0ull, 1ull, 1000000ull}) {
    for (std::uint64_t misses : {0ull, 5ull, 100000ull}) {
      Counts c;
      c.insns = insns;
      c.l1d_misses = misses;
      c.l2_misses = misses / 2;
      const auto e = aibo::budget::estimate(c);
      EXPECT_LE(e.low_ms, e.central_ms);
      EXPECT_LE(e.central_ms, e.high_ms);
    }
  }
}

// ers7-target.md: cycles ~= 1.1 x instructions + 6 x L1D misses + 100 x L2 misses reproduced
// Tekkotsu's measured 4.01 ms; the central model is that formula, the others bracket it. (The
// calibration itself, on counted reference kernels, is the budget_ref_calibration test.)
TEST(CostModel, CentralIsTheCalibratedFormulaAndTheRangeBracketsIt) {
  EXPECT_DOUBLE_EQ(aibo::budget::kCentral.cpi, 1.1);
  EXPECT_DOUBLE_EQ(aibo::budget::kCentral.l2_hit_cycles, 6.0);
  EXPECT_DOUBLE_EQ(aibo::budget::kCentral.memory_cycles, 100.0);
  for (const auto& p : {aibo::budget::kLow, aibo::budget::kHigh}) {
    EXPECT_NE(p.cpi, aibo::budget::kCentral.cpi);
  }
  EXPECT_LT(aibo::budget::kLow.cpi, aibo::budget::kCentral.cpi);
  EXPECT_GT(aibo::budget::kHigh.cpi, aibo::budget::kCentral.cpi);
  // DRAM latency: ers7-target.md assumes 50-100 cycles; the range must cover that assumption.
  EXPECT_LE(aibo::budget::kLow.memory_cycles, 50.0);
  EXPECT_GE(aibo::budget::kHigh.memory_cycles, 100.0);
}

TEST(CostModel, CountsAdd) {
  Counts a, b;
  a.insns = 1;
  a.stores = 2;
  b.insns = 10;
  b.l2_writebacks = 4;
  a += b;
  EXPECT_EQ(a.insns, 11u);
  EXPECT_EQ(a.stores, 2u);
  EXPECT_EQ(a.l2_writebacks, 4u);
}

// Software prefetch: fills cost their bus transfer, stalled ones a full latency; the bus terms
// come from the 800-1000 MB/s of ers7-target.md; no prefetch, no change.
TEST(CostModel, PrefetchFillsCostTheBusTransfer) {
  using aibo::budget::bus_line_cycles;
  EXPECT_NEAR(aibo::budget::kLow.bus_line_cycles, 32.0 / 1000e6 * 576e6, 1e-9);
  EXPECT_NEAR(aibo::budget::kCentral.bus_line_cycles, 32.0 / 900e6 * 576e6 * 1.25, 1e-9);
  EXPECT_NEAR(aibo::budget::kHigh.bus_line_cycles, 32.0 / 800e6 * 576e6 * 1.5, 1e-9);
  for (const auto& p : aibo::budget::kModels) {
    EXPECT_LT(p.bus_line_cycles, p.memory_cycles) << p.name;  // a timely prefetch pays off
  }
  EXPECT_LT(aibo::budget::kLow.bus_line_cycles, aibo::budget::kCentral.bus_line_cycles);
  EXPECT_LT(aibo::budget::kCentral.bus_line_cycles, aibo::budget::kHigh.bus_line_cycles);
  Counts c;
  c.insns = 1000;
  c.l2_misses = 5;
  c.prefs = 40;
  c.pref_fills = 30;
  c.pref_stalled = 2;
  c.pref_late = 3;  // already among the 5 demand misses
  const auto& p = aibo::budget::kHigh;
  EXPECT_DOUBLE_EQ(aibo::budget::cycles(c, p),
                   1000 * 1.4 + 5 * 150.0 + 28 * p.bus_line_cycles + 2 * 150.0);
  Counts plain;
  plain.insns = 1000;
  plain.l2_misses = 5;
  plain.pref_uncredited = 7;  // a pref the model does not credit changes nothing
  EXPECT_DOUBLE_EQ(aibo::budget::cycles(plain, p), 1000 * 1.4 + 5 * 150.0);
}

// The timeliness threshold: N instructions at the lowest CPI cover the highest memory latency,
// and the report's copy is the cache model's.
TEST(CostModel, PrefetchTimelinessThresholdCoversTheSlowestMemory) {
  double lowest_cpi = 1e9, highest_memory = 0;
  for (const auto& p : aibo::budget::kModels) {
    lowest_cpi = std::min(lowest_cpi, p.cpi);
    highest_memory = std::max(highest_memory, p.memory_cycles);
  }
  EXPECT_GE(aibo::budget::kPrefTimelyInsns * lowest_cpi, highest_memory);
  EXPECT_LT((aibo::budget::kPrefTimelyInsns - 1) * lowest_cpi, highest_memory);  // the least such N
  EXPECT_EQ(aibo::budget::kPrefTimelyInsns, CM_PREF_TIMELY_INSNS);
}

}  // namespace
