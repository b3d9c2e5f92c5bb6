// Frame input and output for the host tools: PNG (RGB and false-colour labels) and raw OPEN-R
// layer dumps out; PNG/JPEG (RGB, converted to BT.601 full-range YCbCr), "YUV stored in PNG"
// (R = Y, G = Cb, B = Cr, as in ../shared/data/real/tekkotsu_ers7) and raw OPEN-R dumps in.
// Uses libpng and libjpeg; every failure is a false return with a one-line reason.
#ifndef AIBO_HOST_SIM_TOOLS_IMAGE_IO_H
#define AIBO_HOST_SIM_TOOLS_IMAGE_IO_H

#include <cstdint>
#include <string>
#include <vector>

namespace aibo::sim::io {

struct YcbcrImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> y, cb, cr;  // width * height each
};

enum class InputFormat { kAuto, kRgb, kYuvPng, kRaw };
bool parse_input_format(const std::string& s, InputFormat* out);

// Largest image accepted on input (pixels per side): far above any camera this project meets.
inline constexpr int kMaxImageSide = 8192;

bool read_frame(const std::string& path, InputFormat format, YcbcrImage* out, std::string* error);

// OPEN-R H layer <-> planes (208x160 only).
void openr_to_image(const std::uint8_t* openr, YcbcrImage* out);
bool image_to_openr(const YcbcrImage& img, std::vector<std::uint8_t>* openr, std::string* error);

void ycbcr_to_rgb(const YcbcrImage& img, std::vector<std::uint8_t>* rgb);
void rgb_to_ycbcr(const std::uint8_t* rgb, int width, int height, YcbcrImage* out);
// The Y, Cb, Cr planes stored as R, G, B (the Tekkotsu convention).
void ycbcr_to_yuvpng(const YcbcrImage& img, std::vector<std::uint8_t>* rgb);

// False-colour palette of the nine labels (Label codes).
void labels_to_rgb(const std::vector<std::uint8_t>& labels, std::vector<std::uint8_t>* rgb);

bool write_png_rgb(const std::string& path, int width, int height,
                   const std::vector<std::uint8_t>& rgb, std::string* error);
bool write_file(const std::string& path, const void* data, std::size_t bytes, std::string* error);

}  // namespace aibo::sim::io

#endif
