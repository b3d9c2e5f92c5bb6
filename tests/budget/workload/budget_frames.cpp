#include "budget_frames.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "hal/openr_image_layout.h"

namespace aibo::budget_test {
namespace {

std::vector<std::uint8_t> read_file(const std::string& path) {
  std::vector<std::uint8_t> data;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return data;
  std::uint8_t buf[65536];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) data.insert(data.end(), buf, buf + n);
  std::fclose(f);
  return data;
}

struct Colour {
  int y, cb, cr;
  std::uint8_t label;
};

// ERS-7 colour means (ers7-target.md); "red" stands for the orange objects of the lab frames.
constexpr Colour kColours[] = {
    {53, 123, 100, 2},   // field green
    {142, 57, 162, 3},   // yellow
    {47, 113, 178, 4},   // red/orange
    {113, 118, 201, 5},  // pink
    {78, 151, 92, 6},    // beacon blue
    {150, 104, 141, 1},  // white: unsaturated
};

std::uint8_t clamp_byte(int v) { return static_cast<std::uint8_t>(v < 0 ? 0 : (v > 255 ? 255 : v)); }

}  // namespace

std::vector<std::uint8_t> load_tmap(const std::string& path) {
  const std::vector<std::uint8_t> data = read_file(path);
  // Three text lines, then the table.
  std::size_t pos = 0;
  for (int lines = 0; lines < 3; ++lines) {
    while (pos < data.size() && data[pos] != '\n') ++pos;
    if (pos == data.size()) return {};
    ++pos;
  }
  if (data.size() < 5 || std::memcmp(data.data(), "TMAP", 4) != 0 ||
      data.size() - pos < 65536u) {
    return {};
  }
  return std::vector<std::uint8_t>(data.begin() + static_cast<long>(pos),
                                   data.begin() + static_cast<long>(pos) + 65536);
}

std::vector<std::uint8_t> synthetic_table() {
  std::vector<std::uint8_t> t(65536, 0);
  for (int yb = 0; yb < 16; ++yb) {
    for (int ub = 0; ub < 64; ++ub) {
      for (int vb = 0; vb < 64; ++vb) {
        const int y = yb * 16 + 8, cb = ub * 4 + 2, cr = vb * 4 + 2;
        for (const Colour& c : kColours) {
          if (std::abs(y - c.y) <= 24 && std::abs(cb - c.cb) <= 14 && std::abs(cr - c.cr) <= 14) {
            t[static_cast<std::size_t>((yb << 12) | (ub << 6) | vb)] = c.label;
            break;
          }
        }
      }
    }
  }
  return t;
}

std::vector<PlanarFrame> load_raw_frames(const std::string& path) {
  const std::vector<std::uint8_t> data = read_file(path);
  std::vector<PlanarFrame> frames;
  const std::size_t frame_bytes = 3u * kPlaneBytes;
  if (data.empty() || data.size() % frame_bytes != 0) return frames;
  for (std::size_t off = 0; off < data.size(); off += frame_bytes) {
    PlanarFrame f;
    const auto* p = data.data() + off;
    f.y.assign(p, p + kPlaneBytes);
    f.cb.assign(p + kPlaneBytes, p + 2 * kPlaneBytes);
    f.cr.assign(p + 2 * kPlaneBytes, p + 3 * kPlaneBytes);
    frames.push_back(std::move(f));
  }
  return frames;
}

PlanarFrame synthetic_frame(int index) {
  PlanarFrame f;
  f.y.resize(kPlaneBytes);
  f.cb.resize(kPlaneBytes);
  f.cr.resize(kPlaneBytes);
  std::uint32_t rng = 12345u + static_cast<std::uint32_t>(index) * 7919u;
  const int ball_x = 50 + 12 * index, ball_y = 95, ball_r = 16;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const Colour* c = &kColours[0];                              // carpet
      if (y < 28) c = &kColours[5];                                // white wall
      if (y >= 10 && y < 40 && x >= 140 && x < 170) c = &kColours[4];  // blue pyramid
      if (y >= 50 && y < 80 && x >= 20 + index * 4 && x < 50 + index * 4 &&
          (x - 20 - index * 4) <= (y - 50)) {
        c = &kColours[2];  // orange pyramid (a triangle)
      }
      const int d = (x + 2 * y + index * 3) % 70;
      if (y > 40 && d < 3) c = &kColours[3];  // pink tape lines
      const int dx = x - ball_x, dy = y - ball_y;
      if (dx * dx + dy * dy <= ball_r * ball_r) c = &kColours[3];  // pink ball
      // Sensor noise of a few levels per channel (the median patch std is 1-4).
      rng = rng * 1664525u + 1013904223u;
      const int ny = static_cast<int>((rng >> 24) & 7u) - 3;
      const int nu = static_cast<int>((rng >> 16) & 7u) - 3;
      const int nv = static_cast<int>((rng >> 8) & 7u) - 3;
      const std::size_t i = static_cast<std::size_t>(y * kWidth + x);
      f.y[i] = clamp_byte(c->y + ny);
      f.cb[i] = clamp_byte(c->cb + nu);
      f.cr[i] = clamp_byte(c->cr + nv);
    }
  }
  return f;
}

std::vector<std::uint8_t> to_openr(const PlanarFrame& f) {
  namespace openr = aibo::hal::openr;
  static_assert(openr::kWidth == kWidth && openr::kHeight == kHeight, "H layer size");
  std::vector<std::uint8_t> buf(static_cast<std::size_t>(openr::kFrameBytes), 128);
  for (int y = 0; y < kHeight; ++y) {
    std::uint8_t* row = buf.data() + y * openr::kRowStride;
    std::memcpy(row + openr::kYOffset, f.y.data() + y * kWidth, kWidth);
    std::memcpy(row + openr::kCrOffset, f.cr.data() + y * kWidth, kWidth);
    std::memcpy(row + openr::kCbOffset, f.cb.data() + y * kWidth, kWidth);
  }
  return buf;
}

}  // namespace aibo::budget_test
