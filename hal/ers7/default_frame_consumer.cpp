// The firmware entry point the robot build gets until the vision pipeline provides its own
// frame_consumer(): the brightness seeker. It is alone in this object file on purpose: an
// application (or a test) that defines frame_consumer() itself never pulls it from the archive.
#include "hal/demo/brightness_seeker.h"
#include "hal/ers7/aibo_vision.h"

namespace aibo::hal::ers7 {
namespace {
demo::BrightnessSeeker g_default_consumer;
}  // namespace

FrameConsumer& frame_consumer() { return g_default_consumer; }

}  // namespace aibo::hal::ers7
