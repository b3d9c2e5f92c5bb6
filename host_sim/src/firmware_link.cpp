#include "host_sim/firmware_link.h"

#include <OPENR/ODataFormats.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/RCRegion.h>

#include <cstddef>
#include <cstring>
#include <deque>
#include <fstream>
#include <sstream>

#include "firmware/behaviour/ball_chaser.h"
#include "hal/demo/brightness_seeker.h"
#include "hal/ers7/aibo_vision.h"
#include "hal/ers7/openr_decode.h"
#include "hal/motion.h"
#include "hal/openr_image_layout.h"
#include "host_sim/det_math.h"
#include "openr_shim/kernel.h"
#include "openr_shim/virtual_robot_comm.h"

extern AiboVision Self;  // the binding's object instance (its stub, as on the robot)

namespace aibo::sim {

namespace {

namespace openr = aibo::hal::openr;
namespace ers7 = aibo::hal::ers7;

// The one link alive (the shim, AiboVision and the HAL backend are process-wide).
FirmwareLink::Impl* g_active = nullptr;
// What frame_consumer() gives the binding when no link is alive (never reached in a link's run).
hal::demo::BrightnessSeeker g_idle_consumer;

constexpr const char* kWalkService = "AiboSim.Walk.WalkRequest.O";
constexpr const char* kBindingWalkService = "AiboVision.Walk.WalkRequest.S";
// The effector's command queue: 16 frames (128 ms, four camera frames' worth of 4-frame
// commands), OPEN-R's per-command maximum; older frames are dropped if the firmware floods it.
constexpr std::size_t kHeadQueueFrames = 16;

std::size_t align8(std::size_t n) { return (n + 7u) & ~static_cast<std::size_t>(7u); }

std::int32_t rad_to_urad(double rad) {
  return static_cast<std::int32_t>(dm::round_to_i64(rad * 1e6));
}
double urad_to_rad(std::int32_t urad) { return static_cast<double>(urad) * 1e-6; }

// 8-byte aligned storage for one OPEN-R vector.
struct VectorStorage {
  std::vector<std::uint64_t> words;
  std::size_t bytes = 0;
  void resize(std::size_t n) {
    bytes = n;
    words.assign((n + 7u) / 8u, 0u);
  }
  void* data() { return words.data(); }
};

void fnv_u8(std::uint64_t* h, std::uint8_t v) { *h = (*h ^ v) * 0x100000001b3ULL; }
void fnv_le(std::uint64_t* h, std::uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) fnv_u8(h, static_cast<std::uint8_t>(v >> (8 * i)));
}

}  // namespace

struct FirmwareLink::Impl {
  Impl(const World& world, const LinkOptions& o)
      : opt(o), sim(world, SimOptions{o.seed, o.lux}) {}

  bool boot();
  void step();
  void sample_sensors();
  void publish_sensors();
  void publish_image();
  void collect_head_commands();
  void apply_next_head_frame();
  static void on_walk(void* self, const ONotifyEvent& event);

  LinkOptions opt;
  Simulator sim;
  std::string error;
  bool ok = false;

  std::unique_ptr<behaviour::BallChaser> chaser;
  std::unique_ptr<hal::demo::BrightnessSeeker> seeker;
  hal::FrameConsumer* consumer = nullptr;

  OObserver walk_observer;
  OPrimitiveID sensor_ids[ers7::kSensorSlots] = {};
  OPrimitiveID joint_ids[ers7::kHeadJoints] = {};

  VectorStorage image;
  std::size_t image_data_offset = 0;
  VectorStorage sensors;
  std::size_t sensor_data_offset = 0;
  int sensor_samples = 0;
  std::uint32_t sensor_first_frame = 0;

  GroundTruth truth;
  bool rendered = false;

  std::deque<hal::HeadAngles> head_queue;
  std::uint32_t vectors_seen = 0;
  MotionRequest request;

  LinkStats stats;
  std::vector<AppliedCommand> log;
  std::uint64_t digest = 0xcbf29ce484222325ULL;

  void record(CommandKind kind, std::int32_t a, std::int32_t b, std::int32_t c) {
    log.push_back(AppliedCommand{sim.now_us(), kind, {a, b, c}});
    fnv_le(&digest, static_cast<std::uint64_t>(sim.now_us()), 8);
    fnv_u8(&digest, static_cast<std::uint8_t>(kind));
    for (std::int32_t v : {a, b, c}) fnv_le(&digest, static_cast<std::uint32_t>(v), 4);
  }
};

bool FirmwareLink::Impl::boot() {
  if (g_active != nullptr) {
    error = "another firmware link is alive (the OPEN-R shim is process-wide)";
    return false;
  }
  if (opt.consumer == ConsumerKind::kBall) {
    if (opt.cube == nullptr) {
      error = "the ball consumer needs a colour cube";
      return false;
    }
    chaser = std::make_unique<behaviour::BallChaser>(opt.cube);
    consumer = chaser.get();
  } else {
    seeker = std::make_unique<hal::demo::BrightnessSeeker>();
    consumer = seeker.get();
  }
  if (opt.has_start) {
    BodyPose start = opt.start;
    start.height_mm = BodyPose().height_mm;
    sim.robot_model().reset(start, opt.start_head);
  }

  const std::string cfg = opt.openr_dir + "/connect.cfg";
  std::ifstream in(cfg);
  if (!in) {
    error = cfg + ": cannot open";
    return false;
  }
  openr_shim::reset();
  openr_shim::VirtualRobotComm& vrc = openr_shim::virtual_robot_comm();
  if (vrc.install() != oSUCCESS) {
    error = "OVirtualRobotComm: install failed";
    return false;
  }
  aibo_vision_stub::install();
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    std::istringstream ls(line);
    std::string s, o;
    if (!(ls >> s)) continue;  // blank line
    if (!(ls >> o) || openr_shim::connect(s.c_str(), o.c_str()) != oSUCCESS) {
      error = cfg + ":" + std::to_string(lineno) + ": cannot connect '" + line + "'";
      return false;
    }
  }
  // The locomotion object connect.cfg does not have yet: the link itself.
  if (openr_shim::add_observer(kWalkService, &walk_observer, 0, this, &Impl::on_walk) != oSUCCESS ||
      openr_shim::connect(kBindingWalkService, kWalkService) != oSUCCESS) {
    error = "cannot connect the walk observer";
    return false;
  }
  g_active = this;
  if (openr_shim::boot() != oSUCCESS || openr_shim::counters().unresolved != 0) {
    g_active = nullptr;
    error = "OPEN-R boot failed (a connect.cfg service did not resolve)";
    return false;
  }
  walk_observer.AssertReady();
  openr_shim::run_until_idle();

  for (int s = 0; s < ers7::kSensorSlots; ++s) {
    OPENR::OpenPrimitive(ers7::kSensorLocators[s], &sensor_ids[s]);
  }
  for (int j = 0; j < ers7::kHeadJoints; ++j) joint_ids[j] = sensor_ids[j];  // same primitives

  // The image vector: header, one info (the H layer), the layer 8-byte aligned after them.
  image_data_offset = align8(offsetof(OFbkImageVectorData, info) + sizeof(OFbkImageInfo));
  image.resize(image_data_offset + static_cast<std::size_t>(openr::kFrameBytes));
  auto* iv = static_cast<OFbkImageVectorData*>(image.data());
  iv->vectorInfo.totalSize = image.bytes;
  iv->vectorInfo.type = odataFBKIMAGE_VECTOR;
  iv->vectorInfo.numData = 1;
  OFbkImageInfo* ii = iv->GetInfo(ofbkimageLAYER_H);
  ii->type = odataFBK_YCrCb_HPF;
  ii->dataOffset = image_data_offset;
  ii->dataSize = static_cast<std::size_t>(openr::kFrameBytes);
  ii->width = static_cast<std::size_t>(openr::kWidth);
  ii->height = static_cast<std::size_t>(openr::kHeight);

  // The sensor vector: the six primitives the binding reads, 4 frames each.
  sensor_data_offset =
      align8(offsetof(OSensorFrameVectorData, info) + ers7::kSensorSlots * sizeof(OSensorFrameInfo));
  sensors.resize(sensor_data_offset + ers7::kSensorSlots * sizeof(OSensorFrameData));
  auto* sv = static_cast<OSensorFrameVectorData*>(sensors.data());
  sv->vectorInfo.totalSize = sensors.bytes;
  sv->vectorInfo.type = odataSENSOR_FRAME_VECTOR;
  sv->vectorInfo.numData = ers7::kSensorSlots;
  for (int s = 0; s < ers7::kSensorSlots; ++s) {
    OSensorFrameInfo* info = sv->GetInfo(s);
    info->type = s < ers7::kHeadJoints ? odataJOINT_VALUE : odataACCELERATION;
    info->primitiveID = sensor_ids[s];
    info->numFrames = static_cast<std::size_t>(hal::kSensorFramesPerBuffer);
    info->frameSize = sizeof(OSensorValue);
    info->dataOffset = sensor_data_offset + static_cast<std::size_t>(s) * sizeof(OSensorFrameData);
    info->dataSize = sizeof(OSensorFrameData);
  }
  request.head_target = sim.robot().head;
  return true;
}

void FirmwareLink::Impl::on_walk(void* self, const ONotifyEvent& event) {
  auto* impl = static_cast<Impl*>(self);
  hal::WalkRequest w{};
  if (event.Data(0) != nullptr && event.Size(0) == sizeof(w)) {
    std::memcpy(&w, event.Data(0), sizeof(w));
    hal::WalkRequest c{};
    if (hal::clamp_walk(w, &c) != hal::Status::kOk) ++impl->stats.walk_clamped;
    impl->request.vx_mm_s = static_cast<double>(c.forward_mm_s);
    impl->request.vy_mm_s = static_cast<double>(c.left_mm_s);
    impl->request.omega_rad_s = static_cast<double>(c.turn_mrad_s) * 1e-3;
    ++impl->stats.walk_requests;
    impl->record(CommandKind::kWalk, c.forward_mm_s, c.left_mm_s, c.turn_mrad_s);
  } else {
    ++impl->stats.bad_vectors;
  }
  impl->walk_observer.AssertReady();
}

void FirmwareLink::Impl::sample_sensors() {
  const RobotState& r = sim.robot();
  const std::uint32_t frame = static_cast<std::uint32_t>(sim.now_us() / kSensorPeriodUs);
  if (sensor_samples == 0) sensor_first_frame = frame;
  const std::int32_t values[ers7::kSensorSlots] = {
      rad_to_urad(r.head.tilt_rad), rad_to_urad(r.head.pan_rad), rad_to_urad(r.head.nod_rad),
      static_cast<std::int32_t>(dm::round_to_i64(r.accel_m_s2[0] * 1e6)),
      static_cast<std::int32_t>(dm::round_to_i64(r.accel_m_s2[1] * 1e6)),
      static_cast<std::int32_t>(dm::round_to_i64(r.accel_m_s2[2] * 1e6))};
  auto* sv = static_cast<OSensorFrameVectorData*>(sensors.data());
  for (int s = 0; s < ers7::kSensorSlots; ++s) {
    OSensorValue& v = sv->GetData(s)->frame[sensor_samples];
    v = OSensorValue{};
    v.value = values[s];
    v.signal = 0;
  }
  ++stats.sensor_frames;
  if (++sensor_samples == hal::kSensorFramesPerBuffer) {
    publish_sensors();
    sensor_samples = 0;
  }
}

void FirmwareLink::Impl::publish_sensors() {
  auto* sv = static_cast<OSensorFrameVectorData*>(sensors.data());
  for (int s = 0; s < ers7::kSensorSlots; ++s) sv->GetInfo(s)->frameNumber = sensor_first_frame;
  RCRegion region(1, 0, sensors.data(), sensors.bytes);
  ++stats.sensor_buffers;
  openr_shim::virtual_robot_comm().publish_sensors(&region);
  openr_shim::run_until_idle();
  collect_head_commands();
}

void FirmwareLink::Impl::publish_image() {
  auto* iv = static_cast<OFbkImageVectorData*>(image.data());
  iv->GetInfo(ofbkimageLAYER_H)->frameNumber = sim.frames();
  sim.render_frame(iv->GetData(ofbkimageLAYER_H), &truth);
  rendered = true;
  ++stats.frames_rendered;
  RCRegion region(2, 0, image.data(), image.bytes);
  ++stats.images_published;
  openr_shim::virtual_robot_comm().publish_image(&region);
  openr_shim::run_until_idle();
  collect_head_commands();
}

void FirmwareLink::Impl::collect_head_commands() {
  const openr_shim::VirtualRobotComm& vrc = openr_shim::virtual_robot_comm();
  const std::uint32_t received = vrc.commands_received();
  if (received == vectors_seen) return;
  // The effector keeps the newest vector; more than one per dispatch would be lost frames.
  if (received - vectors_seen > 1) stats.bad_vectors += received - vectors_seen - 1;
  vectors_seen = received;
  ++stats.head_vectors;
  const OCommandVectorData* v = vrc.last_command();
  const auto* base = static_cast<const unsigned char*>(static_cast<const void*>(v));
  ODataVectorInfo vi{};
  std::memcpy(&vi, base, sizeof(vi));
  if (vi.numData != static_cast<std::size_t>(ers7::kHeadJoints) ||
      vi.totalSize > openr_shim::kMaxCommandVectorBytes) {
    ++stats.bad_vectors;
    return;
  }
  std::int32_t frames[ers7::kHeadJoints][ocommandMAX_FRAMES] = {};
  std::size_t nframes = 0;
  bool seen[ers7::kHeadJoints] = {};
  for (int i = 0; i < ers7::kHeadJoints; ++i) {
    OCommandInfo info{};
    std::memcpy(&info, base + offsetof(OCommandVectorData, info) + static_cast<std::size_t>(i) * sizeof(OCommandInfo),
                sizeof(info));
    int joint = -1;
    for (int j = 0; j < ers7::kHeadJoints; ++j) {
      if (info.primitiveID == joint_ids[j]) joint = j;
    }
    if (joint < 0 || seen[joint] || info.type != odataJOINT_COMMAND2 || info.numFrames == 0 ||
        info.numFrames > ocommandMAX_FRAMES || (i > 0 && info.numFrames != nframes) ||
        info.dataOffset + info.numFrames * sizeof(OCommandValue) > vi.totalSize) {
      ++stats.bad_vectors;
      return;
    }
    seen[joint] = true;
    nframes = info.numFrames;
    for (std::size_t k = 0; k < nframes; ++k) {
      OJointCommandValue2 jv{};
      std::memcpy(&jv, base + info.dataOffset + k * sizeof(OCommandValue), sizeof(jv));
      frames[joint][k] = jv.value;
    }
  }
  for (std::size_t k = 0; k < nframes; ++k) {
    const hal::HeadAngles h{frames[0][k], frames[1][k], frames[2][k]};
    hal::HeadAngles c{};
    if (hal::clamp_head_angles(h, &c) != hal::Status::kOk) ++stats.head_frames_clamped;
    if (head_queue.size() >= kHeadQueueFrames) {
      head_queue.pop_front();
      ++stats.head_frames_dropped;
    }
    head_queue.push_back(c);
  }
}

void FirmwareLink::Impl::apply_next_head_frame() {
  if (head_queue.empty()) return;  // the joints hold the last target
  const hal::HeadAngles h = head_queue.front();
  head_queue.pop_front();
  HeadAngles target{urad_to_rad(h.tilt_urad), urad_to_rad(h.pan_urad), urad_to_rad(h.nod_urad)};
  request.head_target = clamp_head_angles(target);  // the simulated joints' own limits as well
  ++stats.head_frames_applied;
  record(CommandKind::kHeadFrame, h.tilt_urad, h.pan_urad, h.nod_urad);
}

void FirmwareLink::Impl::step() {
  rendered = false;
  sim.step(request);
  openr_shim::advance_time_us(static_cast<std::uint64_t>(kPhysicsStepUs));
  if (sim.sensor_due()) {
    sample_sensors();
    apply_next_head_frame();
  }
  if (sim.frame_due()) publish_image();
}

FirmwareLink::FirmwareLink(const World& world, const LinkOptions& options)
    : impl_(std::make_unique<Impl>(world, options)) {
  impl_->ok = impl_->boot();
}

FirmwareLink::~FirmwareLink() {
  if (g_active == impl_.get()) {
    openr_shim::shutdown();
    g_active = nullptr;
  }
}

bool FirmwareLink::ok() const { return impl_->ok; }
const std::string& FirmwareLink::error() const { return impl_->error; }

void FirmwareLink::step() {
  if (impl_->ok) impl_->step();
}

void FirmwareLink::run_until(std::int64_t end_us) {
  while (impl_->ok && impl_->sim.now_us() < end_us) impl_->step();
}

const Simulator& FirmwareLink::simulator() const { return impl_->sim; }
const std::uint8_t* FirmwareLink::last_frame() const {
  auto* iv = static_cast<OFbkImageVectorData*>(impl_->image.data());
  return impl_->image.bytes == 0 ? nullptr : iv->GetData(ofbkimageLAYER_H);
}
const GroundTruth& FirmwareLink::last_truth() const { return impl_->truth; }
bool FirmwareLink::frame_rendered() const { return impl_->rendered; }

LinkStats FirmwareLink::stats() const {
  LinkStats s = impl_->stats;
  if (impl_->ok) {
    const AiboVision::Stats& b = Self.stats();
    s.binding_images = b.images;
    s.binding_images_rejected = b.images_rejected;
    s.binding_sensor_frames = b.sensor_frames;
    s.binding_sensor_rejected = b.sensor_rejected;
    s.binding_head_commands = b.head_commands;
    s.binding_head_busy = b.head_busy;
    s.binding_walk_requests = b.walk_requests;
  }
  return s;
}
const std::vector<AppliedCommand>& FirmwareLink::commands() const { return impl_->log; }
std::uint64_t FirmwareLink::command_digest() const { return impl_->digest; }
const MotionRequest& FirmwareLink::request() const { return impl_->request; }
const behaviour::BallChaser* FirmwareLink::ball_chaser() const { return impl_->chaser.get(); }
const hal::demo::BrightnessSeeker* FirmwareLink::brightness_seeker() const {
  return impl_->seeker.get();
}

bool parse_consumer(const std::string& name, ConsumerKind* out) {
  if (name == "ball") {
    *out = ConsumerKind::kBall;
  } else if (name == "brightness") {
    *out = ConsumerKind::kBrightness;
  } else {
    return false;
  }
  return true;
}

const char* consumer_name(ConsumerKind k) {
  return k == ConsumerKind::kBall ? "ball" : "brightness";
}

}  // namespace aibo::sim

// The firmware entry point the binding calls: the live link's consumer. Defining it here keeps
// the archive's default (hal/ers7/default_frame_consumer.cpp) out of every binary that uses the
// link, as an application's own definition would on the robot.
aibo::hal::FrameConsumer& aibo::hal::ers7::frame_consumer() {
  if (aibo::sim::g_active != nullptr && aibo::sim::g_active->consumer != nullptr) {
    return *aibo::sim::g_active->consumer;
  }
  return aibo::sim::g_idle_consumer;
}
