# Vision benchmarks (host, Google Benchmark) and the cube-options report tool.
aibo_bench(bench_vision SOURCES bench_vision.cpp LIBS aibo_fw_vision aibo_vision_host)
# Measures the colour-cube options (size, accuracy against 128^3) on real and synthetic labelled
# pixels, counts runs/regions on the real frames and writes the docs/img pictures:
#   vision_cube_report [--images <dir>]
add_executable(vision_cube_report vision_cube_report.cpp)
target_link_libraries(vision_cube_report PRIVATE aibo_fw_vision aibo_vision_host aibo_hal_sim
                      aibo_common_flags)
