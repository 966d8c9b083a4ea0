# Builds the package from rtl/rs_formats.def with a given attribute set (a file
# of table rows, as rtl/attrs/*.def) and runs `verilator --lint-only` on one
# unit with it, twice, as param_check.cmake does: the unit must refuse the
# table at elaboration with EXPECT (its own message), both as lint (-Wall) and
# as the models are built (-Wno-fatal -Werror-USERFATAL).
#   cmake -DVERILATOR=... -DGEN=rs_formats_gen -DFORMATS_DEF=rtl/rs_formats.def -DROWS=bad.def
#         -DWORK=dir -DSOURCES=a.sv|b.sv -DTOP=x -DEXPECT=... -P table_check.cmake
# SOURCES are the waivers and the unit with what it instantiates; the package
# comes first, from WORK.
string(REPLACE "|" ";" sources "${SOURCES}")
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/attrs)
file(COPY ${FORMATS_DEF} DESTINATION ${WORK})
get_filename_component(rows_name ${ROWS} NAME_WE)
file(COPY ${ROWS} DESTINATION ${WORK}/attrs)
execute_process(
  COMMAND ${GEN} -DATTRS=${rows_name} ${WORK}/rs_formats.def ${WORK}/rs_pkg.sv ${WORK}/rs_formats.hpp
  RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the generator refused ${ROWS}:\n${err}")
endif()
set(failed FALSE)
foreach(mode lint build)
  if(mode STREQUAL "lint")
    set(flags -Wall)
  else()
    set(flags -Wno-fatal -Werror-USERFATAL)
  endif()
  execute_process(
    COMMAND ${VERILATOR} --lint-only ${flags} ${WORK}/rs_pkg.sv ${sources} --top-module ${TOP}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(STRIP "${out}${err}" messages)
  string(FIND "${messages}" "${EXPECT}" at)
  if(rc EQUAL 0 OR at EQUAL -1)
    message("${mode}: ${TOP} with ${rows_name} should be refused with \"${EXPECT}\" (exit ${rc}):\n${messages}")
    set(failed TRUE)
  else()
    message("${mode}: ${TOP} with ${rows_name}: refused (exit ${rc}): ${EXPECT}")
  endif()
endforeach()
if(failed)
  message(FATAL_ERROR "attribute table check failed")
endif()
