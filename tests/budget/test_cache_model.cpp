// Cache model of the budget plugin (tools/qemu_plugin/cache_model.h) on known access patterns.
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>

#include "cache_model.h"

namespace {

constexpr std::uint64_t kLine = 32;

std::unique_ptr<cm_cache> make_cache(std::uint32_t bytes, std::uint32_t ways,
                                     std::uint32_t line = kLine) {
  auto c = std::make_unique<cm_cache>();
  EXPECT_EQ(cm_cache_init(c.get(), bytes, ways, line), 0);
  return c;
}

std::unique_ptr<cm_hier> make_rm7000() {
  auto h = std::make_unique<cm_hier>();
  EXPECT_EQ(cm_hier_init_rm7000(h.get()), 0);
  return h;
}

TEST(CacheModel, RejectsBadGeometry) {
  auto c = std::make_unique<cm_cache>();
  EXPECT_NE(cm_cache_init(c.get(), 16384, 0, 32), 0);
  EXPECT_NE(cm_cache_init(c.get(), 16384, 4, 24), 0);       // line not a power of two
  EXPECT_NE(cm_cache_init(c.get(), 3 * 4096, 4, 32), 0);    // 96 sets
  EXPECT_NE(cm_cache_init(c.get(), 16384, CM_MAX_WAYS + 1, 32), 0);
  EXPECT_NE(cm_cache_init(c.get(), 4u << 20, 4, 32), 0);    // more sets than CM_MAX_SETS
  EXPECT_EQ(cm_cache_init(c.get(), 16384, 4, 32), 0);
  EXPECT_EQ(c->sets, 128u);
  EXPECT_EQ(c->line_shift, 5u);
}

TEST(CacheModel, SequentialStreamMissesOncePerLine) {
  auto c = make_cache(16384, 4);
  // 64 KB read byte by byte: one miss per 32-byte line, everything else hits.
  for (std::uint64_t a = 0; a < 65536; ++a) cm_cache_access(c.get(), a >> 5, 0);
  EXPECT_EQ(c->misses, 65536u / kLine);
  EXPECT_EQ(c->accesses, 65536u);
}

TEST(CacheModel, WorkingSetThatFitsHitsOnTheSecondPass) {
  auto c = make_cache(16384, 4);
  for (int pass = 0; pass < 2; ++pass) {
    for (std::uint64_t a = 0; a < 16384; a += 4) cm_cache_access(c.get(), a >> 5, 0);
  }
  EXPECT_EQ(c->misses, 16384u / kLine);  // cold misses of the first pass only
}

TEST(CacheModel, WorkingSetOneLineTooBigThrashesUnderLru) {
  auto c = make_cache(16384, 4);
  // 16 KB + one set's worth of lines: a cyclic pass over 5 lines per set evicts under LRU each
  // line just before it is needed again, so the second pass misses everywhere in that set.
  const std::uint64_t lines = 16384 / kLine + 128;  // 5 lines in every one of the 128 sets
  for (int pass = 0; pass < 2; ++pass) {
    for (std::uint64_t l = 0; l < lines; ++l) cm_cache_access(c.get(), l, 0);
  }
  EXPECT_EQ(c->misses, 2 * lines);
}

TEST(CacheModel, StridedConflictsOnOneSet) {
  auto c = make_cache(16384, 4);
  // A stride of sets * line = 4 KB maps every access to set 0: 4 lines fit (4 ways), 5 do not.
  const std::uint64_t stride_lines = 128;
  for (int pass = 0; pass < 3; ++pass) {
    for (std::uint64_t k = 0; k < 4; ++k) cm_cache_access(c.get(), k * stride_lines, 0);
  }
  EXPECT_EQ(c->misses, 4u);
  for (int pass = 0; pass < 3; ++pass) {
    for (std::uint64_t k = 0; k < 5; ++k) cm_cache_access(c.get(), 1000 * 128 + k * stride_lines, 0);
  }
  EXPECT_EQ(c->misses, 4u + 15u);
}

TEST(CacheModel, LruKeepsTheRecentlyUsedLine) {
  auto c = make_cache(4 * 32, 4);  // one set, 4 ways
  for (std::uint64_t l = 0; l < 4; ++l) cm_cache_access(c.get(), l, 0);
  cm_cache_access(c.get(), 0, 0);            // 0 is now the most recent; 1 is the LRU
  cm_cache_access(c.get(), 4, 0);            // evicts 1
  EXPECT_TRUE(cm_cache_access(c.get(), 0, 0).hit);
  EXPECT_FALSE(cm_cache_access(c.get(), 1, 0).hit);
}

TEST(CacheModel, DirtyVictimIsWrittenBack) {
  auto c = make_cache(32, 1);  // one line
  cm_cache_access(c.get(), 7, 1);
  const cm_outcome o = cm_cache_access(c.get(), 8, 0);
  EXPECT_FALSE(o.hit);
  EXPECT_TRUE(o.victim_dirty);
  EXPECT_EQ(o.victim_line, 7u);
  EXPECT_EQ(c->writebacks, 1u);
  EXPECT_FALSE(cm_cache_access(c.get(), 9, 0).victim_dirty);  // 8 was clean
}

TEST(CacheModel, Rm7000FrameStreamFillsL2OncePerLine) {
  auto h = make_rm7000();
  cm_counts n{};
  // One 208 x 160 frame of Y, Cr, Cb read byte by byte (99,840 bytes): 3,120 lines from memory.
  for (std::uint64_t a = 0; a < 99840; ++a) cm_hier_data(h.get(), 0x10000000 + a, 1, 0, &n);
  EXPECT_EQ(n.loads, 99840u);
  EXPECT_EQ(n.l1d_misses, 3120u);
  EXPECT_EQ(n.l2_misses, 3120u);
  // Read again: it no longer fits L1 (16 KB) but fits L2 (256 KB).
  cm_counts again{};
  for (std::uint64_t a = 0; a < 99840; ++a) cm_hier_data(h.get(), 0x10000000 + a, 1, 0, &again);
  EXPECT_EQ(again.l1d_misses, 3120u);
  EXPECT_EQ(again.l2_misses, 0u);
}

TEST(CacheModel, Rm7000TableThatFitsL2ButNotL1) {
  auto h = make_rm7000();
  cm_counts n{};
  // A 64 KB colour table, touched twice at every 32nd byte.
  for (int pass = 0; pass < 2; ++pass) {
    for (std::uint64_t a = 0; a < 65536; a += 32) cm_hier_data(h.get(), 0x20000000 + a, 1, 0, &n);
  }
  EXPECT_EQ(n.l1d_misses, 2u * 2048u);
  EXPECT_EQ(n.l2_misses, 2048u);
  // A 512 KB table does not fit L2: a second pass misses all the way to memory.
  cm_counts big{};
  for (int pass = 0; pass < 2; ++pass) {
    for (std::uint64_t a = 0; a < 524288; a += 32) cm_hier_data(h.get(), 0x40000000 + a, 1, 0, &big);
  }
  EXPECT_EQ(big.l2_misses, 2u * 16384u);
}

TEST(CacheModel, StraddlingAccessTouchesBothLines) {
  auto h = make_rm7000();
  cm_counts n{};
  cm_hier_data(h.get(), 30, 4, 0, &n);  // bytes 30..33 span lines 0 and 1
  EXPECT_EQ(n.loads, 1u);
  EXPECT_EQ(n.l1d_misses, 2u);
}

TEST(CacheModel, InvalidateMakesTheNextReadMissToMemory) {
  auto h = make_rm7000();
  cm_counts n{};
  for (std::uint64_t a = 0; a < 4096; a += 4) cm_hier_data(h.get(), a, 4, 0, &n);
  EXPECT_EQ(n.l2_misses, 128u);
  cm_hier_invalidate(h.get(), 0, 4096);  // "camera DMA" over the buffer
  cm_counts after{};
  for (std::uint64_t a = 0; a < 4096; a += 4) cm_hier_data(h.get(), a, 4, 0, &after);
  EXPECT_EQ(after.l1d_misses, 128u);
  EXPECT_EQ(after.l2_misses, 128u);
}

TEST(CacheModel, InstructionFetchUsesItsOwnL1) {
  auto h = make_rm7000();
  cm_counts n{};
  // A 64-byte loop body fetched 1000 times: 2 cold misses, and data traffic does not evict it.
  for (int i = 0; i < 1000; ++i) {
    cm_hier_fetch(h.get(), 0x400000, 64, &n);
    cm_hier_data(h.get(), 0x10000000 + static_cast<std::uint64_t>(i) * 4096, 4, 0, &n);
  }
  EXPECT_EQ(n.l1i_misses, 2u);
}

// ---- Software prefetch (cm_hier_prefetch; docs/budget.md "Software prefetch") ----

// A loop over `lines` fresh lines, one line per `body` instructions, reading each line's 8 words;
// with `ahead` > 0 it prefetches the line `ahead` lines on at the top of each iteration.
cm_counts stream(cm_hier* h, std::uint64_t lines, std::uint64_t body, std::uint64_t ahead) {
  cm_counts n{};
  const std::uint64_t base = 0x10000000;
  for (std::uint64_t i = 0; i < lines; ++i) {
    h->now = 1000 + i * body;
    if (ahead > 0) cm_hier_prefetch(h, base + (i + ahead) * kLine, &n);
    for (std::uint64_t w = 0; w < 8; ++w) {
      h->now = 1000 + i * body + 1 + w;
      cm_hier_data(h, base + i * kLine + 4 * w, 4, 0, &n);
    }
  }
  return n;
}

TEST(CachePrefetch, TimelyPrefetchAheadHidesEveryMissButTheFirst) {
  ASSERT_GE(4u * 100u, CM_PREF_TIMELY_INSNS);  // 4 lines of 100 instructions ahead: timely
  auto plain = make_rm7000();
  const cm_counts a = stream(plain.get(), 1024, 100, 0);
  EXPECT_EQ(a.l1d_misses, 1024u);
  EXPECT_EQ(a.l2_misses, 1024u);
  EXPECT_EQ(a.prefs + a.pref_fills + a.pref_late + a.pref_stalled, 0u);
  auto h = make_rm7000();
  const cm_counts b = stream(h.get(), 1024, 100, 4);
  EXPECT_EQ(b.prefs, 1024u);
  EXPECT_EQ(b.pref_fills, 1024u);  // lines 4..1027: the last 4 are never demanded
  EXPECT_EQ(b.pref_late, 0u);
  EXPECT_EQ(b.pref_stalled, 0u);   // one fill per 100 instructions: a miss slot is always free
  EXPECT_EQ(b.l1d_misses, 4u);     // lines 0..3, before the first prefetch lands
  EXPECT_EQ(b.l2_misses, 4u);
  EXPECT_EQ(b.loads, a.loads);
}

TEST(CachePrefetch, LatePrefetchCostsTheDemandMissItWasMeantToHide) {
  ASSERT_LT(100u, CM_PREF_TIMELY_INSNS);  // one line of 100 instructions ahead: late
  auto h = make_rm7000();
  const cm_counts n = stream(h.get(), 1024, 100, 1);
  EXPECT_EQ(n.pref_fills, 1024u);
  EXPECT_EQ(n.pref_late, 1023u);  // lines 1..1023; line 1024 is never demanded
  EXPECT_EQ(n.l1d_misses, 1024u);
  EXPECT_EQ(n.l2_misses, 1024u);  // as without the prefetch
}

TEST(CachePrefetch, ThresholdIsExact) {
  constexpr std::uint64_t kN = CM_PREF_TIMELY_INSNS;
  for (std::uint64_t gap : {kN - 1, kN}) {
    auto h = make_rm7000();
    cm_counts n{};
    h->now = 500;
    cm_hier_prefetch(h.get(), 0x2000, &n);
    h->now = 500 + gap;
    cm_hier_data(h.get(), 0x2004, 4, 0, &n);
    const bool late = gap < CM_PREF_TIMELY_INSNS;
    EXPECT_EQ(n.pref_late, late ? 1u : 0u) << gap;
    EXPECT_EQ(n.l2_misses, late ? 1u : 0u) << gap;
    EXPECT_EQ(n.l1d_misses, late ? 1u : 0u) << gap;
    // Only the first demand decides: the next access hits either way.
    cm_counts again{};
    cm_hier_data(h.get(), 0x2008, 4, 0, &again);
    EXPECT_EQ(again.l1d_misses + again.l2_misses, 0u);
  }
}

TEST(CachePrefetch, ThirdFillWithinTheLatencyFindsBothMissSlotsBusy) {
  ASSERT_EQ(CM_MISS_SLOTS, 2u);
  auto h = make_rm7000();
  cm_counts n{};
  h->now = 1000;
  for (std::uint64_t k = 0; k < 3; ++k) cm_hier_prefetch(h.get(), 0x30000 + k * 4096, &n);
  EXPECT_EQ(n.pref_fills, 3u);
  EXPECT_EQ(n.pref_stalled, 1u);
  // The stalled one paid its latency at the prefetch: its demand is a plain hit, even soon.
  h->now = 1001;
  cm_counts d{};
  cm_hier_data(h.get(), 0x30000 + 2 * 4096, 4, 0, &d);
  EXPECT_EQ(d.l1d_misses + d.l2_misses + d.pref_late, 0u);
  // A slot frees CM_PREF_TIMELY_INSNS instructions after its fill.
  h->now = 1000 + CM_PREF_TIMELY_INSNS;
  cm_hier_prefetch(h.get(), 0x40000, &n);
  EXPECT_EQ(n.pref_stalled, 1u);
}

TEST(CachePrefetch, PrefetchOfACachedLineDoesNothing) {
  auto h = make_rm7000();
  cm_counts n{};
  cm_hier_data(h.get(), 0x5000, 4, 0, &n);
  const std::uint64_t l1_accesses = h->l1d.accesses;
  h->now = 10;
  cm_hier_prefetch(h.get(), 0x5010, &n);  // same line, in L1 D
  EXPECT_EQ(n.prefs, 1u);
  EXPECT_EQ(n.pref_fills, 0u);
  EXPECT_EQ(h->l1d.accesses, l1_accesses);
  // A line in L2 only: filled into L1 D without a bus transfer; demanded too soon it costs the
  // L1 miss it would have, never an L2 miss.
  auto g = make_rm7000();
  cm_counts m{};
  for (std::uint64_t a = 0; a < 32768; a += 32) cm_hier_data(g.get(), a, 4, 0, &m);  // > L1 D
  cm_counts p{};
  g->now = 100000;
  cm_hier_prefetch(g.get(), 0, &p);
  EXPECT_EQ(p.pref_fills, 0u);
  g->now = 100010;
  cm_hier_data(g.get(), 0, 4, 0, &p);
  EXPECT_EQ(p.l1d_misses, 1u);
  EXPECT_EQ(p.l2_misses, 0u);
  EXPECT_EQ(p.pref_late, 0u);
}

TEST(CachePrefetch, PendingLineEvictedFromL1IsCheckedInL2) {
  auto h = make_rm7000();
  cm_counts n{};
  h->now = 0;
  cm_hier_prefetch(h.get(), 0x0, &n);
  // Four more lines on L1 D set 0 (4 KB apart) evict it from L1 D, not from L2.
  for (std::uint64_t k = 1; k <= 4; ++k) cm_hier_data(h.get(), k * 4096, 4, 0, &n);
  cm_counts d{};
  h->now = 50;  // too soon: the demand waits for memory
  cm_hier_data(h.get(), 0x0, 4, 0, &d);
  EXPECT_EQ(d.l1d_misses, 1u);
  EXPECT_EQ(d.l2_misses, 1u);
  EXPECT_EQ(d.pref_late, 1u);
}

TEST(CachePrefetch, DmaDropsAPendingPrefetch) {
  auto h = make_rm7000();
  cm_counts n{};
  h->now = 0;
  cm_hier_prefetch(h.get(), 0x8000, &n);
  cm_hier_invalidate(h.get(), 0x8000, 32);
  cm_counts d{};
  h->now = 10;
  cm_hier_data(h.get(), 0x8000, 4, 0, &d);
  EXPECT_EQ(d.l2_misses, 1u);  // a plain miss of the new data, not a late prefetch
  EXPECT_EQ(d.pref_late, 0u);
}

}  // namespace
