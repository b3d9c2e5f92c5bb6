# Firmware gate (run with cmake -P). Fails, naming the symbol or instruction and the object file,
# when a firmware archive
#  1. references an external symbol that is neither on the allow-list nor defined by one of the
#     firmware archives given (this catches operator new/delete, malloc, __cxa_* exception and
#     guard symbols, printf and friends, and the soft-float helpers such as __adddf3), or
#  2. contains any MIPS floating-point instruction (an FPU register $fN or $fccN, or an FPU
#     control/branch instruction): proof that no float or double arithmetic survived into the
#     code, whatever the source looked like.
#
# Inputs: -DNM=<target nm> -DOBJDUMP=<target objdump> -DALLOW=<allow-list file>
#         -DFILES=<archive|archive|...>
cmake_minimum_required(VERSION 3.25)
string(REPLACE "|" ";" FILES "${FILES}")
foreach(var NM OBJDUMP ALLOW FILES)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "firmware gate: ${var} not given")
  endif()
endforeach()

file(STRINGS "${ALLOW}" allow_lines)
set(allowed "")
foreach(line IN LISTS allow_lines)
  string(REGEX REPLACE "#.*$" "" line "${line}")
  string(STRIP "${line}" line)
  if(NOT line STREQUAL "")
    list(APPEND allowed "${line}")
  endif()
endforeach()

# Symbols defined by the firmware archives themselves.
set(defined "")
foreach(f IN LISTS FILES)
  execute_process(COMMAND ${NM} -A -P --defined-only "${f}"
                  OUTPUT_VARIABLE out RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "firmware gate: ${NM} failed on ${f}: ${err}")
  endif()
  string(REPLACE "\n" ";" lines "${out}")
  foreach(l IN LISTS lines)
    # POSIX format with -A: "archive[object]: symbol type value size"
    if(l MATCHES "^[^ ]+: ([^ ]+) [A-Za-z]")
      list(APPEND defined "${CMAKE_MATCH_1}")
    endif()
  endforeach()
endforeach()

set(problems "")
foreach(f IN LISTS FILES)
  execute_process(COMMAND ${NM} -A -P -u "${f}" OUTPUT_VARIABLE raw RESULT_VARIABLE rc)
  execute_process(COMMAND ${NM} -A -P -u -C "${f}" OUTPUT_VARIABLE pretty)
  string(REPLACE "\n" ";" raw_lines "${raw}")
  string(REPLACE "\n" ";" pretty_lines "${pretty}")
  list(LENGTH raw_lines n)
  list(LENGTH pretty_lines n_pretty)
  math(EXPR last "${n} - 1")
  if(n GREATER 0)
    foreach(i RANGE 0 ${last})
      list(GET raw_lines ${i} l)
      if(NOT l MATCHES "^([^ ]+): ([^ ]+) [Uw]")
        continue()
      endif()
      set(where "${CMAKE_MATCH_1}")
      set(sym "${CMAKE_MATCH_2}")
      if(sym IN_LIST allowed OR sym IN_LIST defined)
        continue()
      endif()
      set(shown "${sym}")
      if(n EQUAL n_pretty)
        list(GET pretty_lines ${i} p)
        if(p MATCHES "^[^ ]+: (.+) [Uw] *$" AND NOT CMAKE_MATCH_1 STREQUAL sym)
          set(shown "${sym} (${CMAKE_MATCH_1})")
        endif()
      endif()
      list(APPEND problems "forbidden external symbol ${shown} referenced by ${where}")
    endforeach()
  endif()

  execute_process(
    COMMAND ${OBJDUMP} -d --no-show-raw-insn "${f}"
    COMMAND grep -E "(\\.o:[[:space:]]+file format|^[0-9a-f]+ <|\\$f[0-9c]|[[:space:]](c[tf]c1|bc1[tf]l?)[[:space:]])"
    OUTPUT_VARIABLE dis RESULT_VARIABLE rc)
  string(REPLACE "\n" ";" dis_lines "${dis}")
  set(object "?")
  set(func "?")
  set(reported "")
  foreach(l IN LISTS dis_lines)
    if(l MATCHES "^([^ ]+\\.o):[ \t]+file format")
      set(object "${CMAKE_MATCH_1}")
    elseif(l MATCHES "^[0-9a-f]+ <(.+)>:$")
      set(func "${CMAKE_MATCH_1}")
    elseif(NOT l STREQUAL "")
      if(NOT "${object}:${func}" IN_LIST reported)
        list(APPEND reported "${object}:${func}")
        string(STRIP "${l}" insn)
        string(REPLACE "\t" " " insn "${insn}")
        list(APPEND problems
             "floating-point instruction in ${f}(${object}) function ${func}: ${insn}")
      endif()
    endif()
  endforeach()
endforeach()

if(problems)
  list(LENGTH problems count)
  set(msg "firmware gate: ${count} problem(s)")
  foreach(p IN LISTS problems)
    string(APPEND msg "\n  ${p}")
  endforeach()
  message(FATAL_ERROR "${msg}\nSee docs/ARCHITECTURE.md (Firmware gates).")
endif()
list(LENGTH FILES nfiles)
message(STATUS "firmware gate: ${nfiles} archive(s) clean")
