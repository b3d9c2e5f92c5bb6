# Vision pipeline tests (firmware/vision). One binary per stage; each runs in a few seconds under
# qemu. Real-data tests read ../shared/data/real and skip when it is absent.
set(vision_libs aibo_fw_vision aibo_vision_host)
aibo_test(test_vision_cube SOURCES test_colour_cube.cpp test_cube_io.cpp LIBS ${vision_libs})
aibo_test(test_vision_lab SOURCES test_lab_colour.cpp LIBS ${vision_libs})
aibo_test(test_vision_training SOURCES test_cube_training.cpp LIBS ${vision_libs})
aibo_test(test_vision_tmap SOURCES test_tmap_io.cpp LIBS ${vision_libs})
aibo_test(test_vision_segmentation SOURCES test_segmentation.cpp LIBS ${vision_libs})
aibo_test(test_vision_runs_regions SOURCES test_run_length.cpp test_regions.cpp
          LIBS ${vision_libs})
aibo_test(test_vision_geometry SOURCES test_vision_math.cpp test_camera_geometry.cpp
          LIBS ${vision_libs})
aibo_test(test_vision_objects SOURCES test_objects.cpp LIBS ${vision_libs})
aibo_test(test_vision_lines SOURCES test_lines.cpp LIBS ${vision_libs})
if(NOT CMAKE_CROSSCOMPILING)
  find_package(Eigen3 REQUIRED NO_MODULE)
  target_link_libraries(test_vision_lines PRIVATE Eigen3::Eigen)
endif()
aibo_test(test_vision_frame SOURCES test_vision_frame.cpp LIBS ${vision_libs})
aibo_test(test_vision_cube_store SOURCES test_cube_store.cpp LIBS ${vision_libs} aibo_hal_sim)
if(TARGET aibo_openr_shim)  # the ERS-7 memory-stick backend over the shim's simulated stick
  target_link_libraries(test_vision_cube_store PRIVATE aibo_hal_ers7 aibo_openr_shim)
  target_compile_definitions(test_vision_cube_store PRIVATE AIBO_CUBE_STORE_HAVE_MS=1)
endif()
