# Host simulator of the robot in its world. See docs/simulator.md and docs/ARCHITECTURE.md.
#
# aibo_sim_core (world model and files, illumination, camera and sensor model, renderer with
# ground truth, robot walking model, simulator clock) is built for every target: its golden
# digests are checked on the host, the ERS-7 and the big-endian MIPS build alike, so it uses only
# deterministic arithmetic (det_math.h). Image I/O and the command line are host tools.
add_library(aibo_sim_core STATIC
  src/det_math.cpp
  src/json.cpp
  src/world.cpp
  src/world_file.cpp
  src/lighting.cpp
  src/camera.cpp
  src/renderer.cpp
  src/robot.cpp
  src/simulator.cpp)
target_include_directories(aibo_sim_core PUBLIC include)
target_link_libraries(aibo_sim_core PUBLIC aibo_hal PRIVATE aibo_common_flags)
target_compile_options(aibo_sim_core PRIVATE ${AIBO_WARNINGS})
# Where the shipped scenarios live (tests and tools find them here; --scenario-dir overrides).
target_compile_definitions(aibo_sim_core PUBLIC
  AIBO_SIM_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenarios")

# The firmware link (docs/simulator.md, "Closed loop"): the simulator plays the robot's OPEN-R
# system and drives the binding (hal/ers7) through the shim, for every target, so the closed-loop
# golden runs on MIPS too. The ball chaser behind the binding is firmware (firmware/behaviour,
# aibo_fw_behaviour, gated on MIPS); this link only hosts it.
if(TARGET aibo_openr_shim)
  add_library(aibo_sim_firmware STATIC src/firmware_link.cpp src/firmware_cube.cpp)
  target_link_libraries(aibo_sim_firmware
    PUBLIC aibo_sim_core aibo_fw_behaviour aibo_fw_vision aibo_hal_ers7 aibo_openr_shim
           aibo_hal_demo
    PRIVATE aibo_common_flags)
  target_compile_options(aibo_sim_firmware PRIVATE ${AIBO_WARNINGS})
  # The firmware classes have no RTTI (-fno-rtti), so UBSan's vptr check, which needs their
  # typeinfo, cannot be used by host code that calls them (source options come after the
  # sanitizer flags on the command line).
  if(AIBO_SANITIZE)
    set_source_files_properties(src/firmware_link.cpp src/firmware_cube.cpp
                                tools/run_closed_loop.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
  endif()
  target_compile_definitions(aibo_sim_firmware PUBLIC
    AIBO_HAL_OPENR_DIR="${PROJECT_SOURCE_DIR}/hal/ers7/openr")
endif()

if(AIBO_BUILD_SIM_TOOLS)
  find_package(PNG REQUIRED)
  find_package(JPEG REQUIRED)
  add_library(aibo_sim_io STATIC tools/image_io.cpp)
  target_include_directories(aibo_sim_io PUBLIC tools)
  target_link_libraries(aibo_sim_io PUBLIC aibo_sim_core PRIVATE PNG::PNG JPEG::JPEG aibo_common_flags)
  target_compile_options(aibo_sim_io PRIVATE ${AIBO_WARNINGS})

  add_executable(aibo-sim tools/aibo_sim_main.cpp tools/run_closed_loop.cpp)
  target_link_libraries(aibo-sim PRIVATE aibo_sim_io aibo_sim_firmware aibo_sim_core aibo_hal_sim
                        aibo_fw_runtime aibo_common_flags)
  target_compile_options(aibo-sim PRIVATE ${AIBO_WARNINGS})
  # aibo-sim eval / demo (docs/evaluation.md): the vision pipeline against the ground truth.
  add_library(aibo_sim_eval STATIC tools/eval_metrics.cpp tools/eval_core.cpp tools/eval_cli.cpp
              tools/demo_main.cpp)
  target_link_libraries(aibo_sim_eval PUBLIC aibo_sim_io aibo_sim_core aibo_fw_vision
                        aibo_vision_host PRIVATE aibo_common_flags)
  target_compile_options(aibo_sim_eval PRIVATE ${AIBO_WARNINGS})
  target_link_libraries(aibo-sim PRIVATE aibo_sim_eval)
endif()
