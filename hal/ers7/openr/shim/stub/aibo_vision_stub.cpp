// Hand-written twin of stubgen2's AiboVisionStub for the shim build: the object instance `Self`
// (OPEN-R's convention: one instance per loaded object) and the entry points the system calls.
// The subjects and observers live here, statically (stubgen2's code allocates them).
#include "hal/ers7/aibo_vision.h"
#include "openr_shim/kernel.h"

AiboVision Self;

namespace aibo_vision_stub {
namespace {
OSubject g_subjects[numOfSubject];
OObserver g_observers[numOfObserver];

void ready_head(void* self, const OReadyEvent& e) {
  static_cast<AiboVision*>(self)->ReadyHeadCommand(e);
}
void ready_walk(void* self, const OReadyEvent& e) { static_cast<AiboVision*>(self)->ReadyWalk(e); }
void notify_image(void* self, const ONotifyEvent& e) {
  static_cast<AiboVision*>(self)->NotifyImage(e);
}
void notify_sensor(void* self, const ONotifyEvent& e) {
  static_cast<AiboVision*>(self)->NotifySensor(e);
}
}  // namespace

void new_all(OSubject* (&subjects)[numOfSubject], OObserver* (&observers)[numOfObserver]) {
  for (int i = 0; i < numOfSubject; ++i) subjects[i] = &g_subjects[i];
  for (int i = 0; i < numOfObserver; ++i) observers[i] = &g_observers[i];
}

void register_all(AiboVision* self) {
  openr_shim::add_subject(kServices[0].name, &g_subjects[sbjHeadCommand], sbjHeadCommand, self,
                          &ready_head);
  openr_shim::add_subject(kServices[1].name, &g_subjects[sbjWalk], sbjWalk, self, &ready_walk);
  openr_shim::add_observer(kServices[2].name, &g_observers[obsImage], obsImage, self,
                           &notify_image);
  openr_shim::add_observer(kServices[3].name, &g_observers[obsSensor], obsSensor, self,
                           &notify_sensor);
}

void delete_all(OSubject* (&subjects)[numOfSubject], OObserver* (&observers)[numOfObserver]) {
  for (int i = 0; i < numOfSubject; ++i) {
    openr_shim::remove_subject(subjects[i]);
    subjects[i] = nullptr;
  }
  for (int i = 0; i < numOfObserver; ++i) {
    openr_shim::remove_observer(observers[i]);
    observers[i] = nullptr;
  }
}

void enable_all(OSubject* (&subjects)[numOfSubject], bool enabled) {
  for (int i = 0; i < numOfSubject; ++i) openr_shim::enable_subject(subjects[i], enabled);
}

void install() { openr_shim::register_object(&Self); }

}  // namespace aibo_vision_stub
