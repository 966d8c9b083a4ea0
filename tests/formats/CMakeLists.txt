# The formats generator: refuses what it does not understand; the C++ side packs
# exactly as the SystemVerilog side lays out.
rs_add_gtest(formats_tests ATTRS SOURCES formats_test.cpp LIBS rs_formats)
target_compile_definitions(formats_tests PRIVATE
  RS_FORMATS_GEN="$<TARGET_FILE:rs_formats_gen>"
  RS_FORMATS_DEF="${CMAKE_SOURCE_DIR}/rtl/rs_formats.def"
  RS_PKG_SV="${RS_PKG_SV}"
  RS_ATTRS="${RASTERSIM_ATTRS}")
add_dependencies(formats_tests rs_formats_gen)

# Tagged unions: union_test.def through the generator, its C++ used by
# formats_union_tests, its SystemVerilog linted with a module that calls
# every accessor.
set(RS_UNION_DIR ${CMAKE_CURRENT_BINARY_DIR}/union)
add_custom_command(
  OUTPUT ${RS_UNION_DIR}/rs_pkg.sv ${RS_UNION_DIR}/union_test_formats.hpp
  COMMAND ${CMAKE_COMMAND} -E make_directory ${RS_UNION_DIR}
  COMMAND rs_formats_gen ${CMAKE_CURRENT_SOURCE_DIR}/union_test.def ${RS_UNION_DIR}/rs_pkg.sv
    ${RS_UNION_DIR}/union_test_formats.hpp
  DEPENDS rs_formats_gen ${CMAKE_CURRENT_SOURCE_DIR}/union_test.def
  COMMENT "rs_formats_gen union_test.def")
add_custom_target(rs_union_formats DEPENDS ${RS_UNION_DIR}/rs_pkg.sv ${RS_UNION_DIR}/union_test_formats.hpp)
rs_add_gtest(formats_union_tests SOURCES union_test.cpp)
target_include_directories(formats_union_tests PRIVATE ${RS_UNION_DIR})
add_dependencies(formats_union_tests rs_union_formats)

find_program(RS_VERILATOR_LINT verilator HINTS ${VERILATOR_ROOT}/bin $ENV{VERILATOR_ROOT}/bin)
if(RS_VERILATOR_LINT)
  add_test(NAME formats.union_sv_lint
    COMMAND ${RS_VERILATOR_LINT} --lint-only -Wall ${RS_UNION_DIR}/rs_pkg.sv
      ${CMAKE_CURRENT_SOURCE_DIR}/union_lint_top.sv --top-module union_lint_top)
endif()

# Stream taps: taps_test.def's tap lines through the generator; the monitor
# it writes, bound into a stand-in rs_core (taps_core.sv), reports every beat
# and counts the clocks (formats_taps_tests). Generated at configure time, as
# rs_pkg.sv is (rtl/CMakeLists.txt), because verilate() reads its sources then.
set(RS_TAPS_DIR ${CMAKE_CURRENT_BINARY_DIR}/taps)
file(MAKE_DIRECTORY ${RS_TAPS_DIR})
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/taps_test.def)
execute_process(
  COMMAND ${CMAKE_BINARY_DIR}/gen/rs_formats_gen --taps ${RS_TAPS_DIR}/rs_core_taps.sv --busy ${RS_TAPS_DIR}/rs_core_busy.sv
    --stalls ${RS_TAPS_DIR}/rs_core_stalls.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/taps_test.def ${RS_TAPS_DIR}/rs_pkg.sv ${RS_TAPS_DIR}/taps_test_formats.hpp
  RESULT_VARIABLE taps_gen_result ERROR_VARIABLE taps_gen_err)
if(NOT taps_gen_result EQUAL 0)
  message(FATAL_ERROR "rs_formats_gen taps_test.def: ${taps_gen_err}")
endif()
rs_add_gtest(formats_taps_tests SOURCES taps_test.cpp)
target_include_directories(formats_taps_tests PRIVATE ${RS_TAPS_DIR})
target_compile_options(formats_taps_tests PRIVATE -Wno-unused-parameter)
verilate(formats_taps_tests
  SOURCES ${RS_TAPS_DIR}/rs_pkg.sv ${CMAKE_SOURCE_DIR}/rtl/rs_stream_check.sv ${CMAKE_CURRENT_SOURCE_DIR}/taps_core.sv
    ${RS_TAPS_DIR}/rs_core_busy.sv ${RS_TAPS_DIR}/rs_core_stalls.sv ${RS_TAPS_DIR}/rs_core_taps.sv
  TOP_MODULE rs_core
  PREFIX Vtaps_core
  VERILATOR_ARGS -O3 --x-assign fast --x-initial fast -Wno-fatal --assert)
