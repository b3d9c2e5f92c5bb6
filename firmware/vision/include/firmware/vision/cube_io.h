// Saving and loading a colour cube as a byte buffer (the HAL storage glue comes later).
//
// Layout, all multi-byte fields little-endian (identical bytes on every target):
//   0  'A' 'C' 'U' 'B'            magic
//   4  u16 version (kCubeFileVersion)
//   6  u8 Y bits, u8 Cb bits, u8 Cr bits, u8 packing (CubePacking)
//   10 u8 label count (kLabelCount), u16 mask of the labels present in the map, u8 0
//   14 u16 0 (reserved)
//   16 u32 payload bytes
//   20 u32 checksum: FNV-1a (32 bit) over bytes 0..19 and the payload
//   24 payload: dense cubes their cell bytes; two-level cubes u16 detail blocks used, the top
//      entries (u16 each), then the used detail blocks (32 bytes each).
// Loading checks everything (header, sizes, checksum, every cell and top entry) before it writes a
// single byte of the cube, so a refused buffer leaves the previous map in use.
// Memory: none beyond the caller's buffer and cube.
#ifndef AIBO_FIRMWARE_VISION_CUBE_IO_H
#define AIBO_FIRMWARE_VISION_CUBE_IO_H

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "firmware/vision/colour_cube.h"

namespace aibo::vision {

inline constexpr std::uint16_t kCubeFileVersion = 1;
inline constexpr std::size_t kCubeHeaderBytes = 24;

enum class CubeIoStatus : std::uint8_t {
  kOk = 0,
  kTruncated = 1,           // shorter than its header or than the payload it announces
  kBadMagic = 2,            // not a cube file
  kUnsupportedVersion = 3,  // written by a newer or older format
  kFormatMismatch = 4,      // resolution or packing differ from the cube it is loaded into
  kLabelSetMismatch = 5,    // label count differs, or the label mask does not match the cells
  kBadPayloadSize = 6,      // payload size wrong for the format (or trailing bytes)
  kChecksumMismatch = 7,    // corrupt
  kBadContent = 8,          // a cell or top entry out of range
  kBufferTooSmall = 9,      // saving: the output buffer is too small
};

const char* cube_io_status_name(CubeIoStatus s);

struct CubeHeader {
  std::uint16_t version;
  std::uint8_t y_bits, cb_bits, cr_bits, packing, label_count;
  std::uint16_t label_mask;
  std::uint32_t payload_bytes;
  std::uint32_t checksum;
};

namespace cube_io_detail {
std::uint32_t fnv1a32(std::uint32_t h, const std::uint8_t* p, std::size_t n);
inline constexpr std::uint32_t kFnvBasis = 2166136261u;
void write_header(const CubeHeader& h, std::uint8_t* out);
// Reads and checks the header against the expected format; sets *payload to the payload start.
CubeIoStatus read_header(const std::uint8_t* buf, std::size_t len, std::uint8_t y_bits,
                         std::uint8_t cb_bits, std::uint8_t cr_bits, std::uint8_t packing,
                         CubeHeader* h);
inline std::uint16_t get_u16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
inline void put_u16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}
}  // namespace cube_io_detail

// Mask of the labels any cell of the cube holds.
template <typename Cube>
std::uint16_t cube_label_mask(const Cube& cube) {
  std::uint16_t m = 0;
  for (std::uint32_t iy = 0; iy < (1u << Cube::kYBits); ++iy)
    for (std::uint32_t icb = 0; icb < (1u << Cube::kCbBits); ++icb)
      for (std::uint32_t icr = 0; icr < (1u << Cube::kCrBits); ++icr)
        m = static_cast<std::uint16_t>(m | (1u << label_index(cube.cell(iy, icb, icr))));
  return m;
}

template <typename Cube>
std::size_t cube_payload_bytes(const Cube& cube) {
  if constexpr (Cube::kPacking == CubePacking::kTwoLevel) {
    return 2u + Cube::FormatType::kTopEntries * 2u +
           static_cast<std::size_t>(cube.detail_blocks_used()) * kTwoLevelBlockBytes;
  } else {
    (void)cube;
    return Cube::kBytes;
  }
}

template <typename Cube>
std::size_t cube_serialized_bytes(const Cube& cube) {
  return kCubeHeaderBytes + cube_payload_bytes(cube);
}

template <typename Cube>
CubeIoStatus save_cube(const Cube& cube, std::uint8_t* out, std::size_t capacity,
                       std::size_t* written) {
  using namespace cube_io_detail;
  const std::size_t payload = cube_payload_bytes(cube);
  if (written != nullptr) *written = 0;
  if (out == nullptr || capacity < kCubeHeaderBytes + payload) return CubeIoStatus::kBufferTooSmall;
  std::uint8_t* p = out + kCubeHeaderBytes;
  if constexpr (Cube::kPacking == CubePacking::kTwoLevel) {
    put_u16(p, static_cast<std::uint16_t>(cube.detail_blocks_used()));
    for (std::uint32_t i = 0; i < Cube::FormatType::kTopEntries; ++i)
      put_u16(p + 2 + 2 * i, cube.top_entries()[i]);
    std::memcpy(p + 2 + 2 * Cube::FormatType::kTopEntries, cube.detail_bytes(),
                static_cast<std::size_t>(cube.detail_blocks_used()) * kTwoLevelBlockBytes);
  } else {
    std::memcpy(p, cube.dense_bytes(), payload);
  }
  CubeHeader h{kCubeFileVersion,
               static_cast<std::uint8_t>(Cube::kYBits),
               static_cast<std::uint8_t>(Cube::kCbBits),
               static_cast<std::uint8_t>(Cube::kCrBits),
               static_cast<std::uint8_t>(Cube::kPacking),
               static_cast<std::uint8_t>(kLabelCount),
               cube_label_mask(cube),
               static_cast<std::uint32_t>(payload),
               0};
  write_header(h, out);
  const std::uint32_t sum = fnv1a32(fnv1a32(kFnvBasis, out, 20), p, payload);
  out[20] = static_cast<std::uint8_t>(sum);
  out[21] = static_cast<std::uint8_t>(sum >> 8);
  out[22] = static_cast<std::uint8_t>(sum >> 16);
  out[23] = static_cast<std::uint8_t>(sum >> 24);
  if (written != nullptr) *written = kCubeHeaderBytes + payload;
  return CubeIoStatus::kOk;
}

template <typename Cube>
CubeIoStatus load_cube(const std::uint8_t* buf, std::size_t len, Cube& cube) {
  using namespace cube_io_detail;
  CubeHeader h{};
  const CubeIoStatus hs = read_header(
      buf, len, static_cast<std::uint8_t>(Cube::kYBits), static_cast<std::uint8_t>(Cube::kCbBits),
      static_cast<std::uint8_t>(Cube::kCrBits), static_cast<std::uint8_t>(Cube::kPacking), &h);
  if (hs != CubeIoStatus::kOk) return hs;
  const std::uint8_t* p = buf + kCubeHeaderBytes;
  std::uint16_t mask = 0;
  std::uint32_t used = 0;
  if constexpr (Cube::kPacking == CubePacking::kTwoLevel) {
    constexpr std::uint32_t top_n = Cube::FormatType::kTopEntries;
    if (h.payload_bytes < 2u + 2u * top_n) return CubeIoStatus::kBadPayloadSize;
    used = get_u16(p);
    if (used > static_cast<std::uint32_t>(Cube::FormatType::kDetailBlocks) ||
        h.payload_bytes != 2u + 2u * top_n + used * kTwoLevelBlockBytes)
      return CubeIoStatus::kBadPayloadSize;
    std::uint32_t referenced = 0;
    for (std::uint32_t i = 0; i < top_n; ++i) {
      const std::uint16_t e = get_u16(p + 2 + 2 * i);
      if (e < kTwoLevelDetailBase) {
        if (!is_valid_label(e)) return CubeIoStatus::kBadContent;
        mask = static_cast<std::uint16_t>(mask | (1u << e));
      } else if (static_cast<std::uint32_t>(e - kTwoLevelDetailBase) >= used) {
        return CubeIoStatus::kBadContent;
      } else {
        ++referenced;
      }
    }
    (void)referenced;
    const std::uint8_t* d = p + 2 + 2 * top_n;
    for (std::uint32_t i = 0; i < used * kTwoLevelBlockBytes; ++i) {
      const std::uint32_t lo = d[i] & 0xfu, hi = d[i] >> 4;
      if (!is_valid_label(lo) || !is_valid_label(hi)) return CubeIoStatus::kBadContent;
      mask = static_cast<std::uint16_t>(mask | (1u << lo) | (1u << hi));
    }
  } else {
    if (h.payload_bytes != Cube::kBytes) return CubeIoStatus::kBadPayloadSize;
    for (std::size_t i = 0; i < Cube::kBytes; ++i) {
      if constexpr (Cube::kPacking == CubePacking::kByte) {
        if (!is_valid_label(p[i])) return CubeIoStatus::kBadContent;
        mask = static_cast<std::uint16_t>(mask | (1u << p[i]));
      } else {
        const std::uint32_t lo = p[i] & 0xfu, hi = p[i] >> 4;
        if (!is_valid_label(lo) || !is_valid_label(hi)) return CubeIoStatus::kBadContent;
        mask = static_cast<std::uint16_t>(mask | (1u << lo) | (1u << hi));
      }
    }
  }
  // A two-level cube's detail blocks may hold labels no longer referenced; only a superset counts.
  if ((mask & h.label_mask) != h.label_mask ||
      (Cube::kPacking != CubePacking::kTwoLevel && mask != h.label_mask))
    return CubeIoStatus::kLabelSetMismatch;
  // Everything checked: now replace the map.
  if constexpr (Cube::kPacking == CubePacking::kTwoLevel) {
    constexpr std::uint32_t top_n = Cube::FormatType::kTopEntries;
    for (std::uint32_t i = 0; i < top_n; ++i) cube.top_entries_mut()[i] = get_u16(p + 2 + 2 * i);
    std::uint8_t* dst = cube.detail_bytes_mut();
    std::memcpy(dst, p + 2 + 2 * top_n, used * kTwoLevelBlockBytes);
    std::memset(
        dst + used * kTwoLevelBlockBytes, 0,
        static_cast<std::size_t>(Cube::FormatType::kDetailBlocks - used) * kTwoLevelBlockBytes);
    cube.set_detail_blocks_used(used);
  } else {
    std::memcpy(cube.dense_bytes_mut(), p, Cube::kBytes);
  }
  return CubeIoStatus::kOk;
}

}  // namespace aibo::vision

#endif
