// OPEN-R shim kernel: service registry, connections, the event queue, and the OPENR:: calls.
#include "openr_shim/kernel.h"

#include <OPENR/OPENRAPI.h>

namespace openr_shim {
namespace {

bool same_name(const char* a, const char* b) {
  std::size_t i = 0;
  for (; i < kMaxServiceChars; ++i) {
    if (a[i] != b[i]) return false;
    if (a[i] == '\0') return true;
  }
  return false;
}

bool copy_name(const char* from, char (&to)[kMaxServiceChars]) {
  if (from == nullptr) return false;
  for (std::size_t i = 0; i < kMaxServiceChars; ++i) {
    to[i] = from[i];
    if (from[i] == '\0') return true;
  }
  to[0] = '\0';
  return false;
}

struct Endpoint {
  char service[kMaxServiceChars];
  OSubject* subject;
  OObserver* observer;
  int index;
  void* self;
  ReadyEntry ready;
  NotifyEntry notify;
  RCRegion* region;
  byte inline_data[kMaxInlineBytes];
  std::size_t inline_size;
  bool has_data;
  bool enabled;
  bool used;
};

struct Connection {
  char subject_service[kMaxServiceChars];
  char observer_service[kMaxServiceChars];
  int subject;
  int observer;
  bool ready;  // the observer asserted ready towards this subject
};

enum class EventKind : std::uint8_t { kNotify, kReady };

struct Event {
  EventKind kind;
  int endpoint;
  RCRegion* region;
  const void* data;
  std::size_t size;
  byte inline_data[kMaxInlineBytes];
  bool uses_inline;
  bool assert_ready;
};

struct Kernel {
  OObject* objects[kMaxObjects];
  int object_count;
  Endpoint endpoints[kMaxEndpoints];
  Connection connections[kMaxConnections];
  int connection_count;
  Event events[kMaxQueuedEvents];
  int event_head;
  int event_count;
  std::uint64_t now_us;
  Counters counters;
  RobotState robot;
  int resolved;
};

Kernel g_kernel = {};

// Arena for NewCommandVectorData(): vectors live as long as the kernel (until reset()).
constexpr std::size_t kCommandArenaBytes = 8192;  // four 3-joint vectors of all 16 frames
alignas(8) byte g_command_arena[kCommandArenaBytes] = {};
std::size_t g_command_arena_used = 0;

int find_endpoint(const char* service) {
  for (int i = 0; i < kMaxEndpoints; ++i) {
    if (g_kernel.endpoints[i].used && same_name(g_kernel.endpoints[i].service, service)) return i;
  }
  return -1;
}

int free_endpoint() {
  for (int i = 0; i < kMaxEndpoints; ++i) {
    if (!g_kernel.endpoints[i].used) return i;
  }
  return -1;
}

bool push_event(const Event& e) {
  if (g_kernel.event_count == kMaxQueuedEvents) {
    ++g_kernel.counters.queue_full_dropped;
    return false;
  }
  g_kernel.events[(g_kernel.event_head + g_kernel.event_count) % kMaxQueuedEvents] = e;
  ++g_kernel.event_count;
  return true;
}

void resolve_connections() {
  g_kernel.resolved = 0;
  for (int c = 0; c < g_kernel.connection_count; ++c) {
    Connection& k = g_kernel.connections[c];
    k.subject = find_endpoint(k.subject_service);
    k.observer = find_endpoint(k.observer_service);
    k.ready = false;
    const bool ok = k.subject >= 0 && k.observer >= 0 &&
                    g_kernel.endpoints[k.subject].subject != nullptr &&
                    g_kernel.endpoints[k.observer].observer != nullptr;
    if (!ok) {
      k.subject = -1;
      k.observer = -1;
      ++g_kernel.counters.unresolved;
    } else {
      ++g_kernel.resolved;
    }
  }
}

void drop_endpoint(int e) {
  if (e < 0) return;
  for (int c = 0; c < g_kernel.connection_count; ++c) {
    Connection& k = g_kernel.connections[c];
    if (k.subject == e || k.observer == e) {
      k.subject = -1;
      k.observer = -1;
    }
  }
  g_kernel.endpoints[e] = Endpoint{};
}

}  // namespace

void reset() {
  g_kernel = Kernel{};
  g_command_arena_used = 0;
}

OStatus register_object(OObject* object) {
  if (object == nullptr) return oPARAMERROR;
  if (g_kernel.object_count == kMaxObjects) return oNO_MEMORY;
  g_kernel.objects[g_kernel.object_count++] = object;
  return oSUCCESS;
}

// Claims a free endpoint for a new, uniquely named service; the caller adds its subject or
// observer. On failure nothing is claimed.
static OStatus claim_endpoint(const char* service, int index, void* self, int* out) {
  if (service == nullptr) return oPARAMERROR;
  if (find_endpoint(service) >= 0) return oFAIL;
  const int e = free_endpoint();
  if (e < 0) return oNO_MEMORY;
  Endpoint& p = g_kernel.endpoints[e];
  p = Endpoint{};
  if (!copy_name(service, p.service)) return oPARAMERROR;
  p.index = index;
  p.self = self;
  p.enabled = true;
  p.used = true;
  *out = e;
  return oSUCCESS;
}

OStatus add_subject(const char* service, OSubject* subject, int index, void* self,
                    ReadyEntry entry) {
  if (subject == nullptr) return oPARAMERROR;
  int e = -1;
  const OStatus st = claim_endpoint(service, index, self, &e);
  if (st != oSUCCESS) return st;
  g_kernel.endpoints[e].subject = subject;
  g_kernel.endpoints[e].ready = entry;
  subject->endpoint = e;
  return oSUCCESS;
}

OStatus add_observer(const char* service, OObserver* observer, int index, void* self,
                     NotifyEntry entry) {
  if (observer == nullptr) return oPARAMERROR;
  int e = -1;
  const OStatus st = claim_endpoint(service, index, self, &e);
  if (st != oSUCCESS) return st;
  g_kernel.endpoints[e].observer = observer;
  g_kernel.endpoints[e].notify = entry;
  observer->endpoint = e;
  return oSUCCESS;
}

void remove_subject(OSubject* subject) {
  if (subject == nullptr) return;
  drop_endpoint(subject->endpoint);
  subject->endpoint = -1;
}

void remove_observer(OObserver* observer) {
  if (observer == nullptr) return;
  drop_endpoint(observer->endpoint);
  observer->endpoint = -1;
}

void enable_subject(OSubject* subject, bool enabled) {
  if (subject == nullptr || subject->endpoint < 0) return;
  g_kernel.endpoints[subject->endpoint].enabled = enabled;
}

OStatus connect(const char* subject_service, const char* observer_service) {
  if (g_kernel.connection_count == kMaxConnections) return oNO_MEMORY;
  Connection& k = g_kernel.connections[g_kernel.connection_count];
  k = Connection{};
  if (!copy_name(subject_service, k.subject_service) ||
      !copy_name(observer_service, k.observer_service)) {
    return oPARAMERROR;
  }
  k.subject = -1;
  k.observer = -1;
  ++g_kernel.connection_count;
  return oSUCCESS;
}

OStatus boot() {
  const OSystemEvent event;
  for (int i = 0; i < g_kernel.object_count; ++i) {
    if (g_kernel.objects[i]->DoInit(event) != oSUCCESS) return oFAIL;
  }
  resolve_connections();
  for (int i = 0; i < g_kernel.object_count; ++i) {
    if (g_kernel.objects[i]->DoStart(event) != oSUCCESS) return oFAIL;
  }
  run_until_idle();
  return oSUCCESS;
}

OStatus shutdown() {
  const OSystemEvent event;
  OStatus result = oSUCCESS;
  for (int i = 0; i < g_kernel.object_count; ++i) {
    if (g_kernel.objects[i]->DoStop(event) != oSUCCESS) result = oFAIL;
  }
  run_until_idle();
  for (int i = 0; i < g_kernel.object_count; ++i) {
    if (g_kernel.objects[i]->DoDestroy(event) != oSUCCESS) result = oFAIL;
  }
  return result;
}

int run_until_idle() {
  int ran = 0;
  while (g_kernel.event_count > 0) {
    Event e = g_kernel.events[g_kernel.event_head];
    g_kernel.event_head = (g_kernel.event_head + 1) % kMaxQueuedEvents;
    --g_kernel.event_count;
    ++ran;
    if (e.endpoint < 0 || !g_kernel.endpoints[e.endpoint].used) continue;
    const Endpoint& p = g_kernel.endpoints[e.endpoint];
    if (e.kind == EventKind::kNotify) {
      if (p.notify == nullptr) continue;
      ++g_kernel.counters.delivered;
      const ONotifyEvent n(p.index, e.region, e.uses_inline ? e.inline_data : e.data, e.size);
      p.notify(p.self, n);
      if (e.region != nullptr) e.region->RemoveReference();
    } else {
      if (p.ready == nullptr) continue;
      p.ready(p.self, OReadyEvent(p.index, e.assert_ready));
    }
  }
  return ran;
}

void advance_time_us(std::uint64_t delta_us) { g_kernel.now_us += delta_us; }
std::uint64_t now_us() { return g_kernel.now_us; }
const Counters& counters() { return g_kernel.counters; }
int resolved_connections() { return g_kernel.resolved; }
const RobotState& robot_state() { return g_kernel.robot; }

}  // namespace openr_shim

using openr_shim::g_kernel;

OStatus OSubject::SetData(RCRegion* region) {
  if (endpoint < 0 || region == nullptr) return oPARAMERROR;
  auto& p = g_kernel.endpoints[endpoint];
  p.region = region;
  p.inline_size = 0;
  p.has_data = true;
  return oSUCCESS;
}

OStatus OSubject::SetData(const void* data, std::size_t size) {
  if (endpoint < 0 || data == nullptr || size > openr_shim::kMaxInlineBytes) return oPARAMERROR;
  auto& p = g_kernel.endpoints[endpoint];
  std::memcpy(p.inline_data, data, size);
  p.inline_size = size;
  p.region = nullptr;
  p.has_data = true;
  return oSUCCESS;
}

OStatus OSubject::NotifyObservers() {
  if (endpoint < 0) return oPARAMERROR;
  auto& p = g_kernel.endpoints[endpoint];
  if (!p.has_data) return oFAIL;
  if (!p.enabled) {
    ++g_kernel.counters.disabled_sends;
    return oFAIL;
  }
  for (int c = 0; c < g_kernel.connection_count; ++c) {
    auto& k = g_kernel.connections[c];
    if (k.subject != endpoint) continue;
    if (!k.ready) {
      ++g_kernel.counters.not_ready_skipped;
      continue;
    }
    k.ready = false;
    openr_shim::Event e{};
    e.kind = openr_shim::EventKind::kNotify;
    e.endpoint = k.observer;
    if (p.region != nullptr) {
      e.region = p.region;
      e.data = p.region->Base();
      e.size = p.region->Size();
      p.region->AddReference();
    } else {
      std::memcpy(e.inline_data, p.inline_data, p.inline_size);
      e.size = p.inline_size;
      e.uses_inline = true;
    }
    if (!openr_shim::push_event(e) && e.region != nullptr) e.region->RemoveReference();
  }
  return oSUCCESS;
}

namespace {
OStatus set_ready(int endpoint, bool ready) {
  if (endpoint < 0) return oPARAMERROR;
  for (int c = 0; c < g_kernel.connection_count; ++c) {
    auto& k = g_kernel.connections[c];
    if (k.observer != endpoint) continue;
    k.ready = ready;
    openr_shim::Event e{};
    e.kind = openr_shim::EventKind::kReady;
    e.endpoint = k.subject;
    e.assert_ready = ready;
    openr_shim::push_event(e);
  }
  return oSUCCESS;
}
}  // namespace

OStatus OObserver::AssertReady() { return set_ready(endpoint, true); }
OStatus OObserver::DeassertReady() { return set_ready(endpoint, false); }

namespace OPENR {
namespace {
// The ERS-7 primitives the binding opens (ers7-target.md; accelerometer locators as public ERS-7
// code names them). The id is the table index + 1, an arbitrary but stable choice.
constexpr const char* kPrimitives[] = {
    "PRM:/r1/c1-Joint2:11",       "PRM:/r1/c1/c2-Joint2:12", "PRM:/r1/c1/c2/c3-Joint2:13",
    "PRM:/a1-Sensor:a1",          "PRM:/a2-Sensor:a2",       "PRM:/a3-Sensor:a3",
    "PRM:/r1/c1/c2/c3/i1-FbkImageSensor:F1",
};
}  // namespace

OStatus OpenPrimitive(const char* locator, OPrimitiveID* id) {
  if (locator == nullptr || id == nullptr) return oPARAMERROR;
  for (std::size_t i = 0; i < sizeof(kPrimitives) / sizeof(kPrimitives[0]); ++i) {
    if (openr_shim::same_name(kPrimitives[i], locator)) {
      *id = static_cast<OPrimitiveID>(i + 1);
      return oSUCCESS;
    }
  }
  *id = oprimitiveID_UNDEF;
  return oNOT_FOUND;
}

OStatus NewCommandVectorData(std::size_t num_commands, MemoryRegionID* mem_id,
                             OCommandVectorData** vector) {
  if (mem_id == nullptr || vector == nullptr || num_commands == 0) return oPARAMERROR;
  const std::size_t info_offset = offsetof(OCommandVectorData, info);
  const std::size_t data_offset = info_offset + num_commands * sizeof(OCommandInfo);
  std::size_t total = data_offset + num_commands * sizeof(OCommandData);
  total = (total + 7u) & ~static_cast<std::size_t>(7u);
  if (openr_shim::g_command_arena_used + total > openr_shim::kCommandArenaBytes) return oNO_MEMORY;
  byte* base = openr_shim::g_command_arena + openr_shim::g_command_arena_used;
  std::memset(base, 0, total);
  auto* v = static_cast<OCommandVectorData*>(static_cast<void*>(base));
  v->vectorInfo.memRegionID = static_cast<MemoryRegionID>(g_kernel.robot.command_vectors + 1);
  v->vectorInfo.offset = openr_shim::g_command_arena_used;
  v->vectorInfo.totalSize = total;
  v->vectorInfo.type = odataCOMMAND_VECTOR;
  v->vectorInfo.infoOffset = info_offset;
  v->vectorInfo.infoSize = sizeof(OCommandInfo);
  v->vectorInfo.maxNumData = num_commands;
  v->vectorInfo.numData = num_commands;
  for (std::size_t i = 0; i < num_commands; ++i) {
    OCommandInfo* info = v->GetInfo(static_cast<int>(i));
    info->dataOffset = data_offset + i * sizeof(OCommandData);
    info->dataSize = sizeof(OCommandData);
    info->frameSize = sizeof(OCommandValue);
  }
  openr_shim::g_command_arena_used += total;
  ++g_kernel.robot.command_vectors;
  *mem_id = v->vectorInfo.memRegionID;
  *vector = v;
  return oSUCCESS;
}

OStatus SetMotorPower(OPower power) {
  g_kernel.robot.motor_power = power;
  return oSUCCESS;
}

OStatus EnableJointGain(OPrimitiveID) {
  ++g_kernel.robot.gains_enabled;
  return oSUCCESS;
}

OStatus GetTime(SystemTime* time) {
  if (time == nullptr) return oPARAMERROR;
  time->seconds = static_cast<longword>(g_kernel.now_us / 1000000u);
  time->useconds = static_cast<longword>(g_kernel.now_us % 1000000u);
  return oSUCCESS;
}

}  // namespace OPENR
