// Cost model (tools/budget/cost_model.h): arithmetic, ordering of the estimates, and the
// calibration point of ers7-target.md.
#include <gtest/gtest.h>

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

}  // namespace
