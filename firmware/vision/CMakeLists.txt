# Baseline vision pipeline (paper section III): colour cube, training, .tm import, segmentation,
# runs, regions, objects, lines. Firmware rules apply to aibo_fw_vision; see docs/vision.md.
aibo_firmware_library(aibo_fw_vision
  SOURCES
    src/colour_label.cpp
    src/lab_colour.cpp
    src/cube_training.cpp
    src/cube_io.cpp
    src/cube_store.cpp
    src/tmap_io.cpp
    src/frame_view.cpp
    src/run_length.cpp
    src/regions.cpp
    src/vision_math.cpp
    src/camera_geometry.cpp
    src/objects.cpp
    src/lines.cpp
    src/vision_frame.cpp
  DEPENDS aibo_hal aibo_fixed_point aibo_fw_runtime)

# Host-side helpers for tests, benchmarks and tools (not firmware): CSV samples, synthetic labelled
# frames; PNG reading and writing where libpng is available (host builds).
add_library(aibo_vision_host STATIC host/src/vision_host.cpp)
target_include_directories(aibo_vision_host PUBLIC host/include)
target_link_libraries(aibo_vision_host PUBLIC aibo_fw_vision PRIVATE aibo_common_flags)
target_compile_options(aibo_vision_host PRIVATE ${AIBO_WARNINGS})
if(NOT CMAKE_CROSSCOMPILING)
  find_package(PNG)
  if(PNG_FOUND)
    target_sources(aibo_vision_host PRIVATE host/src/vision_png.cpp)
    target_link_libraries(aibo_vision_host PRIVATE PNG::PNG)
    target_compile_definitions(aibo_vision_host PUBLIC AIBO_VISION_HAVE_PNG=1)
  endif()
endif()
# Object recognition and the camera geometry run once or a few times a frame: on a cold frame
# (every budget sequence's first) their cost is their code's size more than their instructions, so
# they are built for size (lab walking's worst frame 3.006 -> 2.988 ms high with session 9's
# lines; docs/budget.md, "Session 9"). The per-pixel loops stay -O2.
set_source_files_properties(src/objects.cpp src/camera_geometry.cpp PROPERTIES COMPILE_OPTIONS -Os)
