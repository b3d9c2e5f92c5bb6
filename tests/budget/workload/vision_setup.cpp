#include "vision_setup.h"

#include <cstring>

namespace aibo::budget_test {

// Class index, display colour, name: the facts of Tekkotsu's default.col (the trailing merge
// parameters are not needed by the import).
const char kTekkotsuCol[] =
    "0 (128 128 128) \"unclassified\" 8 1.00\n"
    "1 (167 152 116) \"unsaturated\" 8 0.75\n"
    "2 (108 191 73) \"green\" 8 0.75\n"
    "3 (188 166 13) \"yellow\" 8 0.75\n"
    "4 (235 127 52) \"orange\" 8 0.75\n"
    "5 (235 99 163) \"pink\" 8 0.75\n"
    "6 (120 158 208) \"blue\" 8 0.75\n";

const vision::TmapClassMapping kTekkotsuMapping[6] = {
    {"green", vision::Label::kGreen},   {"yellow", vision::Label::kYellow},
    {"orange", vision::Label::kOrange}, {"pink", vision::Label::kPink},
    {"blue", vision::Label::kBlue},     {"unsaturated", vision::Label::kWhite}};

std::vector<std::uint8_t> tmap_file_from_cells(const std::vector<std::uint8_t>& cells) {
  const std::string header = "TMAP\nYUV'8\n16 64 64\n";
  std::vector<std::uint8_t> f(header.size() + cells.size());
  for (std::size_t i = 0; i < header.size(); ++i) f[i] = static_cast<std::uint8_t>(header[i]);
  for (std::size_t i = 0; i < cells.size(); ++i) f[header.size() + i] = cells[i];
  return f;
}

vision::TmapStatus import_cube(const std::vector<std::uint8_t>& tm, const std::string& col,
                               vision::DefaultCube& cube) {
  vision::TmapClasses classes;
  vision::TmapStatus s = vision::parse_col(col.data(), col.size(), classes);
  if (s != vision::TmapStatus::kOk) return s;
  vision::TmapView view;
  s = vision::parse_tmap(tm.data(), tm.size(), view);
  if (s != vision::TmapStatus::kOk) return s;
  return vision::import_tmap(view, classes, kTekkotsuMapping, 6, cube);
}

}  // namespace aibo::budget_test
