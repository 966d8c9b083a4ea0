# Runs `verilator --lint-only -Wall` on the design (top rs_core) and on each
# bench top (a file rs_x_top.sv holding module rs_x_top). Fails on a non-zero
# exit or on any message: the waivers in rtl/lint_waivers.vlt are the only
# exceptions allowed. INCLUDE_DIRS: where `include finds its files (the units of
# rs_units_top.sv and the generated list of them).
#   cmake -DVERILATOR=... -DSOURCES=a|b|c -DBENCH_TOPS=d|e [-DINCLUDE_DIRS=f|g] -P lint.cmake
string(REPLACE "|" ";" sources "${SOURCES}")
string(REPLACE "|" ";" bench_tops "${BENCH_TOPS}")
string(REPLACE "|" ";" include_dirs "${INCLUDE_DIRS}")
set(include_args "")
foreach(dir ${include_dirs})
  list(APPEND include_args -I${dir})
endforeach()
set(failed FALSE)
set(tops rs_core)
foreach(file ${bench_tops})
  get_filename_component(name ${file} NAME_WE)
  list(APPEND tops ${name})
  set(file_${name} ${file})
endforeach()
foreach(top ${tops})
  set(files ${sources})
  if(DEFINED file_${top})
    list(APPEND files ${file_${top}})
  endif()
  execute_process(
    COMMAND ${VERILATOR} --lint-only -Wall ${include_args} ${files} --top-module ${top}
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
