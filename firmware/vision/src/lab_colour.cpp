#include "firmware/vision/lab_colour.h"

namespace aibo::vision {

namespace {
#include "vision_tables.inc"

// Rounds x / 2^s to nearest, halves away from zero, without shifting a negative value.
constexpr std::int32_t round_shift(std::int32_t x, int s) {
  const std::int32_t half = static_cast<std::int32_t>(1) << (s - 1);
  return x >= 0 ? (x + half) >> s : -((-x + half) >> s);
}

// BT.601 full-range chroma coefficients, Q16.
constexpr std::int32_t kCrToR = 91881;   // 1.402
constexpr std::int32_t kCbToG = 22553;   // 0.344136
constexpr std::int32_t kCrToG = 46802;   // 0.714136
constexpr std::int32_t kCbToB = 116130;  // 1.772

struct ChromaTables {
  std::int16_t cr_r[256], cb_g[256], cr_g[256], cb_b[256];
};
constexpr ChromaTables make_chroma_tables() {
  ChromaTables t{};
  for (int i = 0; i < 256; ++i) {
    const std::int32_t c = i - 128;
    t.cr_r[i] = static_cast<std::int16_t>(round_shift(kCrToR * c, 16));
    t.cb_b[i] = static_cast<std::int16_t>(round_shift(kCbToB * c, 16));
    // G's two chroma terms are kept in Q8 so their sum is rounded once.
    t.cb_g[i] = static_cast<std::int16_t>(round_shift(kCbToG * c, 8));
    t.cr_g[i] = static_cast<std::int16_t>(round_shift(kCrToG * c, 8));
  }
  return t;
}
constexpr ChromaTables kChroma = make_chroma_tables();

// sRGB (linear) -> XYZ / white(D65), Q14; each row sums to 16384.
constexpr std::int32_t kXyzQ14[3][3] = {
    {7110, 6164, 3110}, {3484, 11717, 1183}, {291, 1794, 14299}};

constexpr std::uint8_t clamp_u8(std::int32_t v) {
  return static_cast<std::uint8_t>(v < 0 ? 0 : v > 255 ? 255 : v);
}

// f(t) for t in Q16 (0..65536), Q16 result, linear interpolation between table entries.
std::int32_t lab_f(std::int32_t t_q16) {
  const std::int32_t i = t_q16 >> 6;
  if (i >= 1024) return kLabFQ16[1024];
  const std::int32_t frac = t_q16 & 63;
  return kLabFQ16[i] + ((kLabFQ16[i + 1] - kLabFQ16[i]) * frac + 32) / 64;
}
}  // namespace

Rgb8 ycbcr_to_rgb(std::uint8_t y, std::uint8_t cb, std::uint8_t cr) {
  const std::int32_t yy = y;
  const std::int32_t g_chroma = round_shift(kChroma.cb_g[cb] + kChroma.cr_g[cr], 8);
  return Rgb8{clamp_u8(yy + kChroma.cr_r[cr]), clamp_u8(yy - g_chroma),
              clamp_u8(yy + kChroma.cb_b[cb])};
}

LabQ4 rgb_to_lab(Rgb8 rgb) {
  const std::int32_t lin[3] = {static_cast<std::int32_t>(kSrgbToLinearQ16[rgb.r]),
                               static_cast<std::int32_t>(kSrgbToLinearQ16[rgb.g]),
                               static_cast<std::int32_t>(kSrgbToLinearQ16[rgb.b])};
  std::int32_t f[3];
  for (int k = 0; k < 3; ++k) {
    // <= 65536 * 16384 = 2^30: fits.
    const std::int32_t t =
        (kXyzQ14[k][0] * lin[0] + kXyzQ14[k][1] * lin[1] + kXyzQ14[k][2] * lin[2] + 8192) >> 14;
    f[k] = lab_f(t);
  }
  // Q16 -> Q4: divide by 2^12 with rounding.
  const std::int32_t l = round_shift(116 * f[1] - 16 * 65536, 12);
  const std::int32_t a = round_shift(500 * (f[0] - f[1]), 12);
  const std::int32_t b = round_shift(200 * (f[1] - f[2]), 12);
  return LabQ4{static_cast<std::int16_t>(l), static_cast<std::int16_t>(a),
               static_cast<std::int16_t>(b)};
}

LabQ4 ycbcr_to_lab(std::uint8_t y, std::uint8_t cb, std::uint8_t cr) {
  return rgb_to_lab(ycbcr_to_rgb(y, cb, cr));
}

const std::uint32_t* srgb_to_linear_q16_table() { return kSrgbToLinearQ16; }
const std::int32_t* lab_f_q16_table() { return kLabFQ16; }

}  // namespace aibo::vision
