// clr_*: rs_clear (rtl_write_test), its flag-word write port brought out (no memories).
`ifdef RS_BENCH_PORTS
  , input  cfg_t clr_cfg_i
  , `RS_SINK(clr)
  , output logic                       clr_wr_en_o
  , output logic [CLEAR_ADDR_BITS-1:0] clr_wr_addr_o
  , output logic [31:0]                clr_color_o
  , output logic [DEPTH_BITS-1:0]      clr_depth_o
  , output logic                       clr_busy_o
`else
  rs_clear u_clear (
    .clk_i, .rst_ni, .cfg_i(clr_cfg_i),
    .valid_i(clr_valid_i), .ready_o(clr_ready_o),
    .wr_en_o(clr_wr_en_o), .wr_addr_o(clr_wr_addr_o), .color_o(clr_color_o),
    .depth_o(clr_depth_o), .busy_o (clr_busy_o)
  );
  `RS_CHECK_IN(clr, 1'b0);  // a request without data
`endif
