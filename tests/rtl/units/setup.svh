// setup_*: rs_setup (rtl_setup_test), behind its clock gate, every attribute row enabled.
`ifdef RS_BENCH_PORTS
  , input  cfg_t setup_cfg_i
  , `RS_SINK(setup),   input  cull_tri_t  setup_tri_i
  , `RS_SOURCE(setup), output setup_tri_t setup_tri_o
  , output logic setup_drop_o, setup_busy_o
`else
  logic setup_clk, setup_active;
  rs_clock_gate u_setup_cg (.clk_i, .rst_ni, .en_i(setup_active), .clk_o(setup_clk));

  rs_setup u_setup (
    .clk_i(setup_clk), .rst_ni, .cfg_i(setup_cfg_i), .attr_en_i('1),
    .valid_i(setup_valid_i), .ready_o(setup_ready_o), .tri_i(setup_tri_i),
    .valid_o(setup_valid_o), .ready_i(setup_ready_i), .tri_o(setup_tri_o),
    .drop_o (setup_drop_o), .busy_o(setup_busy_o), .active_o(setup_active)
  );
  `RS_CHECK_IN(setup, setup_tri_i);
  `RS_CHECK_OUT(setup, setup_tri_o, setup_active);
`endif
