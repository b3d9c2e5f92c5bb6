// The firmware entry point the robot build gets: the ball chaser of firmware/behaviour, on the
// vision pipeline, with its colour cube loaded from the memory stick (CUBE0.BIN) at the first
// camera frame (docs/behaviour.md). It is alone in this object file on purpose: an application
// (or a test, or host_sim's firmware link) that defines frame_consumer() itself never pulls it,
// nor its ~560 KB of static storage, from the archive.
#include "firmware/behaviour/robot_ball_chaser.h"
#include "hal/ers7/aibo_vision.h"
#include "hal/ers7/openr_backend.h"

namespace aibo::hal::ers7 {
namespace {
// Reached at the first frame, not during static initialisation (the storage is another object
// file's static).
Storage& memory_stick() { return storage(); }
behaviour::RobotBallChaser g_default_consumer(&memory_stick);
}  // namespace

FrameConsumer& frame_consumer() { return g_default_consumer; }

}  // namespace aibo::hal::ers7
