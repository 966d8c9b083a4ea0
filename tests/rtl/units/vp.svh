// vp_*: rs_viewport (rtl_viewport_test), behind its clock gate; the perspective path only
// (affine_i low: the affine one is the frame tests').
`ifdef RS_BENCH_PORTS
  , input  cfg_t vp_cfg_i
  , `RS_SINK(vp),   input  clip_tri_t   vp_tri_i
  , `RS_SOURCE(vp), output screen_tri_t vp_tri_o
  , output logic vp_drop_o, vp_busy_o
`else
  logic vp_clk, vp_active;
  rs_clock_gate u_vp_cg (.clk_i, .rst_ni, .en_i(vp_active), .clk_o(vp_clk));

  rs_viewport u_viewport (
    .clk_i(vp_clk), .rst_ni, .cfg_i(vp_cfg_i), .affine_i(1'b0),  // the affine path: the frame tests
    .valid_i(vp_valid_i), .ready_o(vp_ready_o), .tri_i(vp_tri_i),
    .valid_o(vp_valid_o), .ready_i(vp_ready_i), .tri_o(vp_tri_o),
    .drop_o (vp_drop_o), .busy_o(vp_busy_o), .active_o(vp_active)
  );
  `RS_CHECK_IN(vp, vp_tri_i);
  `RS_CHECK_OUT(vp, vp_tri_o, vp_active);
`endif
