// Hand-written twin of what OPEN-R's stubgen2 generates from hal/ers7/openr/stub.cfg for the shim
// build: the subject/observer counts and indices, and the macros the OObject glue uses. Keep it
// in step with stub.cfg; tests/hal/test_openr_binding.cpp parses stub.cfg and checks it against
// kServices below. With the real SDK, stubgen2's own def.h is used instead.
#ifndef AIBO_OPENR_SHIM_STUB_DEF_H
#define AIBO_OPENR_SHIM_STUB_DEF_H

#include <OPENR/OObserver.h>
#include <OPENR/OSubject.h>

#define numOfSubject 2
#define numOfObserver 2

#define sbjHeadCommand 0
#define sbjWalk 1
#define obsImage 0
#define obsSensor 1

class AiboVision;

namespace aibo_vision_stub {

struct ServiceDecl {
  const char* name;  // full service name as in stub.cfg
  bool subject;      // ".S" (else ".O")
  int index;         // sbj... / obs... index
  const char* entry;  // ready (subject) or notify (observer) entry, as in stub.cfg
};
inline constexpr const char* kObjectName = "AiboVision";
inline constexpr ServiceDecl kServices[] = {
    {"AiboVision.HeadCommand.OCommandVectorData.S", true, sbjHeadCommand, "ReadyHeadCommand()"},
    {"AiboVision.Walk.WalkRequest.S", true, sbjWalk, "ReadyWalk()"},
    {"AiboVision.Image.OFbkImageVectorData.O", false, obsImage, "NotifyImage()"},
    {"AiboVision.Sensor.OSensorFrameVectorData.O", false, obsSensor, "NotifySensor()"},
};

void new_all(OSubject* (&subjects)[numOfSubject], OObserver* (&observers)[numOfObserver]);
void register_all(AiboVision* self);
void delete_all(OSubject* (&subjects)[numOfSubject], OObserver* (&observers)[numOfObserver]);
void enable_all(OSubject* (&subjects)[numOfSubject], bool enabled);
// What the system does when it loads the object: registers Self for boot.
void install();

}  // namespace aibo_vision_stub

#define NEW_ALL_SUBJECT_AND_OBSERVER aibo_vision_stub::new_all(subject, observer)
#define REGISTER_ALL_ENTRY aibo_vision_stub::register_all(this)
#define SET_ALL_READY_AND_NOTIFY_ENTRY static_cast<void>(0)
#define ENABLE_ALL_SUBJECT aibo_vision_stub::enable_all(subject, true)
#define DISABLE_ALL_SUBJECT aibo_vision_stub::enable_all(subject, false)
#define ASSERT_READY_TO_ALL_OBSERVER \
  for (int aibo_i_ = 0; aibo_i_ < numOfObserver; ++aibo_i_) observer[aibo_i_]->AssertReady()
#define DEASSERT_READY_TO_ALL_OBSERVER \
  for (int aibo_i_ = 0; aibo_i_ < numOfObserver; ++aibo_i_) observer[aibo_i_]->DeassertReady()
#define DELETE_ALL_SUBJECT_AND_OBSERVER aibo_vision_stub::delete_all(subject, observer)

#endif
