#include "hal/ers7/openr_decode.h"

#include <gtest/gtest.h>

#include "openr_fixture.h"
#include "openr_shim/kernel.h"
#include "test_support/alloc_guard.h"

namespace aibo::hal::ers7 {
namespace {

using hal::test::image_vector;
using hal::test::sensor_vector;
using hal::test::SensorSample;

TEST(DecodeImage, AcceptsTheHighLayerWithoutCopying) {
  const auto frame = hal::test::generated_frame(0x0203);
  auto b = image_vector(frame, 77);
  FrameView v;
  std::uint32_t n = 0;
  Status s = Status::kCount;
  AIBO_EXPECT_NO_ALLOC(s = decode_image(b.as<OFbkImageVectorData>(), b.size, &v, &n));
  ASSERT_EQ(s, Status::kOk);
  EXPECT_EQ(n, 77u);
  EXPECT_EQ(v.data(), b.as<OFbkImageVectorData>()->GetData(ofbkimageLAYER_H));
  EXPECT_EQ(v.frame_counter(), 0x0203);
  YCbCr p{};
  ASSERT_EQ(v.pixel(11, 22, &p), Status::kOk);
  EXPECT_EQ(p.cr, hal::test::gen_cr(11, 22));
  EXPECT_EQ(p.cb, hal::test::gen_cb(11, 22));
}

TEST(DecodeImage, RejectsBadImagesWithoutReadingOutside) {
  const auto frame = hal::test::generated_frame();
  FrameView v;
  std::uint32_t n = 0;
  {
    auto b = image_vector(frame, 1, 208, 160, odataFBK_YCrCb);
    EXPECT_EQ(decode_image(b.as<OFbkImageVectorData>(), b.size, &v, &n), Status::kBadType);
  }
  {
    auto b = image_vector(frame, 1, 104, 80);
    EXPECT_EQ(decode_image(b.as<OFbkImageVectorData>(), b.size, &v, &n), Status::kBadSize);
  }
  {
    auto b = image_vector(frame, 1, 208, 0);
    EXPECT_EQ(decode_image(b.as<OFbkImageVectorData>(), b.size, &v, &n), Status::kBadSize);
  }
  {
    // Three bands only (a layer without the high-frequency bands): stride 3w.
    std::vector<std::uint8_t> half(frame.begin(), frame.begin() + frame.size() / 2);
    auto b = image_vector(half, 1);
    EXPECT_EQ(decode_image(b.as<OFbkImageVectorData>(), b.size, &v, &n), Status::kBadStride);
  }
  {
    auto b = image_vector(frame, 1);
    // The region ends before the data does (a truncated message).
    EXPECT_EQ(decode_image(b.as<OFbkImageVectorData>(), b.size - 1, &v, &n),
              Status::kBufferTooSmall);
    EXPECT_EQ(decode_image(b.as<OFbkImageVectorData>(), 16, &v, &n), Status::kBufferTooSmall);
    // totalSize says less than the region.
    b.as<OFbkImageVectorData>()->vectorInfo.totalSize = 1000;
    EXPECT_EQ(decode_image(b.as<OFbkImageVectorData>(), b.size, &v, &n), Status::kBufferTooSmall);
  }
  {
    auto b = image_vector(frame, 1);
    b.as<OFbkImageVectorData>()->GetInfo(0)->dataOffset = SIZE_MAX - 10;  // would wrap
    EXPECT_EQ(decode_image(b.as<OFbkImageVectorData>(), b.size, &v, &n), Status::kBufferTooSmall);
  }
  {
    auto b = image_vector(frame, 1);
    b.as<OFbkImageVectorData>()->vectorInfo.numData = 0;
    EXPECT_EQ(decode_image(b.as<OFbkImageVectorData>(), b.size, &v, &n), Status::kBadLayer);
  }
  EXPECT_EQ(decode_image(nullptr, 100, &v, &n), Status::kNullArgument);
  EXPECT_FALSE(v.valid());
}

class DecodeSensors : public ::testing::Test {
 protected:
  void SetUp() override {
    openr_shim::reset();
    const auto a = hal::test::sensor_ids();
    for (int s = 0; s < kSensorSlots; ++s) ids[s] = a[static_cast<std::size_t>(s)];
  }
  OPrimitiveID ids[kSensorSlots] = {};
};

TEST_F(DecodeSensors, SplitsABufferIntoFourEightMillisecondFrames) {
  const std::int32_t tilt = degrees_to_urad(-30), nod = degrees_to_urad(10);
  std::vector<SensorSample> samples;
  for (int k = 0; k < 4; ++k) samples.push_back({tilt, 1000 * k, nod, 1, -9806650 + k, 3});
  auto b = sensor_vector(500, samples);
  SensorIndex index{};
  ASSERT_EQ(find_sensor_index(b.as<OSensorFrameVectorData>(), b.size, ids, &index), Status::kOk);
  SensorFrameQueue q;
  int pushed = 0;
  Status s = Status::kCount;
  AIBO_EXPECT_NO_ALLOC(s = decode_sensor_frames(b.as<OSensorFrameVectorData>(), b.size, index, &q,
                                                &pushed));
  ASSERT_EQ(s, Status::kOk);
  ASSERT_EQ(pushed, 4);
  for (int k = 0; k < 4; ++k) {
    SensorFrame f{};
    ASSERT_EQ(q.pop(&f), Status::kOk);
    EXPECT_EQ(f.frame_number, 500u + static_cast<std::uint32_t>(k));
    EXPECT_EQ(f.timestamp_us, (500u + static_cast<std::uint64_t>(k)) * 8000u);
    EXPECT_EQ(f.head, (HeadAngles{tilt, 1000 * k, nod}));
    EXPECT_EQ(f.body_accel.x_um_s2, 1);
    EXPECT_EQ(f.body_accel.y_um_s2, -9806650 + k);
    EXPECT_EQ(f.body_accel.z_um_s2, 3);
    EXPECT_EQ(f.clamped_joints, 0);
  }
}

TEST_F(DecodeSensors, OutOfRangeJointsAreClampedAndFlagged) {
  auto b = sensor_vector(0, {{degrees_to_urad(5), degrees_to_urad(-95), 0, 0, 0, 0}});
  SensorIndex index{};
  ASSERT_EQ(find_sensor_index(b.as<OSensorFrameVectorData>(), b.size, ids, &index), Status::kOk);
  SensorFrameQueue q;
  int pushed = 0;
  EXPECT_EQ(decode_sensor_frames(b.as<OSensorFrameVectorData>(), b.size, index, &q, &pushed),
            Status::kClamped);
  SensorFrame f{};
  ASSERT_EQ(q.pop(&f), Status::kOk);
  EXPECT_EQ(f.head, (HeadAngles{0, ers7::kPanMinUrad, 0}));
  EXPECT_EQ(f.clamped_joints, kTiltBit | kPanBit);
}

TEST_F(DecodeSensors, BadBuffersAreRejected) {
  std::vector<SensorSample> four(4, SensorSample{0, 0, 0, 0, 0, 0});
  SensorIndex index{};
  SensorFrameQueue q;
  int pushed = 0;
  {
    auto b = sensor_vector(0, four, {0, 1, 2, 3, 4, 5}, 0);
    ASSERT_EQ(find_sensor_index(b.as<OSensorFrameVectorData>(), b.size, ids, &index), Status::kOk);
    // An invalid signal in frame 2: the other three still arrive.
    b.as<OSensorFrameVectorData>()->GetData(1)->frame[2].signal = osensorframeINVALID_SIGNAL;
    EXPECT_EQ(decode_sensor_frames(b.as<OSensorFrameVectorData>(), b.size, index, &q, &pushed),
              Status::kBadValue);
    EXPECT_EQ(pushed, 3);
    // Slots that disagree on the frame count: nothing.
    b.as<OSensorFrameVectorData>()->GetInfo(4)->numFrames = 3;
    EXPECT_EQ(decode_sensor_frames(b.as<OSensorFrameVectorData>(), b.size, index, &q, &pushed),
              Status::kBadValue);
    EXPECT_EQ(pushed, 0);
    b.as<OSensorFrameVectorData>()->GetInfo(4)->numFrames = 4;
    b.as<OSensorFrameVectorData>()->GetData(1)->frame[2].signal = 0;
    // A region that ends inside the last sensor's frames (frames 1..3 outside).
    const std::size_t cut = b.size - sizeof(OSensorFrameData) + sizeof(OSensorValue);
    EXPECT_EQ(decode_sensor_frames(b.as<OSensorFrameVectorData>(), cut, index, &q, &pushed),
              Status::kBufferTooSmall);
    // A frame count beyond osensorframeMAX_FRAMES.
    for (int i = 0; i < 6; ++i) b.as<OSensorFrameVectorData>()->GetInfo(i)->numFrames = 17;
    EXPECT_EQ(decode_sensor_frames(b.as<OSensorFrameVectorData>(), b.size, index, &q, &pushed),
              Status::kBadValue);
  }
  {
    auto b = sensor_vector(0, four);
    b.as<OSensorFrameVectorData>()->GetInfo(3)->primitiveID = 4242;  // a slot's sensor missing
    EXPECT_EQ(find_sensor_index(b.as<OSensorFrameVectorData>(), b.size, ids, &index),
              Status::kNotFound);
    b.as<OSensorFrameVectorData>()->vectorInfo.numData = 1000000;  // infos beyond the region
    EXPECT_EQ(find_sensor_index(b.as<OSensorFrameVectorData>(), b.size, ids, &index),
              Status::kBufferTooSmall);
  }
}

TEST(EncodeHead, StepsLinearlyAndEndsOnTheTarget) {
  openr_shim::reset();
  MemoryRegionID id = 0;
  OCommandVectorData* v = nullptr;
  ASSERT_EQ(OPENR::NewCommandVectorData(kHeadJoints, &id, &v), oSUCCESS);
  const OPrimitiveID joints[kHeadJoints] = {1, 2, 3};
  const HeadAngles from{degrees_to_urad(-10), 0, 0};
  const HeadAngles to{degrees_to_urad(-20), degrees_to_urad(30), degrees_to_urad(10)};
  Status s = Status::kCount;
  AIBO_EXPECT_NO_ALLOC(s = encode_head_command(v, joints, from, to, kHeadCommandFrames));
  ASSERT_EQ(s, Status::kOk);
  EXPECT_EQ(v->vectorInfo.numData, 3u);
  const std::int32_t a[3] = {from.tilt_urad, from.pan_urad, from.nod_urad};
  const std::int32_t e[3] = {to.tilt_urad, to.pan_urad, to.nod_urad};
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(v->GetInfo(j)->type, odataJOINT_COMMAND2);
    EXPECT_EQ(v->GetInfo(j)->primitiveID, joints[j]);
    EXPECT_EQ(v->GetInfo(j)->numFrames, 4u);
    for (int k = 0; k < 4; ++k) {
      const std::int64_t expect = a[j] + (static_cast<std::int64_t>(e[j]) - a[j]) * (k + 1) / 4;
      EXPECT_EQ(v->GetData(j)->value[k].value[0], expect) << j << " " << k;
    }
  }
  EXPECT_EQ(encode_head_command(v, joints, from, to, 0), Status::kOutOfRange);
  EXPECT_EQ(encode_head_command(v, joints, from, to, 17), Status::kOutOfRange);
  EXPECT_EQ(encode_head_command(v, joints, from, HeadAngles{1, 0, 0}, 4), Status::kOutOfRange);
  EXPECT_EQ(encode_head_command(nullptr, joints, from, to, 4), Status::kNullArgument);
}

}  // namespace
}  // namespace aibo::hal::ers7
