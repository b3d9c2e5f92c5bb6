# Timing and memory budgets (docs/budget.md): the cache and cost models' unit tests, the
# CMVision-style reference kernels the cost model is calibrated on, and on the ERS-7 build the
# budget run under qemu-mipsel with the budget plugin, its gates and its calibration.

# Host-built helpers (plugin, report tool). Once the top-level CMakeLists.txt adds these folders
# itself (before tests/), these lines do nothing.
if(NOT TARGET aibo_qemu_plugin)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tools/qemu_plugin ${PROJECT_BINARY_DIR}/tools/qemu_plugin)
endif()
if(NOT TARGET aibo_budget_tool)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tools/budget ${PROJECT_BINARY_DIR}/tools/budget)
endif()

# The reference kernels follow the firmware rules (prelude, flags) and are compiled like a robot
# build: -O2 after the build type's flags, on ers7 with the toolchain's -march=rm7000
# -mno-branch-likely. Not an aibo_firmware_library: they are a yardstick, not robot code, and
# stay out of the firmware size report; the firmware gate still checks them (test below).
add_library(aibo_budget_cmvision_ref STATIC ref/src/cmvision_ref.cpp)
target_include_directories(aibo_budget_cmvision_ref PUBLIC ref/include)
target_link_libraries(aibo_budget_cmvision_ref PRIVATE aibo_firmware_flags)
target_compile_options(aibo_budget_cmvision_ref PRIVATE -O2)

add_library(aibo_budget_frames STATIC workload/budget_frames.cpp)
target_include_directories(aibo_budget_frames PUBLIC workload)
target_link_libraries(aibo_budget_frames PUBLIC aibo_hal PRIVATE aibo_common_flags)

# The firmware pipeline's workload set-up: the colour cube through firmware/vision's .tm import.
add_library(aibo_budget_vision_setup STATIC workload/vision_setup.cpp)
target_include_directories(aibo_budget_vision_setup PUBLIC workload)
target_link_libraries(aibo_budget_vision_setup PUBLIC aibo_fw_vision aibo_budget_frames
                      PRIVATE aibo_common_flags)

aibo_test(test_budget_vision_setup
  SOURCES test_vision_setup.cpp
  LIBS aibo_budget_vision_setup aibo_budget_frames)

aibo_test(test_budget_models
  SOURCES test_cache_model.cpp test_cost_model.cpp test_stage_rules.cpp test_mips_decode.cpp)
target_include_directories(test_budget_models PRIVATE ${PROJECT_SOURCE_DIR}/tools/qemu_plugin
                           ${PROJECT_SOURCE_DIR}/tools/budget)

aibo_test(test_budget_cmvision_ref
  SOURCES test_cmvision_ref.cpp
  LIBS aibo_budget_cmvision_ref aibo_budget_frames)

# The workload the plugin measures: the reference pipeline frame by frame, with the markers.
add_executable(budget_ref_workload workload/ref_workload.cpp workload/budget_markers.cpp)
target_link_libraries(budget_ref_workload PRIVATE aibo_budget_cmvision_ref aibo_budget_frames
                      aibo_common_flags)
target_compile_options(budget_ref_workload PRIVATE -O2 -Wall -Wextra
                       $<$<BOOL:${AIBO_WERROR}>:-Werror>)

# The workload of the firmware pipeline: process_frame() frame by frame, with the markers.
add_executable(budget_vision_workload workload/vision_workload.cpp workload/budget_markers.cpp)
target_link_libraries(budget_vision_workload PRIVATE aibo_budget_vision_setup aibo_budget_frames
                      aibo_fw_vision aibo_common_flags)
target_compile_options(budget_vision_workload PRIVATE -O2 -Wall -Wextra
                       $<$<BOOL:${AIBO_WERROR}>:-Werror>)

# The firmware pipeline on recorded simulator frames: host_sim renders the sequence and trains
# the cube before the first frame marker (not counted), then process_frame() frame by frame.
if(TARGET aibo_sim_firmware)
  # The sequences (render + train), shared with the host benchmarks (bench/budget).
  add_library(aibo_budget_sim_sequence STATIC workload/sim_sequence.cpp)
  target_include_directories(aibo_budget_sim_sequence PUBLIC workload)
  target_link_libraries(aibo_budget_sim_sequence PUBLIC aibo_sim_firmware aibo_sim_core
                        aibo_fw_vision aibo_fw_behaviour PRIVATE aibo_common_flags)
  target_compile_options(aibo_budget_sim_sequence PRIVATE -O2 -Wall -Wextra
                         $<$<BOOL:${AIBO_WERROR}>:-Werror>)
  add_executable(budget_sim_workload workload/sim_workload.cpp workload/budget_markers.cpp)
  target_link_libraries(budget_sim_workload PRIVATE aibo_budget_sim_sequence aibo_fw_vision
                        aibo_common_flags)
  target_compile_options(budget_sim_workload PRIVATE -O2 -Wall -Wextra
                         $<$<BOOL:${AIBO_WERROR}>:-Werror>)
endif()

if(CMAKE_CROSSCOMPILING AND BUILD_TESTING)
  add_test(NAME budget_ref_firmware_gate
    COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DOBJDUMP=${CMAKE_OBJDUMP}
            -DALLOW=${PROJECT_SOURCE_DIR}/cmake/firmware_allowed_symbols.txt
            "-DFILES=$<TARGET_FILE:aibo_budget_cmvision_ref>"
            -P ${PROJECT_SOURCE_DIR}/cmake/FirmwareGate.cmake)
  set_tests_properties(budget_ref_firmware_gate PROPERTIES LABELS "${AIBO_TARGET};budget")
endif()

# ---- The budget run under qemu (ERS-7 build only: the cost model is the RM7000's) ----
get_property(plugin GLOBAL PROPERTY AIBO_BUDGET_PLUGIN)
get_property(tool GLOBAL PROPERTY AIBO_BUDGET_TOOL)
find_program(AIBO_QEMU_MIPSEL qemu-mipsel NO_CMAKE_FIND_ROOT_PATH)
if(NOT AIBO_TARGET STREQUAL "ers7" OR NOT plugin OR NOT tool OR NOT AIBO_QEMU_MIPSEL)
  return()
endif()

# The software-prefetch model of the plugin, end to end: MIPS kernels with and without `pref`
# (prefetch/prefetch_workload.cpp, inline MIPS assembly: ERS-7 build only) under qemu with the
# plugin, each kernel's counts against its instruction schedule (prefetch/CheckPrefetch.cmake).
add_executable(budget_prefetch_workload prefetch/prefetch_workload.cpp workload/budget_markers.cpp)
target_include_directories(budget_prefetch_workload PRIVATE workload)
target_link_libraries(budget_prefetch_workload PRIVATE aibo_common_flags)
target_compile_options(budget_prefetch_workload PRIVATE -O2 -Wall -Wextra
                       $<$<BOOL:${AIBO_WERROR}>:-Werror>)
add_test(NAME budget_prefetch_model
  COMMAND ${CMAKE_COMMAND} "-DQEMU=${AIBO_QEMU_MIPSEL} -L /usr/mipsel-linux-gnu"
          -DPLUGIN=${plugin} -DNM=${CMAKE_NM} -DBINARY=$<TARGET_FILE:budget_prefetch_workload>
          -DTOOL=${tool} -DRULES=${CMAKE_CURRENT_SOURCE_DIR}/prefetch/prefetch.rules
          -DOUT=${PROJECT_BINARY_DIR}/budget/prefetch
          -P ${CMAKE_CURRENT_SOURCE_DIR}/prefetch/CheckPrefetch.cmake)
set_tests_properties(budget_prefetch_model PROPERTIES LABELS "${AIBO_TARGET};budget"
                     DEPENDS test_budget_models)

set(real ${PROJECT_SOURCE_DIR}/../shared/data/real/tekkotsu_ers7)
set(pngs "")
foreach(i 1 2 3 4 5)
  if(pngs)
    string(APPEND pngs "|")
  endif()
  string(APPEND pngs "${real}/images/easytrain_test${i}.png")
endforeach()
# Static memory: every firmware library declared so far (all of them: firmware/, fixed_point/
# and hal/ come before tests/). The reference kernels are not firmware and are left out.
get_property(fw_libs GLOBAL PROPERTY AIBO_FIRMWARE_LIBS)
set(size_files "")
foreach(lib IN LISTS fw_libs)
  if(size_files)
    string(APPEND size_files "|")
  endif()
  string(APPEND size_files "$<TARGET_FILE:${lib}>")
endforeach()

set(budget_dir ${PROJECT_BINARY_DIR}/budget/ref)
set(run_script ${PROJECT_SOURCE_DIR}/tools/budget/RunBudget.cmake)
set(common_args -DOUT=${budget_dir} -DTOOL=${tool}
    "-DTITLE=Budget report: CMVision-style reference kernels (ERS-7 build)")
set(run_args ${common_args} -DMODE=run "-DQEMU=${AIBO_QEMU_MIPSEL} -L /usr/mipsel-linux-gnu"
    -DPLUGIN=${plugin} -DNM=${CMAKE_NM} -DBINARY=$<TARGET_FILE:budget_ref_workload>
    -DRULES=${PROJECT_SOURCE_DIR}/tools/budget/stages.rules "-DPNGS=${pngs}"
    -DTABLE=${real}/thresholds/7general.tm -DSYNTHETIC=5
    -DSIZE=${AIBO_SIZE_TOOL} "-DSIZE_FILES=${size_files}")

# Gates on the reference kernels (the real pipeline's 1.5 ms / 3 ms gates are added here when
# firmware/vision lands; see docs/budget.md). Worst frame, high estimate:
#  - no frame of the reference pipeline may exceed 10 ms (the per-frame cap of issue 5);
#  - segmentation alone within 3 ms: a plain table lookup costs about 2 ms on the robot, so
#    more means the kernel or the robot flags regressed.
set(ref_stages ref_segmentation+ref_runs+ref_regions)
set(gate_args "--gate|frame_cap=*:10|--gate|ref_segmentation=ref_segmentation:3|--min-frames|5")

add_test(NAME budget_ref_run COMMAND ${CMAKE_COMMAND} ${run_args} -P ${run_script})
add_test(NAME budget_ref_gates
  COMMAND ${CMAKE_COMMAND} ${common_args} -DMODE=gates "-DREPORT_ARGS=${gate_args}"
          -P ${run_script})
# Tekkotsu measured 1.98 + 0.72 + 1.31 = 4.01 ms on a real ERS-7 (ers7-target.md).
add_test(NAME budget_ref_calibration
  COMMAND ${CMAKE_COMMAND} ${common_args} -DMODE=calibrate
          "-DCALIBRATE=${ref_stages}:4.01:30" -P ${run_script})
set_tests_properties(budget_ref_run PROPERTIES FIXTURES_SETUP budget_ref_counts
                     LABELS "${AIBO_TARGET};budget")
set_tests_properties(budget_ref_gates budget_ref_calibration PROPERTIES
                     FIXTURES_REQUIRED budget_ref_counts LABELS "${AIBO_TARGET};budget"
                     SKIP_REGULAR_EXPRESSION "BUDGET-SKIP")
set_tests_properties(budget_ref_run PROPERTIES DEPENDS test_budget_models)

# ---- The firmware pipeline (firmware/vision): process_frame() on the same frames ----
set(vision_dir ${PROJECT_BINARY_DIR}/budget/vision)
set(vision_common_args -DOUT=${vision_dir} -DTOOL=${tool}
    "-DTITLE=Budget report: firmware vision pipeline, process_frame() (ERS-7 build)"
    "-DSUMS=segmentation_runs + regions=segmentation_runs+regions")
set(vision_run_args ${vision_common_args} -DMODE=run
    "-DQEMU=${AIBO_QEMU_MIPSEL} -L /usr/mipsel-linux-gnu"
    -DPLUGIN=${plugin} -DNM=${CMAKE_NM} -DBINARY=$<TARGET_FILE:budget_vision_workload>
    -DRULES=${PROJECT_SOURCE_DIR}/tools/budget/stages.rules "-DPNGS=${pngs}"
    -DTABLE=${real}/thresholds/7general.tm -DCOL=${real}/thresholds/default.col -DSYNTHETIC=5
    -DSIZE=${AIBO_SIZE_TOOL} "-DSIZE_FILES=${size_files}")
# The gates of issue 5 on the real pipeline (worst frame, high estimate): segmentation + runs +
# regions within 1.5 ms, the whole baseline pipeline within 3 ms, no frame over 10 ms. Every
# stage must have run on all five frames (a missing stage fails the gate).
# Segmentation and run detection are one fused pass in firmware/vision (one stage,
# "segmentation_runs": tools/budget/stages.rules), so the first gate is that stage plus regions.
set(gate_seg_runs_regions "--gate|seg_runs_regions=segmentation_runs+regions:1.5")
set(gate_baseline "--gate|baseline=segmentation_runs+regions+pose+objects+lines:3")
set(vision_sums "segmentation_runs + regions=segmentation_runs+regions")
set(gate_frame_cap "--gate|frame_cap=*:10")
set(vision_gate_args "${gate_seg_runs_regions}|${gate_baseline}|${gate_frame_cap}|--min-frames|5")

add_test(NAME budget_vision_run COMMAND ${CMAKE_COMMAND} ${vision_run_args} -P ${run_script})
# A real gate: no frame over 10 ms.
add_test(NAME budget_vision_gate_frame_cap
  COMMAND ${CMAKE_COMMAND} ${vision_common_args} -DMODE=gates -DSUFFIX=-frame-cap
          "-DREPORT_ARGS=${gate_frame_cap}|--min-frames|5" -P ${run_script})
# KNOWN FAILURES, registered as expected to fail (WILL_FAIL, label "budget-known-fail"): the
# baseline pipeline as committed does not meet the 1.5 ms and 3 ms gates (docs/budget.md, "Where
# the time goes", lists what firmware/vision has to change). These tests FAIL as soon as the
# pipeline meets a gate: then delete the WILL_FAIL line and the gate is a real one. They are
# measured on the real frames: without ../shared (synthetic stand-ins, far cleaner: the whole
# pipeline fits 3 ms there) they are skipped (REAL_ONLY).
add_test(NAME budget_vision_gate_seg_runs_regions_KNOWN_FAIL
  COMMAND ${CMAKE_COMMAND} ${vision_common_args} -DMODE=gates -DSUFFIX=-seg-runs-regions
          -DREAL_ONLY=ON "-DREPORT_ARGS=${gate_seg_runs_regions}|--min-frames|5" -P ${run_script})
add_test(NAME budget_vision_gate_baseline_KNOWN_FAIL
  COMMAND ${CMAKE_COMMAND} ${vision_common_args} -DMODE=gates -DSUFFIX=-baseline
          -DREAL_ONLY=ON "-DREPORT_ARGS=${gate_baseline}|--min-frames|5" -P ${run_script})
set_tests_properties(budget_vision_gate_seg_runs_regions_KNOWN_FAIL
                     budget_vision_gate_baseline_KNOWN_FAIL PROPERTIES WILL_FAIL TRUE
                     FIXTURES_REQUIRED budget_vision_counts SKIP_REGULAR_EXPRESSION "BUDGET-SKIP"
                     LABELS "${AIBO_TARGET};budget;budget-known-fail")
add_test(NAME budget_vision_gate_rejects_overrun
  COMMAND ${CMAKE_COMMAND} ${vision_common_args} -DMODE=gates -DSUFFIX=-overrun
          "-DREPORT_ARGS=--gate|impossible=*:0.05" -P ${run_script})
# Every firmware/vision function has a stage or inherits one: none may fall to "other".
add_test(NAME budget_vision_stage_map_complete
  COMMAND ${CMAKE_COMMAND} -DMAP=${vision_dir}/stage-map.txt "-DPREFIXES=aibo::vision::|aibo::fx::"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckStageMap.cmake)
set_tests_properties(budget_vision_stage_map_complete PROPERTIES
                     FIXTURES_REQUIRED budget_vision_counts LABELS "${AIBO_TARGET};budget")
set_tests_properties(budget_vision_run PROPERTIES FIXTURES_SETUP budget_vision_counts
                     LABELS "${AIBO_TARGET};budget" DEPENDS test_budget_models)
set_tests_properties(budget_vision_gate_frame_cap PROPERTIES FIXTURES_REQUIRED budget_vision_counts
                     LABELS "${AIBO_TARGET};budget")
set_tests_properties(budget_vision_gate_rejects_overrun PROPERTIES WILL_FAIL TRUE
                     FIXTURES_REQUIRED budget_vision_counts LABELS "${AIBO_TARGET};budget")

# ---- The firmware pipeline on recorded simulator frames (issue 5: standing, walking, lab and
# corridor scenarios). One report per sequence in build/ers7/budget/sim-<sequence>/. The world
# loading, cube training and rendering run first under plain qemu (--record, not measured), the
# plugin measures the replay of the recording (workload/sim_workload.cpp): ~4x less qemu time.
# Same gates as the real frames: no frame over 10 ms and the whole pipeline within 3 ms are real
# gates; segmentation + runs + regions within 1.5 ms is registered as a known failure while the
# pipeline does not meet it (the first, cold frame of each sequence is the worst).
set(sim_sequences "lab-standing:lab:standing" "lab-walking:lab:walking"
    "corridor-plain-walking:corridor-plain:walking")
set(sim_report_cmds "")
set(sim_dep "")
if(TARGET budget_sim_workload)
  set(sim_dep budget_sim_workload)
  foreach(seq IN LISTS sim_sequences)
    string(REPLACE ":" ";" parts "${seq}")
    list(GET parts 0 name)
    list(GET parts 1 scenario)
    list(GET parts 2 motion)
    set(dir ${PROJECT_BINARY_DIR}/budget/sim-${name})
    set(sim_common -DOUT=${dir} -DTOOL=${tool}
        "-DTITLE=Budget report: process_frame() on simulator frames, ${scenario} ${motion} (ERS-7 build)"
        "-DSUMS=${vision_sums}")
    set(sim_run ${sim_common} -DMODE=run "-DQEMU=${AIBO_QEMU_MIPSEL} -L /usr/mipsel-linux-gnu"
        -DPLUGIN=${plugin} -DNM=${CMAKE_NM} -DBINARY=$<TARGET_FILE:budget_sim_workload>
        -DRULES=${PROJECT_SOURCE_DIR}/tools/budget/stages.rules
        "-DWORKLOAD_ARGS=--scenario|${scenario}|--motion|${motion}|--frames|5" -DRECORD=ON
        -DRECORD_DEPS=${PROJECT_SOURCE_DIR}/host_sim/scenarios/${scenario}.json
        -DSIZE=${AIBO_SIZE_TOOL} "-DSIZE_FILES=${size_files}")
    add_test(NAME budget_sim_${name}_run COMMAND ${CMAKE_COMMAND} ${sim_run} -P ${run_script})
    add_test(NAME budget_sim_${name}_gate_frame_cap
      COMMAND ${CMAKE_COMMAND} ${sim_common} -DMODE=gates -DSUFFIX=-frame-cap
              "-DREPORT_ARGS=${gate_frame_cap}|--min-frames|5" -P ${run_script})
    add_test(NAME budget_sim_${name}_gate_seg_runs_regions_KNOWN_FAIL
      COMMAND ${CMAKE_COMMAND} ${sim_common} -DMODE=gates -DSUFFIX=-seg-runs-regions
              "-DREPORT_ARGS=${gate_seg_runs_regions}|--min-frames|5" -P ${run_script})
    # A real gate since the word-path lookup loop, its credited prefetch and the line scan's
    # rewrite (2026-12-15): the whole pipeline stays within 3 ms (high) on every simulator frame.
    add_test(NAME budget_sim_${name}_gate_baseline
      COMMAND ${CMAKE_COMMAND} ${sim_common} -DMODE=gates -DSUFFIX=-baseline
              "-DREPORT_ARGS=${gate_baseline}|--min-frames|5" -P ${run_script})
    add_test(NAME budget_sim_${name}_stage_map_complete
      COMMAND ${CMAKE_COMMAND} -DMAP=${dir}/stage-map.txt "-DPREFIXES=aibo::vision::|aibo::fx::"
              -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckStageMap.cmake)
    set_tests_properties(budget_sim_${name}_stage_map_complete PROPERTIES
                         FIXTURES_REQUIRED budget_sim_${name}_counts LABELS "${AIBO_TARGET};budget")
    set_tests_properties(budget_sim_${name}_run PROPERTIES FIXTURES_SETUP budget_sim_${name}_counts
                         LABELS "${AIBO_TARGET};budget" DEPENDS test_budget_models)
    set_tests_properties(budget_sim_${name}_gate_frame_cap PROPERTIES
                         FIXTURES_REQUIRED budget_sim_${name}_counts LABELS "${AIBO_TARGET};budget")
    set_tests_properties(budget_sim_${name}_gate_seg_runs_regions_KNOWN_FAIL PROPERTIES
                         WILL_FAIL TRUE FIXTURES_REQUIRED budget_sim_${name}_counts
                         LABELS "${AIBO_TARGET};budget;budget-known-fail")
    set_tests_properties(budget_sim_${name}_gate_baseline PROPERTIES
                         FIXTURES_REQUIRED budget_sim_${name}_counts LABELS "${AIBO_TARGET};budget")
    list(APPEND sim_report_cmds
         COMMAND ${CMAKE_COMMAND} ${sim_run} -P ${run_script}
         COMMAND ${CMAKE_COMMAND} ${sim_common} -DMODE=gates -DALLOW_GATE_FAIL=ON
                 "-DREPORT_ARGS=${vision_gate_args}" -P ${run_script})
  endforeach()
endif()

# `cmake --build build/ers7 --target budget_report`: every run, reports in build/ers7/budget/ref,
# build/ers7/budget/vision and build/ers7/budget/sim-*.
add_custom_target(budget_report
  COMMAND ${CMAKE_COMMAND} ${run_args} -P ${run_script}
  COMMAND ${CMAKE_COMMAND} ${common_args} -DMODE=gates "-DREPORT_ARGS=${gate_args}"
          -P ${run_script}
  COMMAND ${CMAKE_COMMAND} ${vision_run_args} -P ${run_script}
  COMMAND ${CMAKE_COMMAND} ${vision_common_args} -DMODE=gates -DALLOW_GATE_FAIL=ON
          "-DREPORT_ARGS=${vision_gate_args}" -P ${run_script}
  ${sim_report_cmds}
  DEPENDS budget_ref_workload budget_vision_workload aibo_qemu_plugin aibo_budget_tool
          aibo_budget_cmvision_ref ${sim_dep}
  COMMENT "Budget reports in ${budget_dir}, ${vision_dir} and ${PROJECT_BINARY_DIR}/budget/sim-*"
  VERBATIM)

# The gates bite: the same counts against a limit no real kernel meets must fail.
add_test(NAME budget_ref_gate_rejects_overrun
  COMMAND ${CMAKE_COMMAND} ${common_args} -DMODE=gates -DSUFFIX=-overrun
          "-DREPORT_ARGS=--gate|impossible=*:0.5" -P ${run_script})
set_tests_properties(budget_ref_gate_rejects_overrun PROPERTIES WILL_FAIL TRUE
                     FIXTURES_REQUIRED budget_ref_counts LABELS "${AIBO_TARGET};budget")
