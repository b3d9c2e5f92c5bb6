# The budget plugin for qemu-user (budget_plugin.c, cache_model.h, mips_decode.h; docs/budget.md).
#
# It is a host shared object loaded by qemu-mipsel, so it is built with the host C compiler in
# every build, the ERS-7 cross build included (there the project's C compiler is mipsel GCC).
# Target: aibo_qemu_plugin. Global property AIBO_BUDGET_PLUGIN: path of the .so.
find_program(AIBO_HOST_CC NAMES cc gcc clang NO_CMAKE_FIND_ROOT_PATH)
if(NOT AIBO_HOST_CC)
  message(STATUS "budget plugin: no host C compiler found, not built")
  return()
endif()

set(plugin ${CMAKE_CURRENT_BINARY_DIR}/budget_plugin.so)
add_custom_command(OUTPUT ${plugin}
  COMMAND ${AIBO_HOST_CC} -std=c99 -D_GNU_SOURCE -shared -fPIC -O2 -fvisibility=hidden
          -Wall -Wextra -Werror -o ${plugin} ${CMAKE_CURRENT_SOURCE_DIR}/budget_plugin.c
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/budget_plugin.c ${CMAKE_CURRENT_SOURCE_DIR}/cache_model.h
          ${CMAKE_CURRENT_SOURCE_DIR}/mips_decode.h
  COMMENT "Host build of the qemu budget plugin"
  VERBATIM)
add_custom_target(aibo_qemu_plugin ALL DEPENDS ${plugin})
set_property(GLOBAL PROPERTY AIBO_BUDGET_PLUGIN ${plugin})
