# Proof that the firmware rules are enforced: deliberately bad translation units, compiled with the
# firmware flags, must be rejected, each with a message naming what is wrong and where.

# 1. The compile-time rule: `float`/`double` and the C heap are poisoned in firmware sources.
add_test(NAME gate_rejects_float_keyword
  COMMAND ${CMAKE_COMMAND}
    "-DCOMMAND=${CMAKE_CXX_COMPILER};-std=c++17;-fsyntax-only;-include;${PROJECT_SOURCE_DIR}/cmake/firmware_prelude.h;${CMAKE_CURRENT_SOURCE_DIR}/bad_float_keyword.cpp"
    "-DEXPECT=poisoned.*float"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/ExpectFailure.cmake)
add_test(NAME gate_rejects_malloc_call
  COMMAND ${CMAKE_COMMAND}
    "-DCOMMAND=${CMAKE_CXX_COMPILER};-std=c++17;-fsyntax-only;-include;${PROJECT_SOURCE_DIR}/cmake/firmware_prelude.h;${CMAKE_CURRENT_SOURCE_DIR}/bad_malloc_call.cpp"
    "-DEXPECT=poisoned.*malloc"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/ExpectFailure.cmake)

# 2. The link-level rule (MIPS builds): external symbols and FPU instructions in the archives.
if(CMAKE_CROSSCOMPILING)
  set(gate ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DOBJDUMP=${CMAKE_OBJDUMP}
      -DALLOW=${PROJECT_SOURCE_DIR}/cmake/firmware_allowed_symbols.txt)
  foreach(bad heap printf float_literal)
    add_library(gate_bad_${bad} STATIC bad_${bad}.cpp)
    target_link_libraries(gate_bad_${bad} PRIVATE aibo_firmware_flags)
  endforeach()
  set(expect_heap "forbidden external symbol _Zna[jm] \\(operator new\\[\\].*bad_heap\\.cpp\\.o")
  set(expect_printf "forbidden external symbol printf referenced by .*bad_printf\\.cpp\\.o")
  set(expect_float_literal "floating-point instruction in .*bad_float_literal\\.cpp\\.o.* function _Z.*scale")
  foreach(bad heap printf float_literal)
    add_test(NAME gate_rejects_${bad}
      COMMAND ${CMAKE_COMMAND}
        "-DCOMMAND=${gate};-DFILES=$<TARGET_FILE:gate_bad_${bad}>;-P;${PROJECT_SOURCE_DIR}/cmake/FirmwareGate.cmake"
        "-DEXPECT=${expect_${bad}}"
        -P ${CMAKE_CURRENT_SOURCE_DIR}/ExpectFailure.cmake)
  endforeach()
endif()
