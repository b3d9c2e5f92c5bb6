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
 *  - the non-blocking D-cache (two outstanding misses) and any prefetch are not modelled: that
 *    overlap is what the low estimate of the cost model stands for.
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

typedef struct cm_cache {
  uint32_t sets;       /* power of two */
  uint32_t ways;       /* 1..CM_MAX_WAYS */
  uint32_t line_shift; /* log2(line bytes) */
  uint64_t clock;      /* LRU time stamp source */
  uint64_t tag[CM_MAX_SETS][CM_MAX_WAYS];  /* line address (addr >> line_shift) + 1; 0 = empty */
  uint64_t used[CM_MAX_SETS][CM_MAX_WAYS]; /* time of last use */
  uint8_t dirty[CM_MAX_SETS][CM_MAX_WAYS];
  uint64_t accesses;
  uint64_t misses;
  uint64_t writebacks; /* dirty victims */
} cm_cache;

/* Result of one access to one cache. */
typedef struct cm_outcome {
  int hit;
  int victim_dirty;     /* a dirty line was evicted */
  uint64_t victim_line; /* its line address when victim_dirty */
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
  cm_outcome r = {0, 0, 0};
  uint32_t set = (uint32_t)(line & (uint64_t)(c->sets - 1u));
  uint64_t key = line + 1u;
  uint32_t w, victim = 0;
  ++c->accesses;
  ++c->clock;
  for (w = 0; w < c->ways; ++w) {
    if (c->tag[set][w] == key) {
      c->used[set][w] = c->clock;
      if (is_write) c->dirty[set][w] = 1;
      r.hit = 1;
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
  return r;
}

/* Drops a line without writing it back. Returns 1 when it was present. */
static inline int cm_cache_invalidate(cm_cache* c, uint64_t line) {
  uint32_t set = (uint32_t)(line & (uint64_t)(c->sets - 1u));
  uint32_t w;
  for (w = 0; w < c->ways; ++w) {
    if (c->tag[set][w] == line + 1u) {
      c->tag[set][w] = 0u;
      c->dirty[set][w] = 0u;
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
  uint64_t l2_misses;     /* demand misses (instruction or data) that go to memory */
  uint64_t l2_writebacks; /* dirty lines L2 writes back to memory */
} cm_counts;

typedef struct cm_hier {
  cm_cache l1i;
  cm_cache l1d;
  cm_cache l2;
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
  return 0;
}

static inline int cm_hier_init_rm7000(cm_hier* h) {
  return cm_hier_init(h, CM_RM7000_L1_BYTES, CM_RM7000_L2_BYTES, CM_RM7000_WAYS,
                      CM_RM7000_LINE_BYTES);
}

/* An L1 miss: read the line through L2; write the L1's dirty victim into L2. */
static inline void cm_hier_l1_miss(cm_hier* h, uint64_t line, cm_outcome l1, cm_counts* n) {
  cm_outcome o = cm_cache_access(&h->l2, line, 0);
  if (!o.hit) ++n->l2_misses;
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
    }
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
