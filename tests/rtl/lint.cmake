# Runs `verilator --lint-only -Wall` on the design (top rs_core) and on the
# unit-bench top (rs_units_top). Fails on a non-zero exit or on any message:
# the waivers in rtl/lint_waivers.vlt are the only exceptions allowed.
#   cmake -DVERILATOR=... -DSOURCES=a|b|c -DBENCH_TOP=... -P lint.cmake
string(REPLACE "|" ";" sources "${SOURCES}")
set(failed FALSE)
foreach(top rs_core rs_units_top)
  set(files ${sources})
  if(top STREQUAL "rs_units_top")
    list(APPEND files ${BENCH_TOP})
  endif()
  execute_process(
    COMMAND ${VERILATOR} --lint-only -Wall ${files} --top-module ${top}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(STRIP "${out}${err}" messages)
  if(NOT rc EQUAL 0 OR NOT messages STREQUAL "")
    message("lint of ${top} FAILED (exit ${rc}):\n${messages}")
    set(failed TRUE)
  else()
    message("lint of ${top}: clean")
  endif()
endforeach()
if(failed)
  message(FATAL_ERROR "verilator --lint-only -Wall reported problems")
endif()
