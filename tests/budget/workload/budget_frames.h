// Frames and colour tables for the budget workloads, tests and benchmarks (test code).
//
// Frames are planar Y, Cb, Cr, 208 x 160 each. Real ones come from the five Tekkotsu ERS-7
// frames in ../shared/data/real/tekkotsu_ers7/images, converted on the host by
// `aibo_budget png2yuv` (PNG R = Y, G = Cb, B = Cr) into a raw file of concatenated frames;
// without that folder a deterministic synthetic lab scene stands in. The table is CMVision's
// TMAP 16x64x64 (7general.tm) or a synthetic one with the same classes.
#ifndef AIBO_TESTS_BUDGET_FRAMES_H
#define AIBO_TESTS_BUDGET_FRAMES_H

#include <cstdint>
#include <string>
#include <vector>

namespace aibo::budget_test {

inline constexpr int kWidth = 208;
inline constexpr int kHeight = 160;
inline constexpr int kPlaneBytes = kWidth * kHeight;

struct PlanarFrame {
  std::vector<std::uint8_t> y, cb, cr;  // kPlaneBytes each
};

// Reads a TMAP file (text header "TMAP\nYUV'8\n16 64 64\n", then 65,536 bytes [Y>>4][Cb>>2][Cr>>2]).
// Returns an empty vector when the file is missing or malformed.
std::vector<std::uint8_t> load_tmap(const std::string& path);
// A table with 7general.tm's classes (0 unclassified, 2 green, 3 yellow, 4 orange, 5 pink,
// 6 blue, 1 unsaturated) drawn as boxes around the ERS-7 colour means of ers7-target.md.
std::vector<std::uint8_t> synthetic_table();

// Reads concatenated planar frames; empty when missing or not a whole number of frames.
std::vector<PlanarFrame> load_raw_frames(const std::string& path);
// A lab-like scene (green carpet, pink ball, orange and blue blobs, pink tape lines, sensor
// noise); `index` moves the objects so frames differ.
PlanarFrame synthetic_frame(int index);

// The OPEN-R H-layer buffer (row stride 6 * 208: Y, Cr, Cb, then 3 high-frequency bands).
std::vector<std::uint8_t> to_openr(const PlanarFrame& f);

}  // namespace aibo::budget_test

#endif
