# Builds the package from rtl/rs_formats.def with NORMAL_BITS set to BITS (the
# .def's line rewritten, every width below it derived again) and runs
# `verilator --lint-only` on rs_shade with it, as lint and as the models are
# built (lint_expect.cmake): clean with EXPECT empty, else refused at
# elaboration with EXPECT (the unit's own message).
#   cmake -DVERILATOR=... -DGEN=rs_formats_gen -DFORMATS_DEF=rtl/rs_formats.def -DATTRS_DIR=rtl/attrs
#         -DBITS=16 -DWORK=dir -DSOURCES=a.sv|b.sv -DEXPECT=... -P normal_bits_check.cmake
include(${CMAKE_CURRENT_LIST_DIR}/lint_expect.cmake)
string(REPLACE "|" ";" sources "${SOURCES}")
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(COPY ${ATTRS_DIR} DESTINATION ${WORK})
get_filename_component(def_dir ${FORMATS_DEF} DIRECTORY)
file(COPY ${def_dir}/tables DESTINATION ${WORK})  # the lookup tables' rows it includes
file(READ ${FORMATS_DEF} def)
string(REGEX REPLACE "\nconst NORMAL_BITS +[0-9]+" "\nconst NORMAL_BITS ${BITS}" changed "${def}")
if(changed STREQUAL def)
  message(FATAL_ERROR "no line 'const NORMAL_BITS <n>' in ${FORMATS_DEF}")
endif()
file(WRITE ${WORK}/rs_formats.def "${changed}")
execute_process(
  COMMAND ${GEN} -DATTRS=default ${WORK}/rs_formats.def ${WORK}/rs_pkg.sv ${WORK}/rs_formats.hpp
  RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the generator refused NORMAL_BITS ${BITS}:\n${err}")
endif()
rs_lint_expect("${WORK}/rs_pkg.sv;${sources}" rs_shade "" "${EXPECT}" "NORMAL_BITS ${BITS} check")
