# Optional peer comparison with OpenCV (docs/budget.md): built only when OpenCV is installed
# (Debian: libopencv-dev); the normal build never needs it.
find_package(OpenCV QUIET COMPONENTS core imgproc)
if(NOT OpenCV_FOUND OR NOT TARGET aibo_budget_cmvision_ref OR NOT TARGET aibo_budget_frames OR
   NOT TARGET aibo_budget_vision_setup)
  message(STATUS "bench/peer: OpenCV not found, peer comparison not built")
  return()
endif()
find_package(PNG REQUIRED)
aibo_bench(bench_peer SOURCES bench_peer.cpp
           LIBS aibo_budget_cmvision_ref aibo_budget_frames aibo_budget_vision_setup
                aibo_vision_host aibo_fw_vision PNG::PNG ${OpenCV_LIBS})
target_include_directories(bench_peer PRIVATE ${PROJECT_SOURCE_DIR}/bench/budget
                           ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(bench_peer PRIVATE AIBO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
