#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <vector>

#include "firmware/vision/run_length.h"
#include "firmware/vision/segmentation.h"
#include "firmware/vision/tmap_io.h"
#include "test_support/alloc_guard.h"
#include "test_support/golden.h"
#include "vision_host/vision_host.h"

namespace aibo::vision {
using test::Digest;
using test::Golden;
namespace {

std::unique_ptr<Cube64Nibble> chroma_cube() {
  auto c = std::make_unique<Cube64Nibble>();
  c->fill([](std::uint32_t iy, std::uint32_t icb, std::uint32_t icr) {
    if (icr >= 48) return Label::kPink;  // high Cr
    if (icb >= 48) return Label::kBlue;  // high Cb
    if (iy >= 48) return Label::kWhite;
    if (icr < 16) return Label::kGreen;
    return Label::kUnknown;
  });
  return c;
}

TEST(FrameView, RejectsBadFrames) {
  std::vector<std::uint8_t> buf(hal::openr::kFrameBytes, 0);
  YCbCrFrame f;
  EXPECT_EQ(openr_frame_view(buf.data(), buf.size(), 24, 208, 160, &f), FrameStatus::kOk);
  EXPECT_EQ(f.row_stride, 6 * 208);
  EXPECT_EQ(f.cr - f.y, 208);
  EXPECT_EQ(f.cb - f.y, 416);
  EXPECT_EQ(openr_frame_view(nullptr, buf.size(), 24, 208, 160, &f), FrameStatus::kNullFrame);
  EXPECT_EQ(openr_frame_view(buf.data(), buf.size(), 23, 208, 160, &f), FrameStatus::kWrongType);
  EXPECT_EQ(openr_frame_view(buf.data(), buf.size() - 1, 24, 208, 160, &f),
            FrameStatus::kWrongSize);
  EXPECT_EQ(openr_frame_view(buf.data(), buf.size(), 24, 416, 80, &f),
            FrameStatus::kWrongDimensions);
  EXPECT_EQ(openr_frame_view(buf.data(), buf.size(), 24, 0, 160, &f),
            FrameStatus::kWrongDimensions);
  EXPECT_EQ(openr_frame_view(buf.data(), 6 * 104 * 80, 24, 104, 80, &f), FrameStatus::kOk);
}

// ers7-target.md: "a test must prove a pure-Cr stimulus lands where it should". A frame whose Cr
// band (at +w in each row) is high and whose Cb band (+2w) is neutral must segment as high-Cr.
TEST(Segmentation, PureCrStimulusLandsOnCr) {
  host::HostImage img;
  img.width = 208;
  img.height = 160;
  img.y.assign(208 * 160, 100);
  img.cb.assign(208 * 160, 128);
  img.cr.assign(208 * 160, 128);
  for (int x = 0; x < 104; ++x)
    for (int y = 0; y < 160; ++y) img.cr[static_cast<std::size_t>(y * 208 + x)] = 230;
  const auto bytes = host::to_openr_frame(img);
  ASSERT_EQ(bytes[208 + 5], 230);  // OPEN-R: Cr at +w
  YCbCrFrame f;
  ASSERT_EQ(openr_frame_view(bytes.data(), bytes.size(), 24, 208, 160, &f), FrameStatus::kOk);
  auto cube = chroma_cube();
  auto labels = std::make_unique<LabelImage>();
  segment_frame(f, *cube, *labels);
  EXPECT_EQ(labels->at(10, 10), Label::kPink);
  EXPECT_EQ(labels->at(150, 10), Label::kUnknown);
  // The tag pixels of the last row are not image data.
  EXPECT_EQ(labels->at(5, 159), Label::kUnknown);
  EXPECT_EQ(labels->at(20, 159), Label::kPink);
}

TEST(Segmentation, FusedPassEqualsSeparatePasses) {
  host::SceneSpec spec;
  std::vector<std::uint8_t> truth;
  const auto img = host::synthetic_scene(spec, &truth);
  const auto bytes = host::to_openr_frame(img);
  YCbCrFrame f;
  ASSERT_EQ(openr_frame_view(bytes.data(), bytes.size(), 24, 208, 160, &f), FrameStatus::kOk);
  auto cube = chroma_cube();
  auto a = std::make_unique<LabelImage>();
  auto b = std::make_unique<LabelImage>();
  auto ra = std::make_unique<RunList>();
  auto rb = std::make_unique<RunList>();
  AIBO_EXPECT_NO_ALLOC(segment_frame(f, *cube, *a));
  encode_runs(*a, kAllLabels, *ra);
  AIBO_EXPECT_NO_ALLOC(segment_and_encode(f, *cube, kAllLabels, *b, *rb));
  EXPECT_EQ(std::memcmp(a->px, b->px, sizeof a->px), 0);
  ASSERT_EQ(ra->count, rb->count);
  EXPECT_EQ(std::memcmp(ra->runs, rb->runs, sizeof(aibo::vision::Run) * ra->count), 0);
  Golden g("vision_segmentation");
  EXPECT_TRUE(g.blocks("scene_labels", a->px, sizeof a->px, 208 * 16));
}

// The fused pass detects runs inside the lookup loop; it must still equal the two passes when the
// run pool overflows (whole rows dropped) and on the generic (non-208) path and the tag row.
TEST(Segmentation, FusedPassEqualsSeparatePassesOnOverflowAndSmallLayers) {
  auto cube = chroma_cube();
  for (int w : {208, 104}) {
    const int h = w == 208 ? 160 : 80;
    host::HostImage img;
    img.width = w;
    img.height = h;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const int k = (x + y + (x * y) % 3) % 3;  // pink, blue, unknown mixed pixel by pixel
        img.y.push_back(100);
        img.cb.push_back(k == 1 ? 230 : 128);
        img.cr.push_back(k == 0 ? 230 : 128);
      }
    const auto bytes = host::to_openr_frame(img);
    YCbCrFrame f;
    ASSERT_EQ(openr_frame_view(bytes.data(), bytes.size(), 24, w, h, &f), FrameStatus::kOk);
    auto a = std::make_unique<LabelImage>();
    auto b = std::make_unique<LabelImage>();
    auto ra = std::make_unique<RunList>();
    auto rb = std::make_unique<RunList>();
    for (LabelMask mask : {kAllLabels, kObjectLabels}) {
      segment_frame(f, *cube, *a);
      encode_runs(*a, mask, *ra);
      segment_and_encode(f, *cube, mask, *b, *rb);
      if (w == 208 && mask == kAllLabels) {
        EXPECT_TRUE(ra->truncated);
      }
      for (int y = 0; y < h; ++y) ASSERT_EQ(std::memcmp(a->px[y], b->px[y], w), 0) << y;
      ASSERT_EQ(ra->count, rb->count);
      ASSERT_EQ(ra->rows_complete, rb->rows_complete);
      ASSERT_EQ(ra->truncated, rb->truncated);
      EXPECT_EQ(std::memcmp(ra->runs, rb->runs, sizeof(aibo::vision::Run) * ra->count), 0);
      EXPECT_EQ(std::memcmp(ra->row_start, rb->row_start, sizeof ra->row_start[0] * (h + 1)), 0);
    }
  }
}

// The word path of the fused pass (OPEN-R layout, 4-aligned rows, dense cube: four pixels per
// word load, indices of two pixels built in one register, byte lanes in the CPU's byte order)
// against segment_frame() + encode_runs() (cube.lookup() pixel by pixel). Random bytes reach
// every cube cell and every bit of each band; cubes of several resolutions and both dense
// packings; a buffer offset by 1..3 bytes (the byte path) and by 4; with and without the tag row;
// masks; and random labels (~30,000 runs) that overflow the run pool.
template <typename Cube>
void expect_word_path_equals_separate_passes(std::uint32_t seed) {
  std::uint32_t s = seed;
  auto next = [&s] {
    s = s * 1664525u + 1013904223u;
    return s >> 24;
  };
  auto cube = std::make_unique<Cube>();
  // Mostly large uniform volumes (long runs), some speckle; cells outside 0..8 are not possible
  // through fill(), so the raw bytes get a few 0xff cells (never encoded) too.
  cube->fill([&](std::uint32_t iy, std::uint32_t icb, std::uint32_t icr) {
    const std::uint32_t r = next();
    if (r < 8) return static_cast<Label>(r % 9);
    return static_cast<Label>((iy * 3 + (icb >> 2) + (icr >> 3)) % 9);
  });
  if constexpr (Cube::kPacking == CubePacking::kByte) {
    for (std::uint32_t i = 0; i < Cube::kCells; i += 997) cube->dense_bytes_mut()[i] = 0xff;
  }
  constexpr int kW = 208, kH = 160, kStride = 6 * kW;
  std::vector<std::uint8_t> buf(kStride * kH + 8);
  auto a = std::make_unique<LabelImage>();
  auto b = std::make_unique<LabelImage>();
  auto ra = std::make_unique<RunList>();
  auto rb = std::make_unique<RunList>();
  for (int content = 0; content < 2; ++content) {
    // 0: smooth bands (long runs); 1: random bytes (every cell, pool overflow).
    for (int y = 0; y < kH; ++y)
      for (int k = 0; k < kStride; ++k) {
        const int x = k % kW;
        buf[static_cast<std::size_t>(y * kStride + k)] =
            content == 1 ? static_cast<std::uint8_t>(next())
                         : static_cast<std::uint8_t>((x * (k / kW + 1) + y * 3) & 0xff);
      }
    for (int offset : {0, 4, 1, 3}) {
      for (bool tag : {true, false}) {
        for (LabelMask mask : {kAllLabels, kObjectLabels, static_cast<LabelMask>(0xffff)}) {
          SCOPED_TRACE(testing::Message() << "content " << content << " offset " << offset
                                          << " tag " << tag << " mask " << mask);
          YCbCrFrame f;
          f.y = buf.data() + offset;
          f.cr = f.y + kW;
          f.cb = f.y + 2 * kW;
          f.width = kW;
          f.height = kH;
          f.row_stride = kStride;
          f.tag_row = tag;
          segment_frame(f, *cube, *a);
          encode_runs(*a, mask, *ra);
          std::memset(b->px, 0xee, sizeof b->px);
          AIBO_EXPECT_NO_ALLOC(segment_and_encode(f, *cube, mask, *b, *rb));
          if (content == 1 && mask != kObjectLabels) {
            EXPECT_TRUE(ra->truncated);
          }
          for (int y = 0; y < kH; ++y) ASSERT_EQ(std::memcmp(a->px[y], b->px[y], kW), 0) << y;
          ASSERT_EQ(ra->count, rb->count);
          ASSERT_EQ(ra->rows_complete, rb->rows_complete);
          ASSERT_EQ(ra->truncated, rb->truncated);
          ASSERT_EQ(std::memcmp(ra->runs, rb->runs, sizeof(aibo::vision::Run) * ra->count), 0);
          ASSERT_EQ(std::memcmp(ra->row_start, rb->row_start, sizeof ra->row_start[0] * (kH + 1)),
                    0);
        }
      }
    }
  }
}

// The word path keeps "this row did not fit" in its run count (a count above kMaxRuns): a pool
// that becomes exactly full at the end of a row keeps that row, and the next row, the first that
// does not fit, is dropped whole. 64 runs a row (63 of 3 pixels, one of 19, two labels
// alternating by Y) fill the 8,192 runs at the end of row 127.
TEST(Segmentation, WordPathKeepsTheRowThatFillsThePoolExactly) {
  auto cube = std::make_unique<DefaultCube>();
  cube->fill([](std::uint32_t iy, std::uint32_t, std::uint32_t) {
    return (iy & 1u) != 0 ? Label::kOrange : Label::kGreen;
  });
  constexpr int kW = 208, kH = 160, kStride = 6 * kW;
  static_assert(kMaxRuns == 128 * 64, "row 127 ends the pool");
  std::vector<std::uint32_t> storage(kStride * kH / 4);  // 4-aligned: the word path
  auto* buf = reinterpret_cast<std::uint8_t*>(storage.data());
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const int run = x < 189 ? x / 3 : 63;
      buf[y * kStride + x] = static_cast<std::uint8_t>((run & 1) != 0 ? 8 : 0);  // Y cell 1 / 0
      buf[y * kStride + kW + x] = 128;
      buf[y * kStride + 2 * kW + x] = 128;
    }
  YCbCrFrame f;
  f.y = buf;
  f.cr = f.y + kW;
  f.cb = f.y + 2 * kW;
  f.width = kW;
  f.height = kH;
  f.row_stride = kStride;
  f.tag_row = false;
  auto a = std::make_unique<LabelImage>();
  auto b = std::make_unique<LabelImage>();
  auto ra = std::make_unique<RunList>();
  auto rb = std::make_unique<RunList>();
  segment_frame(f, *cube, *a);
  encode_runs(*a, kAllLabels, *ra);
  AIBO_EXPECT_NO_ALLOC(segment_and_encode(f, *cube, kAllLabels, *b, *rb));
  EXPECT_EQ(ra->count, kMaxRuns);
  EXPECT_EQ(ra->rows_complete, 128);
  EXPECT_TRUE(ra->truncated);
  EXPECT_EQ(rb->count, ra->count);
  EXPECT_EQ(rb->rows_complete, ra->rows_complete);
  EXPECT_EQ(rb->truncated, ra->truncated);
  EXPECT_EQ(std::memcmp(ra->runs, rb->runs, sizeof(aibo::vision::Run) * ra->count), 0);
  EXPECT_EQ(std::memcmp(ra->row_start, rb->row_start, sizeof ra->row_start[0] * (kH + 1)), 0);
  EXPECT_EQ(std::memcmp(a->px, b->px, sizeof a->px), 0);
}

// The word path stores four labels at once: a label image that is only 2-aligned (its alignment
// as a type) takes the byte path and gives the same result.
TEST(Segmentation, WordPathNeedsAnAlignedLabelImage) {
  host::SceneSpec spec;
  const auto bytes = host::to_openr_frame(host::synthetic_scene(spec, nullptr));
  YCbCrFrame f;
  ASSERT_EQ(openr_frame_view(bytes.data(), bytes.size(), 24, 208, 160, &f), FrameStatus::kOk);
  auto cube = std::make_unique<DefaultCube>();
  cube->fill([](std::uint32_t iy, std::uint32_t icb, std::uint32_t icr) {
    return static_cast<Label>((iy / 4 + icb / 8 + icr / 8) % 9);
  });
  static_assert(alignof(LabelImage) <= 2, "the test needs a 2-aligned label image");
  std::vector<std::uint32_t> storage(sizeof(LabelImage) / 4 + 2);
  auto* odd = new (reinterpret_cast<std::uint8_t*>(storage.data()) + 2) LabelImage;
  auto a = std::make_unique<LabelImage>();
  auto ra = std::make_unique<RunList>();
  auto rb = std::make_unique<RunList>();
  segment_and_encode(f, *cube, kAllLabels, *a, *ra);
  segment_and_encode(f, *cube, kAllLabels, *odd, *rb);
  EXPECT_GT(ra->count, 100);
  EXPECT_EQ(std::memcmp(a->px, odd->px, sizeof a->px), 0);
  ASSERT_EQ(ra->count, rb->count);
  EXPECT_EQ(std::memcmp(ra->runs, rb->runs, sizeof(aibo::vision::Run) * ra->count), 0);
  odd->~LabelImage();
}

TEST(Segmentation, WordPathEqualsSeparatePasses) {
  expect_word_path_equals_separate_passes<DefaultCube>(1);
  expect_word_path_equals_separate_passes<Cube16Y64Byte>(2);
  expect_word_path_equals_separate_passes<Cube64Nibble>(3);
  expect_word_path_equals_separate_passes<ColourCube<CubeFormat<3, 2, 5, CubePacking::kByte>>>(4);
  expect_word_path_equals_separate_passes<ColourCube<CubeFormat<1, 8, 8, CubePacking::kNibble>>>(5);
}

// The five real ERS-7 frames through the imported 7general.tm (host: the frames are PNGs).
TEST(Segmentation, RealErs7FramesThroughTheImportedTable) {
#if !defined(AIBO_VISION_HAVE_PNG)
  GTEST_SKIP() << "no PNG reader on this target";
#else
  const std::string dir = test::shared_real_data_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/data/real absent";
  std::vector<std::uint8_t> tm, col;
  ASSERT_TRUE(host::read_file(dir + "/tekkotsu_ers7/thresholds/7general.tm", &tm));
  ASSERT_TRUE(host::read_file(dir + "/tekkotsu_ers7/thresholds/default.col", &col));
  TmapClasses classes;
  TmapView view;
  ASSERT_EQ(parse_col(reinterpret_cast<const char*>(col.data()), col.size(), classes),
            TmapStatus::kOk);
  ASSERT_EQ(parse_tmap(tm.data(), tm.size(), view), TmapStatus::kOk);
  const TmapClassMapping mapping[] = {{"green", Label::kGreen},   {"yellow", Label::kYellow},
                                      {"orange", Label::kOrange}, {"pink", Label::kPink},
                                      {"blue", Label::kBlue},     {"unsaturated", Label::kWhite}};
  auto cube = std::make_unique<DefaultCube>();
  ASSERT_EQ(import_tmap(view, classes, mapping, 6, *cube), TmapStatus::kOk);
  Golden g("vision_segmentation_real");
  auto labels = std::make_unique<LabelImage>();
  for (int i = 1; i <= 5; ++i) {
    host::HostImage img;
    ASSERT_TRUE(host::read_png_ycbcr(
        dir + "/tekkotsu_ers7/images/easytrain_test" + std::to_string(i) + ".png", &img));
    ASSERT_EQ(img.width, 208);
    ASSERT_EQ(img.height, 160);
    const auto bytes = host::to_openr_frame(img);
    YCbCrFrame f;
    ASSERT_EQ(openr_frame_view(bytes.data(), bytes.size(), 24, 208, 160, &f), FrameStatus::kOk);
    segment_frame(f, *cube, *labels);
    // The default cube (5 bits of Y) covers the table's 16 Y levels exactly, so segmentation
    // equals a direct look-up in the .tm table.
    for (int y = 0; y < 159; ++y)
      for (int x = 0; x < 208; ++x) {
        const std::size_t p = static_cast<std::size_t>(y * 208 + x);
        const std::uint8_t c = tmap_class_at(view, img.y[p], img.cb[p], img.cr[p]);
        Label want = Label::kUnknown;
        for (const auto& m : mapping)
          if (std::string(classes.classes[c].name) == m.class_name) want = m.label;
        ASSERT_EQ(labels->at(x, y), want) << i << ": " << x << "," << y;
      }
    EXPECT_TRUE(
        g.blocks("easytrain_test" + std::to_string(i), labels->px, sizeof labels->px, 208 * 32));
  }
#endif
}

}  // namespace
}  // namespace aibo::vision
