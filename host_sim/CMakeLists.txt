# Host simulator of the robot in its world. See docs/ARCHITECTURE.md.
# The core is built for every target (determinism digests on all of them); the command line and
# image I/O only when AIBO_BUILD_SIM_TOOLS is on (host builds).
if(AIBO_BUILD_SIM_TOOLS)
  add_executable(aibo-sim aibo_sim_main.cpp)
  target_link_libraries(aibo-sim PRIVATE aibo_hal_sim aibo_fw_runtime aibo_common_flags)
  target_compile_options(aibo-sim PRIVATE ${AIBO_WARNINGS})
endif()
