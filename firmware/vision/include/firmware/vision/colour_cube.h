// The colour cube: a table that maps a pixel's (Y, Cb, Cr) to a colour label (paper III-A).
//
// The resolution per channel and the packing are compile-time choices (CubeFormat):
//  - kByte:     one byte per cell (the paper's 128^3 layout is 2 MB);
//  - kNibble:   4 bits per cell, two cells per byte (labels are 0..8);
//  - kTwoLevel: the cells are grouped in blocks of 4x4x4; a 16-bit top entry per block holds either
//               the label of a block that is all one colour, or the index of a 32-byte
//               nibble-packed detail block. Colour maps are mostly large uniform volumes, so this
//               keeps full resolution in a fraction of the memory, at the cost of a second
//               dependent load.
// A channel with B bits is indexed by value >> (8 - B): a cell covers 2^(8-B) code values.
// Memory: kBytes of static storage inside the object (no heap); the chosen default fits the
// RM7000's 256 KB L2 next to a frame (see docs/vision.md for the measured options).
// A two-level cube has a fixed detail-block capacity; fill() checks it in a first pass and leaves
// the cube unchanged (returning kCapacityExceeded) when the map does not fit.
#ifndef AIBO_FIRMWARE_VISION_COLOUR_CUBE_H
#define AIBO_FIRMWARE_VISION_COLOUR_CUBE_H

#include <array>
#include <cstddef>
#include <cstdint>

#include "firmware/vision/colour_label.h"

namespace aibo::vision {

enum class CubePacking : std::uint8_t { kByte = 0, kNibble = 1, kTwoLevel = 2 };

enum class CubeStatus : std::uint8_t {
  kOk = 0,
  kCapacityExceeded = 1,  // a two-level cube has too few detail blocks for this map
};

// Detail blocks of a two-level cube: 4x4x4 cells.
inline constexpr int kTwoLevelBlockBits = 2;
inline constexpr int kTwoLevelBlockCells = 64;
inline constexpr int kTwoLevelBlockBytes = 32;
// Top entries below this value are uniform labels; the rest are detail indices + this value.
inline constexpr std::uint16_t kTwoLevelDetailBase = 16;

template <int YBits, int CbBits, int CrBits, CubePacking Packing, int DetailBlocks = 0>
struct CubeFormat {
  static_assert(YBits >= 1 && YBits <= 8 && CbBits >= 1 && CbBits <= 8 && CrBits >= 1 &&
                    CrBits <= 8,
                "1..8 bits per channel");
  static_assert(Packing != CubePacking::kTwoLevel ||
                    (YBits >= kTwoLevelBlockBits && CbBits >= kTwoLevelBlockBits &&
                     CrBits >= kTwoLevelBlockBits && DetailBlocks > 0 &&
                     DetailBlocks + kTwoLevelDetailBase <= 65535),
                "two-level cubes need >= 2 bits per channel and a detail capacity");
  static_assert(Packing == CubePacking::kTwoLevel || DetailBlocks == 0,
                "only two-level cubes have detail blocks");
  static constexpr int kYBits = YBits;
  static constexpr int kCbBits = CbBits;
  static constexpr int kCrBits = CrBits;
  static constexpr CubePacking kPacking = Packing;
  static constexpr int kDetailBlocks = DetailBlocks;
  static constexpr std::uint32_t kCells = 1u << (YBits + CbBits + CrBits);
  static constexpr std::uint32_t kTopEntries =
      Packing == CubePacking::kTwoLevel ? kCells / kTwoLevelBlockCells : 0u;
  static constexpr std::size_t kBytes =
      Packing == CubePacking::kByte ? kCells
      : Packing == CubePacking::kNibble
          ? (kCells + 1u) / 2u
          : kTopEntries * 2u + static_cast<std::size_t>(DetailBlocks) * kTwoLevelBlockBytes;
};

// The cell of channel value v (0..255) at `bits` bits, and the first code value of a cell.
constexpr std::uint32_t cell_of(std::uint32_t v, int bits) { return (v & 0xffu) >> (8 - bits); }
constexpr std::uint32_t cell_first_value(std::uint32_t cell, int bits) {
  return cell << (8 - bits);
}
// The code value in the middle of a cell (rounded down), used to sample other maps.
constexpr std::uint32_t cell_centre_value(std::uint32_t cell, int bits) {
  return (cell << (8 - bits)) + ((1u << (8 - bits)) >> 1);
}

template <typename Format>
class ColourCube {
 public:
  using FormatType = Format;
  static constexpr int kYBits = Format::kYBits;
  static constexpr int kCbBits = Format::kCbBits;
  static constexpr int kCrBits = Format::kCrBits;
  static constexpr CubePacking kPacking = Format::kPacking;
  static constexpr std::uint32_t kCells = Format::kCells;
  static constexpr std::size_t kBytes = Format::kBytes;

  ColourCube() { clear(); }

  // All cells unknown.
  void clear() {
    if constexpr (kPacking == CubePacking::kTwoLevel) {
      for (auto& t : top_) t = 0;
      for (auto& b : detail_) b = 0;
      detail_used_ = 0;
    } else {
      for (auto& b : cells_) b = 0;
    }
  }

  static constexpr std::uint32_t index(std::uint32_t iy, std::uint32_t icb, std::uint32_t icr) {
    return (iy << (kCbBits + kCrBits)) | (icb << kCrBits) | icr;
  }

  Label lookup(std::uint8_t y, std::uint8_t cb, std::uint8_t cr) const {
    return cell(cell_of(y, kYBits), cell_of(cb, kCbBits), cell_of(cr, kCrBits));
  }

  // The cell at a dense index (index() above); dense packings only. The segmentation loop builds
  // index() from word loads of four pixels at a time (run_length.h) and reads the cell with this.
  Label at_index(std::uint32_t i) const {
    static_assert(kPacking != CubePacking::kTwoLevel, "dense packings only");
    if constexpr (kPacking == CubePacking::kByte) {
      return static_cast<Label>(cells_[i]);
    } else {
      return static_cast<Label>((cells_[i >> 1] >> ((i & 1u) * 4u)) & 0xfu);
    }
  }

  Label cell(std::uint32_t iy, std::uint32_t icb, std::uint32_t icr) const {
    if constexpr (kPacking == CubePacking::kByte) {
      return static_cast<Label>(cells_[index(iy, icb, icr)]);
    } else if constexpr (kPacking == CubePacking::kNibble) {
      const std::uint32_t i = index(iy, icb, icr);
      return static_cast<Label>((cells_[i >> 1] >> ((i & 1u) * 4u)) & 0xfu);
    } else {
      constexpr int b = kTwoLevelBlockBits;
      constexpr std::uint32_t m = (1u << b) - 1u;
      const std::uint32_t top =
          ((iy >> b) << (kCbBits - b + kCrBits - b)) | ((icb >> b) << (kCrBits - b)) | (icr >> b);
      const std::uint16_t e = top_[top];
      if (e < kTwoLevelDetailBase) return static_cast<Label>(e);
      const std::uint32_t within = ((iy & m) << (2 * b)) | ((icb & m) << b) | (icr & m);
      const std::uint8_t byte =
          detail_[static_cast<std::uint32_t>(e - kTwoLevelDetailBase) * kTwoLevelBlockBytes +
                  (within >> 1)];
      return static_cast<Label>((byte >> ((within & 1u) * 4u)) & 0xfu);
    }
  }

  // Sets every cell to label_of(iy, icb, icr) (labels outside 0..8 become unknown). A two-level
  // cube counts the detail blocks it needs first and is left unchanged when they do not fit.
  template <typename Fn>
  CubeStatus fill(Fn&& label_of) {
    constexpr std::uint32_t ny = 1u << kYBits, ncb = 1u << kCbBits, ncr = 1u << kCrBits;
    if constexpr (kPacking != CubePacking::kTwoLevel) {
      for (std::uint32_t iy = 0; iy < ny; ++iy)
        for (std::uint32_t icb = 0; icb < ncb; ++icb)
          for (std::uint32_t icr = 0; icr < ncr; ++icr)
            set_dense(index(iy, icb, icr), clean(label_of(iy, icb, icr)));
      return CubeStatus::kOk;
    } else {
      constexpr int b = kTwoLevelBlockBits;
      constexpr std::uint32_t edge = 1u << b;
      std::uint8_t block[kTwoLevelBlockCells];
      for (int pass = 0; pass < 2; ++pass) {
        std::uint32_t used = 0;
        std::uint32_t top = 0;
        for (std::uint32_t by = 0; by < ny; by += edge)
          for (std::uint32_t bcb = 0; bcb < ncb; bcb += edge)
            for (std::uint32_t bcr = 0; bcr < ncr; bcr += edge, ++top) {
              bool uniform = true;
              std::uint32_t k = 0;
              for (std::uint32_t y = 0; y < edge; ++y)
                for (std::uint32_t c = 0; c < edge; ++c)
                  for (std::uint32_t r = 0; r < edge; ++r, ++k) {
                    block[k] = label_index(clean(label_of(by + y, bcb + c, bcr + r)));
                    uniform = uniform && block[k] == block[0];
                  }
              if (pass == 1) {
                if (uniform) {
                  top_[top] = block[0];
                } else {
                  top_[top] = static_cast<std::uint16_t>(kTwoLevelDetailBase + used);
                  std::uint8_t* d = &detail_[used * kTwoLevelBlockBytes];
                  for (std::uint32_t j = 0; j < kTwoLevelBlockCells; j += 2)
                    d[j >> 1] = static_cast<std::uint8_t>(block[j] | (block[j + 1] << 4));
                }
              }
              if (!uniform) ++used;
            }
        if (pass == 0 && used > static_cast<std::uint32_t>(Format::kDetailBlocks))
          return CubeStatus::kCapacityExceeded;
        if (pass == 1) {
          for (std::uint32_t j = used * kTwoLevelBlockBytes; j < detail_.size(); ++j)
            detail_[j] = 0;
          detail_used_ = static_cast<std::uint16_t>(used);
        }
      }
      return CubeStatus::kOk;
    }
  }

  // Detail blocks in use (two-level only; 0 otherwise).
  std::uint32_t detail_blocks_used() const {
    if constexpr (kPacking == CubePacking::kTwoLevel) return detail_used_;
    return 0;
  }

  // Raw storage, for serialisation (cube_io.h). Dense cubes: kBytes cell bytes. Two-level cubes:
  // the top entries and the detail bytes.
  const std::uint8_t* dense_bytes() const {
    if constexpr (kPacking != CubePacking::kTwoLevel) return cells_.data();
    return nullptr;
  }
  std::uint8_t* dense_bytes_mut() {
    if constexpr (kPacking != CubePacking::kTwoLevel) return cells_.data();
    return nullptr;
  }
  const std::uint16_t* top_entries() const {
    if constexpr (kPacking == CubePacking::kTwoLevel) return top_.data();
    return nullptr;
  }
  std::uint16_t* top_entries_mut() {
    if constexpr (kPacking == CubePacking::kTwoLevel) return top_.data();
    return nullptr;
  }
  const std::uint8_t* detail_bytes() const {
    if constexpr (kPacking == CubePacking::kTwoLevel) return detail_.data();
    return nullptr;
  }
  std::uint8_t* detail_bytes_mut() {
    if constexpr (kPacking == CubePacking::kTwoLevel) return detail_.data();
    return nullptr;
  }
  void set_detail_blocks_used(std::uint32_t n) {
    if constexpr (kPacking == CubePacking::kTwoLevel) detail_used_ = static_cast<std::uint16_t>(n);
    (void)n;
  }

 private:
  static Label clean(Label l) { return label_from_index(label_index(l)); }
  void set_dense(std::uint32_t i, Label l) {
    if constexpr (kPacking == CubePacking::kByte) {
      cells_[i] = label_index(l);
    } else {
      const std::uint32_t shift = (i & 1u) * 4u;
      cells_[i >> 1] =
          static_cast<std::uint8_t>((cells_[i >> 1] & ~(0xfu << shift)) |
                                    (static_cast<std::uint32_t>(label_index(l)) << shift));
    }
  }

  static constexpr std::size_t kDenseBytes =
      kPacking == CubePacking::kTwoLevel ? 1u : Format::kBytes;
  static constexpr std::size_t kTop = kPacking == CubePacking::kTwoLevel ? Format::kTopEntries : 1u;
  static constexpr std::size_t kDetail =
      kPacking == CubePacking::kTwoLevel
          ? static_cast<std::size_t>(Format::kDetailBlocks) * kTwoLevelBlockBytes
          : 1u;
  std::array<std::uint8_t, kDenseBytes> cells_{};
  std::array<std::uint16_t, kTop> top_{};
  std::array<std::uint8_t, kDetail> detail_{};
  std::uint16_t detail_used_ = 0;
};

// The formats measured in docs/vision.md.
using Cube128Byte = ColourCube<CubeFormat<7, 7, 7, CubePacking::kByte>>;        // 2 MB (paper)
using Cube64Byte = ColourCube<CubeFormat<6, 6, 6, CubePacking::kByte>>;         // 256 KB
using Cube64Nibble = ColourCube<CubeFormat<6, 6, 6, CubePacking::kNibble>>;     // 128 KB
using Cube32Y64Byte = ColourCube<CubeFormat<5, 6, 6, CubePacking::kByte>>;      // 128 KB
using Cube32Y64Nibble = ColourCube<CubeFormat<5, 6, 6, CubePacking::kNibble>>;  // 64 KB
using Cube16Y64Byte = ColourCube<CubeFormat<4, 6, 6, CubePacking::kByte>>;      // 64 KB (CMVision)
using Cube16Y64Nibble = ColourCube<CubeFormat<4, 6, 6, CubePacking::kNibble>>;  // 32 KB
// 128^3 in two levels: 64 KB of top entries + detail blocks. 3072 blocks (96 KB) keep the cube at
// 160 KB; that holds a smooth map (2,504 blocks for the synthetic-patch map) but not the LAB map
// trained on real frames (5,780 blocks), which is why it is not the default (docs/vision.md).
inline constexpr int kTwoLevel128DetailBlocks = 3072;
using Cube128TwoLevel =
    ColourCube<CubeFormat<7, 7, 7, CubePacking::kTwoLevel, kTwoLevel128DetailBlocks>>;

// The default: 32 Y x 64 Cb x 64 Cr, one byte per cell, 128 KB. It is the fastest lookup among the
// layouts that leave half of the 256 KB L2 to the frame and the run/region pools, and its pixel
// accuracy is within 0.05 pp of the 128^3 cube on synthetic patches and 1.6 pp above it on the real
// frames (the majority vote smooths the trained map); measured table in docs/vision.md.
using DefaultCube = Cube32Y64Byte;

}  // namespace aibo::vision

#endif
