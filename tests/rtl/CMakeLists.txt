# Unit benches: each RTL unit checked bit for bit against its model stage,
# with directed and random vectors and random stalls on its streams.
#
# One verilated model holds every unit (rs_units_top.sv, a prefix per unit),
# so the slow Verilator build happens once for all benches.
add_library(rs_vunits STATIC ${CMAKE_CURRENT_SOURCE_DIR}/bench_common.cpp)
target_include_directories(rs_vunits PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rs_vunits PUBLIC rs_model GTest::gtest)
verilate(rs_vunits
  SOURCES ${RS_LINT_WAIVERS} ${RS_RTL_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/rs_units_top.sv
  TOP_MODULE rs_units_top
  PREFIX Vrs_units
  VERILATOR_ARGS -O3 --x-assign fast --x-initial fast -Wno-fatal --assert)

rs_add_gtest(rtl_divider_test  SOURCES divider_test.cpp  LIBS rs_vunits rs_model)
rs_add_gtest(rtl_clipper_test  SOURCES clipper_test.cpp  LIBS rs_vunits rs_model)
rs_add_gtest(rtl_viewport_test SOURCES viewport_test.cpp LIBS rs_vunits rs_model)
rs_add_gtest(rtl_cull_test     SOURCES cull_test.cpp     LIBS rs_vunits rs_model)
rs_add_gtest(rtl_setup_test    SOURCES setup_test.cpp    LIBS rs_vunits rs_model)
rs_add_gtest(rtl_span_test     SOURCES span_test.cpp     LIBS rs_vunits rs_model)
rs_add_gtest(rtl_interp_test   SOURCES interp_test.cpp   LIBS rs_vunits rs_model)
rs_add_gtest(rtl_depth_test    SOURCES depth_test.cpp    LIBS rs_vunits rs_model)
rs_add_gtest(rtl_stream_test   SOURCES stream_test.cpp   LIBS rs_vunits rs_model)
rs_add_gtest(rtl_write_test    SOURCES write_test.cpp    LIBS rs_vunits rs_model)

# rtl_assert_test: rs_stream_check fires on each kind of broken handshake and
# passes legal traffic. Its own small model (the checker alone, rs_assert_top.sv).
rs_add_gtest(rtl_assert_test SOURCES assert_test.cpp LIBS rs_formats)
# Verilator's own headers do not build cleanly with -Wextra.
target_compile_options(rtl_assert_test PRIVATE -Wno-unused-parameter)
verilate(rtl_assert_test
  SOURCES ${RS_LINT_WAIVERS} ${RS_PKG_SV} ${CMAKE_SOURCE_DIR}/rtl/rs_stream_check.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/rs_assert_top.sv
  TOP_MODULE rs_assert_top
  PREFIX Vrs_assert
  VERILATOR_ARGS -O3 --x-assign fast --x-initial fast -Wno-fatal --assert)

# lint.verilator: the whole design (top rs_core) and the bench tops pass
# `verilator --lint-only -Wall` with the project's waivers and nothing else.
find_program(RS_VERILATOR_EXE verilator HINTS ${VERILATOR_ROOT}/bin $ENV{VERILATOR_ROOT}/bin)
if(NOT RS_VERILATOR_EXE)
  set(RS_VERILATOR_EXE ${VERILATOR_BIN})
endif()
string(REPLACE ";" "|" rs_lint_rtl "${RS_LINT_WAIVERS};${RS_RTL_SOURCES}")
add_test(NAME lint.verilator
  COMMAND ${CMAKE_COMMAND}
    -DVERILATOR=${RS_VERILATOR_EXE}
    -DSOURCES=${rs_lint_rtl}
    "-DBENCH_TOPS=${CMAKE_CURRENT_SOURCE_DIR}/rs_units_top.sv|${CMAKE_CURRENT_SOURCE_DIR}/rs_assert_top.sv"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/lint.cmake)
set_tests_properties(lint.verilator PROPERTIES TIMEOUT 120)
