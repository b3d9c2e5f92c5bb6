/* Just enough of a MIPS32 / MIPS IV decoder for the budget plugin's software-prefetch model
 * (budget_plugin.c, docs/budget.md "Software prefetch"), and its unit tests on every target.
 *
 * What it computes, per 32-bit instruction word (already in host order):
 *  - PREF (opcode 0x33): base register, hint, signed 16-bit offset;
 *  - the loads and stores whose address is exactly base + signed 16-bit offset, i.e. whose
 *    recorded access address minus the offset is the base register's value (LB LH LW LBU LHU
 *    LWU LD LL LLD SB SH SW SD SC SCD and the coprocessor loads/stores LWC1/LDC1/SWC1/SDC1,
 *    LWC2/LDC2/SWC2/SDC2). The unaligned LWL/LWR/LDL/LDR/SWL/SWR are not anchors: qemu reports
 *    their aligned address, not base + offset;
 *  - conservatively, the set of general registers an instruction may write (a 32-bit mask; an
 *    encoding not listed here may write any register).
 * And, for a pref in a translation block, its anchor: the nearest memory instruction on the same
 * base register before it with no instruction in between (the anchor included) that may write
 * the base, else the nearest one after it with no write in between (the anchor's own load into
 * its base comes after its address). The pref's address is then
 *     anchor's access address - anchor offset + pref offset.
 * PREFX (COP1X, base + index) has no immediate and is reported as MD_PREFX (never credited).
 * md_written_before() and md_live_at_end() support the plugin's second rule, across blocks: a pref
 * with no anchor in its block and no write of its base before it in the block uses the base value
 * the last anchor access on that register established, when no executed block wrote the register
 * since (budget_plugin.c tracks that at run time from the blocks' write sets).
 *
 * Plain C99, no heap, no state.
 */
#ifndef AIBO_QEMU_PLUGIN_MIPS_DECODE_H
#define AIBO_QEMU_PLUGIN_MIPS_DECODE_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

enum md_kind {
  MD_OTHER = 0, /* anything else (branches, ALU, unaligned loads/stores, ...) */
  MD_MEM = 1,   /* load or store at base + offset: a possible anchor */
  MD_PREF = 2,  /* PREF hint, offset(base) */
  MD_PREFX = 3  /* PREFX hint, index(base): not modelled */
};

#define MD_ALL_GPRS 0xfffffffeu /* $1..$31 ($0 is never written) */

typedef struct md_insn {
  int kind;
  uint32_t base;   /* MD_MEM, MD_PREF, MD_PREFX */
  int32_t offset;  /* MD_MEM, MD_PREF */
  uint32_t hint;   /* MD_PREF, MD_PREFX */
  uint32_t writes; /* GPRs the instruction may write (bit r = $r) */
} md_insn;

static inline uint32_t md_bit(uint32_t r) { return r == 0u ? 0u : (1u << r); }

static inline md_insn md_decode(uint32_t w) {
  md_insn d;
  const uint32_t op = w >> 26;
  const uint32_t rs = (w >> 21) & 31u;
  const uint32_t rt = (w >> 16) & 31u;
  const uint32_t rd = (w >> 11) & 31u;
  const uint32_t funct = w & 63u;
  const int32_t imm = (int32_t)(int16_t)(uint16_t)(w & 0xffffu);
  d.kind = MD_OTHER;
  d.base = rs;
  d.offset = imm;
  d.hint = 0u;
  d.writes = 0u;
  switch (op) {
    case 0x00: /* SPECIAL */
      switch (funct) {
        case 0x0c: /* SYSCALL: the kernel writes v0, v1, a3 (and a signal handler anything) */
          d.writes = MD_ALL_GPRS;
          break;
        case 0x08: /* JR */
        case 0x0d: /* BREAK */
        case 0x0f: /* SYNC */
        case 0x11: /* MTHI */
        case 0x13: /* MTLO */
          break;
        default:
          if ((funct >= 0x18 && funct <= 0x1f) || (funct >= 0x30 && funct <= 0x36)) {
            break; /* (D)MULT(U), (D)DIV(U): HI/LO only; traps */
          }
          d.writes = md_bit(rd); /* ALU, shifts, MFHI/MFLO, MOVZ/MOVN, JALR */
          break;
      }
      break;
    case 0x01: /* REGIMM: the branch-and-link forms write $31 */
      if (rt >= 0x10 && rt <= 0x13) d.writes = md_bit(31u);
      break;
    case 0x02: /* J */
    case 0x04: case 0x05: case 0x06: case 0x07: /* BEQ BNE BLEZ BGTZ */
    case 0x14: case 0x15: case 0x16: case 0x17: /* the branch-likely forms */
    case 0x2f: /* CACHE */
      break;
    case 0x03: /* JAL */
      d.writes = md_bit(31u);
      break;
    case 0x08: case 0x09: case 0x0a: case 0x0b: /* ADDI ADDIU SLTI SLTIU */
    case 0x0c: case 0x0d: case 0x0e: case 0x0f: /* ANDI ORI XORI LUI */
    case 0x18: case 0x19:                       /* DADDI DADDIU */
      d.writes = md_bit(rt);
      break;
    case 0x11: /* COP1: MFC1, DMFC1, CFC1 write rt; the rest only FP state */
      if (rs == 0x00 || rs == 0x01 || rs == 0x02) d.writes = md_bit(rt);
      break;
    case 0x13: /* COP1X: indexed FP loads/stores, MADD.fmt...; PREFX */
      if (funct == 0x0f) {
        d.kind = MD_PREFX;
        d.hint = rd; /* PREFX hint, index(base): hint in the fd position */
      }
      break;
    case 0x1c: /* SPECIAL2 */
      if (funct == 0x00 || funct == 0x01 || funct == 0x04 || funct == 0x05) {
        break; /* MADD MADDU MSUB MSUBU: HI/LO only */
      }
      d.writes = (funct == 0x02 || funct == 0x20 || funct == 0x21) ? md_bit(rd) /* MUL CLZ CLO */
                                                                   : MD_ALL_GPRS;
      break;
    case 0x20: case 0x21: case 0x23: case 0x24: case 0x25: case 0x27: /* LB LH LW LBU LHU LWU */
    case 0x37: case 0x30: case 0x34:                                 /* LD LL LLD */
      d.kind = MD_MEM;
      d.writes = md_bit(rt);
      break;
    case 0x22: case 0x26: case 0x1a: case 0x1b: /* LWL LWR LDL LDR: not anchors */
      d.writes = md_bit(rt);
      break;
    case 0x28: case 0x29: case 0x2b: case 0x3f: /* SB SH SW SD */
    case 0x31: case 0x35: case 0x39: case 0x3d: /* LWC1 LDC1 SWC1 SDC1 */
    case 0x32: case 0x36: case 0x3a: case 0x3e: /* LWC2 LDC2 SWC2 SDC2 */
      d.kind = MD_MEM;
      break;
    case 0x2a: case 0x2e: case 0x2c: case 0x2d: /* SWL SWR SDL SDR: not anchors */
      break;
    case 0x38: case 0x3c: /* SC SCD: write the success flag into rt */
      d.kind = MD_MEM;
      d.writes = md_bit(rt);
      break;
    case 0x33: /* PREF hint, offset(base) */
      d.kind = MD_PREF;
      d.hint = rt;
      break;
    default: /* COP0/COP2 moves, SPECIAL3 (EXT/INS/RDHWR...), JALX, anything else */
      d.writes = MD_ALL_GPRS;
      break;
  }
  return d;
}

/* Hints the RM7000 acts on (MIPS IV: 0 load, 1 store, 4/5 streamed, 6/7 retained); any other
 * hint is treated as a no-op and the pref is not credited. */
static inline int md_pref_hint_modelled(uint32_t hint) {
  return hint == 0u || hint == 1u || (hint >= 4u && hint <= 7u);
}

/* Anchor of the pref at insns[p] among insns[0..n): its index, or -1 when there is none.
 * *after = 1 when the anchor follows the pref (its address is known only when it executes). */
static inline long md_find_anchor(const md_insn* insns, size_t n, size_t p, int* after) {
  const uint32_t b = insns[p].base;
  size_t j;
  *after = 0;
  for (j = p; j-- > 0;) {
    if (insns[j].writes & md_bit(b)) break;
    if (insns[j].kind == MD_MEM && insns[j].base == b) return (long)j;
  }
  for (j = p + 1; j < n; ++j) {
    if (insns[j].kind == MD_MEM && insns[j].base == b) {
      *after = 1;
      return (long)j;
    }
    if (insns[j].writes & md_bit(b)) break;
  }
  return -1;
}

/* 1 when an instruction of insns[0..p) may write register r. */
static inline int md_written_before(const md_insn* insns, size_t p, uint32_t r) {
  size_t j;
  for (j = 0; j < p; ++j) {
    if (insns[j].writes & md_bit(r)) return 1;
  }
  return 0;
}

/* 1 when insns[j] is a memory access whose base register still holds the same value at the end
 * of the block: it does not write its own base, no later instruction may write it, and no later
 * access on the same base supersedes it. */
static inline int md_live_at_end(const md_insn* insns, size_t n, size_t j) {
  const uint32_t b = insns[j].base;
  size_t k;
  if (insns[j].kind != MD_MEM || b == 0u || (insns[j].writes & md_bit(b))) return 0;
  for (k = j + 1; k < n; ++k) {
    if (insns[k].writes & md_bit(b)) return 0;
    if (insns[k].kind == MD_MEM && insns[k].base == b) return 0;
  }
  return 1;
}

#ifdef __cplusplus
}
#endif

#endif
