#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>

#include "test_support/digest.h"
#include "test_support/golden.h"

namespace aibo::test {
namespace {

TEST(Digest, MatchesPublishedFnv1a64Vectors) {
  EXPECT_EQ(Digest().value(), 0xcbf29ce484222325ull);
  EXPECT_EQ(Digest().add_bytes("a", 1).value(), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(Digest().add_bytes("foobar", 6).value(), 0x85944171f73967e8ull);
}

TEST(Digest, SerialisesLittleEndianWhateverTheHostOrder) {
  const std::uint8_t le[4] = {0x04, 0x03, 0x02, 0x01};
  EXPECT_EQ(Digest().add_u32(0x01020304u).value(), Digest().add_bytes(le, 4).value());
  const std::uint8_t le16[2] = {0xcd, 0xab};
  EXPECT_EQ(Digest().add_i16(static_cast<std::int16_t>(0xabcd)).value(),
            Digest().add_bytes(le16, 2).value());
  // The in-memory bytes of a uint32 differ between the targets; the digest must not.
  std::uint32_t v = 0x01020304u;
  std::uint8_t mem[4];
  std::memcpy(mem, &v, 4);
  const bool little = mem[0] == 0x04;
  EXPECT_EQ(Digest().add_bytes(mem, 4).value() == Digest().add_u32(v).value(), little);
}

TEST(Digest, WidthIsPartOfTheValue) {
  EXPECT_NE(Digest().add_u16(1).value(), Digest().add_u32(1).value());
  EXPECT_NE(Digest().add_string("ab").add_string("c").value(),
            Digest().add_string("a").add_string("bc").value());
  EXPECT_EQ(Digest().add_int(static_cast<std::int16_t>(-2)).value(),
            Digest().add_u16(0xfffe).value());
}

TEST(Digest, HexIsSixteenLowerCaseDigits) {
  EXPECT_EQ(hex64(0x0123456789abcdefull), "0123456789abcdef");
  EXPECT_EQ(hex64(0), "0000000000000000");
}

// The same arithmetic on every target gives the same committed digest (checks the whole chain:
// integer arithmetic, serialisation, golden file reading).
TEST(Digest, CommittedGoldenHoldsOnThisTarget) {
  Golden golden("backbone");
  std::uint32_t x = 2463534242u;
  Digest d;
  std::int64_t wide[8];
  for (int i = 0; i < 1000; ++i) {
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    d.add_u32(x).add_i16(static_cast<std::int16_t>(x >> 7));
    if (i < 8) wide[i] = static_cast<std::int64_t>(x) * -3;
  }
  EXPECT_TRUE(golden.digest("xorshift32_1000", d));
  EXPECT_TRUE(golden.int_values("xorshift32_first8_times_minus3", wide, 8));
}

}  // namespace
}  // namespace aibo::test
