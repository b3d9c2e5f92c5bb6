# Behaviour tests (firmware/behaviour, docs/behaviour.md): body attitude from the accelerometer
# against a double reference, the per-frame vision consumer (pose, horizon, bad sensors, no
# allocation, golden), the ball chaser's control, the robot's default entry (cube from storage)
# and the robot/field configuration against the simulator's world files. Under a second on qemu.
aibo_test(test_behaviour
  SOURCES test_body_attitude.cpp test_vision_consumer.cpp test_ball_chaser.cpp
          test_robot_ball_chaser.cpp test_robot_config.cpp
  LIBS aibo_fw_behaviour aibo_vision_host aibo_sim_core aibo_hal_sim)
