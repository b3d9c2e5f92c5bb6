# Host microbenchmarks of the budget stages (docs/budget.md). The reference kernels live in
# tests/budget; without the test tree (BUILD_TESTING off) there is nothing to benchmark.
if(NOT TARGET aibo_budget_cmvision_ref OR NOT TARGET aibo_budget_frames)
  return()
endif()
find_package(PNG REQUIRED)
aibo_bench(bench_budget SOURCES bench_budget.cpp
           LIBS aibo_budget_cmvision_ref aibo_budget_frames PNG::PNG)
target_include_directories(bench_budget PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(bench_budget PRIVATE AIBO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
