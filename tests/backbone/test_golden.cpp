#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "test_support/golden.h"

namespace aibo::test {
namespace {

// tests/golden/backbone_selftest.golden is hand-written; these tests check the mismatch report.
class GoldenSelfTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (updating_goldens()) GTEST_SKIP() << "self-test of the comparison, not a recording";
  }
};

TEST_F(GoldenSelfTest, MatchingValuesPass) {
  Golden g("backbone_selftest");
  EXPECT_TRUE(g.values("five", {1, 2, 3, 4, 5}));
  EXPECT_TRUE(g.digest("empty", Digest()));
}

TEST_F(GoldenSelfTest, MismatchListsIndicesInHex) {
  Golden g("backbone_selftest");
  const auto r = g.values("five", {1, 2, 4, 4, -1});
  ASSERT_FALSE(r);
  const std::string msg = r.message();
  EXPECT_NE(msg.find("[2] expected 0x3 (3), got 0x4 (4)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("[4] expected 0x5 (5), got -0x1 (-1)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("2 of 5 differ"), std::string::npos) << msg;
}

TEST_F(GoldenSelfTest, BlockMismatchNamesTheBlock) {
  Golden g("backbone_selftest");
  std::vector<unsigned char> bytes(64, 0);
  EXPECT_TRUE(g.blocks("zeros64_by16", bytes.data(), bytes.size(), 16));
  bytes[40] = 1;
  const auto r = g.blocks("zeros64_by16", bytes.data(), bytes.size(), 16);
  ASSERT_FALSE(r);
  EXPECT_NE(std::string(r.message()).find("block 2 (bytes 32..)"), std::string::npos) << r.message();
}

TEST_F(GoldenSelfTest, MissingKeyAndWrongShapeAreReported) {
  Golden g("backbone_selftest");
  const auto missing = g.digest("no_such_key", Digest());
  ASSERT_FALSE(missing);
  EXPECT_NE(std::string(missing.message()).find("tools/update-goldens"), std::string::npos);
  const auto shape = g.values("five", {1, 2, 3});
  ASSERT_FALSE(shape);
  EXPECT_NE(std::string(shape.message()).find("shape differs"), std::string::npos);
}

}  // namespace
}  // namespace aibo::test
