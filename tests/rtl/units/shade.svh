// shade_*: rs_shade (rtl_shade_test), a 32-bit tag as its user bits.
`ifdef RS_BENCH_PORTS
  , input  shade_state_t shade_state_i
  , `RS_SINK(shade),   input  shade_vec_t shade_n_i, shade_l_i, shade_v_i
  , input  rgba8_t shade_base_i, input logic [31:0] shade_tag_i  // user bits
  , `RS_SOURCE(shade), output rgba8_t shade_color_o, output logic [31:0] shade_tag_o
  , output logic shade_busy_o
`else
  rs_shade #(
    .user_t(logic [31:0])
  ) u_shade (
    .clk_i, .rst_ni, .state_i(shade_state_i),
    .valid_i(shade_valid_i), .ready_o(shade_ready_o),
    .n_i    (shade_n_i), .l_i(shade_l_i), .v_i(shade_v_i), .base_i(shade_base_i),
    .user_i (shade_tag_i),
    .valid_o(shade_valid_o), .ready_i(shade_ready_i),
    .color_o(shade_color_o), .user_o(shade_tag_o), .busy_o(shade_busy_o)
  );
  `RS_CHECK_IN(shade, ({shade_n_i, shade_l_i, shade_v_i, shade_base_i, shade_tag_i}));
  `RS_CHECK_OUT(shade, ({shade_color_o, shade_tag_o}), 1'b1);
`endif
