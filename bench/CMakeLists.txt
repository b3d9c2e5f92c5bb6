# Google Benchmark microbenchmarks (host). Each area adds a bench_*.cpp here.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
if(bench_sources)
  add_executable(aibo-bench ${bench_sources})
  target_link_libraries(aibo-bench PRIVATE benchmark::benchmark_main aibo_fixed_point
                        aibo_common_flags)
endif()
