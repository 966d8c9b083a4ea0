# Unit benches: each RTL unit checked bit for bit against its model stage,
# with directed and random vectors and random stalls on its streams.
#
# One verilated model holds every unit (rs_units_top.sv, a prefix per unit),
# so the slow Verilator build happens once for all benches.
add_library(rs_vunits STATIC ${CMAKE_CURRENT_SOURCE_DIR}/bench_common.cpp)
target_include_directories(rs_vunits PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rs_vunits PUBLIC rs_model rs_coverage GTest::gtest)
# -Werror-USERFATAL: a parameter out of its limits (an elaboration-time $fatal in
# rtl/) stops the build, which -Wno-fatal alone would let through as a warning.
verilate(rs_vunits ${RS_VERILATE_COVERAGE}
  SOURCES ${RS_LINT_WAIVERS} ${RS_RTL_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/rs_units_top.sv
  TOP_MODULE rs_units_top
  PREFIX Vrs_units
  VERILATOR_ARGS -O3 --x-assign fast --x-initial fast -Wno-fatal -Werror-USERFATAL --assert)

rs_add_gtest(rtl_divider_test  ATTRS SOURCES divider_test.cpp  LIBS rs_vunits rs_model)
rs_add_gtest(rtl_clipper_test  ATTRS SOURCES clipper_test.cpp  LIBS rs_vunits rs_model)
rs_add_gtest(rtl_viewport_test ATTRS SOURCES viewport_test.cpp LIBS rs_vunits rs_model)
rs_add_gtest(rtl_cull_test     ATTRS SOURCES cull_test.cpp     LIBS rs_vunits rs_model)
rs_add_gtest(rtl_setup_test    ATTRS SOURCES setup_test.cpp    LIBS rs_vunits rs_model)
rs_add_gtest(rtl_span_test     ATTRS SOURCES span_test.cpp     LIBS rs_vunits rs_model)
rs_add_gtest(rtl_interp_test   ATTRS SOURCES interp_test.cpp   LIBS rs_vunits rs_model)
rs_add_gtest(rtl_depth_test    ATTRS SOURCES depth_test.cpp    LIBS rs_vunits rs_model)
rs_add_gtest(rtl_stream_test   ATTRS SOURCES stream_test.cpp   LIBS rs_vunits rs_model)
rs_add_gtest(rtl_write_test    ATTRS SOURCES write_test.cpp    LIBS rs_vunits rs_model)
rs_add_gtest(rtl_recip_test    SOURCES recip_test.cpp    LIBS rs_vunits rs_model)
rs_add_gtest(rtl_tex_coord_test ATTRS SOURCES tex_coord_test.cpp LIBS rs_vunits rs_model)
rs_add_gtest(rtl_tex_sample_test SOURCES tex_sample_test.cpp LIBS rs_vunits rs_model rs_host)
rs_add_gtest(rtl_blend_test    SOURCES blend_test.cpp    LIBS rs_vunits rs_model)
rs_add_gtest(rtl_shade_test    SOURCES shade_test.cpp    LIBS rs_vunits rs_model)

# rtl_assert_test: rs_stream_check fires on each kind of broken handshake and
# passes legal traffic. Its own small model (the checker alone, rs_assert_top.sv).
rs_add_gtest(rtl_assert_test ATTRS SOURCES assert_test.cpp LIBS rs_formats)
verilate(rtl_assert_test
  SOURCES ${RS_LINT_WAIVERS} ${RS_PKG_SV} ${CMAKE_SOURCE_DIR}/rtl/rs_stream_check.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/rs_assert_top.sv
  TOP_MODULE rs_assert_top
  PREFIX Vrs_assert
  VERILATOR_ARGS -O3 --x-assign fast --x-initial fast -Wno-fatal -Werror-USERFATAL --assert)

# rtl_upset_test: the assertions inside the units fire on the state they guard against (an
# upset of one register, written by the bench top between two edges) and stay quiet without it.
# Its own small model (rs_upset_top.sv): the upsets drive the units' registers from a second
# block, which Verilator reports as MULTIDRIVEN (waived for this model) and -Wall lint would too,
# so this top stays out of lint.verilator; it is the only place that writes a unit's insides.
rs_add_gtest(rtl_upset_test ATTRS SOURCES upset_test.cpp LIBS rs_formats)
verilate(rtl_upset_test
  SOURCES ${RS_LINT_WAIVERS} ${RS_RTL_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/rs_upset_top.sv
  TOP_MODULE rs_upset_top
  PREFIX Vrs_upset
  VERILATOR_ARGS -O3 --x-assign fast --x-initial fast -Wno-fatal -Werror-USERFATAL --assert
    -Wno-MULTIDRIVEN)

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
set_tests_properties(lint.verilator PROPERTIES TIMEOUT 120 LABELS attrs)

# lint.line_length: no line of rtl/*.sv or of the bench tops (tests/rtl/*.sv) longer than 100
# columns (docs/units.md, RTL conventions).
file(GLOB rs_rtl_sv CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/rtl/*.sv ${CMAKE_CURRENT_SOURCE_DIR}/*.sv)
string(REPLACE ";" "|" rs_rtl_sv "${rs_rtl_sv}")
add_test(NAME lint.line_length
  COMMAND ${CMAKE_COMMAND} -DMAX=100 "-DFILES=${rs_rtl_sv}" -P ${CMAKE_CURRENT_SOURCE_DIR}/line_length.cmake)
set_tests_properties(lint.line_length PROPERTIES TIMEOUT 30)

# lint.params.*: parameters out of their limits are refused at elaboration,
# each with its module's own message, both by lint and as the models are
# built (see param_check.cmake); the same module with good parameters is clean.
# The widths come from the generated package (rs_formats_value), never restated.
function(rs_param_test name top expect)
  string(REPLACE ";" "|" params "${ARGN}")
  add_test(NAME lint.params.${name}
    COMMAND ${CMAKE_COMMAND}
      -DVERILATOR=${RS_VERILATOR_EXE}
      -DSOURCES=${CMAKE_SOURCE_DIR}/rtl/${top}.sv
      -DTOP=${top}
      "-DPARAMS=${params}"
      "-DEXPECT=${expect}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/param_check.cmake)
  set_tests_properties(lint.params.${name} PROPERTIES TIMEOUT 60 LABELS attrs)
endfunction()
# The same for a unit that imports rs_pkg and instantiates rs_divider, rs_qdiv, rs_qdiv_bank or rs_recip
# (and its own submodules, rtl/rs_setup_*.sv).
set(rs_unit_support "")
foreach(f rs_recip_pkg.sv rs_stream_reg.sv rs_op_stage.sv rs_fifo.sv rs_divider.sv rs_pipe_ctrl.sv rs_recip.sv rs_qdiv.sv rs_qdiv_bank.sv rs_setup_box.sv rs_setup_edges.sv rs_setup_planes.sv
          rs_ram.sv rs_tex_addr.sv rs_tex_mem.sv rs_tex_filter.sv)
  if(EXISTS ${CMAKE_SOURCE_DIR}/rtl/${f})
    list(APPEND rs_unit_support ${CMAKE_SOURCE_DIR}/rtl/${f})
  endif()
endforeach()
string(REPLACE ";" "|" rs_unit_support "${rs_unit_support}")
function(rs_unit_param_test name top expect)
  string(REPLACE ";" "|" params "${ARGN}")
  add_test(NAME lint.params.${name}
    COMMAND ${CMAKE_COMMAND}
      -DVERILATOR=${RS_VERILATOR_EXE}
      "-DSOURCES=${RS_LINT_WAIVERS}|${RS_PKG_SV}|${rs_unit_support}|${CMAKE_SOURCE_DIR}/rtl/${top}.sv"
      -DTOP=${top}
      "-DPARAMS=${params}"
      "-DEXPECT=${expect}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/param_check.cmake)
  set_tests_properties(lint.params.${name} PROPERTIES TIMEOUT 60 LABELS attrs)
endfunction()
foreach(c TEX_BANK_ADDR_BITS SETUP_NUM_BITS AREA_BITS SETUP_ATTR_QUO_BITS SETUP_ATTR_DIV_STEPS SETUP_WIDE_BITS SCREEN_BITS
          SETUP_EDGE_NUM_BITS SETUP_GRAD_NUM_BITS SETUP_GRAD_PROD_BITS SCREEN_DELTA_BITS
          VP_NUM_BITS VP_DEN_BITS VP_QUO_BITS CLIP_DIST_BITS CLIP_DIV_NUM_BITS CLIP_LERP_BITS CLIP_BITS CLIP_T_BITS
          AREA_RECIP_BITS SETUP_EDGE_DEN_BITS SETUP_EDGE_QUO_BITS)
  rs_formats_value(${c} ${c})
endforeach()
set(rs_fifo_msg "rs_fifo: DEPTH must be a power of two and at least 2")
rs_param_test(fifo_depth_8       rs_fifo    ""             -GDEPTH=8)
rs_param_test(fifo_depth_2       rs_fifo    ""             -GDEPTH=2)
rs_param_test(fifo_depth_3       rs_fifo    "${rs_fifo_msg}, not 3" -GDEPTH=3)
rs_param_test(fifo_depth_6       rs_fifo    "${rs_fifo_msg}, not 6" -GDEPTH=6)
rs_param_test(fifo_depth_1       rs_fifo    "${rs_fifo_msg}, not 1" -GDEPTH=1)
rs_param_test(divider_setup_attr rs_divider ""
  -GNUM_W=${SETUP_NUM_BITS} -GDEN_W=${AREA_BITS} -GQUO_W=${SETUP_ATTR_QUO_BITS} -GSTEPS=${SETUP_ATTR_DIV_STEPS})
rs_param_test(divider_full_width rs_divider "" -GNUM_W=64 -GDEN_W=64 -GQUO_W=64 -GSTEPS=4)
rs_param_test(divider_steps_0    rs_divider "rs_divider: STEPS (0), QUO_W (48) and DEN_W (48) must each be at least 1"
  -GSTEPS=0)
rs_param_test(divider_quo_w_0    rs_divider "rs_divider: STEPS (1), QUO_W (0) and DEN_W (48) must each be at least 1" -GQUO_W=0)
rs_param_test(divider_padded_quo rs_divider "rs_divider: QUO_W 62 in steps of 5 pads the quotient to 65 bits, more than NUM_W 64"
  -GNUM_W=64 -GDEN_W=48 -GQUO_W=62 -GSTEPS=5)
rs_param_test(divider_wide_den   rs_divider "rs_divider: DEN_W 48 is wider than NUM_W 40"
  -GNUM_W=40 -GDEN_W=48 -GQUO_W=30)
# The units' widths from rs_formats.def: their own values are clean, one bit less is refused.
math(EXPR n "${SETUP_EDGE_NUM_BITS} - 1")
math(EXPR g "${SETUP_GRAD_NUM_BITS} - 1")
math(EXPR p "${SETUP_GRAD_PROD_BITS} - 1")
math(EXPR edge_need "2 * ${SCREEN_DELTA_BITS} + 3")
rs_unit_param_test(setup_widths    rs_setup "")
rs_unit_param_test(setup_edge_w    rs_setup
  "rs_setup_edges: NUM_W ${n} is not in 2 SCREEN_DELTA_BITS + 3 = ${edge_need} .. EDGE_BITS" -GEDGE_NUM_W=${n})
rs_unit_param_test(setup_grad_w    rs_setup
  "rs_setup_planes: NUM_W ${g} is below ${SETUP_GRAD_NUM_BITS}, the numerator of attribute row" -GGRAD_NUM_W=${g})
rs_unit_param_test(setup_prod_w    rs_setup
  "rs_setup_planes: PROD_W ${p} is below NUM_W + AREA_RECIP_BITS + 1 = ${SETUP_GRAD_PROD_BITS}" -GGRAD_PROD_W=${p})
math(EXPR n "${VP_NUM_BITS} - 1")
math(EXPR d "${CLIP_BITS} - 1")
math(EXPR q "${VP_QUO_BITS} - 2")
rs_unit_param_test(viewport_widths rs_viewport "")
rs_unit_param_test(viewport_num_w  rs_viewport "rs_viewport: NUM_W ${n} is below CLIP_BITS + 2 + max(" -GNUM_W=${n})
rs_unit_param_test(viewport_den_w  rs_viewport "rs_viewport: DEN_W ${d} is below CLIP_BITS ${CLIP_BITS}" -GDEN_W=${d})
rs_unit_param_test(viewport_quo_w  rs_viewport "rs_viewport: QUO_W ${q} is not in" -GQUO_W=${q})
math(EXPR dist "${CLIP_DIST_BITS} - 1")
math(EXPR n "${CLIP_DIV_NUM_BITS} - 1")
math(EXPR l "${CLIP_LERP_BITS} - 1")
math(EXPR num_need "${CLIP_DIST_BITS} + ${CLIP_T_BITS}")
rs_unit_param_test(clipper_widths  rs_clipper "")
rs_unit_param_test(clipper_dist_w  rs_clipper "rs_clipper: DIST_W ${dist} is below CLIP_BITS + clog2(CLIP_GUARD + 1) = ${CLIP_DIST_BITS}"
  -GDIST_W=${dist})
rs_unit_param_test(clipper_num_w   rs_clipper "rs_clipper: NUM_W ${n} is below DIST_W + CLIP_T_BITS = ${num_need}" -GNUM_W=${n})
rs_unit_param_test(clipper_lerp_w  rs_clipper "rs_clipper: LERP_W ${l} is below CLIP_BITS + CLIP_T_BITS + 2 = ${CLIP_LERP_BITS}"
  -GLERP_W=${l})

# rs_tex_sample: its full-size banks elaborate cleanly (the bench top has smaller ones);
# banks wider than the descriptors' words are refused.
math(EXPR tb "${TEX_BANK_ADDR_BITS} + 1")
rs_unit_param_test(tex_sample_full rs_tex_sample "")
rs_unit_param_test(tex_sample_bank_bits rs_tex_sample
  "rs_tex_mem: BANK_ADDR_BITS (${tb}) must be 1 to TEX_BANK_ADDR_BITS (${TEX_BANK_ADDR_BITS})" -GBANK_ADDR_BITS=${tb})

# lint.table.*: an attribute table that a unit cannot take is refused when that
# unit is elaborated, with its own message (table_check.cmake builds the
# package from rs_formats.def with the rows of bad_attrs/NAME.def).
function(rs_table_test name top expect)
  add_test(NAME lint.table.${name}
    COMMAND ${CMAKE_COMMAND}
      -DVERILATOR=${RS_VERILATOR_EXE}
      -DGEN=$<TARGET_FILE:rs_formats_gen>
      -DFORMATS_DEF=${CMAKE_SOURCE_DIR}/rtl/rs_formats.def
      -DROWS=${CMAKE_CURRENT_SOURCE_DIR}/bad_attrs/${name}.def
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/table_check/${name}
      "-DSOURCES=${RS_LINT_WAIVERS}|${CMAKE_SOURCE_DIR}/rtl/rs_tile_pkg.sv|${rs_unit_support}|${CMAKE_SOURCE_DIR}/rtl/${top}.sv"
      -DTOP=${top}
      "-DEXPECT=${expect}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/table_check.cmake)
  set_tests_properties(lint.table.${name} PROPERTIES TIMEOUT 60)
endfunction()
rs_table_test(persp_without_rhw rs_viewport "is InterpPersp, but no row is AttrRhw")
rs_table_test(depth_from_vertex rs_viewport "the viewport computes exactly the AttrDepth and AttrRhw rows")
rs_table_test(colour_10_bits    rs_color_write "rs_color_write: ATTR_R, ATTR_G, ATTR_B, ATTR_A must be AttrColor")
rs_table_test(vtx_frac_too_fine rs_setup "rs_setup: attribute row 6: vtx_frac 20 is above ATTR_FRAC_BITS 16")

# The same for a module that needs more files than its own (a package, a submodule):
# SOURCES is a list of file names in rtl/, in compile order.
function(rs_param_test_files name top sources expect)
  set(files "")
  foreach(f ${sources})
    list(APPEND files ${CMAKE_SOURCE_DIR}/rtl/${f})
  endforeach()
  string(REPLACE ";" "|" files "${files}")
  string(REPLACE ";" "|" params "${ARGN}")
  add_test(NAME lint.params.${name}
    COMMAND ${CMAKE_COMMAND}
      -DVERILATOR=${RS_VERILATOR_EXE}
      "-DSOURCES=${files}"
      -DTOP=${top}
      "-DPARAMS=${params}"
      "-DEXPECT=${expect}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/param_check.cmake)
  set_tests_properties(lint.params.${name} PROPERTIES TIMEOUT 60)
endfunction()
rs_param_test_files(pipe_ctrl_two     rs_pipe_ctrl "rs_pipe_ctrl.sv" "" -GSTAGES=2)
rs_param_test_files(pipe_ctrl_one     rs_pipe_ctrl "rs_pipe_ctrl.sv" "rs_pipe_ctrl: STAGES must be at least 2, not 1"
  -GSTAGES=1)
set(rs_recip_files rs_recip_pkg.sv rs_pipe_ctrl.sv rs_recip.sv)
set(rs_qdiv_files rs_recip_pkg.sv rs_pipe_ctrl.sv rs_recip.sv rs_qdiv.sv)
rs_param_test_files(recip_area        rs_recip "${rs_recip_files}" "" -GDEN_W=${AREA_BITS} -GRECIP_BITS=${AREA_RECIP_BITS})
rs_param_test_files(recip_one_bit_den rs_recip "${rs_recip_files}" "" -GDEN_W=1 -GRECIP_BITS=2 -GTABLE_BITS=2)
rs_param_test_files(recip_widest      rs_recip "${rs_recip_files}" "" -GDEN_W=64 -GRECIP_BITS=64 -GTABLE_BITS=2)
rs_param_test_files(recip_big_table   rs_recip "${rs_recip_files}" "" -GDEN_W=4 -GRECIP_BITS=64 -GTABLE_BITS=12)
rs_param_test_files(recip_den_w_0     rs_recip "${rs_recip_files}" "rs_recip: DEN_W (0) must be 1 to 64" -GDEN_W=0)
rs_param_test_files(recip_den_w_65    rs_recip "${rs_recip_files}" "rs_recip: DEN_W (65) must be 1 to 64" -GDEN_W=65)
rs_param_test_files(recip_bits_1      rs_recip "${rs_recip_files}" "rs_recip: RECIP_BITS (1) must be 2 to 64"
  -GRECIP_BITS=1)
rs_param_test_files(recip_bits_65     rs_recip "${rs_recip_files}" "rs_recip: RECIP_BITS (65) must be 2 to 64"
  -GRECIP_BITS=65)
rs_param_test_files(recip_table_1     rs_recip "${rs_recip_files}" "rs_recip: TABLE_BITS (1) must be 2 to 12"
  -GTABLE_BITS=1)
rs_param_test_files(recip_table_13    rs_recip "${rs_recip_files}" "rs_recip: TABLE_BITS (13) must be 2 to 12"
  -GTABLE_BITS=13)
# rs_qdiv as rs_setup_edges and rs_viewport have it, and as the bench's qd_wide_ (rs_units_top.sv).
set(rs_qdiv_edge -GNUM_W=${SETUP_EDGE_NUM_BITS} -GDEN_W=${SETUP_EDGE_DEN_BITS} -GQUO_W=${SETUP_EDGE_QUO_BITS})
set(rs_qdiv_vp -GNUM_W=${VP_NUM_BITS} -GDEN_W=${VP_DEN_BITS} -GQUO_W=${VP_QUO_BITS})
rs_param_test_files(qdiv_edge         rs_qdiv  "${rs_qdiv_files}"  "" ${rs_qdiv_edge})
rs_param_test_files(qdiv_viewport     rs_qdiv  "${rs_qdiv_files}"  "" ${rs_qdiv_vp})
rs_param_test_files(qdiv_wide         rs_qdiv  "${rs_qdiv_files}"  ""
  -GNUM_W=${SETUP_NUM_BITS} -GDEN_W=${AREA_BITS} -GQUO_W=${SETUP_EDGE_QUO_BITS})
rs_param_test_files(qdiv_widest       rs_qdiv  "${rs_qdiv_files}"  "" -GNUM_W=64 -GDEN_W=64 -GQUO_W=62)
math(EXPR rb "${SETUP_EDGE_QUO_BITS} + 1")
math(EXPR rb_need "${SETUP_EDGE_QUO_BITS} + 2")
rs_param_test_files(qdiv_recip_short  rs_qdiv  "${rs_qdiv_files}"
  "rs_qdiv: RECIP_BITS ${rb} is below QUO_W + 2 = ${rb_need}"
  ${rs_qdiv_edge} -GRECIP_BITS=${rb})
rs_param_test_files(qdiv_quo_w_0      rs_qdiv  "${rs_qdiv_files}"  "rs_qdiv: QUO_W (0) must be at least 1" -GQUO_W=0)
rs_param_test_files(qdiv_shared_den   rs_qdiv  "${rs_qdiv_files}"  "" ${rs_qdiv_vp} -GNUMS=4)
rs_param_test_files(qdiv_nums_0       rs_qdiv  "${rs_qdiv_files}"  "rs_qdiv: NUMS (0) must be at least 1" -GNUMS=0)
rs_param_test_files(qdiv_wide_den     rs_qdiv  "${rs_qdiv_files}"  "rs_qdiv: DEN_W 48 is wider than NUM_W 40"
  -GNUM_W=40 -GDEN_W=48 -GQUO_W=30)
rs_param_test_files(qdiv_wide_quo     rs_qdiv  "${rs_qdiv_files}"  "rs_qdiv: QUO_W 41 is wider than NUM_W 40"
  -GNUM_W=40 -GDEN_W=20 -GQUO_W=41)
rs_param_test_files(qdiv_product      rs_qdiv  "${rs_qdiv_files}"
  "rs_qdiv: NUM_W + RECIP_BITS = 142 exceeds 128 (the model's product of num and r)"
  -GNUM_W=100 -GDEN_W=48 -GQUO_W=40)
rs_param_test_files(qdiv_recip_limit  rs_qdiv  "${rs_qdiv_files}"  "rs_recip: RECIP_BITS (65) must be 2 to 64"
  -GNUM_W=63 -GDEN_W=48 -GQUO_W=63)
set(rs_qdiv_bank_files ${rs_qdiv_files} rs_qdiv_bank.sv)
rs_param_test_files(qdiv_bank_viewport rs_qdiv_bank "${rs_qdiv_bank_files}" ""
  -GN=3 ${rs_qdiv_vp} -GNUMS=4)  # rs_viewport's: a divider per vertex, dividing X, Y, Z and rhw
rs_param_test_files(qdiv_bank_one     rs_qdiv_bank "${rs_qdiv_bank_files}" "" -GN=1 -GNUMS=2)
rs_param_test_files(qdiv_bank_n_0     rs_qdiv_bank "${rs_qdiv_bank_files}" "rs_qdiv_bank: N (0) must be at least 1"
  -GN=0)

# lint.normal_bits.*: rs_shade (its package and parts with it) elaborates cleanly with every
# NORMAL_BITS it takes
# (10 to 16: the package built again from rs_formats.def with that value, every
# width derived from it) and refuses one outside with its own message.
set(rs_shade_files "")
foreach(f rs_pipe_ctrl.sv rs_shade_pkg.sv rs_shade_norm.sv rs_shade_dot.sv rs_shade_pow.sv rs_shade.sv)
  list(APPEND rs_shade_files ${CMAKE_SOURCE_DIR}/rtl/${f})
endforeach()
string(REPLACE ";" "|" rs_shade_files "${rs_shade_files}")
function(rs_normal_bits_test bits expect)
  add_test(NAME lint.normal_bits.${bits}
    COMMAND ${CMAKE_COMMAND}
      -DVERILATOR=${RS_VERILATOR_EXE}
      -DGEN=$<TARGET_FILE:rs_formats_gen>
      -DFORMATS_DEF=${CMAKE_SOURCE_DIR}/rtl/rs_formats.def
      -DATTRS_DIR=${CMAKE_SOURCE_DIR}/rtl/attrs
      -DBITS=${bits}
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/normal_bits_check/${bits}
      "-DSOURCES=${RS_LINT_WAIVERS}|${rs_shade_files}"
      "-DEXPECT=${expect}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/normal_bits_check.cmake)
  set_tests_properties(lint.normal_bits.${bits} PROPERTIES TIMEOUT 60)
endfunction()
foreach(bits 10 12 16)
  rs_normal_bits_test(${bits} "")
endforeach()
rs_normal_bits_test(9  "rs_shade: NORMAL_BITS (9) must be 10 to 16")
rs_normal_bits_test(17 "rs_shade: NORMAL_BITS (17) must be 10 to 16")
