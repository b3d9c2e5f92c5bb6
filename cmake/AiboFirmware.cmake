# Project-wide flags and the firmware rules (see docs/ARCHITECTURE.md, "Firmware gates").
#
# Every library that may run on the robot is declared with aibo_firmware_library(). Such a library:
#  - compiles with -fno-exceptions -fno-rtti -fno-threadsafe-statics and strict warnings;
#  - has cmake/firmware_prelude.h force-included, which poisons the identifiers `float`, `double`
#    and the heap entry points, so any use of them in firmware source is a compile error;
#  - on the MIPS targets is checked after it is built by cmake/FirmwareGate.cmake: every external
#    symbol must be on cmake/firmware_allowed_symbols.txt (no heap, no exceptions, no printf, no
#    soft-float helpers) and no object may contain a floating-point instruction.

set(AIBO_TARGET_DEFINE "AIBO_TARGET_HOST")
if(AIBO_TARGET STREQUAL "ers7")
  set(AIBO_TARGET_DEFINE "AIBO_TARGET_ERS7")
elseif(AIBO_TARGET STREQUAL "mips-be")
  set(AIBO_TARGET_DEFINE "AIBO_TARGET_MIPS_BE")
endif()

set(AIBO_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wdouble-promotion
    -Wcast-align -Wnon-virtual-dtor -Wold-style-cast)
if(AIBO_WERROR)
  list(APPEND AIBO_WARNINGS -Werror)
endif()

# Code every target (firmware, simulator, tests) compiles with.
add_library(aibo_common_flags INTERFACE)
target_compile_definitions(aibo_common_flags INTERFACE ${AIBO_TARGET_DEFINE}=1)
if(AIBO_SANITIZE)
  # No vptr check: firmware classes are built without RTTI, so host code calling them would need
  # typeinfo that does not exist.
  target_compile_options(aibo_common_flags INTERFACE -fsanitize=address,undefined
                         -fno-sanitize=vptr -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(aibo_common_flags INTERFACE -fsanitize=address,undefined)
endif()
if(CMAKE_CROSSCOMPILING)
  # Static test binaries: quicker start under qemu-user and no loader search path to get wrong.
  target_link_options(aibo_common_flags INTERFACE -static)
endif()

# Flags for code that runs on the robot.
add_library(aibo_firmware_flags INTERFACE)
target_link_libraries(aibo_firmware_flags INTERFACE aibo_common_flags)
target_compile_options(aibo_firmware_flags INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti -fno-threadsafe-statics>
  ${AIBO_WARNINGS}
  "SHELL:-include ${PROJECT_SOURCE_DIR}/cmake/firmware_prelude.h")

set_property(GLOBAL PROPERTY AIBO_FIRMWARE_LIBS "")

# aibo_firmware_library(name [HEADER_ONLY] SOURCES ... [DEPENDS ...])
function(aibo_firmware_library name)
  cmake_parse_arguments(ARG "HEADER_ONLY" "" "SOURCES;DEPENDS" ${ARGN})
  if(ARG_HEADER_ONLY)
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_link_libraries(${name} INTERFACE ${ARG_DEPENDS})
    return()
  endif()
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(${name} PRIVATE aibo_firmware_flags PUBLIC ${ARG_DEPENDS})
  set_property(GLOBAL APPEND PROPERTY AIBO_FIRMWARE_LIBS ${name})
endfunction()

# Adds the gate over all firmware libraries: a target that is part of ALL on the MIPS builds
# (so a bad symbol fails the build) and a test on every MIPS build.
function(aibo_firmware_gate_targets)
  get_property(libs GLOBAL PROPERTY AIBO_FIRMWARE_LIBS)
  if(NOT CMAKE_CROSSCOMPILING OR NOT libs)
    return()
  endif()
  # Archives joined with '|' so the list survives as one command-line argument.
  set(files "")
  foreach(lib IN LISTS libs)
    if(files)
      string(APPEND files "|")
    endif()
    string(APPEND files "$<TARGET_FILE:${lib}>")
  endforeach()
  set(gate_cmd ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DOBJDUMP=${CMAKE_OBJDUMP}
      -DALLOW=${PROJECT_SOURCE_DIR}/cmake/firmware_allowed_symbols.txt
      "-DFILES=${files}" -P ${PROJECT_SOURCE_DIR}/cmake/FirmwareGate.cmake)
  add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/firmware_gate.ok
    COMMAND ${gate_cmd}
    COMMAND ${CMAKE_COMMAND} -E touch ${PROJECT_BINARY_DIR}/firmware_gate.ok
    DEPENDS ${libs} ${PROJECT_SOURCE_DIR}/cmake/FirmwareGate.cmake
            ${PROJECT_SOURCE_DIR}/cmake/firmware_allowed_symbols.txt
    COMMENT "Firmware gate: symbols and floating point in ${libs}"
    VERBATIM)
  add_custom_target(firmware_gate ALL DEPENDS ${PROJECT_BINARY_DIR}/firmware_gate.ok)
  if(BUILD_TESTING)
    add_test(NAME firmware_gate COMMAND ${gate_cmd})
  endif()
  if(AIBO_SIZE_TOOL)
    add_custom_target(size_report
      COMMAND ${CMAKE_COMMAND} -DSIZE=${AIBO_SIZE_TOOL} "-DFILES=${files}"
              -DOUT=${PROJECT_BINARY_DIR}/size-report.md -DTARGET=${AIBO_TARGET}
              -P ${PROJECT_SOURCE_DIR}/cmake/SizeReport.cmake
      DEPENDS ${libs} VERBATIM)
  endif()
endfunction()
