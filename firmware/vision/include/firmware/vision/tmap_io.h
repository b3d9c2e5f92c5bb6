// Import and export of Tekkotsu/CMVision threshold maps (.tm) and their class files (.col), so
// teams can bring the colour tables they already have.
//
// A .tm file is a text header "TMAP\nYUV'8\n<ny> <nu> <nv>\n" and then ny*nu*nv bytes, one class
// index per cell, laid out [Y][U][V] with V innermost (U = Cb, V = Cr; a channel of n cells is
// indexed by value >> (8 - log2 n)). Tekkotsu's ERS-7 tables are 16 64 64. The "YUV8" variant
// (U innermost) is refused as unsupported rather than guessed at. A .col file has one class per
// line: `idx (R G B) "name" ...`. Import maps class names to our labels with a user-given table
// (unmapped classes become kUnknown) and samples the .tm at the centre of every cube cell.
// Everything is checked before the cube is touched; a malformed file gets a status naming what
// is wrong. Memory: TmapClasses is 1.2 KB; no heap.
#ifndef AIBO_FIRMWARE_VISION_TMAP_IO_H
#define AIBO_FIRMWARE_VISION_TMAP_IO_H

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "firmware/vision/colour_cube.h"

namespace aibo::vision {

// CMVision's class indices are bytes, but real tables use fewer than ten classes; 32 leaves room
// for every table we know of while keeping TmapClasses small.
inline constexpr int kMaxTmapClasses = 32;
// Longest class name kept (longer names are refused, not cut, so mappings cannot match wrongly).
inline constexpr int kMaxTmapNameChars = 31;

enum class TmapStatus : std::uint8_t {
  kOk = 0,
  kBadMagic = 1,                // does not start with "TMAP\n"
  kUnsupportedColourSpace = 2,  // the second line is not "YUV'8"
  kBadDimensions = 3,           // third line missing, or a size not a power of two in 1..256
  kTruncated = 4,               // fewer table bytes than the dimensions need
  kTrailingBytes = 5,           // more bytes than the dimensions need
  kBadColFile = 6,              // a .col line that does not parse, a duplicate or too large index
  kUndeclaredClass = 7,         // a table byte names a class the .col file does not declare
  kBadMapping = 8,              // a mapping names a class the .col file does not have
  kBufferTooSmall = 9,          // export: output buffer too small
  kCubeTooSmall = 10,           // a two-level cube could not hold the imported map
};

const char* tmap_status_name(TmapStatus s);

struct TmapClass {
  bool declared;
  std::uint8_t r, g, b;
  char name[kMaxTmapNameChars + 1];
};

struct TmapClasses {
  TmapClass classes[kMaxTmapClasses];
  int count;  // 1 + the highest declared index
};

// A parsed .tm: points into the caller's buffer.
struct TmapView {
  const std::uint8_t* cells;
  std::uint16_t ny, nu, nv;
  std::uint8_t y_shift, u_shift, v_shift;
};

struct TmapClassMapping {
  const char* class_name;
  Label label;
};

TmapStatus parse_col(const char* text, std::size_t len, TmapClasses& out);
TmapStatus parse_tmap(const std::uint8_t* data, std::size_t len, TmapView& out);

// Resolves the user's mapping into a class -> label table, and checks that every byte of the table
// is a declared class.
TmapStatus resolve_tmap_mapping(const TmapView& tm, const TmapClasses& classes,
                                const TmapClassMapping* mapping, std::size_t n_mapping,
                                Label (&class_to_label)[kMaxTmapClasses]);

inline std::uint8_t tmap_class_at(const TmapView& tm, std::uint8_t y, std::uint8_t cb,
                                  std::uint8_t cr) {
  const std::uint32_t iy = static_cast<std::uint32_t>(y) >> tm.y_shift;
  const std::uint32_t iu = static_cast<std::uint32_t>(cb) >> tm.u_shift;
  const std::uint32_t iv = static_cast<std::uint32_t>(cr) >> tm.v_shift;
  return tm.cells[(iy * tm.nu + iu) * tm.nv + iv];
}

template <typename Cube>
TmapStatus import_tmap(const TmapView& tm, const TmapClasses& classes,
                       const TmapClassMapping* mapping, std::size_t n_mapping, Cube& cube) {
  Label class_to_label[kMaxTmapClasses];
  const TmapStatus s = resolve_tmap_mapping(tm, classes, mapping, n_mapping, class_to_label);
  if (s != TmapStatus::kOk) return s;
  const CubeStatus cs = cube.fill([&](std::uint32_t iy, std::uint32_t icb, std::uint32_t icr) {
    const std::uint8_t c =
        tmap_class_at(tm, static_cast<std::uint8_t>(cell_centre_value(iy, Cube::kYBits)),
                      static_cast<std::uint8_t>(cell_centre_value(icb, Cube::kCbBits)),
                      static_cast<std::uint8_t>(cell_centre_value(icr, Cube::kCrBits)));
    return class_to_label[c];
  });
  return cs == CubeStatus::kOk ? TmapStatus::kOk : TmapStatus::kCubeTooSmall;
}

// Export in Tekkotsu's ERS-7 layout (16 64 64); class index = our label index.
inline constexpr std::size_t kTmapExportHeaderBytes = 20;
inline constexpr std::size_t kTmapExportBytes = kTmapExportHeaderBytes + 16u * 64u * 64u;

void write_tmap_export_header(std::uint8_t* out);

template <typename Cube>
TmapStatus export_tmap(const Cube& cube, std::uint8_t* out, std::size_t capacity,
                       std::size_t* written) {
  if (written != nullptr) *written = 0;
  if (out == nullptr || capacity < kTmapExportBytes) return TmapStatus::kBufferTooSmall;
  write_tmap_export_header(out);
  std::uint8_t* t = out + kTmapExportHeaderBytes;
  for (std::uint32_t y = 0; y < 16; ++y)
    for (std::uint32_t u = 0; u < 64; ++u)
      for (std::uint32_t v = 0; v < 64; ++v)
        *t++ = label_index(cube.lookup(static_cast<std::uint8_t>(cell_centre_value(y, 4)),
                                       static_cast<std::uint8_t>(cell_centre_value(u, 6)),
                                       static_cast<std::uint8_t>(cell_centre_value(v, 6))));
  if (written != nullptr) *written = kTmapExportBytes;
  return TmapStatus::kOk;
}

// Our nine labels as a .col file (index = label). Returns kBufferTooSmall if it does not fit.
TmapStatus export_col(char* out, std::size_t capacity, std::size_t* written);

}  // namespace aibo::vision

#endif
