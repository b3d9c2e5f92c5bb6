# The budget report tool (aibo_budget.cpp; docs/budget.md), a host program built with the host
# C++ compiler in every build, the ERS-7 cross build included. Needs libpng (tools/install-deps).
# Target: aibo_budget_tool. Global property AIBO_BUDGET_TOOL: path of the executable.
find_program(AIBO_HOST_CXX NAMES c++ g++ clang++ NO_CMAKE_FIND_ROOT_PATH)
find_path(AIBO_HOST_PNG_INCLUDE png.h PATHS /usr/include /usr/local/include
          NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH)
if(NOT AIBO_HOST_CXX OR NOT AIBO_HOST_PNG_INCLUDE)
  message(STATUS "budget tool: no host C++ compiler or no libpng headers, not built")
  return()
endif()

set(tool ${CMAKE_CURRENT_BINARY_DIR}/aibo_budget)
add_custom_command(OUTPUT ${tool}
  COMMAND ${AIBO_HOST_CXX} -std=c++17 -O2 -Wall -Wextra -Werror -I${AIBO_HOST_PNG_INCLUDE}
          -o ${tool} ${CMAKE_CURRENT_SOURCE_DIR}/aibo_budget.cpp -lpng
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/aibo_budget.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cost_model.h
          ${CMAKE_CURRENT_SOURCE_DIR}/stage_rules.h
  COMMENT "Host build of the budget report tool"
  VERBATIM)
add_custom_target(aibo_budget_tool ALL DEPENDS ${tool})
set_property(GLOBAL PROPERTY AIBO_BUDGET_TOOL ${tool})
