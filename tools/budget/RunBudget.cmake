# Runs a budget workload under qemu with the budget plugin and writes the budget report
# (cmake -P; docs/budget.md). Steps:
#   MODE=run     nm -> stage map (aibo_budget stagemap), PNG frames -> raw (aibo_budget png2yuv,
#                or synthetic frames when the PNGs are absent), qemu -plugin -> counts, counts
#                per function (funcs.txt) and the workload's per-frame stats,
#                static memory (cmake/SizeReport.cmake), then the report without gates;
#   MODE=gates   the report again with the gates (REPORT_ARGS); fails when a gate fails; with
#                -DREAL_ONLY=ON prints BUDGET-SKIP on synthetic frames instead;
#   MODE=calibrate  the calibration check (CALIBRATE); prints BUDGET-SKIP on synthetic frames.
# Inputs: -DMODE -DOUT=<dir> -DTOOL=<aibo_budget> and for run: -DQEMU=<qemu-user> -DPLUGIN=<.so>
#   -DNM=<target nm> -DBINARY=<workload> -DRULES=<rules> -DPNGS=<a.png|b.png|...> -DTABLE=<tm>
#   -DSYNTHETIC=<frames> -DSIZE=<target size> -DSIZE_FILES=<archives|...>; -DTITLE;
#   -DCOL=<.col file> (passed to the workload as --col with the real table, when given);
#   -DWORKLOAD_ARGS=<arg|arg|...>: the workload makes its own frames (the simulator workload):
#   these arguments replace the frame/table ones, PNGS/TABLE/SYNTHETIC are not used, and the
#   source is "simulator"; with -DRECORD=ON the workload first runs under qemu WITHOUT the plugin
#   with these arguments and `--record <OUT>/recording.bin` (rendering, cube training), then the
#   plugin measures `--replay <OUT>/recording.bin`; the recording is reused while the binary, the
#   arguments and -DRECORD_DEPS=<file|...> (the scenario) hash the same (<OUT>/recording.key);
#   -DSUMS=<label=a+b|...>: extra rows of the per-stage table (every mode);
#   -DREPORT_ARGS=<arg|arg|...> (gates), -DSUFFIX=<name suffix of the gate report files>;
#   -DCALIBRATE=<stages:ms:tolerance %>; -DALLOW_GATE_FAIL=ON: a failing gate is reported (in the
#   Markdown/JSON and on the console) without failing the step (the budget_report target).
cmake_minimum_required(VERSION 3.25)

function(check_run what)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "budget: ${what} failed (${rc})\n${out}\n${err}")
  endif()
endfunction()

file(MAKE_DIRECTORY "${OUT}")
set(counts "${OUT}/counts.txt")
set(stats "${OUT}/stats.txt")
set(funcs "${OUT}/funcs.txt")
set(size_md "${OUT}/static-memory.md")

if(MODE STREQUAL "run")
  execute_process(COMMAND ${NM} -C -S --defined-only -n "${BINARY}"
    OUTPUT_FILE "${OUT}/nm.txt" RESULT_VARIABLE rc ERROR_VARIABLE err)
  check_run("nm")
  execute_process(COMMAND "${TOOL}" stagemap --nm "${OUT}/nm.txt" --rules "${RULES}"
    --out "${OUT}/stage-map.txt" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  check_run("stagemap")
  message("${out}")

  string(REPLACE "|" ";" pngs "${PNGS}")
  if(DEFINED WORKLOAD_ARGS)
    set(pngs "")
  endif()
  set(have_real ON)
  if(NOT pngs OR NOT EXISTS "${TABLE}")
    set(have_real OFF)
  endif()
  foreach(p IN LISTS pngs)
    if(NOT EXISTS "${p}")
      set(have_real OFF)
    endif()
  endforeach()
  string(REPLACE " " ";" qemu_cmd "${QEMU}")
  if(DEFINED WORKLOAD_ARGS)
    string(REPLACE "|" ";" workload_args "${WORKLOAD_ARGS}")
    if(RECORD)
      # The recording is a function of the workload binary (host_sim, the cube training and
      # the pipeline are linked in), its arguments and the files it reads (RECORD_DEPS: the
      # scenario): with the same key the previous recording is reused.
      file(SHA256 "${BINARY}" key)
      string(APPEND key " ${WORKLOAD_ARGS}")
      string(REPLACE "|" ";" record_deps "${RECORD_DEPS}")
      foreach(dep IN LISTS record_deps)
        if(NOT EXISTS "${dep}")
          message(FATAL_ERROR "budget: recording input ${dep} missing")
        endif()
        file(SHA256 "${dep}" h)
        string(APPEND key " ${h}")
      endforeach()
      string(SHA256 key "${key}")
      set(old_key "")
      if(EXISTS "${OUT}/recording.key" AND EXISTS "${OUT}/recording.bin")
        file(READ "${OUT}/recording.key" old_key)
        string(STRIP "${old_key}" old_key)
      endif()
      if(old_key STREQUAL key)
        message("budget: recording up to date, reused (${OUT}/recording.bin, key ${key})")
      else()
        file(REMOVE "${OUT}/recording.key")
        execute_process(COMMAND ${qemu_cmd} "${BINARY}" ${workload_args}
          --record "${OUT}/recording.bin"
          RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
        check_run("recording under qemu")
        message("${out}")
        file(WRITE "${OUT}/recording.key" "${key}\n")
      endif()
      # The replay keeps the workload's arguments: the motion sets the frames' params.walking.
      list(APPEND workload_args --replay "${OUT}/recording.bin")
    endif()
    file(WRITE "${OUT}/source.txt" "simulator\n")
  elseif(have_real)
    execute_process(COMMAND "${TOOL}" png2yuv --out "${OUT}/frames.raw" ${pngs}
      RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    check_run("png2yuv")
    set(workload_args --frames "${OUT}/frames.raw" --table "${TABLE}")
    if(COL)
      if(NOT EXISTS "${COL}")
        message(FATAL_ERROR "budget: class file ${COL} missing beside ${TABLE}")
      endif()
      list(APPEND workload_args --col "${COL}")
    endif()
    file(WRITE "${OUT}/source.txt" "real\n")
  else()
    set(workload_args --synthetic ${SYNTHETIC})
    file(WRITE "${OUT}/source.txt" "synthetic\n")
    message("budget: real frames absent, using ${SYNTHETIC} synthetic frames")
  endif()

  execute_process(COMMAND ${qemu_cmd} -plugin "${PLUGIN},map=${OUT}/stage-map.txt,out=${counts},funcs=${funcs}"
    "${BINARY}" ${workload_args}
    OUTPUT_FILE "${stats}" RESULT_VARIABLE rc ERROR_VARIABLE err)
  set(out "")
  check_run("workload under qemu")

  if(SIZE AND SIZE_FILES)
    execute_process(COMMAND ${CMAKE_COMMAND} -DSIZE=${SIZE} "-DFILES=${SIZE_FILES}"
      -DOUT=${size_md} -DTARGET=budget -P ${CMAKE_CURRENT_LIST_DIR}/../../cmake/SizeReport.cmake
      RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
    set(out "")
    check_run("size report")
  endif()
endif()

set(report_args --counts "${counts}" --stats "${stats}" --title "${TITLE}")
if(EXISTS "${size_md}")
  list(APPEND report_args --size "${size_md}")
endif()
if(EXISTS "${funcs}")
  list(APPEND report_args --funcs "${funcs}" --map "${OUT}/stage-map.txt")
endif()
if(SUMS)
  string(REPLACE "|" ";" sums "${SUMS}")
  foreach(sm IN LISTS sums)
    list(APPEND report_args --sum "${sm}")
  endforeach()
endif()
file(READ "${OUT}/source.txt" source)
string(STRIP "${source}" source)

if(MODE STREQUAL "run")
  list(APPEND report_args --md "${OUT}/budget-report.md" --json "${OUT}/budget-report.json")
elseif(MODE STREQUAL "gates")
  # -DREAL_ONLY=ON: a gate about the real frames (a known failure measured on them) says nothing
  # on the synthetic stand-ins, which are far cleaner: skipped there.
  if(REAL_ONLY AND NOT source STREQUAL "real")
    message("BUDGET-SKIP: the real ERS-7 frames (../shared/data/real) are absent")
    return()
  endif()
  string(REPLACE "|" ";" extra "${REPORT_ARGS}")
  list(APPEND report_args --md "${OUT}/budget-gates${SUFFIX}.md"
       --json "${OUT}/budget-gates${SUFFIX}.json" ${extra})
elseif(MODE STREQUAL "calibrate")
  if(NOT source STREQUAL "real")
    message("BUDGET-SKIP: the real ERS-7 frames (../shared/data/real) are absent")
    return()
  endif()
  list(APPEND report_args --md "${OUT}/budget-calibration.md"
       --json "${OUT}/budget-calibration.json" --calibrate "${CALIBRATE}")
else()
  message(FATAL_ERROR "budget: unknown MODE '${MODE}'")
endif()
execute_process(COMMAND "${TOOL}" report ${report_args}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}")
if(ALLOW_GATE_FAIL AND rc EQUAL 1)
  message("budget: a gate failed (reported, not fatal here): see ${OUT}")
  set(rc 0)
endif()
check_run("report (${MODE}, ${source} frames)")
