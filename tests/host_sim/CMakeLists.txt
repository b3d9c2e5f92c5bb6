# The simulator core on every target (determinism goldens, world files, camera, robot); the
# command line and image I/O on the host only.
aibo_test(test_host_sim
  SOURCES test_det_math.cpp test_world_file.cpp test_camera_robot.cpp test_renderer.cpp
  LIBS aibo_sim_core)
# The closed loop through the OPEN-R binding and its shim, on every target (golden digest).
if(TARGET aibo_sim_firmware)
  aibo_test(test_host_sim_closed_loop SOURCES test_closed_loop.cpp LIBS aibo_sim_firmware)
  if(AIBO_SANITIZE)  # no vptr check against the firmware's RTTI-less classes (host_sim/CMakeLists.txt)
    set_source_files_properties(test_closed_loop.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
  endif()
endif()
if(AIBO_BUILD_SIM_TOOLS)
  aibo_test(test_host_sim_tools
    SOURCES test_cli.cpp test_image_io.cpp
    LIBS aibo_sim_io aibo_sim_core)
  target_compile_definitions(test_host_sim_tools PRIVATE
    AIBO_SIM_EXE="$<TARGET_FILE:aibo-sim>" AIBO_SIM_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
  add_dependencies(test_host_sim_tools aibo-sim)
  if(TARGET aibo_sim_firmware)
    aibo_test(test_host_sim_closed_loop_cli SOURCES test_closed_loop_cli.cpp)
    target_compile_definitions(test_host_sim_closed_loop_cli PRIVATE
      AIBO_SIM_EXE="$<TARGET_FILE:aibo-sim>" AIBO_SIM_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp_loop")
    add_dependencies(test_host_sim_closed_loop_cli aibo-sim)
  endif()
  # aibo-sim eval / demo: scoring rules, a tiny evaluation, the demo's files (docs/evaluation.md).
  aibo_test(test_host_sim_eval SOURCES test_eval.cpp LIBS aibo_sim_eval)
  target_compile_definitions(test_host_sim_eval PRIVATE
    AIBO_SIM_EXE="$<TARGET_FILE:aibo-sim>" AIBO_SIM_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp_eval")
  add_dependencies(test_host_sim_eval aibo-sim)
endif()
