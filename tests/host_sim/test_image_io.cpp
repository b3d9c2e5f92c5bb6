// Frame I/O (host only): PNG, YUV-in-PNG and raw OPEN-R round trips; real ERS-7 images from
// ../shared/data/real when present (skipped otherwise); corrupt files are rejected cleanly.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sys/stat.h>

#include "hal/openr_image_layout.h"
#include "host_sim/renderer.h"
#include "host_sim/world_file.h"
#include "image_io.h"
#include "test_support/golden.h"

namespace aibo::sim {
namespace {

const std::string kTmp = AIBO_SIM_TEST_TMP;

std::vector<std::uint8_t> lab_frame() {
  World w;
  std::string err;
  EXPECT_TRUE(load_world_file(scenario_path(AIBO_SIM_SCENARIO_DIR, "lab"), &w, &err)) << err;
  Renderer r(w);
  RenderInput in;
  in.body.x_mm = 1100;
  in.head.tilt_rad = -0.25;
  std::vector<std::uint8_t> f(hal::openr::kFrameBytes);
  r.render(in, f.data(), nullptr);
  return f;
}

TEST(ImageIo, RawAndYuvPngRoundTripExactly) {
  ::mkdir(kTmp.c_str(), 0755);
  const std::vector<std::uint8_t> f = lab_frame();
  io::YcbcrImage img;
  io::openr_to_image(f.data(), &img);
  std::string err;
  ASSERT_TRUE(io::write_file(kTmp + "/rt.openr", f.data(), f.size(), &err)) << err;
  io::YcbcrImage back;
  ASSERT_TRUE(io::read_frame(kTmp + "/rt.openr", io::InputFormat::kAuto, &back, &err)) << err;
  EXPECT_EQ(back.y, img.y);
  EXPECT_EQ(back.cb, img.cb);
  EXPECT_EQ(back.cr, img.cr);
  std::vector<std::uint8_t> rgb;
  io::ycbcr_to_yuvpng(img, &rgb);
  ASSERT_TRUE(io::write_png_rgb(kTmp + "/rt_yuv.png", img.width, img.height, rgb, &err)) << err;
  ASSERT_TRUE(io::read_frame(kTmp + "/rt_yuv.png", io::InputFormat::kYuvPng, &back, &err)) << err;
  EXPECT_EQ(back.y, img.y);
  EXPECT_EQ(back.cr, img.cr);
  std::vector<std::uint8_t> again;
  ASSERT_TRUE(io::image_to_openr(back, &again, &err)) << err;
  for (int y = 0; y < hal::openr::kHeight; ++y) {
    for (int x = 0; x < 3 * hal::openr::kWidth; ++x) {
      ASSERT_EQ(again[static_cast<std::size_t>(y * hal::openr::kRowStride + x)],
                f[static_cast<std::size_t>(y * hal::openr::kRowStride + x)]);
    }
  }
}

TEST(ImageIo, RgbPngRoundTripIsClose) {
  const std::vector<std::uint8_t> f = lab_frame();
  io::YcbcrImage img, back;
  io::openr_to_image(f.data(), &img);
  std::vector<std::uint8_t> rgb;
  io::ycbcr_to_rgb(img, &rgb);
  std::string err;
  ASSERT_TRUE(io::write_png_rgb(kTmp + "/rt_rgb.png", img.width, img.height, rgb, &err));
  ASSERT_TRUE(io::read_frame(kTmp + "/rt_rgb.png", io::InputFormat::kAuto, &back, &err)) << err;
  int worst = 0;
  for (std::size_t i = 0; i < img.y.size(); ++i) {
    // Colours outside the RGB cube clip, so compare pixels whose RGB did not clip.
    const int d = back.y[i] - img.y[i];
    bool clipped = false;
    for (int c = 0; c < 3; ++c) clipped = clipped || rgb[3 * i + c] == 0 || rgb[3 * i + c] == 255;
    if (!clipped) {
      worst = std::max(worst, d < 0 ? -d : d);
    }
  }
  EXPECT_LE(worst, 3);
}

TEST(ImageIo, CorruptFilesAreRejected) {
  std::ofstream(kTmp + "/junk.png", std::ios::binary) << "\x89PNG\r\n\x1a\nthis is not a png";
  std::ofstream(kTmp + "/junk.jpg", std::ios::binary) << "\xff\xd8\xff\xe0 not a jpeg";
  std::ofstream(kTmp + "/short.openr", std::ios::binary) << "short";
  io::YcbcrImage img;
  std::string err;
  EXPECT_FALSE(io::read_frame(kTmp + "/junk.png", io::InputFormat::kAuto, &img, &err));
  EXPECT_NE(err.find("PNG"), std::string::npos) << err;
  EXPECT_FALSE(io::read_frame(kTmp + "/junk.jpg", io::InputFormat::kAuto, &img, &err));
  EXPECT_NE(err.find("JPEG"), std::string::npos) << err;
  EXPECT_FALSE(io::read_frame(kTmp + "/short.openr", io::InputFormat::kAuto, &img, &err));
  EXPECT_FALSE(io::read_frame(kTmp + "/missing.png", io::InputFormat::kAuto, &img, &err));
  io::YcbcrImage small;
  small.width = 10;
  small.height = 10;
  std::vector<std::uint8_t> out;
  EXPECT_FALSE(io::image_to_openr(small, &out, &err));
}

TEST(ImageIo, RealErs7FramesRead) {
  const std::string dir = test::shared_real_data_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/data/real not present";
  io::YcbcrImage img;
  std::string err;
  ASSERT_TRUE(io::read_frame(dir + "/tekkotsu_ers7/images/easytrain_test1.png",
                             io::InputFormat::kYuvPng, &img, &err)) << err;
  EXPECT_EQ(img.width, 208);
  EXPECT_EQ(img.height, 160);
  std::vector<std::uint8_t> openr;
  EXPECT_TRUE(io::image_to_openr(img, &openr, &err)) << err;
  // The webcam sample is 320x240: readable, but not an OPEN-R layer.
  ASSERT_TRUE(io::read_frame(dir + "/tekkotsu_ers7/images/logged_sample-image.png",
                             io::InputFormat::kYuvPng, &img, &err)) << err;
  EXPECT_FALSE(io::image_to_openr(img, &openr, &err));
  // The Nao frames are 4-component JPEGs: rejected with a reason, not misread.
  EXPECT_FALSE(io::read_frame(dir + "/bhuman2009_nao/frames/frame000.jpg", io::InputFormat::kAuto, &img, &err));
  EXPECT_NE(err.find("components"), std::string::npos) << err;
}

}  // namespace
}  // namespace aibo::sim
