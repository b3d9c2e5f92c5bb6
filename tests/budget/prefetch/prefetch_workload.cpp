// Test workload of the budget plugin's software-prefetch model (docs/budget.md, "Software
// prefetch"; checked by CheckPrefetch.cmake on the ERS-7 build). Small MIPS kernels in inline
// assembly, so the instructions between a pref and the demand of its line are known exactly:
// each reads a freshly DMA'd buffer of kLines 32-byte lines, one line per loop iteration of
// 100 instructions (8 loads, each followed by 11 ALU instructions, the pointer step, the branch
// and its delay slot, and the pref, or a nop in the kernel without one; pf_unanchored has 102).
// Every kernel runs twice, each time
// after the "camera DMA" of the buffer (budget_markers.h), in a frame of its own; the check
// reads the second (code warm, data cold).
//
//  pf_none         no pref: every line a demand miss
//  pf_ahead_after  pref 0, 128(p) at the top: 4 lines (400 instructions) ahead, its anchor is the
//                  first load AFTER it
//  pf_ahead_before pref 4, 128(p) after the loads: anchor BEFORE it, streamed hint
//  pf_ahead_neg    loop pointer q = line + 256, loads at -256..-228(q), pref 6, -128(q): another
//                  base register, negative offsets, retained hint
//  pf_late         pref 0, 32(p): one line (100 instructions) ahead, fewer than the 188 the model
//                  needs: every prefetched line is late
//  pf_unanchored   pref 0, 0($9) with $9 = p + 128 and no load on $9; and pref 0, 96(p) after the
//                  pointer step (no load on p after it): neither has an anchor
// Two kernels over three "bands" (like the camera's Y, Cr, Cb) of kBandLines lines, kBandBytes
// apart, one line of each per iteration of 294 instructions, each band's line 4 ahead prefetched:
//  pf_bands_burst  the three prefs together at the top: the third finds both miss slots busy
//  pf_bands_spread one pref before each band's loads, 97 instructions apart: never stalls
// And GCC's own code for the pattern the firmware's fused lookup loop will use: a per-pixel loop
// over kRows rows of an OPEN-R-like buffer (row stride 1248 bytes, Y at +0, Cr at +208, Cb at
// +416), a table lookup and a label store per pixel, in C++:
//  pf_gcc_rows_plain    no prefetch
//  pf_gcc_rows_prefetch __builtin_prefetch of the next row's three bands at every pixel (GCC
//                       emits `pref 6, 0/208/416(v)` on the pointer its band loads use)
//  pf_gcc_rows_every32  the same prefetches only when x % 32 == 0: GCC puts them in a block of
//                       their own, with no load: credited through the run-time base value
//
//   prefetch_workload   (no arguments; prints nothing but errors)
#include <cstddef>
#include <cstdint>
#include <cstdio>

#include "budget_markers.h"

namespace {

// 1024 lines (32 KB): larger than L1 D, and ~100 k instructions a kernel under qemu.
constexpr std::size_t kLines = 1024;
// The prefetches run up to 4 lines past the end: padding keeps them inside the DMA'd buffer.
constexpr std::size_t kPadLines = 8;
constexpr std::size_t kBytes = (kLines + kPadLines) * 32;

alignas(32) std::uint8_t g_buf[kBytes];
std::uint8_t g_src[kBytes];

// 256 lines a band (8 KB), the same 4-line padding margin; the band distance is a 16-bit offset.
constexpr std::size_t kBandLines = 256;
constexpr std::size_t kBandBytes = (kBandLines + kPadLines) * 32;  // 8448, see AIBO_PF_B1
alignas(32) std::uint8_t g_bands[3 * kBandBytes];

}  // namespace

// One loop iteration per line; PRE and POST are the optional pref lines. .balign keeps the loop
// (400 bytes) inside one 4 KB page, so qemu translates it as one block.
#define AIBO_PF_LOOP(PRE, POST)                                   \
  ".set push\n.set noreorder\n.balign 512\n"                     \
  "1:\n" PRE                                                      \
  ".irp k, 0,4,8,12,16,20,24,28\n"                                \
  "lw $8, \\k(%[p])\n"                                            \
  "addu %[s], %[s], $8\n"                                         \
  ".rept 10\naddiu %[s], %[s], 1\n.endr\n"                        \
  ".endr\n" POST                                                  \
  "addiu %[p], %[p], 32\n"                                        \
  "bne %[p], %[e], 1b\n"                                          \
  "nop\n"                                                         \
  ".set pop\n"

#define AIBO_PF_KERNEL(NAME, PRE, POST)                                              \
  extern "C" __attribute__((noinline, used)) std::uint32_t NAME(const std::uint8_t* p, \
                                                                const std::uint8_t* e) { \
    std::uint32_t s = 0;                                                             \
    __asm__ volatile(AIBO_PF_LOOP(PRE, POST)                                         \
                     : [p] "+r"(p), [s] "+r"(s)                                      \
                     : [e] "r"(e)                                                    \
                     : "$8", "$9", "memory");                                        \
    return s;                                                                        \
  }

AIBO_PF_KERNEL(pf_none, "", "nop\n")
AIBO_PF_KERNEL(pf_ahead_after, "pref 0, 128(%[p])\n", "")
AIBO_PF_KERNEL(pf_ahead_before, "", "pref 4, 128(%[p])\n")
AIBO_PF_KERNEL(pf_late, "pref 0, 32(%[p])\n", "")

// One band's line: 8 loads, each followed by 11 ALU instructions (96 instructions).
#define AIBO_PF_BAND(OFF)                                         \
  ".irp k, 0,4,8,12,16,20,24,28\n"                                \
  "lw $8, " OFF "+\\k(%[p])\n"                                    \
  "addu %[s], %[s], $8\n"                                         \
  ".rept 10\naddiu %[s], %[s], 1\n.endr\n"                        \
  ".endr\n"
#define AIBO_PF_B1 "8448"
#define AIBO_PF_B2 "16896"
static_assert(kBandBytes == 8448, "AIBO_PF_B1/B2 are the band distance and twice it");

#define AIBO_PF_BANDS_KERNEL(NAME, P0, P1, P2)                                      \
  extern "C" __attribute__((noinline, used)) std::uint32_t NAME(const std::uint8_t* p, \
                                                                const std::uint8_t* e) { \
    std::uint32_t s = 0;                                                             \
    __asm__ volatile(".set push\n.set noreorder\n.balign 2048\n"                    \
                     "1:\n" P0 AIBO_PF_BAND("0") P1 AIBO_PF_BAND(AIBO_PF_B1) P2        \
                     AIBO_PF_BAND(AIBO_PF_B2)                                        \
                     "addiu %[p], %[p], 32\n"                                        \
                     "bne %[p], %[e], 1b\n"                                          \
                     "nop\n"                                                         \
                     ".set pop\n"                                                    \
                     : [p] "+r"(p), [s] "+r"(s)                                      \
                     : [e] "r"(e)                                                    \
                     : "$8", "memory");                                              \
    return s;                                                                        \
  }

AIBO_PF_BANDS_KERNEL(pf_bands_burst,
                     "pref 0, 128(%[p])\npref 0, " AIBO_PF_B1 "+128(%[p])\npref 0, " AIBO_PF_B2
                     "+128(%[p])\n",
                     "", "")
AIBO_PF_BANDS_KERNEL(pf_bands_spread, "pref 0, 128(%[p])\n",
                     "pref 0, " AIBO_PF_B1 "+128(%[p])\n", "pref 0, " AIBO_PF_B2 "+128(%[p])\n")

// 16 rows of the OPEN-R layout; the prefetch version also touches row 16 (inside g_buf).
constexpr int kRows = 16;
constexpr std::size_t kRowBytes = 6 * 208;
static_assert((kRows + 1) * kRowBytes <= kBytes, "the rows fit the DMA'd buffer");
std::uint8_t g_table[64];
std::uint8_t g_labels[kRows * 208];

// Band reads, a 64-byte table (stays in L1 D: only the frame's lines miss) and a label store.
#define AIBO_PF_ROWS_KERNEL(NAME, PREFETCH)                                                  \
  extern "C" __attribute__((noinline, used)) std::uint32_t NAME(const std::uint8_t* frame, \
                                                                const std::uint8_t*) {     \
    for (int r = 0; r < kRows; ++r) {                                                       \
      const std::uint8_t* p = frame + static_cast<std::size_t>(r) * kRowBytes;              \
      std::uint8_t* out = g_labels + r * 208;                                               \
      for (int x = 0; x < 208; ++x) {                                                       \
        if (PREFETCH == 1 || (PREFETCH == 2 && (x & 31) == 0)) {                            \
          __builtin_prefetch(p + kRowBytes, 0, 3);                                          \
          __builtin_prefetch(p + kRowBytes + 208, 0, 3);                                    \
          __builtin_prefetch(p + kRowBytes + 416, 0, 3);                                    \
        }                                                                                   \
        const unsigned y = p[0], cr = p[208], cb = p[416];                                  \
        out[x] = g_table[(y ^ (cr >> 1) ^ (cb >> 2)) & 63u];                                \
        ++p;                                                                                \
      }                                                                                     \
    }                                                                                       \
    return g_labels[5];                                                                     \
  }
AIBO_PF_ROWS_KERNEL(pf_gcc_rows_plain, 0)
AIBO_PF_ROWS_KERNEL(pf_gcc_rows_prefetch, 1)
AIBO_PF_ROWS_KERNEL(pf_gcc_rows_every32, 2)

// The pointer runs 256 bytes (8 lines) ahead of the line it reads.
extern "C" __attribute__((noinline, used)) std::uint32_t pf_ahead_neg(const std::uint8_t* p,
                                                                      const std::uint8_t* e) {
  std::uint32_t s = 0;
  const std::uint8_t* q = p + 256;
  const std::uint8_t* qe = e + 256;
  __asm__ volatile(
      ".set push\n.set noreorder\n.balign 512\n"
      "1:\n"
      ".irp k, 0,4,8,12,16,20,24,28\n"
      "lw $8, \\k-256(%[q])\n"
      "addu %[s], %[s], $8\n"
      ".rept 10\naddiu %[s], %[s], 1\n.endr\n"
      ".endr\n"
      "pref 6, -128(%[q])\n"
      "addiu %[q], %[q], 32\n"
      "bne %[q], %[e], 1b\n"
      "nop\n"
      ".set pop\n"
      : [q] "+r"(q), [s] "+r"(s)
      : [e] "r"(qe)
      : "$8", "memory");
  return s;
}

// Two prefs without an anchor: on a register no load uses, and after the pointer step.
extern "C" __attribute__((noinline, used)) std::uint32_t pf_unanchored(const std::uint8_t* p,
                                                                       const std::uint8_t* e) {
  std::uint32_t s = 0;
  __asm__ volatile(
      ".set push\n.set noreorder\n.balign 512\n"
      "1:\n"
      "addiu $9, %[p], 128\n"
      "pref 0, 0($9)\n"
      ".irp k, 0,4,8,12,16,20,24,28\n"
      "lw $8, \\k(%[p])\n"
      "addu %[s], %[s], $8\n"
      ".rept 10\naddiu %[s], %[s], 1\n.endr\n"
      ".endr\n"
      "addiu %[p], %[p], 32\n"
      "pref 0, 96(%[p])\n"
      "bne %[p], %[e], 1b\n"
      "nop\n"
      ".set pop\n"
      : [p] "+r"(p), [s] "+r"(s)
      : [e] "r"(e)
      : "$8", "$9", "memory");
  return s;
}

int main() {
  using Kernel = std::uint32_t (*)(const std::uint8_t*, const std::uint8_t*);
  const Kernel kernels[] = {pf_none, pf_ahead_after, pf_ahead_before, pf_ahead_neg, pf_late,
                            pf_unanchored};
  for (std::size_t i = 0; i < kBytes; ++i) g_src[i] = static_cast<std::uint8_t>(i * 7u);
  for (std::size_t i = 0; i < sizeof g_table; ++i) g_table[i] = static_cast<std::uint8_t>(i);
  std::uint32_t first = 0;
  int errors = 0;
  for (std::size_t k = 0; k < sizeof kernels / sizeof kernels[0]; ++k) {
    for (int run = 0; run < 2; ++run) {
      aibo_budget_frame_mark();
      aibo_budget_dma_frame(g_buf, g_src, kBytes);
      const std::uint32_t s = kernels[k](g_buf, g_buf + kLines * 32);
      if (k == 0 && run == 0) first = s;
      if (s != first) ++errors;  // every kernel reads the same words
    }
  }
  const Kernel band_kernels[] = {pf_bands_burst, pf_bands_spread};
  std::uint32_t band_first = 0;
  for (std::size_t k = 0; k < sizeof band_kernels / sizeof band_kernels[0]; ++k) {
    for (int run = 0; run < 2; ++run) {
      aibo_budget_frame_mark();
      aibo_budget_dma_frame(g_bands, g_src, sizeof g_bands);
      const std::uint32_t s = band_kernels[k](g_bands, g_bands + kBandLines * 32);
      if (k == 0 && run == 0) band_first = s;
      if (s != band_first) ++errors;
    }
  }
  static_assert(sizeof g_bands <= sizeof g_src, "the bands' DMA source");
  const Kernel row_kernels[] = {pf_gcc_rows_plain, pf_gcc_rows_prefetch, pf_gcc_rows_every32};
  std::uint32_t row_first = 0;
  for (std::size_t k = 0; k < sizeof row_kernels / sizeof row_kernels[0]; ++k) {
    for (int run = 0; run < 2; ++run) {
      aibo_budget_frame_mark();
      aibo_budget_dma_frame(g_buf, g_src, kBytes);
      const std::uint32_t s = row_kernels[k](g_buf, nullptr);
      if (k == 0 && run == 0) row_first = s;
      if (s != row_first) ++errors;
    }
  }
  aibo_budget_frame_mark();
  if (errors) std::fprintf(stderr, "prefetch_workload: kernels disagree\n");
  return errors == 0 ? 0 : 1;
}
