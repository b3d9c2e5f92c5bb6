#include <gtest/gtest.h>

#include <memory>

#include "firmware/vision/colour_cube.h"
#include "test_support/alloc_guard.h"
#include "test_support/golden.h"

namespace aibo::vision {
using test::Digest;
using test::Golden;
namespace {

// A map with both large uniform volumes and fine detail, defined on 8-bit code values.
Label pattern(std::uint32_t y, std::uint32_t cb, std::uint32_t cr) {
  if (cr > 180 && cb < 140) return Label::kOrange;
  if (y < 40) return Label::kDarkBlue;
  if (((y ^ cb ^ cr) & 0x38u) == 0x38u && y > 200) return label_from_index((y + cb) % 9u);
  if (cb > 150) return Label::kBlue;
  return Label::kGreen;
}

template <typename Cube>
void fill_pattern(Cube& c) {
  ASSERT_EQ(c.fill([](std::uint32_t iy, std::uint32_t icb, std::uint32_t icr) {
    return pattern(cell_first_value(iy, Cube::kYBits), cell_first_value(icb, Cube::kCbBits),
                   cell_first_value(icr, Cube::kCrBits));
  }),
            CubeStatus::kOk);
}

template <typename Cube>
void expect_lookups_follow_cells() {
  auto c = std::make_unique<Cube>();
  fill_pattern(*c);
  for (std::uint32_t y = 0; y < 256; y += 3)
    for (std::uint32_t cb = 0; cb < 256; cb += 5)
      for (std::uint32_t cr = 0; cr < 256; cr += 7) {
        const Label want = pattern(cell_first_value(cell_of(y, Cube::kYBits), Cube::kYBits),
                                   cell_first_value(cell_of(cb, Cube::kCbBits), Cube::kCbBits),
                                   cell_first_value(cell_of(cr, Cube::kCrBits), Cube::kCrBits));
        ASSERT_EQ(c->lookup(static_cast<std::uint8_t>(y), static_cast<std::uint8_t>(cb),
                            static_cast<std::uint8_t>(cr)),
                  want)
            << y << "," << cb << "," << cr;
      }
}

TEST(ColourCube, SizesAreTheDocumentedOnes) {
  EXPECT_EQ(Cube128Byte::kBytes, 2097152u);
  EXPECT_EQ(Cube64Byte::kBytes, 262144u);
  EXPECT_EQ(Cube64Nibble::kBytes, 131072u);
  EXPECT_EQ(Cube16Y64Byte::kBytes, 65536u);
  EXPECT_EQ(Cube128TwoLevel::kBytes, 65536u + 3072u * 32u);
  EXPECT_EQ(DefaultCube::kBytes, 131072u);
  EXPECT_LE(sizeof(DefaultCube), 131072u + 64u);
}

TEST(ColourCube, EveryFormatLooksUpItsCells) {
  expect_lookups_follow_cells<Cube64Byte>();
  expect_lookups_follow_cells<Cube64Nibble>();
  expect_lookups_follow_cells<Cube32Y64Nibble>();
  expect_lookups_follow_cells<Cube16Y64Byte>();
  expect_lookups_follow_cells<Cube16Y64Nibble>();
  expect_lookups_follow_cells<ColourCube<CubeFormat<6, 6, 6, CubePacking::kTwoLevel, 4096>>>();
  expect_lookups_follow_cells<Cube128TwoLevel>();
}

TEST(ColourCube, NewCubeIsAllUnknownAndFillCleansBadLabels) {
  auto c = std::make_unique<Cube64Nibble>();
  EXPECT_EQ(c->lookup(10, 20, 30), Label::kUnknown);
  c->fill([](std::uint32_t, std::uint32_t, std::uint32_t) { return static_cast<Label>(200); });
  EXPECT_EQ(c->lookup(10, 20, 30), Label::kUnknown);
}

TEST(ColourCube, TwoLevelRefusesAMapItCannotHoldAndStaysUnchanged) {
  using Small = ColourCube<CubeFormat<6, 6, 6, CubePacking::kTwoLevel, 8>>;
  auto c = std::make_unique<Small>();
  ASSERT_EQ(c->fill([](std::uint32_t iy, std::uint32_t, std::uint32_t) {
    return iy < 32 ? Label::kGreen : Label::kWhite;
  }),
            CubeStatus::kOk);
  EXPECT_EQ(c->detail_blocks_used(), 0u);
  // A checkerboard needs a detail block everywhere.
  EXPECT_EQ(c->fill([](std::uint32_t iy, std::uint32_t icb, std::uint32_t icr) {
    return ((iy + icb + icr) & 1u) ? Label::kPink : Label::kBlue;
  }),
            CubeStatus::kCapacityExceeded);
  EXPECT_EQ(c->lookup(0, 0, 0), Label::kGreen);
  EXPECT_EQ(c->lookup(255, 0, 0), Label::kWhite);
  // Exactly at capacity is fine.
  EXPECT_EQ(c->fill([](std::uint32_t iy, std::uint32_t icb, std::uint32_t icr) {
    return (iy < 4 && icb < 4 && icr < 32 && ((icr + iy) & 1u)) ? Label::kPink : Label::kBlue;
  }),
            CubeStatus::kOk);
  EXPECT_EQ(c->detail_blocks_used(), 8u);
  EXPECT_EQ(c->cell(0, 0, 1), Label::kPink);
  EXPECT_EQ(c->cell(0, 0, 0), Label::kBlue);
}

TEST(ColourCube, LookupDoesNotAllocate) {
  auto c = std::make_unique<Cube128TwoLevel>();
  fill_pattern(*c);
  std::uint32_t acc = 0;
  AIBO_EXPECT_NO_ALLOC(for (int i = 0; i < 1000; ++i) acc += label_index(
                           c->lookup(static_cast<std::uint8_t>(i), static_cast<std::uint8_t>(i * 3),
                                     static_cast<std::uint8_t>(i * 7))));
  EXPECT_GT(acc, 0u);
}

}  // namespace
}  // namespace aibo::vision
