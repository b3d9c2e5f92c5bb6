#include <png.h>

#include <cstdio>

#include "vision_host/vision_host.h"

namespace aibo::vision::host {

bool read_png_rgb(const std::string& path, int* w, int* h, std::vector<std::uint8_t>* rgb) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, path.c_str())) return false;
  img.format = PNG_FORMAT_RGB;
  rgb->resize(PNG_IMAGE_SIZE(img));
  if (!png_image_finish_read(&img, nullptr, rgb->data(), 0, nullptr)) {
    png_image_free(&img);
    return false;
  }
  *w = static_cast<int>(img.width);
  *h = static_cast<int>(img.height);
  return true;
}

bool write_png_rgb(const std::string& path, int w, int h, const std::vector<std::uint8_t>& rgb) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  img.width = static_cast<png_uint_32>(w);
  img.height = static_cast<png_uint_32>(h);
  img.format = PNG_FORMAT_RGB;
  return png_image_write_to_file(&img, path.c_str(), 0, rgb.data(), 0, nullptr) != 0;
}

bool read_png_ycbcr(const std::string& path, HostImage* out) {
  int w = 0, h = 0;
  std::vector<std::uint8_t> rgb;
  if (!read_png_rgb(path, &w, &h, &rgb)) return false;
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  out->width = w;
  out->height = h;
  out->y.resize(n);
  out->cb.resize(n);
  out->cr.resize(n);
  for (std::size_t p = 0; p < n; ++p) {
    out->y[p] = rgb[3 * p];
    out->cb[p] = rgb[3 * p + 1];
    out->cr[p] = rgb[3 * p + 2];
  }
  return true;
}

}  // namespace aibo::vision::host
