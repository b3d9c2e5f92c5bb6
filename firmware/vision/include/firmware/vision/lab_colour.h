// Fixed-point, table-driven conversion of camera YCbCr to CIE LAB (paper III-A: the colour map is
// labelled and generalised in LAB, then carried back to the YCbCr cube).
//
// Steps: YCbCr (ITU-R BT.601 full range, as JPEG/JFIF; an assumption for the ERS-7 camera) -> 8-bit
// sRGB by four 256-entry chroma tables (Q16 coefficients, rounded, clamped to 0..255) -> linear
// light by a 256-entry sRGB decoding table (Q16) -> XYZ relative to the D65 white by a Q14 matrix
// whose rows sum to exactly 1.0 (so white maps to t = 1) -> f(t) by a 1025-entry Q16 table with
// linear interpolation -> L = 116 f(Y) - 16, a = 500 (f(X) - f(Y)), b = 200 (f(Y) - f(Z)).
// Output in Q4 (1/16 of a LAB unit): L 0..1600, a and b about -1400..1600.
// Error against a double-precision reference of the same formulas (RGB not rounded): stated and
// checked in tests/vision/test_lab_colour.cpp (max |dL|, |da|, |db| below 1.0 LAB unit over every
// YCbCr code; the 8-bit RGB rounding dominates). Memory: 7.2 KB of constant tables. No overflow:
// every intermediate is bounded by 2^28.
#ifndef AIBO_FIRMWARE_VISION_LAB_COLOUR_H
#define AIBO_FIRMWARE_VISION_LAB_COLOUR_H

#include <cstdint>

namespace aibo::vision {

struct LabQ4 {
  std::int16_t l_q4;  // lightness, 1/16 units, 0..1600
  std::int16_t a_q4;  // green(-) .. red(+), 1/16 units
  std::int16_t b_q4;  // blue(-) .. yellow(+), 1/16 units
};

struct Rgb8 {
  std::uint8_t r, g, b;
};

// 8-bit sRGB of a YCbCr pixel (BT.601 full range, rounded, clamped).
Rgb8 ycbcr_to_rgb(std::uint8_t y, std::uint8_t cb, std::uint8_t cr);
LabQ4 ycbcr_to_lab(std::uint8_t y, std::uint8_t cb, std::uint8_t cr);
LabQ4 rgb_to_lab(Rgb8 rgb);

// The tables themselves, exposed so the tests can check every entry against <cmath>.
const std::uint32_t* srgb_to_linear_q16_table();  // 256 entries
const std::int32_t* lab_f_q16_table();            // 1025 entries, t = i/1024

}  // namespace aibo::vision

#endif
