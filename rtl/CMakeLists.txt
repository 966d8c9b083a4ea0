# The shared formats: rs_formats.def -> rs_pkg.sv (RTL) and rs_formats.hpp (model).
#
# Generated at configure time, because verilate() reads the RTL then; CMake
# configures again whenever the .def file or the generator changes.
set(RS_GEN_DIR ${CMAKE_BINARY_DIR}/gen)
set(RS_FORMATS_DEF ${CMAKE_CURRENT_SOURCE_DIR}/rs_formats.def)
set(RS_FORMATS_GEN_SRC ${CMAKE_SOURCE_DIR}/sim/rs_formats_gen.cpp)
set(RS_PKG_SV ${RS_GEN_DIR}/rs_pkg.sv CACHE INTERNAL "generated RTL package")
set(RS_FORMATS_HPP ${RS_GEN_DIR}/rs_formats.hpp)
file(MAKE_DIRECTORY ${RS_GEN_DIR})
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${RS_FORMATS_DEF} ${RS_FORMATS_GEN_SRC})

execute_process(
  COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -O1 -o ${RS_GEN_DIR}/rs_formats_gen ${RS_FORMATS_GEN_SRC}
  RESULT_VARIABLE gen_build_result ERROR_VARIABLE gen_build_err)
if(NOT gen_build_result EQUAL 0)
  message(FATAL_ERROR "building rs_formats_gen failed:\n${gen_build_err}")
endif()
execute_process(
  COMMAND ${RS_GEN_DIR}/rs_formats_gen ${RS_FORMATS_DEF} ${RS_PKG_SV} ${RS_FORMATS_HPP}
  RESULT_VARIABLE gen_result ERROR_VARIABLE gen_err)
if(NOT gen_result EQUAL 0)
  message(FATAL_ERROR "${gen_err}")
endif()

add_library(rs_formats INTERFACE)
target_include_directories(rs_formats INTERFACE ${RS_GEN_DIR})

# The generator as a target too, for its own tests (it must refuse what it does not understand).
add_executable(rs_formats_gen ${RS_FORMATS_GEN_SRC})

# RTL sources in package-first order, shared by every verilated model and the lint test.
set(RS_RTL_SOURCES
  ${RS_PKG_SV}
  ${CMAKE_CURRENT_SOURCE_DIR}/rs_tile_pkg.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rs_recip_pkg.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rs_stream_check.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rs_stream_reg.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rs_fifo.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rs_ram.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rs_ram_bw.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rs_divider.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rs_recip.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rs_qdiv.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rs_clipper.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rs_viewport.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rs_cull.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rs_setup.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rs_span.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rs_interp.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rs_depth.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rs_color_write.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rs_clear.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rs_core.sv
  CACHE INTERNAL "RTL sources")
set(RS_LINT_WAIVERS ${CMAKE_CURRENT_SOURCE_DIR}/lint_waivers.vlt CACHE INTERNAL "lint waivers")
