#include "hal/frame_view.h"

#include <gtest/gtest.h>

#include <vector>

#include "frame_fixture.h"
#include "test_support/alloc_guard.h"
#include "test_support/golden.h"

namespace aibo::hal {
namespace {

using test::generated_frame;
namespace L = openr;

TEST(FrameView, AcceptsTheHighLayer) {
  const auto f = generated_frame();
  FrameView v;
  Status s = Status::kCount;
  AIBO_EXPECT_NO_ALLOC(s = FrameView::make(f.data(), f.size(), openr_high_layer_geometry(), &v));
  ASSERT_EQ(s, Status::kOk);
  EXPECT_TRUE(v.valid());
  EXPECT_EQ(v.width(), 208);
  EXPECT_EQ(v.height(), 160);
  EXPECT_EQ(v.data(), f.data());  // zero-copy
}

struct BadGeometry {
  const char* what;
  FrameGeometry g;
  std::size_t bytes;
  Status expected;
};

TEST(FrameView, RejectsWrongTypeLayerSizeStrideAndShortBuffers) {
  const auto f = generated_frame();
  const FrameGeometry ok = openr_high_layer_geometry();
  auto with = [&](auto change) {
    FrameGeometry g = ok;
    change(g);
    return g;
  };
  const BadGeometry cases[] = {
      {"YCrCb without HPF (19)", with([](FrameGeometry& g) { g.data_type = 19; }), f.size(),
       Status::kBadType},
      {"middle layer", with([](FrameGeometry& g) { g.layer = L::Layer::kMiddle; }), f.size(),
       Status::kBadLayer},
      {"colour detection layer", with([](FrameGeometry& g) { g.layer = L::Layer::kColorDetection; }),
       f.size(), Status::kBadLayer},
      {"M-layer size", with([](FrameGeometry& g) { g.width = 104, g.height = 80; }), f.size(),
       Status::kBadSize},
      {"one row short", with([](FrameGeometry& g) { g.height = 159; }), f.size(), Status::kBadSize},
      {"negative width", with([](FrameGeometry& g) { g.width = -208; }), f.size(),
       Status::kBadSize},
      {"stride 3w (no HF bands)", with([](FrameGeometry& g) { g.row_stride_bytes = 3 * 208; }),
       f.size(), Status::kBadStride},
      {"stride 6w+1", with([](FrameGeometry& g) { g.row_stride_bytes = 6 * 208 + 1; }), f.size(),
       Status::kBadStride},
      {"buffer one byte short", ok, f.size() - 1, Status::kBufferTooSmall},
      {"empty buffer", ok, 0, Status::kBufferTooSmall},
  };
  for (const auto& c : cases) {
    FrameView v;
    EXPECT_EQ(FrameView::make(f.data(), c.bytes, c.g, &v), c.expected) << c.what;
    EXPECT_FALSE(v.valid()) << c.what;
    // A rejected view reads nothing.
    EXPECT_EQ(v.y_row(0), nullptr) << c.what;
    YCbCr p{};
    EXPECT_EQ(v.pixel(0, 0, &p), Status::kOutOfRange) << c.what;
    EXPECT_EQ(v.frame_counter(), 0) << c.what;
  }
  FrameView v;
  EXPECT_EQ(FrameView::make(nullptr, f.size(), ok, &v), Status::kNullArgument);
  EXPECT_EQ(FrameView::make(f.data(), f.size(), ok, nullptr), Status::kNullArgument);
}

TEST(FrameView, RejectedMakeClearsAPreviouslyValidView) {
  const auto f = generated_frame();
  FrameView v;
  ASSERT_EQ(FrameView::make(f.data(), f.size(), openr_high_layer_geometry(), &v), Status::kOk);
  FrameGeometry g = openr_high_layer_geometry();
  g.row_stride_bytes = 0;
  EXPECT_EQ(FrameView::make(f.data(), f.size(), g, &v), Status::kBadStride);
  EXPECT_FALSE(v.valid());
}

// The chroma-order trap: OPEN-R stores Cr before Cb. A stimulus written by byte offset into the
// Cr band must come out of cr(), and one in the Cb band out of cb().
TEST(FrameView, PureCrLandsInCrAndPureCbInCb) {
  {
    const auto f = test::uniform_frame(128, 128, 255);  // Y, Cb, Cr: strong red-difference
    FrameView v;
    ASSERT_EQ(FrameView::make(f.data(), f.size(), openr_high_layer_geometry(), &v), Status::kOk);
    YCbCr p{};
    ASSERT_EQ(v.pixel(100, 50, &p), Status::kOk);
    EXPECT_EQ(p.cr, 255);
    EXPECT_EQ(p.cb, 128);
    EXPECT_EQ(v.cr_row(50)[100], 255);
    EXPECT_EQ(v.cb_row(50)[100], 128);
    // And it is the byte at +w in the row, the Cr band of the OPEN-R layout.
    EXPECT_EQ(f[50 * L::kRowStride + L::kWidth + 100], 255);
  }
  {
    const auto f = test::uniform_frame(128, 255, 128);
    FrameView v;
    ASSERT_EQ(FrameView::make(f.data(), f.size(), openr_high_layer_geometry(), &v), Status::kOk);
    YCbCr p{};
    ASSERT_EQ(v.pixel(3, 150, &p), Status::kOk);
    EXPECT_EQ(p.cb, 255);
    EXPECT_EQ(p.cr, 128);
    EXPECT_EQ(f[150 * L::kRowStride + 2 * L::kWidth + 3], 255);
  }
}

TEST(FrameView, PixelsAndRowsReadTheRightBands) {
  const auto f = generated_frame();
  FrameView v;
  ASSERT_EQ(FrameView::make(f.data(), f.size(), openr_high_layer_geometry(), &v), Status::kOk);
  for (int y = 0; y < L::kHeight; y += 13) {
    for (int x = 0; x < L::kWidth; x += 7) {
      YCbCr p{};
      ASSERT_EQ(v.pixel(x, y, &p), Status::kOk);
      EXPECT_EQ(p.y, test::gen_y(x, y));
      EXPECT_EQ(p.cb, test::gen_cb(x, y));
      EXPECT_EQ(p.cr, test::gen_cr(x, y));
      EXPECT_EQ(v.y_row(y)[x], p.y);
      EXPECT_EQ(v.cb_row(y)[x], p.cb);
      EXPECT_EQ(v.cr_row(y)[x], p.cr);
    }
  }
  // Last pixel of the last row: the end of the Cb band, well inside the 6w row.
  YCbCr p{};
  ASSERT_EQ(v.pixel(207, 159, &p), Status::kOk);
  EXPECT_EQ(p.cb, test::gen_cb(207, 159));
}

TEST(FrameView, OutOfRangeCoordinatesReadNothing) {
  const auto f = generated_frame();
  FrameView v;
  ASSERT_EQ(FrameView::make(f.data(), f.size(), openr_high_layer_geometry(), &v), Status::kOk);
  YCbCr p{1, 2, 3};
  for (auto xy : {std::pair{-1, 0}, {0, -1}, {208, 0}, {0, 160}, {INT32_MIN, INT32_MAX}}) {
    EXPECT_EQ(v.pixel(xy.first, xy.second, &p), Status::kOutOfRange);
  }
  EXPECT_EQ(p.y, 1);  // untouched
  EXPECT_EQ(v.y_row(-1), nullptr);
  EXPECT_EQ(v.cb_row(160), nullptr);
  EXPECT_EQ(v.pixel(0, 0, nullptr), Status::kNullArgument);
  EXPECT_EQ(v.cdt_frequency(-1), 0);
  EXPECT_EQ(v.cdt_frequency(8), 0);
}

TEST(FrameView, TagRowGivesFrameCounterAndCdtFrequencies) {
  for (std::uint16_t counter : {0x0000, 0x0001, 0x1234, 0xff00, 0xffff}) {
    const auto f = generated_frame(counter);
    FrameView v;
    ASSERT_EQ(FrameView::make(f.data(), f.size(), openr_high_layer_geometry(), &v), Status::kOk);
    EXPECT_EQ(v.frame_counter(), counter);
    EXPECT_EQ(v.cdt_frequency(0), 1);
    EXPECT_EQ(v.cdt_frequency(4), 250);
    EXPECT_EQ(v.cdt_frequency(7), 253);
  }
  EXPECT_FALSE(FrameView::is_image_pixel(0, 159));
  EXPECT_FALSE(FrameView::is_image_pixel(15, 159));
  EXPECT_TRUE(FrameView::is_image_pixel(16, 159));
  EXPECT_TRUE(FrameView::is_image_pixel(0, 158));
  EXPECT_FALSE(FrameView::is_image_pixel(208, 0));
  EXPECT_FALSE(FrameView::is_image_pixel(-1, 0));
}

// What the view reads from a generated frame, checked bit-exactly on every target.
TEST(FrameView, GoldenDigestOfWhatTheViewReads) {
  const auto f = generated_frame(0xbeef);
  FrameView v;
  ASSERT_EQ(FrameView::make(f.data(), f.size(), openr_high_layer_geometry(), &v), Status::kOk);
  aibo::test::Digest pixels;
  std::vector<std::uint8_t> y_plane;
  for (int y = 0; y < v.height(); ++y) {
    for (int x = 0; x < v.width(); ++x) {
      YCbCr p{};
      ASSERT_EQ(v.pixel(x, y, &p), Status::kOk);
      pixels.add_u8(p.y).add_u8(p.cb).add_u8(p.cr).add_bool(FrameView::is_image_pixel(x, y));
      y_plane.push_back(v.y_row(y)[x]);
    }
  }
  aibo::test::Digest tags;
  tags.add_u16(v.frame_counter());
  for (int i = 0; i < FrameView::kCdtChannels; ++i) tags.add_u8(v.cdt_frequency(i));
  aibo::test::Golden g("hal_frame_view");
  EXPECT_TRUE(g.digest("pixels_y_cb_cr_isimage", pixels));
  EXPECT_TRUE(g.digest("tags", tags));
  EXPECT_TRUE(g.blocks("y_plane_by_row", y_plane.data(), y_plane.size(), 208));
}

}  // namespace
}  // namespace aibo::hal
