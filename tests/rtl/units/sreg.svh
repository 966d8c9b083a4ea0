// sreg_*: rs_stream_reg (rtl_stream_test), 32-bit beats.
`ifdef RS_BENCH_PORTS
  , `RS_SINK(sreg),   input  logic [31:0] sreg_data_i
  , `RS_SOURCE(sreg), output logic [31:0] sreg_data_o
`else
  rs_stream_reg #(
    .data_t(logic [31:0])
  ) u_sreg (
    .clk_i, .rst_ni,
    .valid_i(sreg_valid_i), .ready_o(sreg_ready_o), .data_i(sreg_data_i),
    .valid_o(sreg_valid_o), .ready_i(sreg_ready_i), .data_o(sreg_data_o)
  );
  `RS_CHECK_IN(sreg, sreg_data_i);
  `RS_CHECK_OUT(sreg, sreg_data_o, 1'b1);
`endif
