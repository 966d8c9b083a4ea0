# Builds the package from rtl/rs_formats.def with a given attribute set (a file
# of table rows, as rtl/attrs/*.def) and runs `verilator --lint-only` on one
# unit with it, as lint and as the models are built (lint_expect.cmake): the
# unit must refuse the table at elaboration with EXPECT (its own message).
#   cmake -DVERILATOR=... -DGEN=rs_formats_gen -DFORMATS_DEF=rtl/rs_formats.def -DROWS=bad.def
#         -DWORK=dir -DSOURCES=a.sv|b.sv -DTOP=x -DEXPECT=... -P table_check.cmake
# SOURCES are the waivers and the unit with what it instantiates; the package
# comes first, from WORK.
include(${CMAKE_CURRENT_LIST_DIR}/lint_expect.cmake)
string(REPLACE "|" ";" sources "${SOURCES}")
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/attrs)
file(COPY ${FORMATS_DEF} DESTINATION ${WORK})
get_filename_component(def_dir ${FORMATS_DEF} DIRECTORY)
file(COPY ${def_dir}/tables DESTINATION ${WORK})  # the lookup tables' rows it includes
get_filename_component(rows_name ${ROWS} NAME_WE)
file(COPY ${ROWS} DESTINATION ${WORK}/attrs)
execute_process(
  COMMAND ${GEN} -DATTRS=${rows_name} ${WORK}/rs_formats.def ${WORK}/rs_pkg.sv ${WORK}/rs_formats.hpp
  RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the generator refused ${ROWS}:\n${err}")
endif()
rs_lint_expect("${WORK}/rs_pkg.sv;${sources}" "${TOP}" "" "${EXPECT}" "attribute table check")
