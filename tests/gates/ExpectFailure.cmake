# Runs COMMAND (a list) and passes only if it fails AND its output matches the regex EXPECT:
# a gate that rejects for the wrong reason does not count.
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(all "${out}${err}")
if(rc EQUAL 0)
  message(FATAL_ERROR "expected a rejection, but the command succeeded:\n${all}")
endif()
string(REPLACE "\n" " " flat "${all}")
if(NOT flat MATCHES "${EXPECT}")
  message(FATAL_ERROR "rejected, but the message does not match '${EXPECT}':\n${all}")
endif()
message(STATUS "rejected as expected:\n${all}")
