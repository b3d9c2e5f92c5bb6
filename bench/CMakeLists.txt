# Google Benchmark microbenchmarks (host only). Each area is a subfolder with a CMakeLists.txt
# that calls aibo_bench(); every benchmark binary accepts the usual --benchmark_format=json.
find_package(benchmark REQUIRED)

# aibo_bench(name SOURCES ... [LIBS ...])
function(aibo_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark_main aibo_common_flags)
endfunction()

file(GLOB areas LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT areas)
foreach(a IN LISTS areas)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${a}/CMakeLists.txt)
    add_subdirectory(${a})
  endif()
endforeach()
