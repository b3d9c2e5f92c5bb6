// Colour cube and camera pose for the budget's firmware-pipeline workload and benchmarks (test
// code, not firmware).
//
// The cube is always built through firmware/vision's own .tm import (parse_col, parse_tmap,
// import_tmap into the DefaultCube), the way tests/vision does it: from the real 7general.tm and
// default.col when ../shared is present, else from the synthetic CMVision table of
// budget_frames.h wrapped in a TMAP header with default.col's class names. The pose is the one
// tests/vision uses (head tilted 10 degrees down, horizon near row 50): the lab frames were taken
// with the head level or tilted down, and the pose only moves the horizon, which the object and
// line stages use to reject candidates.
#ifndef AIBO_TESTS_BUDGET_VISION_SETUP_H
#define AIBO_TESTS_BUDGET_VISION_SETUP_H

#include <cstdint>
#include <string>
#include <vector>

#include "firmware/vision/camera_geometry.h"
#include "firmware/vision/colour_cube.h"
#include "firmware/vision/tmap_io.h"

namespace aibo::budget_test {

inline constexpr vision::CameraPose kBudgetPose{-174533, 0, 0, 0, 0};

// default.col's class names (Tekkotsu's ERS-7 table) and the labels tests/vision maps them to.
extern const char kTekkotsuCol[];
extern const vision::TmapClassMapping kTekkotsuMapping[6];

// The raw 65,536 cells of a 16x64x64 table as a complete .tm file.
std::vector<std::uint8_t> tmap_file_from_cells(const std::vector<std::uint8_t>& cells);

// Imports a .tm file (bytes) with a .col text into `cube`; the status of the first failing step.
vision::TmapStatus import_cube(const std::vector<std::uint8_t>& tm, const std::string& col,
                               vision::DefaultCube& cube);

}  // namespace aibo::budget_test

#endif
