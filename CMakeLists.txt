cmake_minimum_required(VERSION 3.25)
project(aibo_vision VERSION 0.1.0 LANGUAGES C CXX)

# Structure-based colour learning for the Sony ERS-7: firmware, HAL, host simulator, tools.
# Layers and allowed dependencies: docs/ARCHITECTURE.md.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT DEFINED AIBO_TARGET)
  set(AIBO_TARGET host CACHE STRING "Target this build is for (host, ers7, mips-be)")
endif()
option(AIBO_WERROR "Treat warnings as errors" ON)
option(AIBO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(AIBO_BUILD_BENCH "Build the Google Benchmark microbenchmarks (host only)" ON)
option(AIBO_BUILD_SIM_TOOLS "Build the simulator's host tools (aibo-sim, image I/O)" ON)

if(CMAKE_CROSSCOMPILING)
  # The simulator's core (world, renderer, robot) is built for every target, so its determinism
  # digests are checked on the MIPS builds too; its command line and image I/O are host tools.
  set(AIBO_BUILD_BENCH OFF)
  set(AIBO_BUILD_SIM_TOOLS OFF)
endif()

include(cmake/AiboFirmware.cmake)
include(CTest)

add_subdirectory(fixed_point)
add_subdirectory(hal)
add_subdirectory(firmware)
add_subdirectory(host_sim)
# Host-built measuring tools for the ERS-7 budget (docs/budget.md): a qemu TCG plugin and the
# report generator. Built with the host compiler even in the cross builds.
add_subdirectory(tools/qemu_plugin)
add_subdirectory(tools/budget)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(AIBO_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# Must come last: it needs the full list of firmware libraries.
aibo_firmware_gate_targets()
