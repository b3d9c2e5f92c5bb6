#include "openr_shim/virtual_robot_comm.h"

#include "openr_shim/kernel.h"

namespace openr_shim {
namespace {
VirtualRobotComm g_virtual_robot_comm;
}  // namespace

VirtualRobotComm& virtual_robot_comm() { return g_virtual_robot_comm; }

OStatus VirtualRobotComm::install() {
  commands_ = 0;
  too_large_ = 0;
  auto_ready_ = true;
  std::memset(last_, 0, sizeof(last_));
  if (register_object(this) != oSUCCESS) return oFAIL;
  if (add_subject(kImageService, &image_, 0, this, nullptr) != oSUCCESS) return oFAIL;
  if (add_subject(kSensorService, &sensor_, 1, this, nullptr) != oSUCCESS) return oFAIL;
  return add_observer(kEffectorService, &effector_, 0, this, &VirtualRobotComm::on_effector);
}

OStatus VirtualRobotComm::publish_image(RCRegion* region) {
  if (image_.SetData(region) != oSUCCESS) return oFAIL;
  return image_.NotifyObservers();
}

OStatus VirtualRobotComm::publish_sensors(RCRegion* region) {
  if (sensor_.SetData(region) != oSUCCESS) return oFAIL;
  return sensor_.NotifyObservers();
}

const OCommandVectorData* VirtualRobotComm::last_command() const {
  if (commands_ == 0) return nullptr;
  return static_cast<const OCommandVectorData*>(static_cast<const void*>(last_));
}

void VirtualRobotComm::on_effector(void* self, const ONotifyEvent& event) {
  auto* vrc = static_cast<VirtualRobotComm*>(self);
  const RCRegion* region = event.RCData(0);
  if (region == nullptr || region->Size() > kMaxCommandVectorBytes) {
    ++vrc->too_large_;
  } else {
    std::memcpy(vrc->last_, region->Base(), region->Size());
    ++vrc->commands_;
  }
  if (vrc->auto_ready_) vrc->effector_.AssertReady();
}
}  // namespace openr_shim
