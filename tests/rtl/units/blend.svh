// blend_*: rs_blend (rtl_blend_test), a 32-bit tag as its user bits.
`ifdef RS_BENCH_PORTS
  , input  blend_state_t blend_state_i
  , `RS_SINK(blend),   input  rgba8_t blend_src_i, blend_dst_i
  , input  logic [31:0] blend_tag_i  // user bits
  , `RS_SOURCE(blend), output rgba8_t blend_color_o, output logic [31:0] blend_tag_o
  , output logic blend_busy_o
`else
  rs_blend #(
    .user_t(logic [31:0])
  ) u_blend (
    .clk_i, .rst_ni, .state_i(blend_state_i),
    .valid_i(blend_valid_i), .ready_o(blend_ready_o),
    .src_i  (blend_src_i), .dst_i(blend_dst_i), .user_i(blend_tag_i),
    .valid_o(blend_valid_o), .ready_i(blend_ready_i),
    .color_o(blend_color_o), .user_o(blend_tag_o), .busy_o(blend_busy_o)
  );
  `RS_CHECK_IN(blend, ({blend_src_i, blend_dst_i, blend_tag_i}));
  `RS_CHECK_OUT(blend, ({blend_color_o, blend_tag_o}), 1'b1);
`endif
