# The shared formats: rs_formats.def -> rs_pkg.sv (RTL) and rs_formats.hpp (model).
#
# Generated at configure time, because verilate() reads the RTL then; CMake
# configures again whenever the .def files or the generator change.
#
# RASTERSIM_ATTRS picks the attribute table's rows: rtl/attrs/<name>.def,
# included by rs_formats.def as attrs/${ATTRS}.def.
set(RASTERSIM_ATTRS default CACHE STRING "attribute set: the rows of the attribute table, rtl/attrs/<name>.def")
file(GLOB rs_attr_files RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/attrs ${CMAKE_CURRENT_SOURCE_DIR}/attrs/*.def)
string(REPLACE ".def" "" rs_attr_sets "${rs_attr_files}")
set_property(CACHE RASTERSIM_ATTRS PROPERTY STRINGS ${rs_attr_sets})
set(RS_ATTRS_DEF ${CMAKE_CURRENT_SOURCE_DIR}/attrs/${RASTERSIM_ATTRS}.def)
if(NOT EXISTS ${RS_ATTRS_DEF})
  message(FATAL_ERROR "RASTERSIM_ATTRS=${RASTERSIM_ATTRS}: there is no rtl/attrs/${RASTERSIM_ATTRS}.def "
                      "(attribute sets: ${rs_attr_sets})")
endif()
message(STATUS "rastersim attribute set: ${RASTERSIM_ATTRS} (rtl/attrs/${RASTERSIM_ATTRS}.def)")
set(RS_GEN_DIR ${CMAKE_BINARY_DIR}/gen)
set(RS_FORMATS_DEF ${CMAKE_CURRENT_SOURCE_DIR}/rs_formats.def)
set(RS_FORMATS_GEN_SRC ${CMAKE_SOURCE_DIR}/tools/rs_formats_gen.cpp)
set(RS_PKG_SV ${RS_GEN_DIR}/rs_pkg.sv CACHE INTERNAL "generated RTL package")
set(RS_FORMATS_HPP ${RS_GEN_DIR}/rs_formats.hpp)
file(MAKE_DIRECTORY ${RS_GEN_DIR})
# The lookup tables' rows, included by rs_formats.def as tables/NAME.def.
file(GLOB rs_table_files ${CMAKE_CURRENT_SOURCE_DIR}/tables/*.def)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${RS_FORMATS_DEF} ${RS_ATTRS_DEF}
  ${rs_table_files} ${RS_FORMATS_GEN_SRC})

execute_process(
  COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -O1 -o ${RS_GEN_DIR}/rs_formats_gen ${RS_FORMATS_GEN_SRC}
  RESULT_VARIABLE gen_build_result ERROR_VARIABLE gen_build_err)
if(NOT gen_build_result EQUAL 0)
  message(FATAL_ERROR "building rs_formats_gen failed:\n${gen_build_err}")
endif()
execute_process(
  COMMAND ${RS_GEN_DIR}/rs_formats_gen -DATTRS=${RASTERSIM_ATTRS} --taps ${RS_GEN_DIR}/rs_core_taps.sv
    --busy ${RS_GEN_DIR}/rs_core_busy.sv --stalls ${RS_GEN_DIR}/rs_core_stalls.sv ${RS_FORMATS_DEF}
    ${RS_PKG_SV} ${RS_FORMATS_HPP}
  RESULT_VARIABLE gen_result ERROR_VARIABLE gen_err)
if(NOT gen_result EQUAL 0)
  message(FATAL_ERROR "${gen_err}")
endif()

add_library(rs_formats INTERFACE)
target_include_directories(rs_formats INTERFACE ${RS_GEN_DIR})

# The generator as a target too, for its own tests (it must refuse what it does not understand).
add_executable(rs_formats_gen ${RS_FORMATS_GEN_SRC})

# RTL sources, shared by every verilated model and the lint test: every rtl/*.sv,
# packages first (a package must be read before the files that import it; the
# modules' order does not matter). rs_pkg.sv is imported by the other packages.
# A new unit's file joins by being there (CONFIGURE_DEPENDS: a new file
# configures again).
file(GLOB rs_rtl_pkgs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_pkg.sv)
file(GLOB rs_rtl_all CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.sv)
set(rs_rtl_units ${rs_rtl_all})
list(REMOVE_ITEM rs_rtl_units ${rs_rtl_pkgs})
list(SORT rs_rtl_pkgs)
list(SORT rs_rtl_units)
set(RS_RTL_SOURCES
  ${RS_PKG_SV}
  ${rs_rtl_pkgs}
  ${rs_rtl_units}
  ${RS_GEN_DIR}/rs_core_busy.sv  # rs_core_busy, generated from the tap lines: rs_core's busy term
  ${RS_GEN_DIR}/rs_core_stalls.sv  # rs_core_stalls, generated from the tap lines: the stall injectors
  ${RS_GEN_DIR}/rs_core_taps.sv  # rs_core_taps, generated from the tap lines, bound into rs_core
  CACHE INTERNAL "RTL sources")
set(RS_LINT_WAIVERS ${CMAKE_CURRENT_SOURCE_DIR}/lint_waivers.vlt CACHE INTERNAL "lint waivers")

# rs_formats_value(NAME VAR): VAR = the generated constant NAME, for build scripts
# (the tests' parameters read their widths here, not restated).
function(rs_formats_value name var)
  file(STRINGS ${RS_PKG_SV} line REGEX "^  localparam int ${name} = -?[0-9]+;")
  if(NOT line)
    message(FATAL_ERROR "rs_formats_value: no constant ${name} in ${RS_PKG_SV}")
  endif()
  # (the line's ';' makes it a CMake list: match the number alone)
  string(REGEX MATCH "localparam int ${name} = (-?[0-9]+)" m "${line}")
  set(${var} ${CMAKE_MATCH_1} PARENT_SCOPE)
endfunction()
