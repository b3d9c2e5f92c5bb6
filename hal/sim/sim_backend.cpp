#include "hal/sim/sim_backend.h"

#include <cstdlib>
#include <utility>

namespace aibo::hal::sim {

Status SimCamera::set_frame(const std::uint8_t* data, std::size_t bytes,
                            const FrameGeometry& geometry, std::uint32_t frame_number) {
  FrameView view;
  const Status s = FrameView::make(data, bytes, geometry, &view);
  if (s != Status::kOk) {
    ++rejected_;
    return s;
  }
  pending_ = view;
  stamp_ = FrameStamp{clock_.now_us(), frame_number};
  has_pending_ = true;
  return Status::kOk;
}

Status SimCamera::read_frame(FrameView* view, FrameStamp* stamp) {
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

Status SimMotion::send(const MotionCommand& command) {
  MotionCommand clean{};
  const Status s = sanitize_motion(command, &clean);
  if (has_pending_) ++replaced_;
  pending_ = clean;
  has_pending_ = true;
  ++sent_;
  if (s == Status::kClamped) ++clamped_;
  return s;
}

bool SimMotion::take(MotionCommand* out) {
  if (out == nullptr || !has_pending_) return false;
  *out = pending_;
  has_pending_ = false;
  return true;
}

void SimLog::write(const LogRecord& record) {
  if (records_.size() == kMaxRecords) {
    records_.pop_front();
    ++dropped_;
  }
  records_.push_back(record);
}

SimBackend::SimBackend(std::string storage_root)
    : storage(std::move(storage_root)), hal_{camera, sensors, motion, clock, storage, log} {}

SimBackend& backend() {
  const char* env = std::getenv("AIBO_SIM_STORAGE");
  static SimBackend instance(env != nullptr && *env != '\0' ? env : "aibo-sim-ms");
  return instance;
}

}  // namespace aibo::hal::sim
