#include "image_io.h"

#include <csetjmp>
#include <cstdio>
#include <cstring>

#include <jpeglib.h>
#include <png.h>

#include "hal/openr_image_layout.h"

namespace aibo::sim::io {
namespace {

namespace openr = aibo::hal::openr;

std::uint8_t clamp8(int v) { return static_cast<std::uint8_t>(v < 0 ? 0 : (v > 255 ? 255 : v)); }

bool ends_with(const std::string& s, const char* suffix) {
  const std::size_t n = std::strlen(suffix);
  if (s.size() < n) return false;
  for (std::size_t i = 0; i < n; ++i) {
    char c = s[s.size() - n + i];
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    if (c != suffix[i]) return false;
  }
  return true;
}

bool read_png_rgb(const std::string& path, std::vector<std::uint8_t>* rgb, int* w, int* h,
                  std::string* error) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&image, path.c_str()) == 0) {
    *error = path + ": not a readable PNG (" + image.message + ")";
    return false;
  }
  if (image.width == 0 || image.height == 0 || image.width > kMaxImageSide ||
      image.height > kMaxImageSide) {
    png_image_free(&image);
    *error = path + ": PNG size out of range";
    return false;
  }
  image.format = PNG_FORMAT_RGB;
  rgb->assign(PNG_IMAGE_SIZE(image), 0);
  if (png_image_finish_read(&image, nullptr, rgb->data(), 0, nullptr) == 0) {
    *error = path + ": PNG decode failed (" + image.message + ")";
    png_image_free(&image);
    return false;
  }
  *w = static_cast<int>(image.width);
  *h = static_cast<int>(image.height);
  return true;
}

struct JpegError {
  jpeg_error_mgr mgr;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void jpeg_error_exit(j_common_ptr cinfo) {
  JpegError* e = reinterpret_cast<JpegError*>(cinfo->err);
  (*cinfo->err->format_message)(cinfo, e->message);
  std::longjmp(e->jump, 1);
}

bool read_jpeg_rgb(const std::string& path, std::vector<std::uint8_t>* rgb, int* w, int* h,
                   std::string* error) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    *error = path + ": cannot open";
    return false;
  }
  jpeg_decompress_struct cinfo;
  JpegError jerr;
  cinfo.err = jpeg_std_error(&jerr.mgr);
  jerr.mgr.error_exit = jpeg_error_exit;
  jerr.message[0] = '\0';
  // Everything the jump may skip lives outside this frame or is trivially destructible.
  if (setjmp(jerr.jump) != 0) {
    jpeg_destroy_decompress(&cinfo);
    std::fclose(f);
    *error = path + ": JPEG decode failed (" + jerr.message + ")";
    return false;
  }
  jpeg_create_decompress(&cinfo);
  jpeg_stdio_src(&cinfo, f);
  jpeg_read_header(&cinfo, TRUE);
  if (cinfo.image_width == 0 || cinfo.image_height == 0 ||
      cinfo.image_width > static_cast<JDIMENSION>(kMaxImageSide) ||
      cinfo.image_height > static_cast<JDIMENSION>(kMaxImageSide)) {
    jpeg_destroy_decompress(&cinfo);
    std::fclose(f);
    *error = path + ": JPEG size out of range";
    return false;
  }
  if (cinfo.num_components != 1 && cinfo.num_components != 3) {
    jpeg_destroy_decompress(&cinfo);
    std::fclose(f);
    *error = path + ": JPEG with " + std::to_string(cinfo.num_components) +
             " components (only grey or colour images are read)";
    return false;
  }
  cinfo.out_color_space = JCS_RGB;
  jpeg_start_decompress(&cinfo);
  const int width = static_cast<int>(cinfo.output_width);
  const int height = static_cast<int>(cinfo.output_height);
  rgb->assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3, 0);
  while (cinfo.output_scanline < cinfo.output_height) {
    JSAMPROW row = rgb->data() + static_cast<std::size_t>(cinfo.output_scanline) * static_cast<std::size_t>(width) * 3;
    jpeg_read_scanlines(&cinfo, &row, 1);
  }
  jpeg_finish_decompress(&cinfo);
  jpeg_destroy_decompress(&cinfo);
  std::fclose(f);
  *w = width;
  *h = height;
  return true;
}

bool read_all(const std::string& path, std::vector<std::uint8_t>* data, std::size_t limit,
              std::string* error) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    *error = path + ": cannot open";
    return false;
  }
  data->clear();
  std::uint8_t buf[65536];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) {
    data->insert(data->end(), buf, buf + n);
    if (data->size() > limit) break;
  }
  const bool bad = std::ferror(f) != 0;
  std::fclose(f);
  if (bad) {
    *error = path + ": read error";
    return false;
  }
  return true;
}

}  // namespace

bool parse_input_format(const std::string& s, InputFormat* out) {
  if (s == "auto") *out = InputFormat::kAuto;
  else if (s == "rgb") *out = InputFormat::kRgb;
  else if (s == "yuvpng") *out = InputFormat::kYuvPng;
  else if (s == "raw") *out = InputFormat::kRaw;
  else return false;
  return true;
}

void rgb_to_ycbcr(const std::uint8_t* rgb, int width, int height, YcbcrImage* out) {
  out->width = width;
  out->height = height;
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  out->y.resize(n);
  out->cb.resize(n);
  out->cr.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int r = rgb[3 * i], g = rgb[3 * i + 1], b = rgb[3 * i + 2];
    // BT.601 full range, 16-bit coefficients, rounded (same as the renderer).
    out->y[i] = clamp8((19595 * r + 38470 * g + 7471 * b + 32768) >> 16);
    out->cb[i] = clamp8((-11059 * r - 21709 * g + 32768 * b + (128 << 16) + 32768) >> 16);
    out->cr[i] = clamp8((32768 * r - 27439 * g - 5329 * b + (128 << 16) + 32768) >> 16);
  }
}

void ycbcr_to_rgb(const YcbcrImage& img, std::vector<std::uint8_t>* rgb) {
  const std::size_t n = img.y.size();
  rgb->resize(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const int y = img.y[i], cb = img.cb[i] - 128, cr = img.cr[i] - 128;
    // R = Y + 1.402 Cr, G = Y - 0.344136 Cb - 0.714136 Cr, B = Y + 1.772 Cb (16-bit fixed).
    (*rgb)[3 * i] = clamp8(y + ((91881 * cr + 32768) >> 16));
    (*rgb)[3 * i + 1] = clamp8(y - ((22554 * cb + 46802 * cr + 32768) >> 16));
    (*rgb)[3 * i + 2] = clamp8(y + ((116130 * cb + 32768) >> 16));
  }
}

void ycbcr_to_yuvpng(const YcbcrImage& img, std::vector<std::uint8_t>* rgb) {
  const std::size_t n = img.y.size();
  rgb->resize(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    (*rgb)[3 * i] = img.y[i];
    (*rgb)[3 * i + 1] = img.cb[i];
    (*rgb)[3 * i + 2] = img.cr[i];
  }
}

void openr_to_image(const std::uint8_t* openr_frame, YcbcrImage* out) {
  out->width = openr::kWidth;
  out->height = openr::kHeight;
  const std::size_t n = static_cast<std::size_t>(openr::kWidth * openr::kHeight);
  out->y.resize(n);
  out->cb.resize(n);
  out->cr.resize(n);
  for (int y = 0; y < openr::kHeight; ++y) {
    const std::uint8_t* row = openr_frame + static_cast<std::ptrdiff_t>(y) * openr::kRowStride;
    for (int x = 0; x < openr::kWidth; ++x) {
      const std::size_t i = static_cast<std::size_t>(y * openr::kWidth + x);
      out->y[i] = row[openr::kYOffset + x];
      out->cb[i] = row[openr::kCbOffset + x];
      out->cr[i] = row[openr::kCrOffset + x];
    }
  }
}

bool image_to_openr(const YcbcrImage& img, std::vector<std::uint8_t>* out, std::string* error) {
  if (img.width != openr::kWidth || img.height != openr::kHeight) {
    *error = "image is " + std::to_string(img.width) + "x" + std::to_string(img.height) +
             ", the OPEN-R layer is 208x160";
    return false;
  }
  out->assign(static_cast<std::size_t>(openr::kFrameBytes), 0);
  for (int y = 0; y < openr::kHeight; ++y) {
    std::uint8_t* row = out->data() + static_cast<std::ptrdiff_t>(y) * openr::kRowStride;
    std::memset(row + openr::kHighFreqOffset, openr::kHighFreqBias, 3 * openr::kWidth);
    for (int x = 0; x < openr::kWidth; ++x) {
      const std::size_t i = static_cast<std::size_t>(y * openr::kWidth + x);
      row[openr::kYOffset + x] = img.y[i];
      row[openr::kCbOffset + x] = img.cb[i];
      row[openr::kCrOffset + x] = img.cr[i];
    }
  }
  return true;
}

bool read_frame(const std::string& path, InputFormat format, YcbcrImage* out, std::string* error) {
  if (format == InputFormat::kAuto) {
    if (ends_with(path, ".raw") || ends_with(path, ".openr")) {
      format = InputFormat::kRaw;
    } else if (ends_with(path, ".png") || ends_with(path, ".jpg") || ends_with(path, ".jpeg")) {
      format = InputFormat::kRgb;
    } else {
      *error = path + ": unknown file type (use .png, .jpg, .raw or give the format)";
      return false;
    }
  }
  if (format == InputFormat::kRaw) {
    std::vector<std::uint8_t> data;
    if (!read_all(path, &data, static_cast<std::size_t>(openr::kFrameBytes) + 1, error)) return false;
    if (data.size() != static_cast<std::size_t>(openr::kFrameBytes)) {
      *error = path + ": raw OPEN-R dump must be exactly 199680 bytes (208x160, stride 1248)";
      return false;
    }
    openr_to_image(data.data(), out);
    return true;
  }
  std::vector<std::uint8_t> rgb;
  int w = 0, h = 0;
  const bool jpeg = ends_with(path, ".jpg") || ends_with(path, ".jpeg");
  if (jpeg && format == InputFormat::kYuvPng) {
    *error = path + ": YUV-in-PNG input must be a PNG";
    return false;
  }
  if (!(jpeg ? read_jpeg_rgb(path, &rgb, &w, &h, error) : read_png_rgb(path, &rgb, &w, &h, error))) {
    return false;
  }
  if (format == InputFormat::kYuvPng) {
    out->width = w;
    out->height = h;
    const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    out->y.resize(n);
    out->cb.resize(n);
    out->cr.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      out->y[i] = rgb[3 * i];
      out->cb[i] = rgb[3 * i + 1];
      out->cr[i] = rgb[3 * i + 2];
    }
    return true;
  }
  rgb_to_ycbcr(rgb.data(), w, h, out);
  return true;
}

void labels_to_rgb(const std::vector<std::uint8_t>& labels, std::vector<std::uint8_t>* rgb) {
  static const std::uint8_t kPalette[9][3] = {
      {0, 0, 0},       {255, 105, 180}, {255, 230, 0}, {60, 140, 255}, {255, 140, 0},
      {220, 0, 0},     {0, 0, 140},     {255, 255, 255}, {0, 150, 0}};
  rgb->resize(3 * labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const int l = labels[i] < 9 ? labels[i] : 0;
    (*rgb)[3 * i] = kPalette[l][0];
    (*rgb)[3 * i + 1] = kPalette[l][1];
    (*rgb)[3 * i + 2] = kPalette[l][2];
  }
}

bool write_png_rgb(const std::string& path, int width, int height,
                   const std::vector<std::uint8_t>& rgb, std::string* error) {
  if (rgb.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3) {
    *error = path + ": internal error, wrong RGB buffer size";
    return false;
  }
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.format = PNG_FORMAT_RGB;
  if (png_image_write_to_file(&image, path.c_str(), 0, rgb.data(), 0, nullptr) == 0) {
    *error = path + ": cannot write PNG (" + image.message + ")";
    return false;
  }
  return true;
}

bool write_file(const std::string& path, const void* data, std::size_t bytes, std::string* error) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) {
    *error = path + ": cannot create";
    return false;
  }
  const bool ok = std::fwrite(data, 1, bytes, f) == bytes;
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) {
    *error = path + ": write failed";
    return false;
  }
  return true;
}

}  // namespace aibo::sim::io
