// Stage map generation (tools/budget/stage_rules.h) from nm output and rules.
#include <gtest/gtest.h>

#include "stage_rules.h"

namespace {

using namespace aibo::budget;

const char* kNm =
    "00400100 00000040 T main\n"
    "00400140 00000020 T aibo::budget_ref::segment(aibo::budget_ref::FrameBands const&)\n"
    "00400160 00000010 T memcpy\n"
    "00400160 00000010 T __memcpy_alias\n"
    "00400170 T sizeless_asm_function\n"
    "00400180 00000008 W aibo_budget_frame_mark\n"
    "00400188 00000008 t local_helper\n"
    "00500000 00000100 D some_data\n"
    "00500100 00000004 B some_bss\n"
    "         U undefined_symbol\n";

const char* kRules =
    "# comment\n"
    "aibo_budget_frame_mark    @frame\n"
    "aibo::budget_ref::segment(*   ref_segmentation\n"
    "mem*   -\n";

TEST(StageRules, ParsesNmTextSymbolsOnly) {
  const auto syms = parse_nm(kNm);
  ASSERT_EQ(syms.size(), 7u);
  EXPECT_EQ(syms[1].name, "aibo::budget_ref::segment(aibo::budget_ref::FrameBands const&)");
  EXPECT_EQ(syms[1].start, 0x400140u);
  EXPECT_EQ(syms[1].size, 0x20u);
  EXPECT_EQ(syms[4].name, "sizeless_asm_function");
  EXPECT_EQ(syms[4].size, 0u);
}

TEST(StageRules, FirstMatchWinsAndUnmatchedIsOther) {
  const auto rules = parse_rules(kRules);
  ASSERT_EQ(rules.size(), 3u);
  EXPECT_EQ(stage_of("aibo::budget_ref::segment(aibo::budget_ref::FrameBands const&)", rules),
            "ref_segmentation");
  EXPECT_EQ(stage_of("memcpy", rules), "-");
  EXPECT_EQ(stage_of("main", rules), "other");
}

TEST(StageRules, MapIsSortedDisjointAndResolvesAliases) {
  const auto map = build_stage_map(parse_nm(kNm), parse_rules(kRules));
  ASSERT_EQ(map.size(), 6u);
  EXPECT_EQ(map[0].stage, "other");            // main
  EXPECT_EQ(map[1].stage, "ref_segmentation");
  EXPECT_EQ(map[2].stage, "-");                // memcpy wins over its unmatched alias
  EXPECT_EQ(map[2].end, 0x400170u);
  EXPECT_EQ(map[3].name, "sizeless_asm_function");
  EXPECT_EQ(map[3].end, 0x400180u);            // extends to the next symbol
  EXPECT_EQ(map[4].stage, "@frame");
  for (std::size_t i = 1; i < map.size(); ++i) EXPECT_LE(map[i - 1].end, map[i].start);
  const std::string text = format_stage_map(map);
  EXPECT_NE(text.find("400140 400160 ref_segmentation"), std::string::npos) << text;
}

// nm -C prints template specialisations with their return type; rules name the bare function.
TEST(StageRules, LeadingReturnTypeIsIgnored) {
  EXPECT_EQ(strip_return_type("void aibo::vision::segment_and_encode<aibo::vision::Cube16Y64Byte>"
                              "(aibo::vision::YCbCrFrame const&, aibo::vision::Cube16Y64Byte "
                              "const&, unsigned short, aibo::vision::LabelImage&, "
                              "aibo::vision::RunList&)"),
            "aibo::vision::segment_and_encode<aibo::vision::Cube16Y64Byte>(aibo::vision::"
            "YCbCrFrame const&, aibo::vision::Cube16Y64Byte const&, unsigned short, "
            "aibo::vision::LabelImage&, aibo::vision::RunList&)");
  // Several words, and spaces inside template arguments, belong to the return type.
  EXPECT_EQ(strip_return_type("unsigned int aibo::f<std::pair<int, int> >(int, int)"),
            "aibo::f<std::pair<int, int> >(int, int)");
  EXPECT_EQ(strip_return_type("std::pair<int, int> aibo::g<3>()"), "aibo::g<3>()");
  // Untouched: no return type, spaces only in the arguments, anonymous namespaces, operators.
  EXPECT_EQ(strip_return_type("aibo::vision::process_frame(unsigned char const*, unsigned int)"),
            "aibo::vision::process_frame(unsigned char const*, unsigned int)");
  EXPECT_EQ(strip_return_type("(anonymous namespace)::helper(int)"),
            "(anonymous namespace)::helper(int)");
  EXPECT_EQ(strip_return_type("operator new(unsigned int)"), "operator new(unsigned int)");
  EXPECT_EQ(strip_return_type("operator delete[](void*)"), "operator delete[](void*)");
  EXPECT_EQ(strip_return_type("memcpy"), "memcpy");

  const auto rules = parse_rules(
      "aibo::vision::segment_and_encode*   segmentation_runs\n"
      "aibo::vision::*                      -\n");
  EXPECT_EQ(stage_of("void aibo::vision::segment_and_encode<aibo::vision::Cube16Y64Byte>("
                     "aibo::vision::YCbCrFrame const&)",
                     rules),
            "segmentation_runs");
  EXPECT_EQ(stage_of("aibo::vision::segment_and_encode(aibo::vision::YCbCrFrame const&)", rules),
            "segmentation_runs");
  EXPECT_EQ(stage_of("bool aibo::vision::run_detail::segment_encode_row<208, X>(int)", rules), "-");
  EXPECT_EQ(stage_of("void other::segment_and_encode<int>(int)", rules), "other");

  // And in the map: a templated stage function is no longer "other".
  const char* nm =
      "00400000 00000100 T void aibo::vision::segment_and_encode<aibo::vision::Cube16Y64Byte>("
      "aibo::vision::YCbCrFrame const&)\n"
      "00400100 00000010 T main\n";
  const auto map = build_stage_map(parse_nm(nm), rules);
  ASSERT_EQ(map.size(), 2u);
  EXPECT_EQ(map[0].stage, "segmentation_runs");
  EXPECT_EQ(map[1].stage, "other");
}

}  // namespace
