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

}  // namespace
