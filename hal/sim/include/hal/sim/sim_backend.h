// Host-simulator backend of the HAL: every interface implemented over memory the simulator
// controls, so host_sim drives the firmware through exactly the interfaces the robot uses.
//
// - SimClock: the simulator owns time; it only moves in advance_us().
// - SimCamera: the simulator hands over a rendered OPEN-R layer buffer (set_frame); it is checked
//   like a robot frame and read once by the firmware. The buffer must outlive the next set_frame.
// - SimSensors: the simulator pushes 8 ms SensorFrames (clamped to the joint limits on entry).
// - SimMotion: the firmware's sanitised commands; the simulator takes the newest with take().
// - HostDirStorage: named files in a host directory; replace() writes a private temporary file,
//   flushes it and renames it over the old one (POSIX rename is atomic). A capacity limit and a
//   "cut the power after N bytes" fault let tests prove the no-loss promise.
// - SimLog: records kept in memory (bounded; the oldest drop first and are counted).
// SimBackend bundles one of each and a Hal over them; sim::backend() is the file-static instance
// host_sim uses (AP_HAL style), tests may make their own.
#ifndef AIBO_HAL_SIM_SIM_BACKEND_H
#define AIBO_HAL_SIM_SIM_BACKEND_H

#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>

#include "hal/hal.h"

namespace aibo::hal::sim {

class SimClock final : public Clock {
 public:
  SimClock() = default;
  std::uint64_t now_us() const override { return now_us_; }
  void advance_us(std::uint64_t delta_us) { now_us_ += delta_us; }

 private:
  std::uint64_t now_us_ = 0;
};

class SimCamera final : public Camera {
 public:
  explicit SimCamera(const Clock& clock) : clock_(clock) {}
  // Checks the buffer (FrameView::make); on success it becomes the pending frame, stamped now.
  Status set_frame(const std::uint8_t* data, std::size_t bytes, const FrameGeometry& geometry,
                   std::uint32_t frame_number);
  Status read_frame(FrameView* view, FrameStamp* stamp) override;
  std::uint32_t rejected() const { return rejected_; }

 private:
  const Clock& clock_;
  FrameView pending_;
  FrameStamp stamp_{};
  bool has_pending_ = false;
  std::uint32_t rejected_ = 0;
};

class SimSensors final : public SensorInput {
 public:
  SimSensors() = default;
  Status push(const SensorFrame& frame) { return queue_.push(frame); }
  Status read_frame(SensorFrame* out) override { return queue_.pop(out); }
  Status latest(SensorSnapshot* out) const override { return queue_.latest(out); }
  const SensorFrameQueue& queue() const { return queue_; }

 private:
  SensorFrameQueue queue_;
};

class SimMotion final : public MotionOutput {
 public:
  SimMotion() = default;
  Status send(const MotionCommand& command) override;
  // The newest command not yet taken by the simulator; false when there is none.
  bool take(MotionCommand* out);
  std::uint32_t sent() const { return sent_; }
  std::uint32_t clamped() const { return clamped_; }
  std::uint32_t replaced() const { return replaced_; }  // sent but never taken

 private:
  MotionCommand pending_{};
  bool has_pending_ = false;
  std::uint32_t sent_ = 0;
  std::uint32_t replaced_ = 0;
  std::uint32_t clamped_ = 0;
};

class HostDirStorage final : public Storage {
 public:
  // Files live directly in `root` (created if missing).
  explicit HostDirStorage(std::string root);
  Status read(const char* name, std::uint8_t* buffer, std::size_t capacity,
              std::size_t* bytes_read) override;
  Status write(const char* name, const std::uint8_t* data, std::size_t bytes) override;
  Status replace(const char* name, const std::uint8_t* data, std::size_t bytes) override;

  // Total bytes of files allowed on the medium (0: unlimited), like a nearly full stick.
  void set_capacity_bytes(std::uint64_t bytes) { capacity_bytes_ = bytes; }
  // The next write()/replace() stops after `bytes` bytes of data as if the power failed there.
  void cut_power_after(std::uint64_t bytes) { cut_after_ = bytes, cut_armed_ = true; }
  const std::string& root() const { return root_; }

 private:
  Status store(const char* name, const std::uint8_t* data, std::size_t bytes, bool must_be_new);
  std::uint64_t used_bytes_except(const std::string& path) const;

  std::string root_;
  std::uint64_t capacity_bytes_ = 0;
  std::uint64_t cut_after_ = 0;
  bool cut_armed_ = false;
};

class SimLog final : public LogSink {
 public:
  // A long simulated run at a few records per frame; the oldest go first beyond this.
  static constexpr std::size_t kMaxRecords = 1u << 16;
  SimLog() = default;
  void write(const LogRecord& record) override;
  const std::deque<LogRecord>& records() const { return records_; }
  std::uint64_t dropped() const { return dropped_; }
  void clear() { records_.clear(), dropped_ = 0; }

 private:
  std::deque<LogRecord> records_;
  std::uint64_t dropped_ = 0;
};

class SimBackend {
 public:
  explicit SimBackend(std::string storage_root);
  SimBackend(const SimBackend&) = delete;
  SimBackend& operator=(const SimBackend&) = delete;

  SimClock clock;
  SimCamera camera{clock};
  SimSensors sensors;
  SimMotion motion;
  HostDirStorage storage;
  SimLog log;
  const Hal& hal() const { return hal_; }

 private:
  Hal hal_;
};

// The process-wide backend host_sim drives; its storage is $AIBO_SIM_STORAGE or ./aibo-sim-ms.
SimBackend& backend();

}  // namespace aibo::hal::sim

#endif
