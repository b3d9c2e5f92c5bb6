// OPEN-R vectors as OVirtualRobotComm would deliver them, built in test memory.
#ifndef AIBO_TESTS_HAL_OPENR_FIXTURE_H
#define AIBO_TESTS_HAL_OPENR_FIXTURE_H

#include <OPENR/ODataFormats.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/RCRegion.h>

#include <array>
#include <cstddef>
#include <cstring>
#include <memory>
#include <vector>

#include "frame_fixture.h"
#include "hal/ers7/openr_decode.h"

namespace aibo::hal::test {

// 8-byte aligned storage for a vector of `bytes` bytes.
struct VectorBuffer {
  explicit VectorBuffer(std::size_t bytes) : words((bytes + 7) / 8, 0), size(bytes) {}
  void* data() { return words.data(); }
  template <typename T>
  T* as() { return static_cast<T*>(data()); }
  std::unique_ptr<RCRegion> region() {
    return std::make_unique<RCRegion>(1, 0, data(), size);
  }
  std::vector<std::uint64_t> words;
  std::size_t size;
};

inline std::size_t align8(std::size_t n) { return (n + 7) & ~std::size_t{7}; }

inline VectorBuffer image_vector(const std::vector<std::uint8_t>& frame, std::uint32_t frame_number,
                                 std::size_t width = 208, std::size_t height = 160,
                                 ODataType type = odataFBK_YCrCb_HPF) {
  const std::size_t data_offset = align8(offsetof(OFbkImageVectorData, info) + sizeof(OFbkImageInfo));
  VectorBuffer b(data_offset + frame.size());
  auto* v = b.as<OFbkImageVectorData>();
  v->vectorInfo.totalSize = b.size;
  v->vectorInfo.type = odataFBKIMAGE_VECTOR;
  v->vectorInfo.numData = 1;
  OFbkImageInfo* info = v->GetInfo(ofbkimageLAYER_H);
  info->type = type;
  info->frameNumber = frame_number;
  info->dataOffset = data_offset;
  info->dataSize = frame.size();
  info->width = width;
  info->height = height;
  std::memcpy(v->GetData(ofbkimageLAYER_H), frame.data(), frame.size());
  return b;
}

struct SensorSample {
  std::int32_t tilt, pan, nod, ax, ay, az;
  word signal = 0;
};

inline std::array<OPrimitiveID, ers7::kSensorSlots> sensor_ids() {
  std::array<OPrimitiveID, ers7::kSensorSlots> ids{};
  for (int s = 0; s < ers7::kSensorSlots; ++s) OPENR::OpenPrimitive(ers7::kSensorLocators[s], &ids[s]);
  return ids;
}

// The six sensors the binding reads, in the order given by `order`, plus `extra` other primitives
// (the real vector holds every sensor of the robot), numFrames = samples.size().
inline VectorBuffer sensor_vector(std::uint32_t first_frame, const std::vector<SensorSample>& samples,
                                  std::array<int, ers7::kSensorSlots> order = {5, 0, 3, 1, 4, 2},
                                  int extra = 2) {
  const int n = ers7::kSensorSlots + extra;
  const std::size_t info_offset = offsetof(OSensorFrameVectorData, info);
  const std::size_t data_offset = align8(info_offset + static_cast<std::size_t>(n) * sizeof(OSensorFrameInfo));
  VectorBuffer b(data_offset + static_cast<std::size_t>(n) * sizeof(OSensorFrameData));
  auto* v = b.as<OSensorFrameVectorData>();
  v->vectorInfo.totalSize = b.size;
  v->vectorInfo.type = odataSENSOR_FRAME_VECTOR;
  v->vectorInfo.numData = static_cast<std::size_t>(n);
  const auto ids = sensor_ids();
  for (int i = 0; i < n; ++i) {
    OSensorFrameInfo* info = v->GetInfo(i);
    info->frameNumber = first_frame;
    info->numFrames = samples.size();
    info->frameSize = sizeof(OSensorValue);
    info->dataOffset = data_offset + static_cast<std::size_t>(i) * sizeof(OSensorFrameData);
    info->dataSize = sizeof(OSensorFrameData);
    info->primitiveID = 1000 + static_cast<OPrimitiveID>(i);  // some other sensor
  }
  for (int s = 0; s < ers7::kSensorSlots; ++s) {
    const int i = order[static_cast<std::size_t>(s)] + extra;  // extras first, then the six
    OSensorFrameInfo* info = v->GetInfo(i);
    info->primitiveID = ids[static_cast<std::size_t>(s)];
    info->type = s < 3 ? odataJOINT_VALUE : odataACCELERATION;
    OSensorFrameData* d = v->GetData(i);
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const SensorSample& x = samples[k];
      const std::int32_t vals[ers7::kSensorSlots] = {x.tilt, x.pan, x.nod, x.ax, x.ay, x.az};
      d->frame[k].value = vals[s];
      d->frame[k].signal = x.signal;
    }
  }
  return b;
}

}  // namespace aibo::hal::test

#endif
