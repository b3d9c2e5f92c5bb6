// The software-prefetch decoder of the budget plugin (tools/qemu_plugin/mips_decode.h): PREF and
// base + offset loads/stores, the conservative register-write sets, and the anchor rule.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "mips_decode.h"

namespace {

constexpr std::uint32_t kV0 = 2, kV1 = 3, kA0 = 4, kA1 = 5, kT0 = 8, kT9 = 25, kSp = 29, kRa = 31;

std::uint32_t itype(std::uint32_t op, std::uint32_t rs, std::uint32_t rt, std::int32_t imm) {
  return op << 26 | rs << 21 | rt << 16 | (static_cast<std::uint32_t>(imm) & 0xffffu);
}
std::uint32_t rtype(std::uint32_t rs, std::uint32_t rt, std::uint32_t rd, std::uint32_t funct) {
  return rs << 21 | rt << 16 | rd << 11 | funct;
}
std::uint32_t pref(std::uint32_t hint, std::int32_t off, std::uint32_t base) {
  return itype(0x33, base, hint, off);
}
std::uint32_t lbu(std::uint32_t rt, std::int32_t off, std::uint32_t base) {
  return itype(0x24, base, rt, off);
}
std::uint32_t lw(std::uint32_t rt, std::int32_t off, std::uint32_t base) {
  return itype(0x23, base, rt, off);
}
std::uint32_t sw(std::uint32_t rt, std::int32_t off, std::uint32_t base) {
  return itype(0x2b, base, rt, off);
}
std::uint32_t addiu(std::uint32_t rt, std::uint32_t rs, std::int32_t imm) {
  return itype(0x09, rs, rt, imm);
}

TEST(MipsDecode, PrefAndBasePlusOffsetAccesses) {
  md_insn d = md_decode(pref(4, 416, kA1));
  EXPECT_EQ(d.kind, MD_PREF);
  EXPECT_EQ(d.base, kA1);
  EXPECT_EQ(d.hint, 4u);
  EXPECT_EQ(d.offset, 416);
  EXPECT_EQ(d.writes, 0u);
  d = md_decode(lbu(kV0, -3, kA1));
  EXPECT_EQ(d.kind, MD_MEM);
  EXPECT_EQ(d.base, kA1);
  EXPECT_EQ(d.offset, -3);
  EXPECT_EQ(d.writes, 1u << kV0);
  d = md_decode(sw(kT0, 8, kSp));
  EXPECT_EQ(d.kind, MD_MEM);
  EXPECT_EQ(d.writes, 0u);
  EXPECT_EQ(md_decode(itype(0x35, kA0, 2, -8)).kind, MD_MEM);  // ldc1 $f2, -8(a0)
  // Unaligned accesses report an aligned address: never anchors.
  EXPECT_EQ(md_decode(itype(0x22, kA0, kV0, 1)).kind, MD_OTHER);  // lwl
  EXPECT_EQ(md_decode(itype(0x22, kA0, kV0, 1)).writes, 1u << kV0);
  EXPECT_EQ(md_decode(itype(0x2e, kA0, kV0, 1)).kind, MD_OTHER);  // swr
  // PREFX hint, index(base): recognised, never an anchor or a credited pref.
  d = md_decode(0x13u << 26 | kA0 << 21 | kA1 << 16 | 6u << 11 | 0x0fu);
  EXPECT_EQ(d.kind, MD_PREFX);
  EXPECT_EQ(d.hint, 6u);
}

TEST(MipsDecode, RegisterWritesAreConservative) {
  EXPECT_EQ(md_decode(addiu(kA1, kA1, 1)).writes, 1u << kA1);
  EXPECT_EQ(md_decode(rtype(kA0, kA1, kV0, 0x21)).writes, 1u << kV0);   // addu
  EXPECT_EQ(md_decode(rtype(0, kA1, kV0, 0x00)).writes, 1u << kV0);     // sll
  EXPECT_EQ(md_decode(rtype(kA0, kA1, 0, 0x18)).writes, 0u);            // mult
  EXPECT_EQ(md_decode(rtype(kT9, 0, kRa, 0x09)).writes, 1u << kRa);     // jalr
  EXPECT_EQ(md_decode(rtype(kRa, 0, 0, 0x08)).writes, 0u);              // jr
  EXPECT_EQ(md_decode(itype(0x03, 0, 0, 0)).writes, 1u << kRa);         // jal
  EXPECT_EQ(md_decode(itype(0x01, kA0, 0x11, 4)).writes, 1u << kRa);    // bgezal
  EXPECT_EQ(md_decode(itype(0x04, kA0, kA1, -4)).writes, 0u);           // beq
  EXPECT_EQ(md_decode(itype(0x0f, 0, kA0, 0x1000)).writes, 1u << kA0);  // lui
  EXPECT_EQ(md_decode(0x1cu << 26 | rtype(kA0, kA1, kV0, 0x02)).writes, 1u << kV0);  // mul
  EXPECT_EQ(md_decode(0x1cu << 26 | rtype(kA0, kA1, 0, 0x00)).writes, 0u);           // madd
  EXPECT_EQ(md_decode(itype(0x38, kA0, kV0, 0)).writes, 1u << kV0);                  // sc
  // Anything not decoded (SPECIAL3, COP0, JALX, ...) may write every register.
  EXPECT_EQ(md_decode(0x1fu << 26).writes, static_cast<std::uint32_t>(MD_ALL_GPRS));
  EXPECT_EQ(md_decode(0x10u << 26).writes, static_cast<std::uint32_t>(MD_ALL_GPRS));
  // $0 is never written.
  EXPECT_EQ(md_decode(addiu(0, kA1, 1)).writes, 0u);
}

TEST(MipsDecode, OnlyTheRm7000sHintsAreModelled) {
  for (std::uint32_t h : {0u, 1u, 4u, 5u, 6u, 7u}) EXPECT_TRUE(md_pref_hint_modelled(h)) << h;
  for (std::uint32_t h : {2u, 3u, 8u, 25u, 30u, 31u}) EXPECT_FALSE(md_pref_hint_modelled(h)) << h;
}

long anchor(const std::vector<std::uint32_t>& words, std::size_t p, int* after) {
  std::vector<md_insn> d;
  for (std::uint32_t w : words) d.push_back(md_decode(w));
  return md_find_anchor(d.data(), d.size(), p, after);
}

TEST(MipsDecode, AnchorIsTheNearestAccessOnTheBaseWithNoWriteInBetween) {
  int after = -1;
  // Before the pref, any offset.
  EXPECT_EQ(anchor({lbu(kV0, 0, kA1), pref(0, 416, kA1)}, 1, &after), 0);
  EXPECT_EQ(after, 0);
  // The nearest before wins over one further back and over one after.
  EXPECT_EQ(anchor({sw(kT0, 4, kA0), lbu(kV0, 8, kA0), pref(0, -64, kA0), lbu(kV1, 12, kA0)}, 2,
                   &after),
            1);
  EXPECT_EQ(after, 0);
  // A write of the base between them: no anchor before; one after the pref if unbroken.
  EXPECT_EQ(anchor({lbu(kV0, 0, kA1), addiu(kA1, kA1, 1), pref(0, 415, kA1)}, 2, &after), -1);
  EXPECT_EQ(anchor({pref(0, 416, kA1), lbu(kV0, 0, kA1), addiu(kA1, kA1, 1)}, 0, &after), 1);
  EXPECT_EQ(after, 1);
  EXPECT_EQ(anchor({pref(0, 416, kA1), addiu(kA1, kA1, 1), lbu(kV0, 0, kA1)}, 0, &after), -1);
  // A load into its own base changes the base after its access: an anchor only after the pref.
  EXPECT_EQ(anchor({lw(kA1, 0, kA1), pref(0, 32, kA1)}, 1, &after), -1);
  EXPECT_EQ(anchor({pref(0, 32, kA1), lw(kA1, 0, kA1)}, 0, &after), 1);
  EXPECT_EQ(after, 1);
  // Another base register is no anchor; writes of other registers do not matter.
  EXPECT_EQ(anchor({lbu(kV0, 0, kA0), pref(0, 32, kA1)}, 1, &after), -1);
  EXPECT_EQ(anchor({lbu(kV0, 0, kA1), addiu(kA0, kA0, 1), pref(0, 32, kA1)}, 2, &after), 0);
  // An undecoded instruction between them may write anything.
  EXPECT_EQ(anchor({lbu(kV0, 0, kA1), 0x1fu << 26, pref(0, 32, kA1)}, 2, &after), -1);
}

TEST(MipsDecode, SyscallMayWriteEveryRegister) {
  EXPECT_EQ(md_decode(0x0000000cu).writes, static_cast<std::uint32_t>(MD_ALL_GPRS));
}

std::vector<md_insn> decode_all(const std::vector<std::uint32_t>& words) {
  std::vector<md_insn> d;
  for (std::uint32_t w : words) d.push_back(md_decode(w));
  return d;
}

// The run-time rule across blocks: which accesses leave their base value at the block's end, and
// whether a pref's base is written before it in its block.
TEST(MipsDecode, BaseValuesLiveAtTheEndOfABlock) {
  const auto d = decode_all({lbu(kV0, -1248, kA1), addiu(kA1, kA1, 1), lbu(kV1, -1041, kA1),
                             lbu(kT0, -1457, kA1), sw(kT0, 4, kA0), lw(kA0, 0, kA0)});
  EXPECT_FALSE(md_live_at_end(d.data(), d.size(), 0));  // a1 written after it
  EXPECT_FALSE(md_live_at_end(d.data(), d.size(), 2));  // superseded by the next access on a1
  EXPECT_TRUE(md_live_at_end(d.data(), d.size(), 3));
  EXPECT_FALSE(md_live_at_end(d.data(), d.size(), 4));  // a0 written by the load after it
  EXPECT_FALSE(md_live_at_end(d.data(), d.size(), 5));  // a load into its own base
  EXPECT_FALSE(md_live_at_end(d.data(), d.size(), 1));  // not an access
  const auto p = decode_all({itype(0x0c, kA0, kV0, 31), pref(6, -208, kV1), addiu(kV1, kV1, 1),
                             pref(6, 0, kV1)});
  EXPECT_FALSE(md_written_before(p.data(), 1, kV1));
  EXPECT_TRUE(md_written_before(p.data(), 3, kV1));
}

}  // namespace
