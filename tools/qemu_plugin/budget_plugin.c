/* Budget plugin for qemu-user (TCG plugin API version 1, as in Debian's qemu 7.2).
 *
 * Counts, per pipeline stage and per frame, the guest instructions executed, the loads and
 * stores, and the misses of an RM7000 cache model (cache_model.h): L1 I, L1 D, L2.
 *
 * Stage attribution (docs/budget.md, "Attributing work to stages"): a stage map file, generated
 * from the guest binary's symbol table (mipsel-linux-gnu-nm) by `aibo_budget stagemap`, lists
 * function address ranges and the stage each belongs to:
 *     <start hex> <end hex> <stage>
 * A translation block takes the stage of the function holding its first instruction (a block
 * never spans two functions: calls and returns end blocks). Special stages:
 *     -        inherit: the block counts for the stage that was running (libc/libgcc helpers,
 *              shared utility code), so memcpy called by segmentation is segmentation's cost;
 *     @frame   a frame boundary marker function: entering it starts the next frame;
 *     @dma     memory written while in this stage stands for a device (camera DMA) writing
 *              behind the caches: those lines are invalidated, not filled, and not counted.
 * Addresses outside every range inherit too. Nothing is added to the firmware: the markers are
 * functions of the measuring harness.
 *
 * Software prefetch (docs/budget.md, "Software prefetch"): qemu translates MIPS IV `pref` as a
 * no-op with no memory callback, and a v1 plugin cannot read registers. So at translation every
 * instruction of a block is decoded (mips_decode.h); a pref gets an anchor, a load or store of
 * the same block on the same base register with no write to it in between, and at execution its
 * address is the anchor's access address (recorded by the anchor's memory callback) minus the
 * anchor's offset plus the pref's. An anchor before the pref: the pref's own instruction
 * callback issues the prefetch; an anchor after it: the anchor's memory callback issues it first,
 * at the pref's instruction count. A pref with no anchor in its block but no write of its base
 * before it in the block falls back on the run-time register state: every executed block clears
 * the registers it may write and records the base values its last accesses establish
 * (anchor address - offset), so the pref uses the value of its base register the last access on
 * it gave, if no block wrote the register since (a conditional `pref` in a block of its own
 * after a loop body's loads). A pref with neither (or with a hint the RM7000 ignores)
 * is counted as pref_uncredited and does nothing. Instruction counts for the prefetch timing are
 * exact: the block's start count plus the instruction's index in the block.
 *
 * Arguments: -plugin budget_plugin.so,map=<stage map>,out=<counts file>[,funcs=<file>]
 * Output (text, one record per line, read by `aibo_budget report`):
 *     budget-counts 2
 *     stage <id> <name>
 *     count <frame> <stage id> <insns> <loads> <stores> <l1i> <l1d> <l2> <l2 writebacks>
 *           <prefs> <pref uncredited> <pref fills> <pref late> <pref stalled>
 * Frame 0 is everything before the first marker (start-up, table loading).
 * With funcs=, a second file breaks the same counts down by function (the stage-map range the
 * block belongs to) and running stage, summed over every frame after frame 0:
 *     budget-funcs 2
 *     stage <id> <name>
 *     fn <stage id> <range start hex> <insns> <loads> <stores> <l1i> <l1d> <l2> <l2 writebacks>
 *        <prefs> <pref uncredited> <pref fills> <pref late> <pref stalled>
 * Code outside every range is reported at range start 0.
 *
 * The plugin is host code and runs single-threaded guests only (the budget workloads are).
 *
 * The qemu plugin header is not shipped by Debian; the declarations below follow qemu's public
 * include/qemu/qemu-plugin.h of the 7.2 release (API version 1).
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <stdbool.h>

#include "cache_model.h"
#include "mips_decode.h"

/* ---- qemu plugin API, version 1 (qemu 7.2) ---- */
typedef uint64_t qemu_plugin_id_t;
typedef uint32_t qemu_plugin_meminfo_t;
struct qemu_plugin_tb;
struct qemu_plugin_insn;
/* Only the first member is read (the target name, "mipsel" or "mips": the byte order of the
 * instruction words). */
typedef struct qemu_info_t {
  const char* target_name;
} qemu_info_t;
enum qemu_plugin_cb_flags { QEMU_PLUGIN_CB_NO_REGS, QEMU_PLUGIN_CB_R_REGS, QEMU_PLUGIN_CB_RW_REGS };
enum qemu_plugin_mem_rw { QEMU_PLUGIN_MEM_R = 1, QEMU_PLUGIN_MEM_W, QEMU_PLUGIN_MEM_RW };
typedef void (*qemu_plugin_vcpu_tb_trans_cb_t)(qemu_plugin_id_t id, struct qemu_plugin_tb* tb);
typedef void (*qemu_plugin_vcpu_udata_cb_t)(unsigned int vcpu_index, void* userdata);
typedef void (*qemu_plugin_vcpu_mem_cb_t)(unsigned int vcpu_index, qemu_plugin_meminfo_t info,
                                          uint64_t vaddr, void* userdata);
typedef void (*qemu_plugin_udata_cb_t)(qemu_plugin_id_t id, void* userdata);

extern void qemu_plugin_register_vcpu_tb_trans_cb(qemu_plugin_id_t id,
                                                  qemu_plugin_vcpu_tb_trans_cb_t cb);
extern void qemu_plugin_register_vcpu_tb_exec_cb(struct qemu_plugin_tb* tb,
                                                 qemu_plugin_vcpu_udata_cb_t cb,
                                                 enum qemu_plugin_cb_flags flags, void* userdata);
extern void qemu_plugin_register_vcpu_mem_cb(struct qemu_plugin_insn* insn,
                                             qemu_plugin_vcpu_mem_cb_t cb,
                                             enum qemu_plugin_cb_flags flags,
                                             enum qemu_plugin_mem_rw rw, void* userdata);
extern void qemu_plugin_register_atexit_cb(qemu_plugin_id_t id, qemu_plugin_udata_cb_t cb,
                                           void* userdata);
extern size_t qemu_plugin_tb_n_insns(const struct qemu_plugin_tb* tb);
extern struct qemu_plugin_insn* qemu_plugin_tb_get_insn(const struct qemu_plugin_tb* tb,
                                                        size_t idx);
extern uint64_t qemu_plugin_insn_vaddr(const struct qemu_plugin_insn* insn);
extern const void* qemu_plugin_insn_data(const struct qemu_plugin_insn* insn);
extern void qemu_plugin_register_vcpu_insn_exec_cb(struct qemu_plugin_insn* insn,
                                                   qemu_plugin_vcpu_udata_cb_t cb,
                                                   enum qemu_plugin_cb_flags flags,
                                                   void* userdata);
extern size_t qemu_plugin_insn_size(const struct qemu_plugin_insn* insn);
extern unsigned int qemu_plugin_mem_size_shift(qemu_plugin_meminfo_t info);
extern bool qemu_plugin_mem_is_store(qemu_plugin_meminfo_t info);
extern void qemu_plugin_outs(const char* string);

__attribute__((visibility("default"))) int qemu_plugin_version = 1;

/* ---- stage map ---- */
enum { STAGE_INHERIT = -1, STAGE_FRAME = -2, STAGE_DMA = -3 };
/* Stage names are short identifiers; 64 stages is far more than a pipeline has. */
#define MAX_STAGES 64
#define MAX_STAGE_NAME 64

typedef struct range {
  uint64_t start, end; /* [start, end) */
  int stage;
} range;

static range* g_ranges;
static size_t g_nranges;
static char g_stage_names[MAX_STAGES][MAX_STAGE_NAME];
static int g_nstages;
static int g_dma_stage = -1; /* stage id under which DMA work is reported (never cache-modelled) */
static cm_counts* g_fn_counts; /* [range + 1][stage], only with funcs=; slot 0 = outside ranges */
static size_t g_fn_current;    /* range slot of the running block */
static char g_funcs_path[4096];

/* Per translation block, computed once at translation. */
typedef struct tb_info {
  uint64_t vaddr;
  uint32_t bytes;
  uint32_t n_insns;
  int stage;        /* stage id, or STAGE_INHERIT / STAGE_FRAME / STAGE_DMA */
  int is_entry;     /* first block of its function (frame markers count only there) */
  size_t fn_slot;   /* 1 + index of its range in g_ranges, 0 outside every range */
  uint32_t writes;  /* general registers the block may write */
  uint32_t n_live;  /* accesses whose base value still holds at the block's end */
  struct insn_info** live;
} tb_info;

/* Per instruction of a block (the memory callback's userdata; a pref's instruction callback's). */
typedef struct insn_info {
  uint32_t index;            /* in its block: instruction count = block start + index */
  int32_t offset;            /* MD_MEM: the immediate; MD_PREF: the pref's */
  uint64_t last_vaddr;       /* MD_MEM: address of its latest access */
  struct insn_info* anchor;  /* MD_PREF with an anchor before it */
  struct insn_info* deferred; /* MD_MEM: first pref (after its anchor = this) to issue */
  struct insn_info* next;     /* MD_PREF: next pref deferred to the same anchor */
  uint32_t base;              /* MD_MEM, MD_PREF: base register */
  int entry_state;            /* MD_PREF without anchor, base not written before it in the block */
} insn_info;

/* ---- counters ---- */
static cm_hier g_cache;
static cm_counts* g_counts; /* [frame][stage] */
static size_t g_frames_cap;
static size_t g_frame;
static int g_current; /* running stage id (never negative) */
static int g_in_dma;
static uint64_t g_icount;  /* guest instructions executed before the running block */
static uint64_t g_tb_base; /* instruction count at the running block's first instruction */
static int g_big_endian;   /* guest instruction words are big-endian (qemu-mips) */
/* Run-time base-register knowledge at the start of the running block (see the header). */
static uint64_t g_reg_val[32];
static uint32_t g_reg_known;
static const tb_info* g_prev_tb;
static char g_out_path[4096];

static int stage_id(const char* name) {
  int i;
  for (i = 0; i < g_nstages; ++i) {
    if (strcmp(g_stage_names[i], name) == 0) return i;
  }
  if (g_nstages == MAX_STAGES) return 0; /* folded into "other"; the report says so */
  snprintf(g_stage_names[g_nstages], MAX_STAGE_NAME, "%s", name);
  return g_nstages++;
}

static int cmp_range(const void* a, const void* b) {
  const range* x = (const range*)a;
  const range* y = (const range*)b;
  return x->start < y->start ? -1 : (x->start > y->start ? 1 : 0);
}

static int load_map(const char* path) {
  FILE* f = fopen(path, "r");
  char line[1024];
  size_t cap = 0;
  if (!f) return -1;
  while (fgets(line, sizeof line, f)) {
    unsigned long long s, e;
    char name[MAX_STAGE_NAME];
    int stage;
    if (line[0] == '#' || sscanf(line, "%llx %llx %63s", &s, &e, name) != 3 || e <= s) continue;
    if (strcmp(name, "-") == 0) {
      stage = STAGE_INHERIT;
    } else if (strcmp(name, "@frame") == 0) {
      stage = STAGE_FRAME;
    } else if (strcmp(name, "@dma") == 0) {
      stage = STAGE_DMA;
      if (g_dma_stage < 0) g_dma_stage = stage_id("dma");
    } else {
      stage = stage_id(name);
    }
    if (g_nranges == cap) {
      cap = cap ? cap * 2 : 1024;
      g_ranges = (range*)realloc(g_ranges, cap * sizeof(range));
      if (!g_ranges) {
        fclose(f);
        return -1;
      }
    }
    g_ranges[g_nranges].start = s;
    g_ranges[g_nranges].end = e;
    g_ranges[g_nranges].stage = stage;
    ++g_nranges;
  }
  fclose(f);
  qsort(g_ranges, g_nranges, sizeof(range), cmp_range);
  return 0;
}

static const range* find_range(uint64_t addr) {
  size_t lo = 0, hi = g_nranges;
  while (lo < hi) {
    size_t mid = lo + (hi - lo) / 2;
    if (g_ranges[mid].start <= addr) {
      lo = mid + 1;
    } else {
      hi = mid;
    }
  }
  /* lo is the first range starting after addr; the map has no overlapping ranges (the stage
   * map generator resolves aliases), so only the one before it can hold addr. */
  if (lo > 0 && addr < g_ranges[lo - 1].end) return &g_ranges[lo - 1];
  return NULL;
}

static cm_counts* counts_at(size_t frame, int stage) {
  if (frame >= g_frames_cap) {
    size_t cap = g_frames_cap ? g_frames_cap : 16;
    cm_counts* n;
    while (cap <= frame) cap *= 2;
    n = (cm_counts*)calloc(cap * MAX_STAGES, sizeof(cm_counts));
    if (!n) abort();
    if (g_counts) memcpy(n, g_counts, g_frames_cap * MAX_STAGES * sizeof(cm_counts));
    free(g_counts);
    g_counts = n;
    g_frames_cap = cap;
  }
  return &g_counts[frame * MAX_STAGES + (size_t)stage];
}

static void add_counts(cm_counts* a, const cm_counts* b) {
  a->insns += b->insns;
  a->loads += b->loads;
  a->stores += b->stores;
  a->l1i_misses += b->l1i_misses;
  a->l1d_misses += b->l1d_misses;
  a->l2_misses += b->l2_misses;
  a->l2_writebacks += b->l2_writebacks;
  a->prefs += b->prefs;
  a->pref_uncredited += b->pref_uncredited;
  a->pref_fills += b->pref_fills;
  a->pref_late += b->pref_late;
  a->pref_stalled += b->pref_stalled;
}

/* Adds one event's counts to its stage and frame, and to its function when asked for. */
static void account(const cm_counts* d) {
  add_counts(counts_at(g_frame, g_current), d);
  if (g_fn_counts && g_frame > 0)
    add_counts(&g_fn_counts[g_fn_current * MAX_STAGES + (size_t)g_current], d);
}

/* ---- callbacks ---- */
static void on_tb_exec(unsigned int vcpu, void* udata) {
  const tb_info* t = (const tb_info*)udata;
  cm_counts d;
  (void)vcpu;
  if (g_prev_tb) {
    /* The block that just ran: its writes, then the base values its last accesses gave. */
    const tb_info* p = g_prev_tb;
    uint32_t k;
    g_reg_known &= ~p->writes;
    for (k = 0; k < p->n_live; ++k) {
      const insn_info* a = p->live[k];
      g_reg_known |= 1u << a->base;
      g_reg_val[a->base] = a->last_vaddr - (uint64_t)(int64_t)a->offset;
    }
  }
  g_prev_tb = t;
  if (t->stage == STAGE_FRAME) {
    if (t->is_entry) ++g_frame;
    g_in_dma = 0;
    g_current = stage_id("other");
  } else if (t->stage == STAGE_DMA) {
    g_in_dma = 1;
    g_current = g_dma_stage;
  } else if (t->stage >= 0) {
    g_in_dma = 0;
    g_current = t->stage;
  }
  g_fn_current = t->fn_slot;
  g_tb_base = g_icount;
  g_icount += t->n_insns;
  memset(&d, 0, sizeof d);
  d.insns = t->n_insns;
  g_cache.now = g_tb_base;
  if (!g_in_dma) cm_hier_fetch(&g_cache, t->vaddr, t->bytes, &d);
  account(&d);
}

/* A pref: issues the prefetch at pref's instruction count, to the address its anchor's access
 * gives. */
static void issue_prefetch(const insn_info* pref, const insn_info* anchor, cm_counts* d) {
  const uint64_t base = anchor->last_vaddr - (uint64_t)(int64_t)anchor->offset;
  g_cache.now = g_tb_base + pref->index;
  cm_hier_prefetch(&g_cache, base + (uint64_t)(int64_t)pref->offset, d);
}

/* Instruction callback of a pref whose anchor precedes it (or of one with no anchor). */
static void on_pref(unsigned int vcpu, void* udata) {
  const insn_info* p = (const insn_info*)udata;
  cm_counts d;
  (void)vcpu;
  if (g_in_dma) return;
  memset(&d, 0, sizeof d);
  if (p->anchor) {
    issue_prefetch(p, p->anchor, &d);
  } else if (p->entry_state && (g_reg_known & (1u << p->base))) {
    g_cache.now = g_tb_base + p->index;
    cm_hier_prefetch(&g_cache, g_reg_val[p->base] + (uint64_t)(int64_t)p->offset, &d);
  } else {
    ++d.pref_uncredited;
  }
  account(&d);
}

static void on_mem(unsigned int vcpu, qemu_plugin_meminfo_t info, uint64_t vaddr, void* udata) {
  uint32_t bytes = 1u << qemu_plugin_mem_size_shift(info);
  int store = qemu_plugin_mem_is_store(info) ? 1 : 0;
  insn_info* ii = (insn_info*)udata;
  const insn_info* p;
  cm_counts d;
  (void)vcpu;
  memset(&d, 0, sizeof d);
  ii->last_vaddr = vaddr;
  if (!g_in_dma) {
    /* Prefs before this anchor in the block executed already: their prefetches go first. */
    for (p = ii->deferred; p; p = p->next) issue_prefetch(p, ii, &d);
  }
  g_cache.now = g_tb_base + ii->index;
  if (g_in_dma) {
    /* The device's writes bypass the caches; the CPU's copy loop is not robot work either. */
    if (store) cm_hier_invalidate(&g_cache, vaddr, bytes);
    if (store) {
      ++d.stores;
    } else {
      ++d.loads;
    }
  } else {
    cm_hier_data(&g_cache, vaddr, bytes, store, &d);
  }
  account(&d);
}

static void on_tb_trans(qemu_plugin_id_t id, struct qemu_plugin_tb* tb) {
  size_t n = qemu_plugin_tb_n_insns(tb);
  size_t i;
  tb_info* t;
  const range* r;
  uint64_t last_end;
  insn_info* ii;
  md_insn* dec;
  (void)id;
  if (n == 0) return;
  t = (tb_info*)calloc(1, sizeof(tb_info));
  if (!t) abort();
  t->vaddr = qemu_plugin_insn_vaddr(qemu_plugin_tb_get_insn(tb, 0));
  last_end = qemu_plugin_insn_vaddr(qemu_plugin_tb_get_insn(tb, n - 1)) +
             qemu_plugin_insn_size(qemu_plugin_tb_get_insn(tb, n - 1));
  t->bytes = (uint32_t)(last_end - t->vaddr);
  t->n_insns = (uint32_t)n;
  r = find_range(t->vaddr);
  t->stage = r ? r->stage : STAGE_INHERIT;
  t->is_entry = r ? (r->start == t->vaddr) : 0;
  t->fn_slot = r ? (size_t)(r - g_ranges) + 1u : 0u;
  /* Translation blocks live as long as the guest; these small records do too. */
  qemu_plugin_register_vcpu_tb_exec_cb(tb, on_tb_exec, QEMU_PLUGIN_CB_NO_REGS, t);
  ii = (insn_info*)calloc(n, sizeof(insn_info));
  dec = (md_insn*)calloc(n, sizeof(md_insn));
  if (!ii || !dec) abort();
  for (i = 0; i < n; ++i) {
    struct qemu_plugin_insn* in = qemu_plugin_tb_get_insn(tb, i);
    const uint8_t* b = (const uint8_t*)qemu_plugin_insn_data(in);
    ii[i].index = (uint32_t)i;
    if (qemu_plugin_insn_size(in) == 4u && b) {
      const uint32_t w = g_big_endian ? ((uint32_t)b[0] << 24 | (uint32_t)b[1] << 16 |
                                         (uint32_t)b[2] << 8 | (uint32_t)b[3])
                                      : ((uint32_t)b[3] << 24 | (uint32_t)b[2] << 16 |
                                         (uint32_t)b[1] << 8 | (uint32_t)b[0]);
      dec[i] = md_decode(w);
    } else {
      dec[i].kind = MD_OTHER; /* not a 32-bit MIPS word: may write anything */
      dec[i].writes = MD_ALL_GPRS;
    }
    ii[i].offset = dec[i].offset;
    ii[i].base = dec[i].base;
    t->writes |= dec[i].writes;
  }
  for (i = 0; i < n; ++i) {
    if (md_live_at_end(dec, n, i)) ++t->n_live;
  }
  if (t->n_live) {
    size_t k = 0;
    t->live = (insn_info**)calloc(t->n_live, sizeof(insn_info*));
    if (!t->live) abort();
    for (i = 0; i < n; ++i) {
      if (md_live_at_end(dec, n, i)) t->live[k++] = &ii[i];
    }
  }
  for (i = 0; i < n; ++i) {
    struct qemu_plugin_insn* in = qemu_plugin_tb_get_insn(tb, i);
    if (dec[i].kind == MD_PREF || dec[i].kind == MD_PREFX) {
      int after = 0;
      const long a = dec[i].kind == MD_PREF && md_pref_hint_modelled(dec[i].hint)
                         ? md_find_anchor(dec, n, i, &after)
                         : -1;
      if (a >= 0 && after) {
        /* Issued by the anchor's memory callback, in program order among its deferred prefs. */
        insn_info** tail = &ii[a].deferred;
        while (*tail) tail = &(*tail)->next;
        *tail = &ii[i];
      } else {
        ii[i].anchor = a >= 0 ? &ii[a] : NULL;
        ii[i].entry_state = a < 0 && dec[i].kind == MD_PREF && md_pref_hint_modelled(dec[i].hint) &&
                            !md_written_before(dec, i, dec[i].base);
        qemu_plugin_register_vcpu_insn_exec_cb(in, on_pref, QEMU_PLUGIN_CB_NO_REGS, &ii[i]);
      }
    }
    qemu_plugin_register_vcpu_mem_cb(in, on_mem, QEMU_PLUGIN_CB_NO_REGS, QEMU_PLUGIN_MEM_RW,
                                     &ii[i]);
  }
  free(dec);
}

static void on_guest_exit(qemu_plugin_id_t id, void* udata) {
  FILE* f = g_out_path[0] ? fopen(g_out_path, "w") : NULL;
  size_t fr;
  int s;
  char line[512];
  (void)id;
  (void)udata;
  if (g_out_path[0] && !f) {
    qemu_plugin_outs("budget_plugin: cannot write the counts file\n");
    return;
  }
#define EMIT(...)                                  \
  do {                                             \
    snprintf(line, sizeof line, __VA_ARGS__);      \
    if (f) {                                       \
      fputs(line, f);                              \
    } else {                                       \
      qemu_plugin_outs(line);                      \
    }                                              \
  } while (0)
  EMIT("budget-counts 2\n");
  for (s = 0; s < g_nstages; ++s) EMIT("stage %d %s\n", s, g_stage_names[s]);
  for (fr = 0; fr <= g_frame && fr < g_frames_cap; ++fr) {
    for (s = 0; s < g_nstages; ++s) {
      const cm_counts* n = &g_counts[fr * MAX_STAGES + (size_t)s];
      if (n->insns == 0 && n->loads == 0 && n->stores == 0 && n->prefs == 0 &&
          n->pref_uncredited == 0 && n->pref_late == 0)
        continue;
      EMIT("count %zu %d %llu %llu %llu %llu %llu %llu %llu %llu %llu %llu %llu %llu\n", fr, s,
           (unsigned long long)n->insns, (unsigned long long)n->loads,
           (unsigned long long)n->stores, (unsigned long long)n->l1i_misses,
           (unsigned long long)n->l1d_misses, (unsigned long long)n->l2_misses,
           (unsigned long long)n->l2_writebacks, (unsigned long long)n->prefs,
           (unsigned long long)n->pref_uncredited, (unsigned long long)n->pref_fills,
           (unsigned long long)n->pref_late, (unsigned long long)n->pref_stalled);
    }
  }
#undef EMIT
  if (f) fclose(f);
  if (g_fn_counts) {
    size_t slot;
    FILE* ff = fopen(g_funcs_path, "w");
    if (!ff) {
      qemu_plugin_outs("budget_plugin: cannot write the funcs file\n");
      return;
    }
    fprintf(ff, "budget-funcs 2\n");
    for (s = 0; s < g_nstages; ++s) fprintf(ff, "stage %d %s\n", s, g_stage_names[s]);
    for (slot = 0; slot <= g_nranges; ++slot) {
      for (s = 0; s < g_nstages; ++s) {
        const cm_counts* n = &g_fn_counts[slot * MAX_STAGES + (size_t)s];
        if (n->insns == 0 && n->loads == 0 && n->stores == 0 && n->prefs == 0 &&
            n->pref_uncredited == 0 && n->pref_late == 0)
          continue;
        fprintf(ff, "fn %d %llx %llu %llu %llu %llu %llu %llu %llu %llu %llu %llu %llu %llu\n", s,
                (unsigned long long)(slot ? g_ranges[slot - 1].start : 0u),
                (unsigned long long)n->insns, (unsigned long long)n->loads,
                (unsigned long long)n->stores, (unsigned long long)n->l1i_misses,
                (unsigned long long)n->l1d_misses, (unsigned long long)n->l2_misses,
                (unsigned long long)n->l2_writebacks, (unsigned long long)n->prefs,
                (unsigned long long)n->pref_uncredited, (unsigned long long)n->pref_fills,
                (unsigned long long)n->pref_late, (unsigned long long)n->pref_stalled);
      }
    }
    fclose(ff);
  }
}

__attribute__((visibility("default"))) int qemu_plugin_install(qemu_plugin_id_t id,
                                                               const qemu_info_t* info, int argc,
                                                               char** argv) {
  int i;
  const char* map = NULL;
  for (i = 0; i < argc; ++i) {
    if (strncmp(argv[i], "map=", 4) == 0) {
      map = argv[i] + 4;
    } else if (strncmp(argv[i], "out=", 4) == 0) {
      snprintf(g_out_path, sizeof g_out_path, "%s", argv[i] + 4);
    } else if (strncmp(argv[i], "funcs=", 6) == 0) {
      snprintf(g_funcs_path, sizeof g_funcs_path, "%s", argv[i] + 6);
    } else {
      fprintf(stderr, "budget_plugin: unknown argument '%s'\n", argv[i]);
      return -1;
    }
  }
  /* "mipsel" is little-endian; "mips" (and "mips64", "mipsn32") big-endian. */
  g_big_endian = info && info->target_name && strstr(info->target_name, "el") == NULL;
  (void)stage_id("other"); /* stage 0: everything not in a named stage */
  if (map && load_map(map) != 0) {
    fprintf(stderr, "budget_plugin: cannot read stage map '%s'\n", map);
    return -1;
  }
  if (cm_hier_init_rm7000(&g_cache) != 0) return -1;
  if (g_funcs_path[0]) {
    /* One record per function and stage: a few MB for a binary of a few thousand functions. */
    g_fn_counts = (cm_counts*)calloc((g_nranges + 1u) * MAX_STAGES, sizeof(cm_counts));
    if (!g_fn_counts) return -1;
  }
  g_current = 0;
  qemu_plugin_register_vcpu_tb_trans_cb(id, on_tb_trans);
  qemu_plugin_register_atexit_cb(id, on_guest_exit, NULL);
  return 0;
}
