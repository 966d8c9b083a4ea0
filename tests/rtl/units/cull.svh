// cull_*: rs_cull (rtl_cull_test) with its union streams (screen_beat_t in, cull_beat_t out),
// behind its clock gate.
`ifdef RS_BENCH_PORTS
  , `RS_SINK(cull),   input  screen_beat_t cull_tri_i
  , `RS_SOURCE(cull), output cull_beat_t   cull_tri_o
  , output logic cull_drop_zero_o, cull_drop_back_o, cull_busy_o
`else
  logic cull_clk, cull_active;
  rs_clock_gate u_cull_cg (.clk_i, .rst_ni, .en_i(cull_active), .clk_o(cull_clk));

  rs_cull u_cull (
    .clk_i(cull_clk), .rst_ni,
    .valid_i(cull_valid_i), .ready_o(cull_ready_o), .beat_i(cull_tri_i),
    .valid_o(cull_valid_o), .ready_i(cull_ready_i), .beat_o(cull_tri_o),
    .drop_zero_o(cull_drop_zero_o), .drop_back_o(cull_drop_back_o), .busy_o(cull_busy_o),
    .active_o(cull_active)
  );
  `RS_CHECK_IN(cull, cull_tri_i);
  `RS_CHECK_OUT(cull, cull_tri_o, cull_active);
`endif
