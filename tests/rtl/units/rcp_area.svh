// rcp_area_*: rs_recip as rs_setup_planes has it, 1 / area2 (rtl_recip_test): DEN_W AREA_BITS,
// RECIP_BITS AREA_RECIP_BITS, its table size the default; a 16-bit tag as its user bits. Behind
// its clock gate.
`ifdef RS_BENCH_PORTS
  , `RS_SINK(rcp_area)
  , input  logic [AREA_BITS-1:0]       rcp_area_den_i
  , input  logic [15:0]                rcp_area_tag_i  // user bits
  , `RS_SOURCE(rcp_area)
  , output logic [AREA_RECIP_BITS-1:0] rcp_area_recip_o
  , output logic [rs_recip_pkg::recip_shift_bits(AREA_BITS, AREA_RECIP_BITS)-1:0] rcp_area_shift_o
  , output logic [15:0]                rcp_area_tag_o
  , output logic                       rcp_area_busy_o, rcp_area_active_o
`else
  logic rcp_area_clk;
  rs_clock_gate u_rcp_area_cg (.clk_i, .rst_ni, .en_i(rcp_area_active_o), .clk_o(rcp_area_clk));

  rs_recip #(
    .DEN_W     (AREA_BITS),
    .RECIP_BITS(AREA_RECIP_BITS),
    .user_t    (logic [15:0])
  ) u_rcp_area (
    .clk_i(rcp_area_clk), .rst_ni,
    .valid_i(rcp_area_valid_i), .ready_o(rcp_area_ready_o),
    .den_i  (rcp_area_den_i), .user_i(rcp_area_tag_i),
    .valid_o(rcp_area_valid_o), .ready_i(rcp_area_ready_i),
    .recip_o(rcp_area_recip_o), .shift_o(rcp_area_shift_o), .user_o(rcp_area_tag_o),
    .busy_o (rcp_area_busy_o), .active_o(rcp_area_active_o)
  );
  `RS_CHECK_IN(rcp_area, ({rcp_area_den_i, rcp_area_tag_i}));
  `RS_CHECK_OUT(rcp_area, ({rcp_area_recip_o, rcp_area_shift_o, rcp_area_tag_o}),
                rcp_area_active_o);
`endif
