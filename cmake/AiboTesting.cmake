# GoogleTest for every target and the helper that declares a test binary.
#
# Host: Debian's prebuilt GoogleTest. Cross targets: built here from /usr/src/googletest with the
# target compiler, so the same test sources run on the ERS-7 and big-endian builds under qemu.
if(CMAKE_CROSSCOMPILING)
  set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
  set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
  add_subdirectory(/usr/src/googletest ${PROJECT_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)
  # GoogleTest 1.12 defines the GTest::gtest and GTest::gtest_main aliases itself.
else()
  find_package(GTest REQUIRED)
endif()

# aibo_test(name SOURCES ... [LIBS ...] [LABELS ...])
# One ctest test per binary (cheap under qemu). Tests link the test-support library, the
# allocation guard and the simulator backend of the fatal-error seam.
function(aibo_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} aibo_test_support aibo_alloc_guard
                        aibo_hal_sim GTest::gtest_main aibo_common_flags)
  target_compile_options(${name} PRIVATE -Wall -Wextra $<$<BOOL:${AIBO_WERROR}>:-Werror>)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS "${AIBO_TARGET};${ARG_LABELS}")
endfunction()
