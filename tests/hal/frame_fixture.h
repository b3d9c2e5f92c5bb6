// Test frames in the OPEN-R H-layer layout, built independently of FrameView (by byte offset).
#ifndef AIBO_TESTS_HAL_FRAME_FIXTURE_H
#define AIBO_TESTS_HAL_FRAME_FIXTURE_H

#include <cstdint>
#include <vector>

#include "hal/openr_image_layout.h"

namespace aibo::hal::test {

namespace L = aibo::hal::openr;

// Distinct, position-dependent values per band so a band mix-up or an off-by-one shows.
inline std::uint8_t gen_y(int x, int y) { return static_cast<std::uint8_t>(x * 3 + y * 7 + 11); }
inline std::uint8_t gen_cr(int x, int y) { return static_cast<std::uint8_t>((x * 5) ^ (y * 3)); }
inline std::uint8_t gen_cb(int x, int y) { return static_cast<std::uint8_t>(200 - x + 2 * y); }

inline void set_band(std::vector<std::uint8_t>& f, int band_offset, int x, int y, std::uint8_t v) {
  f[static_cast<std::size_t>(y) * L::kRowStride + static_cast<std::size_t>(band_offset + x)] = v;
}

inline void write_tag(std::vector<std::uint8_t>& f, std::uint16_t counter,
                      const std::uint8_t (&cdt)[8]) {
  std::uint8_t* tag = f.data() + static_cast<std::size_t>(L::kTagRow) * L::kRowStride;
  tag[L::kFrameCounterByte] = static_cast<std::uint8_t>(counter & 0xff);
  tag[L::kFrameCounterByte + 1] = static_cast<std::uint8_t>(counter >> 8);
  for (int i = 0; i < 8; ++i) tag[L::kCdtFrequencyByte + i] = cdt[i];
}

inline std::vector<std::uint8_t> generated_frame(std::uint16_t counter = 0x1234) {
  std::vector<std::uint8_t> f(L::kFrameBytes, 0);
  for (int y = 0; y < L::kHeight; ++y) {
    for (int x = 0; x < L::kWidth; ++x) {
      set_band(f, L::kYOffset, x, y, gen_y(x, y));
      set_band(f, L::kCrOffset, x, y, gen_cr(x, y));
      set_band(f, L::kCbOffset, x, y, gen_cb(x, y));
      for (int b = 3; b < 6; ++b) set_band(f, b * L::kWidth, x, y, L::kHighFreqBias);
    }
  }
  const std::uint8_t cdt[8] = {1, 2, 3, 4, 250, 251, 252, 253};
  write_tag(f, counter, cdt);
  return f;
}

// A uniform frame: every pixel of every band given.
inline std::vector<std::uint8_t> uniform_frame(std::uint8_t y, std::uint8_t cb, std::uint8_t cr) {
  std::vector<std::uint8_t> f(L::kFrameBytes, L::kHighFreqBias);
  for (int r = 0; r < L::kHeight; ++r) {
    for (int x = 0; x < L::kWidth; ++x) {
      set_band(f, L::kYOffset, x, r, y);
      set_band(f, L::kCbOffset, x, r, cb);
      set_band(f, L::kCrOffset, x, r, cr);
    }
  }
  return f;
}

}  // namespace aibo::hal::test

#endif
