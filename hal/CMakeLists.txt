# Hardware abstraction layer (docs/hal.md): interfaces (header-only, firmware may use them) and
# two backends, the OPEN-R ERS-7 backend (firmware rules apply) and the host-simulator backend.
set(OPENR_SDK_DIR "" CACHE PATH
    "Sony OPEN-R SDK root (the folder holding OPEN_R/include); empty: the binding uses the shim")

aibo_firmware_library(aibo_hal HEADER_ONLY DEPENDS aibo_fixed_point aibo_fw_runtime)

# A FrameConsumer that turns the head towards light: drives the binding and the simulator end to
# end until the vision pipeline implements FrameConsumer.
aibo_firmware_library(aibo_hal_demo SOURCES demo/brightness_seeker.cpp DEPENDS aibo_hal)
target_include_directories(aibo_hal_demo PUBLIC demo/include)

# The robot's end of the fatal-error seam is a library of its own: the robot image links it,
# test binaries link the simulator's (aibo_hal_sim), so no binary ever has two definitions.
aibo_firmware_library(aibo_hal_ers7_fatal SOURCES ers7/platform_fatal.cpp DEPENDS aibo_fw_runtime)

set(ers7_sources ers7/ms_storage.cpp ers7/openr_decode.cpp
    ers7/openr_backend.cpp ers7/aibo_vision.cpp ers7/default_frame_consumer.cpp)

if(OPENR_SDK_DIR)
  # The real SDK: stubgen2 turns stub.cfg into def.h, entry.h and AiboVisionStub.cc, and the
  # binding compiles against Sony's headers. Untested here (no SDK); see docs/hal.md.
  set(openr_gen ${CMAKE_CURRENT_BINARY_DIR}/openr_stub)
  file(MAKE_DIRECTORY ${openr_gen})
  add_custom_command(
    OUTPUT ${openr_gen}/def.h ${openr_gen}/entry.h ${openr_gen}/AiboVisionStub.cc
    COMMAND ${OPENR_SDK_DIR}/OPEN_R/bin/stubgen2 ${CMAKE_CURRENT_SOURCE_DIR}/ers7/openr/stub.cfg
    WORKING_DIRECTORY ${openr_gen}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ers7/openr/stub.cfg
    COMMENT "stubgen2: OPEN-R stub of AiboVision")
  # Not a gated firmware library: OPEN-R's own libraries provide the OPENR:: and objcomm symbols.
  add_library(aibo_hal_ers7 STATIC ${ers7_sources} ers7/openr/ms_file_port_openr.cpp
              ${openr_gen}/AiboVisionStub.cc)
  target_include_directories(aibo_hal_ers7 PUBLIC ers7/include include ${openr_gen}
                             ${OPENR_SDK_DIR}/OPEN_R/include)
  target_link_libraries(aibo_hal_ers7 PRIVATE aibo_firmware_flags
                        PUBLIC aibo_hal aibo_hal_demo aibo_fw_runtime aibo_hal_ers7_fatal
                               aibo_fw_behaviour)
else()
  # The shim of the OPEN-R types and message flow the binding uses (ers7/openr/shim), itself
  # built under the firmware rules so the binding's archive passes the firmware gate.
  aibo_firmware_library(aibo_openr_shim
    SOURCES ers7/openr/shim/src/kernel.cpp ers7/openr/shim/src/virtual_robot_comm.cpp
            ers7/openr/shim/src/memory_stick.cpp
    DEPENDS aibo_hal)
  target_include_directories(aibo_openr_shim PUBLIC ers7/openr/shim/include ers7/include)
  # aibo_fw_behaviour: the default frame_consumer() (default_frame_consumer.cpp), the ball chaser.
  aibo_firmware_library(aibo_hal_ers7
    SOURCES ${ers7_sources} ers7/openr/shim/stub/aibo_vision_stub.cpp
    DEPENDS aibo_hal aibo_hal_demo aibo_fw_runtime aibo_openr_shim aibo_fw_behaviour)
  target_include_directories(aibo_hal_ers7 PUBLIC ers7/include ers7/openr/shim/stub)
endif()

add_library(aibo_hal_sim STATIC sim/platform_fatal.cpp sim/sim_backend.cpp
            sim/host_dir_storage.cpp)
target_include_directories(aibo_hal_sim PUBLIC sim/include)
target_link_libraries(aibo_hal_sim PUBLIC aibo_hal aibo_fw_runtime PRIVATE aibo_common_flags)
target_compile_options(aibo_hal_sim PRIVATE ${AIBO_WARNINGS})
