// OPEN-R messages <-> HAL data: the checks and conversions the ERS-7 binding runs on every
// image, sensor buffer and joint command, kept apart from the OObject glue so they can be tested
// on their own and read without the message plumbing.
//
// Every incoming vector is read with explicit bounds: `region_bytes` is the size of the shared
// region the message came in (RCRegion::Size()); no header, info or data record is read unless
// it lies inside both the region and the vector's own totalSize. Records are copied out with
// memcpy (no type punning, no alignment assumption). Units stay OPEN-R's: micro-radians for
// joints, 10^-6 m/s^2 for acceleration; sensor timestamps are frame_number * 8 ms.
// Source for the formats: ../shared/docs/ers7-target.md and the public OPEN-R API description.
#ifndef AIBO_HAL_ERS7_OPENR_DECODE_H
#define AIBO_HAL_ERS7_OPENR_DECODE_H

#include <cstddef>
#include <cstdint>

#include <OPENR/ODataFormats.h>

#include "hal/frame_view.h"
#include "hal/joint_limits.h"
#include "hal/sensors.h"

namespace aibo::hal::ers7 {

// Checks the H layer of an image vector and makes the view over it (no copy).
// kBufferTooSmall: header, info or data outside the region; kBadLayer: no H layer in the vector;
// then the FrameView checks (type, size, stride; stride = dataSize / height).
Status decode_image(const OFbkImageVectorData* vector, std::size_t region_bytes, FrameView* view,
                    std::uint32_t* frame_number);

// The sensors the binding reads, in this order.
enum SensorSlot : int { kSlotTilt = 0, kSlotPan, kSlotNod, kSlotAccelX, kSlotAccelY, kSlotAccelZ,
                        kSensorSlots };

// OPEN-R primitive locators of the slots (ers7-target.md; accelerometer locators as public ERS-7
// code names them: a1 forward, a2 left, a3 up; the axis signs are unconfirmed).
inline constexpr const char* kSensorLocators[kSensorSlots] = {
    "PRM:/r1/c1-Joint2:11", "PRM:/r1/c1/c2-Joint2:12", "PRM:/r1/c1/c2/c3-Joint2:13",
    "PRM:/a1-Sensor:a1",    "PRM:/a2-Sensor:a2",       "PRM:/a3-Sensor:a3",
};

struct SensorIndex {
  int index[kSensorSlots];  // position of each slot's primitive in the sensor vector
};

// Finds each primitive id in the vector (kNotFound if one is missing).
Status find_sensor_index(const OSensorFrameVectorData* vector, std::size_t region_bytes,
                         const OPrimitiveID (&ids)[kSensorSlots], SensorIndex* index);

// Splits one sensor buffer (1..16 frames, 4 on the ERS-7) into SensorFrames pushed onto `queue`.
// kBadValue: the slots disagree on frame count or number, or a count is out of range (nothing
// pushed); a frame with an invalid signal is skipped and the call returns kBadValue after pushing
// the valid ones; otherwise kClamped if any head angle was clamped, else kOk. *pushed counts them.
Status decode_sensor_frames(const OSensorFrameVectorData* vector, std::size_t region_bytes,
                            const SensorIndex& index, SensorFrameQueue* queue, int* pushed);

inline constexpr int kHeadJoints = 3;  // tilt, pan, nod
// One camera frame (33 ms) of 8 ms command frames, so a target is reached by the next image.
inline constexpr int kHeadCommandFrames = 4;

// Fills a command vector made for kHeadJoints primitives: `frames` frames per joint stepping
// linearly from `from` to `to` (both within the joint limits; the last frame is exactly `to`).
Status encode_head_command(OCommandVectorData* vector, const OPrimitiveID (&joint_ids)[kHeadJoints],
                           const HeadAngles& from, const HeadAngles& to, int frames);

}  // namespace aibo::hal::ers7

#endif
