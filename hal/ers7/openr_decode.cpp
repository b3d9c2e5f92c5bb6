#include "hal/ers7/openr_decode.h"

namespace aibo::hal::ers7 {
namespace {

// Copies a T at `offset` from `base` if it lies within `limit` bytes (overflow-safe).
template <typename T>
bool read_at(const void* base, std::size_t limit, std::size_t offset, T* out) {
  if (offset > limit || sizeof(T) > limit - offset) return false;
  std::memcpy(out, static_cast<const std::uint8_t*>(base) + offset, sizeof(T));
  return true;
}

// The usable size of a vector: its region, cut to the vector's own totalSize.
bool vector_limit(const void* vector, std::size_t region_bytes, ODataVectorInfo* info,
                  std::size_t* limit) {
  if (vector == nullptr || !read_at(vector, region_bytes, 0, info)) return false;
  *limit = info->totalSize < region_bytes ? info->totalSize : region_bytes;
  return true;
}

}  // namespace

Status decode_image(const OFbkImageVectorData* vector, std::size_t region_bytes, FrameView* view,
                    std::uint32_t* frame_number) {
  if (view == nullptr || frame_number == nullptr) return Status::kNullArgument;
  *view = FrameView();
  if (vector == nullptr) return Status::kNullArgument;
  ODataVectorInfo vi{};
  std::size_t limit = 0;
  if (!vector_limit(vector, region_bytes, &vi, &limit)) return Status::kBufferTooSmall;
  if (vi.numData < 1) return Status::kBadLayer;
  const std::size_t info_offset =
      offsetof(OFbkImageVectorData, info) +
      static_cast<std::size_t>(ofbkimageLAYER_H) * sizeof(OFbkImageInfo);
  OFbkImageInfo info{};
  if (!read_at(vector, limit, info_offset, &info)) return Status::kBufferTooSmall;
  if (info.dataOffset > limit || info.dataSize > limit - info.dataOffset) {
    return Status::kBufferTooSmall;
  }
  // Reject before narrowing: a width or height beyond int range is simply the wrong size.
  if (info.width > 0x7fffffffu || info.height == 0 || info.height > 0x7fffffffu) {
    return info.type != odataFBK_YCrCb_HPF ? Status::kBadType : Status::kBadSize;
  }
  const std::size_t stride = info.dataSize / info.height;
  FrameGeometry g{};
  g.data_type = info.type;
  g.layer = openr::Layer::kHigh;
  g.width = static_cast<std::int32_t>(info.width);
  g.height = static_cast<std::int32_t>(info.height);
  g.row_stride_bytes = stride > 0x7fffffffu ? -1 : static_cast<std::int32_t>(stride);
  const std::uint8_t* data = static_cast<const std::uint8_t*>(static_cast<const void*>(vector)) +
                             info.dataOffset;
  const Status s = FrameView::make(data, info.dataSize, g, view);
  if (s == Status::kOk) *frame_number = info.frameNumber;
  return s;
}

Status find_sensor_index(const OSensorFrameVectorData* vector, std::size_t region_bytes,
                         const OPrimitiveID (&ids)[kSensorSlots], SensorIndex* index) {
  if (index == nullptr) return Status::kNullArgument;
  ODataVectorInfo vi{};
  std::size_t limit = 0;
  if (!vector_limit(vector, region_bytes, &vi, &limit)) return Status::kBufferTooSmall;
  for (int s = 0; s < kSensorSlots; ++s) index->index[s] = -1;
  for (std::size_t i = 0; i < vi.numData; ++i) {
    OSensorFrameInfo info{};
    if (!read_at(vector, limit, offsetof(OSensorFrameVectorData, info) + i * sizeof(info),
                 &info)) {
      return Status::kBufferTooSmall;
    }
    for (int s = 0; s < kSensorSlots; ++s) {
      if (index->index[s] < 0 && info.primitiveID == ids[s] && i < 0x7fffffffu) {
        index->index[s] = static_cast<int>(i);
      }
    }
  }
  for (int s = 0; s < kSensorSlots; ++s) {
    if (index->index[s] < 0) return Status::kNotFound;
  }
  return Status::kOk;
}

Status decode_sensor_frames(const OSensorFrameVectorData* vector, std::size_t region_bytes,
                            const SensorIndex& index, SensorFrameQueue* queue, int* pushed) {
  if (queue == nullptr || pushed == nullptr) return Status::kNullArgument;
  *pushed = 0;
  ODataVectorInfo vi{};
  std::size_t limit = 0;
  if (!vector_limit(vector, region_bytes, &vi, &limit)) return Status::kBufferTooSmall;
  OSensorFrameInfo info[kSensorSlots];
  for (int s = 0; s < kSensorSlots; ++s) {
    const int i = index.index[s];
    if (i < 0 || static_cast<std::size_t>(i) >= vi.numData) return Status::kBadValue;
    const std::size_t at =
        offsetof(OSensorFrameVectorData, info) + static_cast<std::size_t>(i) * sizeof(info[s]);
    if (!read_at(vector, limit, at, &info[s])) return Status::kBufferTooSmall;
    if (info[s].numFrames < 1 || info[s].numFrames > osensorframeMAX_FRAMES ||
        info[s].numFrames != info[0].numFrames || info[s].frameNumber != info[0].frameNumber) {
      return Status::kBadValue;
    }
  }
  bool clamped = false;
  bool invalid = false;
  const int frames = static_cast<int>(info[0].numFrames);
  for (int k = 0; k < frames; ++k) {
    OSensorValue v[kSensorSlots];
    bool ok = true;
    for (int s = 0; s < kSensorSlots; ++s) {
      const std::size_t at = info[s].dataOffset + static_cast<std::size_t>(k) * sizeof(v[s]);
      if (info[s].dataOffset > limit || !read_at(vector, limit, at, &v[s])) {
        return Status::kBufferTooSmall;
      }
      ok = ok && v[s].signal != osensorframeINVALID_SIGNAL;
    }
    if (!ok) {
      invalid = true;
      continue;
    }
    SensorFrame f{};
    // OPEN-R frame numbers are 32-bit and wrap after 397 days of 8 ms frames; so does this.
    f.frame_number = static_cast<std::uint32_t>(info[0].frameNumber + static_cast<longword>(k));
    f.timestamp_us = static_cast<std::uint64_t>(f.frame_number) * kSensorFramePeriodUs;
    f.head = HeadAngles{v[kSlotTilt].value, v[kSlotPan].value, v[kSlotNod].value};
    f.body_accel = Acceleration{v[kSlotAccelX].value, v[kSlotAccelY].value, v[kSlotAccelZ].value};
    clamped |= queue->push(f) == Status::kClamped;
    ++*pushed;
  }
  if (invalid) return Status::kBadValue;
  return clamped ? Status::kClamped : Status::kOk;
}

Status encode_head_command(OCommandVectorData* vector, const OPrimitiveID (&joint_ids)[kHeadJoints],
                           const HeadAngles& from, const HeadAngles& to, int frames) {
  if (vector == nullptr) return Status::kNullArgument;
  if (frames < 1 || frames > static_cast<int>(ocommandMAX_FRAMES)) return Status::kOutOfRange;
  if (vector->vectorInfo.maxNumData < static_cast<std::size_t>(kHeadJoints)) {
    return Status::kBufferTooSmall;
  }
  if (check_head_angles(from) != Status::kOk || check_head_angles(to) != Status::kOk) {
    return Status::kOutOfRange;
  }
  vector->SetNumData(kHeadJoints);
  const std::int32_t a[kHeadJoints] = {from.tilt_urad, from.pan_urad, from.nod_urad};
  const std::int32_t b[kHeadJoints] = {to.tilt_urad, to.pan_urad, to.nod_urad};
  for (int j = 0; j < kHeadJoints; ++j) {
    OCommandInfo* info = vector->GetInfo(j);
    info->Set(odataJOINT_COMMAND2, joint_ids[j], static_cast<std::size_t>(frames));
    OCommandData* data = vector->GetData(j);
    // |b - a| < 2^23 (joint ranges are < 4 rad) and k + 1 <= 16: the product fits 32 bits; 64
    // are used anyway so the bound is not load-bearing. Division truncates towards zero.
    const std::int64_t delta = static_cast<std::int64_t>(b[j]) - a[j];
    for (int k = 0; k < frames; ++k) {
      OJointCommandValue2 v{};
      v.value = static_cast<slongword>(a[j] + delta * (k + 1) / frames);
      std::memcpy(&data->value[k], &v, sizeof(v));
    }
  }
  return Status::kOk;
}

}  // namespace aibo::hal::ers7
