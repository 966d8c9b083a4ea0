# Unit benches: each RTL unit checked bit for bit against its model stage,
# with directed and random vectors and random stalls on its streams.
#
# One verilated model holds every unit (rs_units_top.sv, a prefix per unit),
# so the slow Verilator build happens once for all benches.
add_library(rs_vunits STATIC ${CMAKE_CURRENT_SOURCE_DIR}/bench_common.cpp)
target_include_directories(rs_vunits PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rs_vunits PUBLIC rs_model GTest::gtest)
# -Werror-USERFATAL: a parameter out of its limits (an elaboration-time $fatal in
# rtl/) stops the build, which -Wno-fatal alone would let through as a warning.
verilate(rs_vunits
  SOURCES ${RS_LINT_WAIVERS} ${RS_RTL_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/rs_units_top.sv
  TOP_MODULE rs_units_top
  PREFIX Vrs_units
  VERILATOR_ARGS -O3 --x-assign fast --x-initial fast -Wno-fatal -Werror-USERFATAL --assert)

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
  VERILATOR_ARGS -O3 --x-assign fast --x-initial fast -Wno-fatal -Werror-USERFATAL --assert)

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

# lint.params.*: parameters out of their limits are refused at elaboration,
# each with its module's own message, both by lint and as the models are
# built (see param_check.cmake); the same module with good parameters is clean.
function(rs_param_test name top expect)
  string(REPLACE ";" "|" params "${ARGN}")
  add_test(NAME lint.params.${name}
    COMMAND ${CMAKE_COMMAND}
      -DVERILATOR=${RS_VERILATOR_EXE}
      -DSOURCE=${CMAKE_SOURCE_DIR}/rtl/${top}.sv
      -DTOP=${top}
      "-DPARAMS=${params}"
      "-DEXPECT=${expect}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/param_check.cmake)
  set_tests_properties(lint.params.${name} PROPERTIES TIMEOUT 60)
endfunction()
set(rs_fifo_msg "rs_fifo: DEPTH must be a power of two and at least 2")
rs_param_test(fifo_depth_8       rs_fifo    ""             -GDEPTH=8)
rs_param_test(fifo_depth_2       rs_fifo    ""             -GDEPTH=2)
rs_param_test(fifo_depth_3       rs_fifo    "${rs_fifo_msg}, not 3" -GDEPTH=3)
rs_param_test(fifo_depth_6       rs_fifo    "${rs_fifo_msg}, not 6" -GDEPTH=6)
rs_param_test(fifo_depth_1       rs_fifo    "${rs_fifo_msg}, not 1" -GDEPTH=1)
rs_param_test(divider_setup_attr rs_divider "" -GNUM_W=74 -GDEN_W=48 -GQUO_W=72 -GSTEPS=6)
rs_param_test(divider_full_width rs_divider "" -GNUM_W=64 -GDEN_W=64 -GQUO_W=64 -GSTEPS=4)
rs_param_test(divider_steps_0    rs_divider "rs_divider: STEPS (0), QUO_W (48) and DEN_W (48) must each be at least 1"
  -GSTEPS=0)
rs_param_test(divider_quo_w_0    rs_divider "rs_divider: STEPS (1), QUO_W (0) and DEN_W (48) must each be at least 1" -GQUO_W=0)
rs_param_test(divider_padded_quo rs_divider "rs_divider: QUO_W 62 in steps of 5 pads the quotient to 65 bits, more than NUM_W 64"
  -GNUM_W=64 -GDEN_W=48 -GQUO_W=62 -GSTEPS=5)
rs_param_test(divider_wide_den   rs_divider "rs_divider: DEN_W 48 is wider than NUM_W 40"
  -GNUM_W=40 -GDEN_W=48 -GQUO_W=30)
