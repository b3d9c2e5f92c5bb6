#include "firmware/vision/colour_label.h"

namespace aibo::vision {

namespace {
constexpr const char* kNames[kLabelCount] = {"unknown", "pink",      "yellow", "blue", "orange",
                                             "red",     "dark_blue", "white",  "green"};
// Chosen to be told apart easily in pictures, close to the objects' real colours.
constexpr std::uint32_t kRgb[kLabelCount] = {0x000000, 0xff60c0, 0xffe000, 0x40a0ff, 0xff8000,
                                             0xd00000, 0x000090, 0xffffff, 0x00a000};
}  // namespace

const char* label_name(Label l) { return kNames[label_index(label_from_index(label_index(l)))]; }

std::uint32_t label_display_rgb(Label l) {
  return kRgb[label_index(label_from_index(label_index(l)))];
}

}  // namespace aibo::vision
