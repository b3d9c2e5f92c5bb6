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
