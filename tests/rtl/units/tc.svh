// tc_*: rs_tex_coord (rtl_tex_coord_test), a 16-bit tag as its user bits.
`ifdef RS_BENCH_PORTS
  , input  tex_state_t tc_state_i
  , `RS_SINK(tc),   input  tex_frag_t  tc_frag_i, input  logic [15:0] tc_tag_i  // user bits
  , `RS_SOURCE(tc), output tex_coord_t tc_tex_o,  output logic [15:0] tc_tag_o
  , output logic tc_busy_o
`else
  rs_tex_coord #(
    .user_t(logic [15:0])
  ) u_tc (
    .clk_i, .rst_ni, .state_i(tc_state_i),
    .valid_i(tc_valid_i), .ready_o(tc_ready_o), .frag_i(tc_frag_i), .user_i(tc_tag_i),
    .valid_o(tc_valid_o), .ready_i(tc_ready_i), .tex_o(tc_tex_o), .user_o(tc_tag_o),
    .busy_o (tc_busy_o)
  );
  `RS_CHECK_IN(tc, ({tc_frag_i, tc_tag_i}));
  `RS_CHECK_OUT(tc, ({tc_tex_o, tc_tag_o}), 1'b1);
`endif
