# End-to-end test of the budget plugin's software-prefetch model on the ERS-7 build (cmake -P;
# docs/budget.md "Software prefetch"): runs prefetch_workload under qemu with the plugin and
# checks each kernel's counts (its second, warm-code frame) against what the kernel's
# instruction schedule implies, then writes the budget report of the kernels.
# Inputs: -DQEMU=<qemu-user command> -DPLUGIN=<.so> -DNM=<target nm> -DBINARY=<workload>
#         -DTOOL=<aibo_budget> -DRULES=<prefetch.rules> -DOUT=<dir>
cmake_minimum_required(VERSION 3.25)
file(MAKE_DIRECTORY "${OUT}")
execute_process(COMMAND ${NM} -C -S --defined-only -n "${BINARY}" OUTPUT_FILE "${OUT}/nm.txt"
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "prefetch: nm failed")
endif()
execute_process(COMMAND "${TOOL}" stagemap --nm "${OUT}/nm.txt" --rules "${RULES}"
  --out "${OUT}/stage-map.txt" RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "prefetch: stagemap failed")
endif()
string(REPLACE " " ";" qemu_cmd "${QEMU}")
execute_process(COMMAND ${qemu_cmd}
  -plugin "${PLUGIN},map=${OUT}/stage-map.txt,out=${OUT}/counts.txt"
  "${BINARY}" RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "prefetch: the workload failed under qemu (${rc}): ${err}")
endif()

file(STRINGS "${OUT}/counts.txt" lines)
set(ids "")
foreach(l IN LISTS lines)
  if(l MATCHES "^stage ([0-9]+) (.+)$")
    set(name_${CMAKE_MATCH_1} "${CMAKE_MATCH_2}")
  endif()
endforeach()
# The last frame a kernel's stage appears in is its second run.
set(fields insns loads stores l1i l1d l2 wb prefs uncredited fills late stalled)
foreach(l IN LISTS lines)
  if(l MATCHES "^count ([0-9]+) ([0-9]+) (.+)$")
    set(st "${name_${CMAKE_MATCH_2}}")
    string(REPLACE " " ";" vals "${CMAKE_MATCH_3}")
    set(i 0)
    foreach(f IN LISTS fields)
      list(GET vals ${i} v)
      set(${st}_${f} ${v})
      math(EXPR i "${i} + 1")
    endforeach()
  endif()
endforeach()

set(failures 0)
# expect(<kernel> <field> <value> <tolerance>): the harness around the loop (prologue, stack,
# the .balign padding) adds a handful of events; the kernels differ by hundreds to thousands.
function(expect k f want tol)
  set(got "${${k}_${f}}")
  if(got STREQUAL "")
    message(SEND_ERROR "prefetch: no counts for ${k}")
    return()
  endif()
  math(EXPR lo "${want} - ${tol}")
  math(EXPR hi "${want} + ${tol}")
  if(got LESS lo OR got GREATER hi)
    message(SEND_ERROR "prefetch: ${k} ${f} = ${got}, expected ${want} +- ${tol}")
  else()
    message("prefetch: ${k} ${f} = ${got} (expected ${want} +- ${tol})")
  endif()
endfunction()

set(n 1024)         # lines a kernel reads
math(EXPR n1 "${n} - 1")
# Instructions: 100 a line (102 in pf_unanchored) plus the function around the loop and the
# .balign padding before it (at most 127 nops, executed once).
foreach(k pf_none pf_ahead_after pf_ahead_before pf_ahead_neg pf_late)
  expect(${k} loads ${n}*8 8)
endforeach()
expect(pf_none insns ${n}*100 150)
expect(pf_ahead_after insns ${n}*100 150)
expect(pf_unanchored insns ${n}*102 150)
# No pref: every line is a demand miss to memory.
expect(pf_none l1d ${n} 4)
expect(pf_none l2 ${n} 4)
expect(pf_none prefs 0 0)
expect(pf_none fills 0 0)
# Prefetch 4 lines = 400 instructions ahead (>= 188): only the first 4 lines miss; each pref
# fills one line from memory (lines 4..1027), none late, none stalled (one fill per 100
# instructions, two miss slots). Same whether the anchor is before or after the pref, whatever
# the base register and the sign of the offsets.
foreach(k pf_ahead_after pf_ahead_before pf_ahead_neg)
  expect(${k} prefs ${n} 0)
  expect(${k} uncredited 0 0)
  expect(${k} fills ${n} 0)
  expect(${k} late 0 0)
  expect(${k} stalled 0 0)
  expect(${k} l1d 4 4)
  expect(${k} l2 4 4)
endforeach()
# One line = 100 instructions ahead (< 188): every prefetched line but the one past the end is
# demanded too soon and charged as the demand miss it was meant to hide.
expect(pf_late prefs ${n} 0)
expect(pf_late fills ${n} 0)
expect(pf_late late ${n1} 0)
expect(pf_late l1d ${n} 4)
expect(pf_late l2 ${n} 4)
# No anchor: two prefs a line, neither credited, every line a demand miss.
expect(pf_unanchored uncredited ${n}*2 0)
expect(pf_unanchored prefs 0 0)
expect(pf_unanchored fills 0 0)
expect(pf_unanchored l2 ${n} 4)
# Three bands, one line of each per 294-instruction iteration, 4 lines ahead: 768 fills (256 a
# band), the first 4 lines of each band demand misses. Issued together, the third pref of each
# iteration finds both miss slots busy (every iteration: 256 stalls); one before each band's
# loads (97 instructions apart, so a slot is always 188 instructions old), none.
foreach(k pf_bands_burst pf_bands_spread)
  expect(${k} loads 256*24 8)
  expect(${k} prefs 768 0)
  expect(${k} fills 768 0)
  expect(${k} late 0 0)
  expect(${k} l2 12 4)
endforeach()
expect(pf_bands_burst stalled 256 0)
expect(pf_bands_spread stalled 0 0)
# GCC's code for the firmware's pattern (16 rows of 208 pixels, OPEN-R row layout): each band row
# of 208 bytes spans lines 0-6, 6-12, 13-19 of its 1248-byte row, 20 lines a row. Without pref:
# 16 x 20 demand misses. With the next row's three bands prefetched at every pixel: 3 x 208 x 16
# credited prefs (GCC puts them on the band loads' pointer), 20 fills a row for rows 1..16, none
# late (a row = 208 pixels ahead), row 0's 20 lines the only demand misses; at each row start the
# three bands begin new lines together, and the third fill stalls: one a row.
expect(pf_gcc_rows_plain l2 320 4)
expect(pf_gcc_rows_plain prefs 0 0)
expect(pf_gcc_rows_prefetch prefs 9984 0)
expect(pf_gcc_rows_prefetch uncredited 0 0)
expect(pf_gcc_rows_prefetch fills 320 0)
expect(pf_gcc_rows_prefetch late 0 0)
expect(pf_gcc_rows_prefetch stalled 16 0)
expect(pf_gcc_rows_prefetch l2 20 4)
# The same prefetches only at x % 32 == 0: GCC puts the three prefs in a block of their own (no
# load on their base); credited through the base value the loop body's last band load left. 7
# bursts of three a row, each with a new line per band except the last (Y's line 6 is Cr's first):
# 3 x 7 x 16 prefs, the same 320 fills, and the third of each full burst stalls: 6 a row.
expect(pf_gcc_rows_every32 prefs 336 0)
expect(pf_gcc_rows_every32 uncredited 0 0)
expect(pf_gcc_rows_every32 fills 320 0)
expect(pf_gcc_rows_every32 late 0 0)
expect(pf_gcc_rows_every32 stalled 96 0)
expect(pf_gcc_rows_every32 l2 20 4)

execute_process(COMMAND "${TOOL}" report --counts "${OUT}/counts.txt"
  --md "${OUT}/prefetch-report.md"
  --json "${OUT}/prefetch-report.json" --title "Budget plugin: software-prefetch test kernels"
  RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "prefetch: report failed")
endif()
message("prefetch: report in ${OUT}/prefetch-report.md")
