// OPEN-R shim: the system object OVirtualRobotComm, as the binding sees it: it publishes camera
// images and sensor frames and receives joint commands on its Effector observer.
//
// The test builds the image and sensor vectors (in OPEN-R layout, in its own memory) and hands
// them over as regions; the effector keeps a copy of the newest command vector (commands are
// small) and by default asserts ready again at once, like an effector that always has room.
#ifndef AIBO_OPENR_SHIM_VIRTUAL_ROBOT_COMM_H
#define AIBO_OPENR_SHIM_VIRTUAL_ROBOT_COMM_H

#include <cstdint>

#include <OPENR/ODataFormats.h>
#include <OPENR/OObject.h>
#include <OPENR/OObserver.h>
#include <OPENR/OSubject.h>

namespace openr_shim {

// Three head joints: vector header + 3 infos + 3 x 16 frames; 2 KiB leaves room for all 16.
inline constexpr std::size_t kMaxCommandVectorBytes = 2048;

class VirtualRobotComm final : public OObject {
 public:
  static constexpr const char* kImageService =
      "OVirtualRobotComm.FbkImageSensor.OFbkImageVectorData.S";
  static constexpr const char* kSensorService = "OVirtualRobotComm.Sensor.OSensorFrameVectorData.S";
  static constexpr const char* kEffectorService =
      "OVirtualRobotComm.Effector.OCommandVectorData.O";

  constexpr VirtualRobotComm() = default;
  VirtualRobotComm(const VirtualRobotComm&) = delete;
  VirtualRobotComm& operator=(const VirtualRobotComm&) = delete;

  // Registers the object and its three services (after reset(), before boot()).
  OStatus install();
  OStatus DoInit(const OSystemEvent&) override { return oSUCCESS; }
  // The effector is ready for commands from the start.
  OStatus DoStart(const OSystemEvent&) override { return effector_.AssertReady(); }
  OStatus DoStop(const OSystemEvent&) override { return effector_.DeassertReady(); }
  OStatus DoDestroy(const OSystemEvent&) override { return oSUCCESS; }
  OStatus publish_image(RCRegion* region);
  OStatus publish_sensors(RCRegion* region);

  void set_effector_auto_ready(bool on) { auto_ready_ = on; }
  OStatus effector_assert_ready() { return effector_.AssertReady(); }

  std::uint32_t commands_received() const { return commands_; }
  std::uint32_t commands_too_large() const { return too_large_; }
  // The newest command vector received (a copy), or null before the first.
  const OCommandVectorData* last_command() const;

 private:
  static void on_effector(void* self, const ONotifyEvent& event);

  OSubject image_;
  OSubject sensor_;
  OObserver effector_;
  alignas(8) byte last_[kMaxCommandVectorBytes] = {};
  std::uint32_t commands_ = 0;
  std::uint32_t too_large_ = 0;
  bool auto_ready_ = true;
};

// The one instance (the system has one OVirtualRobotComm).
VirtualRobotComm& virtual_robot_comm();

}  // namespace openr_shim

#endif
