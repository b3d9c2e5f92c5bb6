#include "firmware/vision/cube_io.h"

namespace aibo::vision {

const char* cube_io_status_name(CubeIoStatus s) {
  switch (s) {
    case CubeIoStatus::kOk:
      return "ok";
    case CubeIoStatus::kTruncated:
      return "truncated";
    case CubeIoStatus::kBadMagic:
      return "not a colour cube (bad magic)";
    case CubeIoStatus::kUnsupportedVersion:
      return "unsupported version";
    case CubeIoStatus::kFormatMismatch:
      return "resolution or packing differ";
    case CubeIoStatus::kLabelSetMismatch:
      return "label set differs";
    case CubeIoStatus::kBadPayloadSize:
      return "payload size wrong for the format";
    case CubeIoStatus::kChecksumMismatch:
      return "checksum mismatch (corrupt)";
    case CubeIoStatus::kBadContent:
      return "cell value out of range";
    case CubeIoStatus::kBufferTooSmall:
      return "output buffer too small";
  }
  return "unknown status";
}

namespace cube_io_detail {

std::uint32_t fnv1a32(std::uint32_t h, const std::uint8_t* p, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 16777619u;
  return h;
}

void write_header(const CubeHeader& h, std::uint8_t* out) {
  out[0] = 'A';
  out[1] = 'C';
  out[2] = 'U';
  out[3] = 'B';
  put_u16(out + 4, h.version);
  out[6] = h.y_bits;
  out[7] = h.cb_bits;
  out[8] = h.cr_bits;
  out[9] = h.packing;
  out[10] = h.label_count;
  put_u16(out + 11, h.label_mask);
  out[13] = 0;
  put_u16(out + 14, 0);
  for (int i = 0; i < 4; ++i) out[16 + i] = static_cast<std::uint8_t>(h.payload_bytes >> (8 * i));
  for (int i = 0; i < 4; ++i) out[20 + i] = static_cast<std::uint8_t>(h.checksum >> (8 * i));
}

CubeIoStatus read_header(const std::uint8_t* buf, std::size_t len, std::uint8_t y_bits,
                         std::uint8_t cb_bits, std::uint8_t cr_bits, std::uint8_t packing,
                         CubeHeader* h) {
  if (buf == nullptr || len < kCubeHeaderBytes) return CubeIoStatus::kTruncated;
  if (buf[0] != 'A' || buf[1] != 'C' || buf[2] != 'U' || buf[3] != 'B')
    return CubeIoStatus::kBadMagic;
  h->version = get_u16(buf + 4);
  if (h->version != kCubeFileVersion) return CubeIoStatus::kUnsupportedVersion;
  h->y_bits = buf[6];
  h->cb_bits = buf[7];
  h->cr_bits = buf[8];
  h->packing = buf[9];
  if (h->y_bits != y_bits || h->cb_bits != cb_bits || h->cr_bits != cr_bits ||
      h->packing != packing)
    return CubeIoStatus::kFormatMismatch;
  h->label_count = buf[10];
  h->label_mask = get_u16(buf + 11);
  if (h->label_count != kLabelCount || (h->label_mask & ~kAllLabels) != 0)
    return CubeIoStatus::kLabelSetMismatch;
  h->payload_bytes = 0;
  h->checksum = 0;
  for (int i = 0; i < 4; ++i) {
    h->payload_bytes |= static_cast<std::uint32_t>(buf[16 + i]) << (8 * i);
    h->checksum |= static_cast<std::uint32_t>(buf[20 + i]) << (8 * i);
  }
  if (h->payload_bytes > len - kCubeHeaderBytes) return CubeIoStatus::kTruncated;
  if (h->payload_bytes != len - kCubeHeaderBytes) return CubeIoStatus::kBadPayloadSize;
  const std::uint32_t sum =
      fnv1a32(fnv1a32(kFnvBasis, buf, 20), buf + kCubeHeaderBytes, h->payload_bytes);
  if (sum != h->checksum) return CubeIoStatus::kChecksumMismatch;
  return CubeIoStatus::kOk;
}

}  // namespace cube_io_detail
}  // namespace aibo::vision
