# Unit, golden and gate tests. Each area is a subfolder with its own CMakeLists.txt using
# aibo_test() (cmake/AiboTesting.cmake); the same binaries run on host, ERS-7 and big-endian MIPS.
include(${PROJECT_SOURCE_DIR}/cmake/AiboTesting.cmake)

add_library(aibo_test_support STATIC support/src/digest.cpp support/src/golden.cpp)
target_include_directories(aibo_test_support PUBLIC support/include)
target_compile_definitions(aibo_test_support PRIVATE AIBO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(aibo_test_support PUBLIC GTest::gtest PRIVATE aibo_common_flags)

add_library(aibo_alloc_guard OBJECT support/src/alloc_guard.cpp)
target_include_directories(aibo_alloc_guard PUBLIC support/include)
target_link_libraries(aibo_alloc_guard PUBLIC GTest::gtest PRIVATE aibo_common_flags)
if(NOT CMAKE_CROSSCOMPILING AND NOT AIBO_SANITIZE)
  # Dynamic glibc on the host: malloc itself can be replaced and forwarded to __libc_malloc.
  target_compile_definitions(aibo_alloc_guard PRIVATE AIBO_ALLOC_GUARD_MALLOC=1)
endif()

file(GLOB areas LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT areas)
foreach(a IN LISTS areas)
  if(NOT a STREQUAL "support" AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${a}/CMakeLists.txt)
    add_subdirectory(${a})
  endif()
endforeach()
