// OPEN-R shim kernel: the message flow between objects, and the handles a test uses to drive it.
//
// What it reproduces of OPEN-R: objects are loaded (DoInit), connected by service name as the
// CONNECT.CFG lines say, started (DoStart); a subject's NotifyObservers() sends its data only to
// connected observers that have asserted ready, and an observer's AssertReady() tells its
// subjects with a ready event. Events are queued and each handler runs to completion before the
// next one starts (OPEN-R's one-message-at-a-time objects). What it does not: separate address
// spaces and processes, real scheduling and priorities, timing, the stubgen2 tool (the stub for
// AiboVision is written by hand from stub.cfg, and a test checks the two agree).
// Capacities are fixed (no heap): sized for the binding, the virtual robot and a test's probes.
#ifndef AIBO_OPENR_SHIM_KERNEL_H
#define AIBO_OPENR_SHIM_KERNEL_H

#include <cstddef>
#include <cstdint>

#include <OPENR/OObject.h>
#include <OPENR/OObserver.h>
#include <OPENR/OSubject.h>

namespace openr_shim {

inline constexpr int kMaxObjects = 4;           // AiboVision plus test objects
inline constexpr int kMaxEndpoints = 16;        // services of all objects (the robot comm has 3)
inline constexpr int kMaxConnections = 16;      // CONNECT.CFG lines
inline constexpr int kMaxQueuedEvents = 32;     // a few frames' worth of notify + ready events
inline constexpr std::size_t kMaxServiceChars = 80;  // "Object.Service.DataType.S" + NUL
inline constexpr std::size_t kMaxInlineBytes = 64;   // SetData(buffer, size) copies at most this

using NotifyEntry = void (*)(void* self, const ONotifyEvent& event);
using ReadyEntry = void (*)(void* self, const OReadyEvent& event);

struct Counters {
  std::uint32_t delivered;            // notify events handed to an observer
  std::uint32_t not_ready_skipped;    // NotifyObservers() found the observer not ready
  std::uint32_t queue_full_dropped;   // events lost because the queue was full
  std::uint32_t unresolved;           // connections naming a service nobody registered
  std::uint32_t disabled_sends;       // NotifyObservers() on a disabled subject
};

// Forgets every object, service, connection, event, primitive vector and the clock.
void reset();

OStatus register_object(OObject* object);
// Services of an object; `index` is the object's own subject/observer index.
OStatus add_subject(const char* service, OSubject* subject, int index, void* self,
                    ReadyEntry entry);
OStatus add_observer(const char* service, OObserver* observer, int index, void* self,
                     NotifyEntry entry);
void remove_subject(OSubject* subject);
void remove_observer(OObserver* observer);
void enable_subject(OSubject* subject, bool enabled);

// One CONNECT.CFG line; resolved at boot() (services register in DoInit).
OStatus connect(const char* subject_service, const char* observer_service);

// DoInit of every object, then the connections, then DoStart, then run_until_idle().
OStatus boot();
// DoStop then DoDestroy of every object, then run_until_idle().
OStatus shutdown();
// Dispatches queued events until none is left; returns how many ran.
int run_until_idle();

void advance_time_us(std::uint64_t delta_us);
std::uint64_t now_us();

const Counters& counters();
// Connections that resolved at boot (for the test that checks CONNECT.CFG).
int resolved_connections();

// Robot state the OPENR:: calls leave behind.
struct RobotState {
  OPower motor_power;
  int gains_enabled;        // EnableJointGain() calls
  int command_vectors;      // NewCommandVectorData() calls that succeeded
};
const RobotState& robot_state();

}  // namespace openr_shim

#endif
