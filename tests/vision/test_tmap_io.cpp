#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "firmware/vision/tmap_io.h"
#include "test_support/alloc_guard.h"
#include "test_support/golden.h"
#include "vision_host/vision_host.h"

namespace aibo::vision {
using test::Digest;
using test::Golden;
namespace {

const char kCol[] =
    "0 (128 128 128) \"unclassified\" 8 1.00\n"
    "1 (167 152 116) \"unsaturated\" 8 0.75\n"
    "2 (108 191 73) \"green\" 8 0.75\n"
    "3 (188 166 13) \"yellow\" 8 0.75\n"
    "4 (235 127 52) \"orange\" 8 0.75\n"
    "5 (235 99 163) \"pink\" 8 0.75\n"
    "6 (120 158 208) \"blue\" 8 0.75\n";

const TmapClassMapping kMapping[] = {{"green", Label::kGreen},   {"yellow", Label::kYellow},
                                     {"orange", Label::kOrange}, {"pink", Label::kPink},
                                     {"blue", Label::kBlue},     {"unsaturated", Label::kWhite}};

std::vector<std::uint8_t> make_tm(const std::string& header, std::size_t cells) {
  std::vector<std::uint8_t> b(header.begin(), header.end());
  for (std::size_t i = 0; i < cells; ++i) b.push_back(static_cast<std::uint8_t>((i / 4096) % 7));
  return b;
}

TEST(Tmap, ParsesColFiles) {
  TmapClasses c;
  ASSERT_EQ(parse_col(kCol, sizeof kCol - 1, c), TmapStatus::kOk);
  EXPECT_EQ(c.count, 7);
  EXPECT_STREQ(c.classes[4].name, "orange");
  EXPECT_EQ(c.classes[6].b, 208);
  EXPECT_EQ(parse_col("0 (1 2) \"x\"\n", 12, c), TmapStatus::kBadColFile);
  EXPECT_EQ(parse_col("0 (1 2 3) \"x\"\n0 (1 2 3) \"y\"\n", 26, c), TmapStatus::kBadColFile);
  EXPECT_EQ(parse_col("99 (1 2 3) \"x\"\n", 15, c), TmapStatus::kBadColFile);
  EXPECT_EQ(parse_col("0 (1 2 300) \"x\"\n", 16, c), TmapStatus::kBadColFile);
  EXPECT_EQ(parse_col("0 (1 2 3) \"unterminated\n", 24, c), TmapStatus::kBadColFile);
  EXPECT_EQ(parse_col("", 0, c), TmapStatus::kBadColFile);
}

TEST(Tmap, RefusesMalformedTables) {
  TmapView v;
  const std::string h = "TMAP\nYUV'8\n16 64 64\n";
  auto good = make_tm(h, 65536);
  EXPECT_EQ(parse_tmap(good.data(), good.size(), v), TmapStatus::kOk);
  EXPECT_EQ(v.ny, 16);
  EXPECT_EQ(v.y_shift, 4);
  EXPECT_EQ(v.u_shift, 2);
  auto t = make_tm(h, 65535);
  EXPECT_EQ(parse_tmap(t.data(), t.size(), v), TmapStatus::kTruncated);
  t = make_tm(h, 65537);
  EXPECT_EQ(parse_tmap(t.data(), t.size(), v), TmapStatus::kTrailingBytes);
  t = make_tm("TMAQ\nYUV'8\n16 64 64\n", 65536);
  EXPECT_EQ(parse_tmap(t.data(), t.size(), v), TmapStatus::kBadMagic);
  t = make_tm("TMAP\nYUV8\n16 64 64\n", 65536);
  EXPECT_EQ(parse_tmap(t.data(), t.size(), v), TmapStatus::kUnsupportedColourSpace);
  t = make_tm("TMAP\nYUV'8\n16 60 64\n", 61440);
  EXPECT_EQ(parse_tmap(t.data(), t.size(), v), TmapStatus::kBadDimensions);
  t = make_tm("TMAP\nYUV'8\n16 64\n", 1024);
  EXPECT_EQ(parse_tmap(t.data(), t.size(), v), TmapStatus::kBadDimensions);
  t = make_tm("TMAP\nYUV'8\n16 64 999999999999\n", 16);
  EXPECT_EQ(parse_tmap(t.data(), t.size(), v), TmapStatus::kBadDimensions);
  EXPECT_EQ(parse_tmap(good.data(), 3, v), TmapStatus::kBadMagic);
  EXPECT_EQ(parse_tmap(nullptr, 0, v), TmapStatus::kBadMagic);
  // A class the .col does not declare.
  TmapClasses c;
  ASSERT_EQ(parse_col(kCol, sizeof kCol - 1, c), TmapStatus::kOk);
  auto undeclared = good;
  undeclared[20 + 500] = 9;
  ASSERT_EQ(parse_tmap(undeclared.data(), undeclared.size(), v), TmapStatus::kOk);
  auto cube = std::make_unique<Cube64Nibble>();
  EXPECT_EQ(import_tmap(v, c, kMapping, 6, *cube), TmapStatus::kUndeclaredClass);
  EXPECT_EQ(cube->lookup(0, 0, 0), Label::kUnknown);
  const TmapClassMapping bad_map[] = {{"purple", Label::kPink}};
  ASSERT_EQ(parse_tmap(good.data(), good.size(), v), TmapStatus::kOk);
  EXPECT_EQ(import_tmap(v, c, bad_map, 1, *cube), TmapStatus::kBadMapping);
}

TEST(Tmap, ImportSamplesTheTableAndExportRoundTrips) {
  TmapClasses c;
  ASSERT_EQ(parse_col(kCol, sizeof kCol - 1, c), TmapStatus::kOk);
  auto tm = make_tm("TMAP\nYUV'8\n16 64 64\n", 65536);
  // Make one cell distinctive: Y 5*16.., U 10*4.., V 20*4.. is orange.
  tm[20 + (5 * 64 + 10) * 64 + 20] = 4;
  TmapView v;
  ASSERT_EQ(parse_tmap(tm.data(), tm.size(), v), TmapStatus::kOk);
  auto cube = std::make_unique<Cube16Y64Byte>();
  TmapStatus s;
  AIBO_EXPECT_NO_ALLOC(s = import_tmap(v, c, kMapping, 6, *cube));
  ASSERT_EQ(s, TmapStatus::kOk);
  EXPECT_EQ(cube->lookup(5 * 16 + 3, 10 * 4 + 1, 20 * 4 + 2), Label::kOrange);
  // Cb is U (the middle index), Cr is V: swapping them must land elsewhere.
  EXPECT_NE(cube->lookup(5 * 16 + 3, 20 * 4 + 2, 10 * 4 + 1), Label::kOrange);
  std::vector<std::uint8_t> out(kTmapExportBytes);
  std::size_t n = 0;
  ASSERT_EQ(export_tmap(*cube, out.data(), out.size(), &n), TmapStatus::kOk);
  char col[1024];
  std::size_t cn = 0;
  ASSERT_EQ(export_col(col, sizeof col, &cn), TmapStatus::kOk);
  TmapClasses ours;
  ASSERT_EQ(parse_col(col, cn, ours), TmapStatus::kOk);
  EXPECT_EQ(ours.count, kLabelCount);
  TmapView v2;
  ASSERT_EQ(parse_tmap(out.data(), n, v2), TmapStatus::kOk);
  const TmapClassMapping identity[] = {{"pink", Label::kPink},   {"yellow", Label::kYellow},
                                       {"blue", Label::kBlue},   {"orange", Label::kOrange},
                                       {"red", Label::kRed},     {"dark_blue", Label::kDarkBlue},
                                       {"white", Label::kWhite}, {"green", Label::kGreen}};
  auto back = std::make_unique<Cube16Y64Byte>();
  ASSERT_EQ(import_tmap(v2, ours, identity, 8, *back), TmapStatus::kOk);
  EXPECT_EQ(std::memcmp(back->dense_bytes(), cube->dense_bytes(), Cube16Y64Byte::kBytes), 0);
  char small[10];
  EXPECT_EQ(export_col(small, sizeof small, &cn), TmapStatus::kBufferTooSmall);
  EXPECT_EQ(export_tmap(*cube, out.data(), 100, &n), TmapStatus::kBufferTooSmall);
}

TEST(Tmap, ImportsTheRealErs7Table) {
  const std::string dir = test::shared_real_data_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/data/real absent";
  std::vector<std::uint8_t> tm, col;
  ASSERT_TRUE(host::read_file(dir + "/tekkotsu_ers7/thresholds/7general.tm", &tm));
  ASSERT_TRUE(host::read_file(dir + "/tekkotsu_ers7/thresholds/default.col", &col));
  TmapClasses c;
  ASSERT_EQ(parse_col(reinterpret_cast<const char*>(col.data()), col.size(), c), TmapStatus::kOk);
  TmapView v;
  ASSERT_EQ(parse_tmap(tm.data(), tm.size(), v), TmapStatus::kOk);
  auto cube = std::make_unique<Cube16Y64Byte>();
  ASSERT_EQ(import_tmap(v, c, kMapping, 6, *cube), TmapStatus::kOk);
  // At the same resolution the import is exact: every cell equals the mapped table byte.
  Label map[kMaxTmapClasses];
  ASSERT_EQ(resolve_tmap_mapping(v, c, kMapping, 6, map), TmapStatus::kOk);
  std::size_t per_label[kLabelCount] = {};
  for (std::uint32_t i = 0; i < 65536; ++i) {
    ASSERT_EQ(cube->dense_bytes()[i], label_index(map[v.cells[i]])) << i;
    ++per_label[cube->dense_bytes()[i]];
  }
  EXPECT_GT(per_label[label_index(Label::kGreen)], 0u);
  EXPECT_GT(per_label[label_index(Label::kOrange)], 0u);
  // The other layouts in that folder are refused, not misread.
  std::vector<std::uint8_t> red;
  ASSERT_TRUE(host::read_file(dir + "/tekkotsu_ers7/thresholds/7red.tm", &red));
  EXPECT_EQ(parse_tmap(red.data(), red.size(), v), TmapStatus::kUnsupportedColourSpace);
  Golden g("vision_tmap_real");
  Digest d;
  d.add_bytes(cube->dense_bytes(), Cube16Y64Byte::kBytes);
  EXPECT_TRUE(g.digest("7general_cube16y64", d));
}

}  // namespace
}  // namespace aibo::vision
