// The nine colour labels of the baseline vision system (paper section III-A, footnote 3).
//
// A label is one byte. kUnknown (the paper's "black") is 0 so that cleared memory means "not
// classified". The order of the others follows the paper's list. Memory: none.
#ifndef AIBO_FIRMWARE_VISION_COLOUR_LABEL_H
#define AIBO_FIRMWARE_VISION_COLOUR_LABEL_H

#include <cstdint>

namespace aibo::vision {

enum class Label : std::uint8_t {
  kUnknown = 0,  // "black" in the paper: no colour class
  kPink = 1,
  kYellow = 2,
  kBlue = 3,
  kOrange = 4,
  kRed = 5,
  kDarkBlue = 6,
  kWhite = 7,
  kGreen = 8,
};

// Labels are 0..8, so every label fits in a nibble (the packed cube layouts rely on this).
inline constexpr int kLabelCount = 9;

constexpr bool is_valid_label(std::uint32_t value) { return value < kLabelCount; }
constexpr std::uint8_t label_index(Label l) { return static_cast<std::uint8_t>(l); }
constexpr Label label_from_index(std::uint32_t i) {
  return i < kLabelCount ? static_cast<Label>(i) : Label::kUnknown;
}

// A set of labels as a bit mask (bit i = label i).
using LabelMask = std::uint16_t;
constexpr LabelMask label_bit(Label l) { return static_cast<LabelMask>(1u << label_index(l)); }
inline constexpr LabelMask kAllLabels = static_cast<LabelMask>((1u << kLabelCount) - 1u);
// Colours of the objects of interest: what the run-length encoder keeps by default (the paper
// leaves green and white to the line detector).
inline constexpr LabelMask kObjectLabels = static_cast<LabelMask>(
    label_bit(Label::kPink) | label_bit(Label::kYellow) | label_bit(Label::kBlue) |
    label_bit(Label::kOrange) | label_bit(Label::kRed) | label_bit(Label::kDarkBlue));

// Lower-case ASCII name ("pink", "dark_blue", "unknown"); never null.
const char* label_name(Label l);
// Display colour for segmented-image pictures, 0xRRGGBB.
std::uint32_t label_display_rgb(Label l);

}  // namespace aibo::vision

#endif
