# Host microbenchmarks of the budget stages (docs/budget.md): the CMVision-style reference kernels
# (bench_budget.cpp) and one benchmark per stage of the firmware pipeline, firmware/vision, on the
# real/synthetic frames (bench_vision_stages.cpp) and on the simulator sequences
# (bench_sim_stages.cpp), in one binary. The kernels and the frame set-up live in tests/budget;
# without the test tree (BUILD_TESTING off) there is nothing to benchmark.
if(NOT TARGET aibo_budget_cmvision_ref OR NOT TARGET aibo_budget_frames OR
   NOT TARGET aibo_budget_vision_setup)
  return()
endif()
find_package(PNG REQUIRED)
# The simulator sequences' benchmarks (bench_sim_stages.cpp) need the sequence helper of
# tests/budget (host_sim's simulator core behind it).
set(sim_sources "")
set(sim_libs "")
if(TARGET aibo_budget_sim_sequence)
  set(sim_sources bench_sim_stages.cpp)
  set(sim_libs aibo_budget_sim_sequence)
endif()
aibo_bench(bench_budget SOURCES bench_budget.cpp bench_vision_stages.cpp ${sim_sources}
           LIBS aibo_budget_cmvision_ref aibo_budget_frames aibo_budget_vision_setup aibo_vision_host
                aibo_fw_vision PNG::PNG ${sim_libs})
target_include_directories(bench_budget PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(bench_budget PRIVATE AIBO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
