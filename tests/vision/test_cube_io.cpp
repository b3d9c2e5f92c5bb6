#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "firmware/vision/cube_io.h"
#include "test_support/alloc_guard.h"
#include "test_support/golden.h"

namespace aibo::vision {
using test::Digest;
using test::Golden;
namespace {

template <typename Cube>
void fill_test_map(Cube& c, std::uint32_t salt) {
  c.fill([salt](std::uint32_t iy, std::uint32_t icb, std::uint32_t icr) {
    if (icr * 2 > (1u << Cube::kCrBits) + icb) return Label::kOrange;
    if (((iy * 7 + icb * 3 + icr + salt) % 23u) == 0) return Label::kPink;
    return iy < (1u << Cube::kYBits) / 3 ? Label::kDarkBlue : Label::kGreen;
  });
}

template <typename Cube>
std::vector<std::uint8_t> save(const Cube& c) {
  std::vector<std::uint8_t> buf(cube_serialized_bytes(c));
  std::size_t n = 0;
  EXPECT_EQ(save_cube(c, buf.data(), buf.size(), &n), CubeIoStatus::kOk);
  EXPECT_EQ(n, buf.size());
  return buf;
}

template <typename Cube>
bool same(const Cube& a, const Cube& b) {
  for (std::uint32_t iy = 0; iy < (1u << Cube::kYBits); ++iy)
    for (std::uint32_t icb = 0; icb < (1u << Cube::kCbBits); ++icb)
      for (std::uint32_t icr = 0; icr < (1u << Cube::kCrBits); ++icr)
        if (a.cell(iy, icb, icr) != b.cell(iy, icb, icr)) return false;
  return true;
}

template <typename Cube>
void roundtrip() {
  auto a = std::make_unique<Cube>();
  auto b = std::make_unique<Cube>();
  fill_test_map(*a, 1);
  const auto buf = save(*a);
  CubeIoStatus s;
  AIBO_EXPECT_NO_ALLOC(s = load_cube(buf.data(), buf.size(), *b));
  EXPECT_EQ(s, CubeIoStatus::kOk);
  EXPECT_TRUE(same(*a, *b));
}

TEST(CubeIo, RoundTripsEveryPacking) {
  roundtrip<Cube64Nibble>();
  roundtrip<Cube16Y64Byte>();
  roundtrip<Cube128TwoLevel>();
}

TEST(CubeIo, RefusesBadBuffersAndKeepsThePreviousMap) {
  auto good = std::make_unique<Cube64Nibble>();
  auto other = std::make_unique<Cube64Nibble>();
  fill_test_map(*good, 1);
  fill_test_map(*other, 5);
  auto buf = save(*other);
  auto expect_refused = [&](std::vector<std::uint8_t> b, CubeIoStatus want) {
    auto target = std::make_unique<Cube64Nibble>(*good);
    EXPECT_EQ(load_cube(b.data(), b.size(), *target), want) << cube_io_status_name(want);
    EXPECT_TRUE(same(*target, *good));
  };
  expect_refused(std::vector<std::uint8_t>(buf.begin(), buf.begin() + 10),
                 CubeIoStatus::kTruncated);
  expect_refused(std::vector<std::uint8_t>(buf.begin(), buf.end() - 1), CubeIoStatus::kTruncated);
  auto longer = buf;
  longer.push_back(0);
  expect_refused(longer, CubeIoStatus::kBadPayloadSize);
  auto magic = buf;
  magic[0] = 'X';
  expect_refused(magic, CubeIoStatus::kBadMagic);
  auto version = buf;
  version[4] = 2;
  expect_refused(version, CubeIoStatus::kUnsupportedVersion);
  auto flipped = buf;
  flipped[kCubeHeaderBytes + 1000] ^= 0x01;
  expect_refused(flipped, CubeIoStatus::kChecksumMismatch);
  auto labels = buf;
  labels[10] = 8;
  expect_refused(labels, CubeIoStatus::kLabelSetMismatch);
  // A bad cell with a matching checksum is still refused.
  auto content = buf;
  content[kCubeHeaderBytes + 7] = 0xff;
  const std::uint32_t sum = cube_io_detail::fnv1a32(
      cube_io_detail::fnv1a32(cube_io_detail::kFnvBasis, content.data(), 20),
      content.data() + kCubeHeaderBytes, content.size() - kCubeHeaderBytes);
  for (int i = 0; i < 4; ++i) content[20 + i] = static_cast<std::uint8_t>(sum >> (8 * i));
  expect_refused(content, CubeIoStatus::kBadContent);
  // Another format is refused by name.
  auto cube16 = std::make_unique<Cube16Y64Byte>();
  const auto buf16 = save(*cube16);
  expect_refused(buf16, CubeIoStatus::kFormatMismatch);
  EXPECT_EQ(load_cube(nullptr, 0, *other), CubeIoStatus::kTruncated);
  std::uint8_t tiny[8];
  EXPECT_EQ(save_cube(*good, tiny, sizeof tiny, nullptr), CubeIoStatus::kBufferTooSmall);
}

TEST(CubeIo, EveryTruncationIsRefused) {
  auto c = std::make_unique<Cube128TwoLevel>();
  fill_test_map(*c, 3);
  const auto buf = save(*c);
  auto target = std::make_unique<Cube128TwoLevel>();
  for (std::size_t n = 0; n < buf.size(); n += 97)
    ASSERT_NE(load_cube(buf.data(), n, *target), CubeIoStatus::kOk) << n;
  EXPECT_EQ(target->lookup(0, 0, 0), Label::kUnknown);
}

TEST(CubeIo, SerialisedBytesAreTheSameOnEveryTarget) {
  Golden g("vision_cube_io");
  auto c = std::make_unique<Cube128TwoLevel>();
  fill_test_map(*c, 2);
  const auto buf = save(*c);
  EXPECT_TRUE(g.blocks("two_level_128", buf.data(), buf.size(), 16384));
  auto d = std::make_unique<Cube64Nibble>();
  fill_test_map(*d, 2);
  const auto buf2 = save(*d);
  EXPECT_TRUE(g.blocks("nibble_64", buf2.data(), buf2.size(), 16384));
}

}  // namespace
}  // namespace aibo::vision
