# Behaviour (docs/behaviour.md): the per-frame vision consumer (camera pose from the head joints and
# the accelerometer, the robot/field configuration, the vision pipeline) and the ball chaser built
# on it. Firmware rules apply; runs behind the OPEN-R binding and in host_sim's closed loop.
aibo_firmware_library(aibo_fw_behaviour
  SOURCES
    src/body_attitude.cpp
    src/vision_consumer.cpp
    src/ball_chaser.cpp
    src/robot_ball_chaser.cpp
  DEPENDS aibo_hal aibo_fw_vision aibo_fw_runtime)
