#include "hal/ers7/openr_backend.h"

#include <OPENR/OPENRAPI.h>

namespace aibo::hal::ers7 {

Status OpenrCamera::read_frame(FrameView* view, FrameStamp* stamp) {
  if (view == nullptr || stamp == nullptr) return Status::kNullArgument;
  if (!has_pending_) {
    *view = FrameView();
    return Status::kNotReady;
  }
  *view = pending_;
  *stamp = stamp_;
  has_pending_ = false;
  return Status::kOk;
}

Status OpenrMotion::send(const MotionCommand& command) {
  MotionCommand clean{};
  const Status s = sanitize_motion(command, &clean);
  if ((clean.flags & kHasHead) != 0) {
    head_ = clean.head;
    has_head_ = true;
  }
  if ((clean.flags & kHasWalk) != 0) {
    walk_ = clean.walk;
    has_walk_ = true;
  }
  if (s == Status::kClamped && clamped_ != UINT32_MAX) ++clamped_;
  return s;
}

bool OpenrMotion::take_head(HeadAngles* out) {
  if (out == nullptr || !has_head_) return false;
  *out = head_;
  has_head_ = false;
  return true;
}

bool OpenrMotion::take_walk(WalkRequest* out) {
  if (out == nullptr || !has_walk_) return false;
  *out = walk_;
  has_walk_ = false;
  return true;
}

std::uint64_t OpenrClock::now_us() const {
  SystemTime t{};
  if (OPENR::GetTime(&t) != oSUCCESS) return 0;
  return static_cast<std::uint64_t>(t.seconds) * 1000000u + t.useconds;
}

void RamLog::write(const LogRecord& record) {
  if (count_ == kRamLogRecords) {
    head_ = (head_ + 1) % kRamLogRecords;
    --count_;
    if (dropped_ != UINT32_MAX) ++dropped_;
  }
  records_[(head_ + count_) % kRamLogRecords] = record;
  ++count_;
}

const LogRecord* RamLog::at(int i) const {
  if (i < 0 || i >= count_) return nullptr;
  return &records_[(head_ + i) % kRamLogRecords];
}

namespace {
OpenrCamera g_camera;
OpenrSensors g_sensors;
OpenrMotion g_motion;
OpenrClock g_clock;
MsStorage g_storage{&memory_stick_port};
RamLog g_log;
const Hal g_hal{g_camera, g_sensors, g_motion, g_clock, g_storage, g_log};
}  // namespace

OpenrCamera& camera() { return g_camera; }
OpenrSensors& sensors() { return g_sensors; }
OpenrMotion& motion() { return g_motion; }
RamLog& log() { return g_log; }
MsStorage& storage() { return g_storage; }
const Hal& hal() { return g_hal; }

}  // namespace aibo::hal::ers7
