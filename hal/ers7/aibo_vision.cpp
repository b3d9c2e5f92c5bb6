#include "hal/ers7/aibo_vision.h"

#include <OPENR/OPENRAPI.h>

#include <new>

#include "hal/ers7/openr_backend.h"

namespace {
using aibo::hal::Status;
namespace ers7 = aibo::hal::ers7;

// Codes of this binding's log records (LogSource::kOpenrBinding).
enum LogWhat : std::uint16_t { kLogImage = 1, kLogSensor = 2, kLogInit = 3, kLogCommand = 4 };

constexpr const char* kHeadLocators[ers7::kHeadJoints] = {
    ers7::kSensorLocators[ers7::kSlotTilt], ers7::kSensorLocators[ers7::kSlotPan],
    ers7::kSensorLocators[ers7::kSlotNod]};

std::size_t region_size(const ONotifyEvent& event) {
  const RCRegion* r = event.RCData(0);
  return r != nullptr ? r->Size() : 0;
}
}  // namespace

AiboVision::AiboVision()
    : subject(), observer(), sensor_ids_(), joint_ids_(), sensor_index_(),
      sensor_index_known_(false), command_vector_(), command_region_(), region_storage_(),
      next_region_(0), head_ready_(false), walk_ready_(false), has_last_target_(false),
      last_target_(), pending_head_(), has_pending_head_(false), stats_() {}

void AiboVision::log_status(Status s, std::uint16_t what, std::int32_t value) {
  aibo::hal::LogRecord r{};
  r.timestamp_us = ers7::hal().clock.now_us();
  r.source = aibo::hal::LogSource::kOpenrBinding;
  r.code = static_cast<std::uint16_t>(s);
  r.level = aibo::hal::succeeded(s) ? aibo::hal::LogLevel::kInfo : aibo::hal::LogLevel::kWarning;
  r.values[0] = what;
  r.values[1] = value;
  ers7::log().write(r);
}

OStatus AiboVision::DoInit(const OSystemEvent&) {
  NEW_ALL_SUBJECT_AND_OBSERVER;
  REGISTER_ALL_ENTRY;
  SET_ALL_READY_AND_NOTIFY_ENTRY;

  for (int s = 0; s < ers7::kSensorSlots; ++s) {
    if (OPENR::OpenPrimitive(ers7::kSensorLocators[s], &sensor_ids_[s]) != oSUCCESS) {
      log_status(Status::kNotFound, kLogInit, s);
      return oFAIL;
    }
  }
  for (int j = 0; j < ers7::kHeadJoints; ++j) {
    if (OPENR::OpenPrimitive(kHeadLocators[j], &joint_ids_[j]) != oSUCCESS) {
      log_status(Status::kNotFound, kLogInit, 16 + j);
      return oFAIL;
    }
  }
  for (int b = 0; b < kCommandRegions; ++b) {
    MemoryRegionID id = 0;
    OCommandVectorData* v = nullptr;
    if (OPENR::NewCommandVectorData(ers7::kHeadJoints, &id, &v) != oSUCCESS || v == nullptr) {
      log_status(Status::kNoSpace, kLogInit, 32 + b);
      return oFAIL;
    }
    command_vector_[b] = v;
    // Placement in this object's own storage: no heap. The region lives as long as the object.
    command_region_[b] = new (region_storage_[b])
        RCRegion(v->vectorInfo.memRegionID, v->vectorInfo.offset, static_cast<void*>(v),
                 v->vectorInfo.totalSize);
  }
  stats_ = Stats{};
  sensor_index_known_ = false;
  has_last_target_ = false;
  has_pending_head_ = false;
  ers7::sensors().queue().clear();
  ers7::camera().clear();
  ers7::motion().clear();
  return oSUCCESS;
}

OStatus AiboVision::DoStart(const OSystemEvent&) {
  OPENR::SetMotorPower(opowerON);
  for (int j = 0; j < ers7::kHeadJoints; ++j) OPENR::EnableJointGain(joint_ids_[j]);
  ENABLE_ALL_SUBJECT;
  ASSERT_READY_TO_ALL_OBSERVER;
  return oSUCCESS;
}

OStatus AiboVision::DoStop(const OSystemEvent&) {
  DISABLE_ALL_SUBJECT;
  DEASSERT_READY_TO_ALL_OBSERVER;
  head_ready_ = false;
  walk_ready_ = false;
  return oSUCCESS;
}

OStatus AiboVision::DoDestroy(const OSystemEvent&) {
  DELETE_ALL_SUBJECT_AND_OBSERVER;
  return oSUCCESS;
}

void AiboVision::NotifySensor(const ONotifyEvent& event) {
  ++stats_.sensor_buffers;
  const auto* v = static_cast<const OSensorFrameVectorData*>(event.Data(0));
  const std::size_t bytes = region_size(event);
  Status s = Status::kOk;
  if (!sensor_index_known_) {
    s = ers7::find_sensor_index(v, bytes, sensor_ids_, &sensor_index_);
    sensor_index_known_ = s == Status::kOk;
  }
  if (sensor_index_known_) {
    int pushed = 0;
    s = ers7::decode_sensor_frames(v, bytes, sensor_index_, &ers7::sensors().queue(), &pushed);
    stats_.sensor_frames += static_cast<std::uint32_t>(pushed);
  }
  if (!aibo::hal::succeeded(s)) {
    ++stats_.sensor_rejected;
    log_status(s, kLogSensor, static_cast<std::int32_t>(stats_.sensor_buffers));
  }
  observer[event.ObsIndex()]->AssertReady();
}

void AiboVision::NotifyImage(const ONotifyEvent& event) {
  aibo::hal::FrameView view;
  std::uint32_t frame_number = 0;
  const Status s = ers7::decode_image(static_cast<const OFbkImageVectorData*>(event.Data(0)),
                                      region_size(event), &view, &frame_number);
  stats_.last_image_status = s;
  if (s != Status::kOk) {
    ++stats_.images_rejected;
    log_status(s, kLogImage, static_cast<std::int32_t>(stats_.images_rejected));
  } else {
    ++stats_.images;
    const aibo::hal::FrameStamp stamp{ers7::hal().clock.now_us(), frame_number};
    ers7::camera().accept(view, stamp);
    aibo::hal::SensorSnapshot snapshot{};
    static_cast<void>(ers7::sensors().latest(&snapshot));  // zeros before the first sensor frame
    const aibo::hal::MotionCommand command = ers7::frame_consumer().on_frame(view, stamp, snapshot);
    static_cast<void>(ers7::motion().send(command));
    ers7::camera().clear();  // the view dies with this message
    flush_motion();
  }
  observer[event.ObsIndex()]->AssertReady();
}

void AiboVision::flush_motion() {
  aibo::hal::HeadAngles target{};
  if (ers7::motion().take_head(&target)) {
    pending_head_ = target;
    has_pending_head_ = true;
  }
  if (has_pending_head_) {
    RCRegion* region = command_region_[next_region_];
    // Reference count 1: only this object holds the region, the effector has let it go.
    if (!head_ready_ || region == nullptr || region->NumberOfReference() > 1) {
      ++stats_.head_busy;
    } else {
      // Before the first command the head moves from the measured position (or the target).
      aibo::hal::HeadAngles from = pending_head_;
      if (has_last_target_) {
        from = last_target_;
      } else {
        aibo::hal::SensorSnapshot snap{};
        if (ers7::sensors().latest(&snap) == Status::kOk) from = snap.head;
      }
      const Status e = ers7::encode_head_command(command_vector_[next_region_], joint_ids_, from,
                                                 pending_head_, ers7::kHeadCommandFrames);
      if (e == Status::kOk) {
        subject[sbjHeadCommand]->SetData(region);
        subject[sbjHeadCommand]->NotifyObservers();
        ++stats_.head_commands;
        head_ready_ = false;
        last_target_ = pending_head_;
        has_last_target_ = true;
        next_region_ = (next_region_ + 1) % kCommandRegions;
      } else {
        log_status(e, kLogCommand, 0);
      }
      has_pending_head_ = false;
    }
  }
  if (walk_ready_) {
    aibo::hal::WalkRequest walk{};
    if (ers7::motion().take_walk(&walk)) {
      subject[sbjWalk]->SetData(&walk, sizeof(walk));
      subject[sbjWalk]->NotifyObservers();
      ++stats_.walk_requests;
      walk_ready_ = false;
    }
  }
}

void AiboVision::ReadyHeadCommand(const OReadyEvent& event) {
  head_ready_ = event.IsAssert();
  if (head_ready_) flush_motion();
}

void AiboVision::ReadyWalk(const OReadyEvent& event) {
  walk_ready_ = event.IsAssert();
  if (walk_ready_) flush_motion();
}
