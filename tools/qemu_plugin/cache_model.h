/* Cache model of the ERS-7's RM7000-class CPU for the budget plugin (and its unit tests).
 *
 * What it computes: hits and misses of a set-associative, LRU, write-back, write-allocate cache,
 * and of the RM7000 hierarchy built from three of them: L1 instruction (16 KB, 4-way, 32-byte
 * lines), L1 data (same geometry) and a unified 256 KB 4-way L2 with 32-byte lines
 * (../shared/docs/ers7-target.md, "CPU and memory").
 *
 * Assumptions the datasheet does not settle (stated in docs/budget.md):
 *  - replacement is true LRU in every level (the RM7000 documents LRU-style replacement for its
 *    primary caches; for the on-chip L2 this is an assumption);
 *  - L1 and L2 are non-inclusive: an L1 miss reads the line through L2 (filling L2 on an L2
 *    miss), a dirty L1 victim is written into L2, a dirty L2 victim goes to memory;
 *  - stores allocate (write-allocate); a store miss costs like a load miss;
 *  - addresses are guest virtual addresses (user-mode qemu has no other), caches are indexed by
 *    them; the RM7000's L1 is virtually indexed too.
 *  - demand misses are blocking (charged in full by the cost model); the overlap of two
 *    outstanding demand misses is what the low estimate of the cost model stands for.
 *
 * Software prefetch (MIPS IV `pref`, docs/budget.md "Software prefetch"): cm_hier_prefetch()
 * fills the line into L2 and L1 D without a demand stall and marks it "pending" with the
 * instruction count at which the pref issued (cm_hier.now, set by the caller). The first demand
 * access to a pending line decides its timeliness: fewer than CM_PREF_TIMELY_INSNS instructions
 * after the pref, it is charged as the demand miss it would have been without the prefetch
 * (pref_late); later, it hits. A prefetch that needs memory while both of the D-cache's two miss
 * slots are still busy with earlier prefetch fills (issued fewer than CM_PREF_TIMELY_INSNS
 * instructions ago) stalls: pref_stalled, charged a full memory latency, never pending. Without
 * any prefetch none of this state is ever set, and the counts are exactly those of the plain
 * model.
 *
 * "DMA": the camera writes a frame to memory behind the caches. cm_hier_invalidate() drops the
 * lines of such a buffer from L1 D and L2 without writing them back, so the next reads miss the
 * way they would on the robot.
 *
 * Memory: fixed arrays sized for the largest geometry (CM_MAX_SETS x CM_MAX_WAYS), no heap, so
 * the same header compiles into the host plugin and into the target unit tests. Plain C99.
 */
#ifndef AIBO_QEMU_PLUGIN_CACHE_MODEL_H
#define AIBO_QEMU_PLUGIN_CACHE_MODEL_H

#include <stdint.h>
#include <string.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The L2 has 256 KB / 32 B / 4 ways = 2048 sets; 4096 leaves room for test geometries. */
#define CM_MAX_SETS 4096u
/* The RM7000 caches are 4-way; 8 lets the tests try other associativities. */
#define CM_MAX_WAYS 8u
/* A prefetched line is timely when first demanded at least this many instructions after its
 * pref: at the cost model's lowest CPI (0.8, tools/budget/cost_model.h) 188 instructions take
 * 150.4 cycles, at least the highest memory latency assumed (150 cycles), so the line has
 * arrived under every parameter set. Also how long a prefetch fill holds a miss slot. */
#define CM_PREF_TIMELY_INSNS 188u
/* The RM7000's non-blocking D-cache keeps two misses outstanding (ers7-target.md). */
#define CM_MISS_SLOTS 2u

typedef struct cm_cache {
  uint32_t sets;       /* power of two */
  uint32_t ways;       /* 1..CM_MAX_WAYS */
  uint32_t line_shift; /* log2(line bytes) */
  uint64_t clock;      /* LRU time stamp source */
  uint64_t tag[CM_MAX_SETS][CM_MAX_WAYS];  /* line address (addr >> line_shift) + 1; 0 = empty */
  uint64_t used[CM_MAX_SETS][CM_MAX_WAYS]; /* time of last use */
  uint8_t dirty[CM_MAX_SETS][CM_MAX_WAYS];
  /* Prefetched and not demanded yet: the pref's instruction count + 1 (0 = not pending), and
   * whether the prefetch brought the line from memory (1) or only from L2 into L1 D (0). */
  uint64_t pref_at[CM_MAX_SETS][CM_MAX_WAYS];
  uint8_t pref_mem[CM_MAX_SETS][CM_MAX_WAYS];
  uint64_t accesses;
  uint64_t misses;
  uint64_t writebacks; /* dirty victims */
} cm_cache;

/* Result of one access to one cache. */
typedef struct cm_outcome {
  int hit;
  int victim_dirty;     /* a dirty line was evicted */
  uint64_t victim_line; /* its line address when victim_dirty */
  uint32_t set, way;    /* where the line is now */
} cm_outcome;

static inline uint32_t cm_log2_u32(uint32_t v) {
  uint32_t s = 0;
  while ((1u << s) < v && s < 31u) ++s;
  return s;
}

/* Returns 0 on success, -1 when the geometry does not fit or is not a power of two. */
static inline int cm_cache_init(cm_cache* c, uint32_t size_bytes, uint32_t ways,
                                uint32_t line_bytes) {
  uint32_t sets;
  if (ways == 0u || ways > CM_MAX_WAYS || line_bytes == 0u ||
      (line_bytes & (line_bytes - 1u)) != 0u || size_bytes % (ways * line_bytes) != 0u) {
    return -1;
  }
  sets = size_bytes / (ways * line_bytes);
  if (sets == 0u || sets > CM_MAX_SETS || (sets & (sets - 1u)) != 0u) return -1;
  memset(c, 0, sizeof(*c));
  c->sets = sets;
  c->ways = ways;
  c->line_shift = cm_log2_u32(line_bytes);
  return 0;
}

/* One access to the line holding line address `line` (byte address >> line_shift). */
static inline cm_outcome cm_cache_access(cm_cache* c, uint64_t line, int is_write) {
  cm_outcome r = {0, 0, 0, 0, 0};
  uint32_t set = (uint32_t)(line & (uint64_t)(c->sets - 1u));
  uint64_t key = line + 1u;
  uint32_t w, victim = 0;
  ++c->accesses;
  ++c->clock;
  r.set = set;
  for (w = 0; w < c->ways; ++w) {
    if (c->tag[set][w] == key) {
      c->used[set][w] = c->clock;
      if (is_write) c->dirty[set][w] = 1;
      r.hit = 1;
      r.way = w;
      return r;
    }
  }
  ++c->misses;
  /* Victim: an empty way first, else the least recently used. */
  for (w = 0; w < c->ways; ++w) {
    if (c->tag[set][w] == 0u) {
      victim = w;
      break;
    }
    if (c->used[set][w] < c->used[set][victim]) victim = w;
  }
  if (c->tag[set][victim] != 0u && c->dirty[set][victim]) {
    r.victim_dirty = 1;
    r.victim_line = c->tag[set][victim] - 1u;
    ++c->writebacks;
  }
  c->tag[set][victim] = key;
  c->used[set][victim] = c->clock;
  c->dirty[set][victim] = (uint8_t)(is_write ? 1 : 0);
  c->pref_at[set][victim] = 0u;
  c->pref_mem[set][victim] = 0u;
  r.way = victim;
  return r;
}

/* Finds a line without touching LRU state. Returns 1 and its way when present. */
static inline int cm_cache_find(const cm_cache* c, uint64_t line, uint32_t* set, uint32_t* way) {
  uint32_t w;
  *set = (uint32_t)(line & (uint64_t)(c->sets - 1u));
  for (w = 0; w < c->ways; ++w) {
    if (c->tag[*set][w] == line + 1u) {
      *way = w;
      return 1;
    }
  }
  return 0;
}

/* Drops a line without writing it back. Returns 1 when it was present. */
static inline int cm_cache_invalidate(cm_cache* c, uint64_t line) {
  uint32_t set = (uint32_t)(line & (uint64_t)(c->sets - 1u));
  uint32_t w;
  for (w = 0; w < c->ways; ++w) {
    if (c->tag[set][w] == line + 1u) {
      c->tag[set][w] = 0u;
      c->dirty[set][w] = 0u;
      c->pref_at[set][w] = 0u;
      c->pref_mem[set][w] = 0u;
      return 1;
    }
  }
  return 0;
}

/* Per-stage event counts the plugin attributes. */
typedef struct cm_counts {
  uint64_t insns;
  uint64_t loads;
  uint64_t stores;
  uint64_t l1i_misses;
  uint64_t l1d_misses;
  uint64_t l2_misses;     /* demand misses (instruction or data) that go to memory, late
                             prefetches included */
  uint64_t l2_writebacks; /* dirty lines L2 writes back to memory */
  /* Software prefetch (all 0 without a pref): */
  uint64_t prefs;           /* pref instructions credited (address known): prefetches issued */
  uint64_t pref_uncredited; /* pref instructions not modelled (no anchor, unsupported hint) */
  uint64_t pref_fills;      /* lines a prefetch brought from memory (bus transfers) */
  uint64_t pref_late;       /* of those, first demanded too soon: charged as demand misses */
  uint64_t pref_stalled;    /* of those, issued with both miss slots busy: a full latency */
} cm_counts;

typedef struct cm_hier {
  cm_cache l1i;
  cm_cache l1d;
  cm_cache l2;
  uint64_t now;                 /* instruction count of the access being modelled (prefetch) */
  uint64_t slot[CM_MISS_SLOTS]; /* issue time + 1 of the latest prefetch fills (0 = never) */
} cm_hier;

/* RM7000 geometry (ers7-target.md). */
#define CM_RM7000_L1_BYTES (16u * 1024u)
#define CM_RM7000_L2_BYTES (256u * 1024u)
#define CM_RM7000_WAYS 4u
#define CM_RM7000_LINE_BYTES 32u

static inline int cm_hier_init(cm_hier* h, uint32_t l1_bytes, uint32_t l2_bytes, uint32_t ways,
                               uint32_t line_bytes) {
  if (cm_cache_init(&h->l1i, l1_bytes, ways, line_bytes) != 0) return -1;
  if (cm_cache_init(&h->l1d, l1_bytes, ways, line_bytes) != 0) return -1;
  if (cm_cache_init(&h->l2, l2_bytes, ways, line_bytes) != 0) return -1;
  h->now = 0u;
  memset(h->slot, 0, sizeof h->slot);
  return 0;
}

static inline int cm_hier_init_rm7000(cm_hier* h) {
  return cm_hier_init(h, CM_RM7000_L1_BYTES, CM_RM7000_L2_BYTES, CM_RM7000_WAYS,
                      CM_RM7000_LINE_BYTES);
}

/* The first demand access to a line a prefetch brought in: late (fewer than
 * CM_PREF_TIMELY_INSNS instructions after the pref) means the demand waits for it as for a plain
 * miss. Returns 1 when late. */
static inline int cm_pref_demand_late(const cm_hier* h, uint64_t pref_at) {
  return h->now - (pref_at - 1u) < (uint64_t)CM_PREF_TIMELY_INSNS;
}

/* Clears a pending mark of L2 (the line was demanded through L1 D). */
static inline void cm_pref_clear_l2(cm_hier* h, uint64_t line) {
  uint32_t set, way;
  if (cm_cache_find(&h->l2, line, &set, &way)) {
    h->l2.pref_at[set][way] = 0u;
    h->l2.pref_mem[set][way] = 0u;
  }
}

/* An L1 miss: read the line through L2; write the L1's dirty victim into L2. */
static inline void cm_hier_l1_miss(cm_hier* h, uint64_t line, cm_outcome l1, cm_counts* n) {
  cm_outcome o = cm_cache_access(&h->l2, line, 0);
  if (!o.hit) ++n->l2_misses;
  if (o.hit && h->l2.pref_at[o.set][o.way] != 0u) {
    /* Prefetched from memory, evicted from L1 D (or never there), first demand now. */
    if (cm_pref_demand_late(h, h->l2.pref_at[o.set][o.way])) {
      ++n->l2_misses;
      ++n->pref_late;
    }
    h->l2.pref_at[o.set][o.way] = 0u;
    h->l2.pref_mem[o.set][o.way] = 0u;
  }
  if (o.victim_dirty) ++n->l2_writebacks;
  if (l1.victim_dirty) {
    o = cm_cache_access(&h->l2, l1.victim_line, 1);
    if (o.victim_dirty) ++n->l2_writebacks;
  }
}

/* A data access of `bytes` bytes at `addr`; an access that straddles lines touches each. */
static inline void cm_hier_data(cm_hier* h, uint64_t addr, uint32_t bytes, int is_store,
                                cm_counts* n) {
  uint64_t first = addr >> h->l1d.line_shift;
  uint64_t last = (addr + (bytes ? bytes - 1u : 0u)) >> h->l1d.line_shift;
  uint64_t line;
  if (is_store) {
    ++n->stores;
  } else {
    ++n->loads;
  }
  for (line = first; line <= last; ++line) {
    cm_outcome o = cm_cache_access(&h->l1d, line, is_store);
    if (!o.hit) {
      ++n->l1d_misses;
      cm_hier_l1_miss(h, line, o, n);
    } else if (h->l1d.pref_at[o.set][o.way] != 0u) {
      /* First demand of a prefetched line: too soon, and it costs what it would have without
       * the prefetch (an L1 miss, and an L2 miss when the prefetch went to memory). */
      const int from_mem = h->l1d.pref_mem[o.set][o.way];
      if (cm_pref_demand_late(h, h->l1d.pref_at[o.set][o.way])) {
        ++n->l1d_misses;
        if (from_mem) {
          ++n->l2_misses;
          ++n->pref_late;
        }
      }
      h->l1d.pref_at[o.set][o.way] = 0u;
      h->l1d.pref_mem[o.set][o.way] = 0u;
      if (from_mem) cm_pref_clear_l2(h, line);
    }
  }
}

/* A software prefetch of the line holding `addr`, issued at instruction count h->now (MIPS IV
 * `pref` with a load or store hint: docs/budget.md). Fills L2 (from memory when absent) and
 * L1 D without a demand stall and marks the line pending; a line already in L1 D is left alone.
 * A fill from memory takes one of the CM_MISS_SLOTS miss slots for CM_PREF_TIMELY_INSNS
 * instructions; with none free the prefetch stalls (pref_stalled) and the line is not pending
 * (its latency is charged at the prefetch). */
static inline void cm_hier_prefetch(cm_hier* h, uint64_t addr, cm_counts* n) {
  const uint64_t line = addr >> h->l1d.line_shift;
  uint32_t set, way, s, oldest = 0;
  uint64_t pend_at = h->now + 1u;
  uint8_t pend_mem = 0u;
  cm_outcome o1, o2;
  ++n->prefs;
  if (cm_cache_find(&h->l1d, line, &set, &way)) return;
  if (cm_cache_find(&h->l2, line, &set, &way)) {
    /* In L2 already; a pending mark from an earlier prefetch to memory carries over. */
    if (h->l2.pref_at[set][way] != 0u) {
      pend_at = h->l2.pref_at[set][way];
      pend_mem = 1u;
    }
    (void)cm_cache_access(&h->l2, line, 0); /* the L2 read that fills L1 D */
  } else {
    int busy = 1;
    for (s = 0; s < CM_MISS_SLOTS; ++s) {
      if (h->slot[s] == 0u || h->now - (h->slot[s] - 1u) >= (uint64_t)CM_PREF_TIMELY_INSNS) {
        busy = 0;
      }
      if (h->slot[s] < h->slot[oldest]) oldest = s;
    }
    h->slot[oldest] = h->now + 1u;
    ++n->pref_fills;
    o2 = cm_cache_access(&h->l2, line, 0);
    if (o2.victim_dirty) ++n->l2_writebacks;
    if (busy) {
      ++n->pref_stalled;
      pend_at = 0u;
    } else {
      h->l2.pref_at[o2.set][o2.way] = pend_at;
      h->l2.pref_mem[o2.set][o2.way] = 1u;
      pend_mem = 1u;
    }
  }
  o1 = cm_cache_access(&h->l1d, line, 0);
  h->l1d.pref_at[o1.set][o1.way] = pend_at;
  h->l1d.pref_mem[o1.set][o1.way] = pend_at != 0u ? pend_mem : 0u;
  if (o1.victim_dirty) {
    o2 = cm_cache_access(&h->l2, o1.victim_line, 1);
    if (o2.victim_dirty) ++n->l2_writebacks;
  }
}

/* Instruction fetch of the bytes [addr, addr + bytes). */
static inline void cm_hier_fetch(cm_hier* h, uint64_t addr, uint32_t bytes, cm_counts* n) {
  uint64_t first = addr >> h->l1i.line_shift;
  uint64_t last = (addr + (bytes ? bytes - 1u : 0u)) >> h->l1i.line_shift;
  uint64_t line;
  for (line = first; line <= last; ++line) {
    cm_outcome o = cm_cache_access(&h->l1i, line, 0);
    if (!o.hit) {
      ++n->l1i_misses;
      cm_hier_l1_miss(h, line, o, n);
    }
  }
}

/* A device wrote [addr, addr + bytes) behind the caches: drop those lines from L1 D and L2. */
static inline void cm_hier_invalidate(cm_hier* h, uint64_t addr, uint32_t bytes) {
  uint64_t first = addr >> h->l1d.line_shift;
  uint64_t last = (addr + (bytes ? bytes - 1u : 0u)) >> h->l1d.line_shift;
  uint64_t line;
  for (line = first; line <= last; ++line) {
    (void)cm_cache_invalidate(&h->l1d, line);
    (void)cm_cache_invalidate(&h->l2, line);
  }
}

#ifdef __cplusplus
}
#endif

#endif
