// fifo_*: rs_fifo (rtl_stream_test), 32-bit beats, DEPTH 4 as rs_core's span FIFO.
`ifdef RS_BENCH_PORTS
  , `RS_SINK(fifo),   input  logic [31:0] fifo_data_i
  , `RS_SOURCE(fifo), output logic [31:0] fifo_data_o
  , output logic fifo_empty_o
`else
  rs_fifo #(
    .data_t(logic [31:0]),
    .DEPTH (4)
  ) u_fifo (
    .clk_i, .rst_ni,
    .valid_i(fifo_valid_i), .ready_o(fifo_ready_o), .data_i(fifo_data_i),
    .valid_o(fifo_valid_o), .ready_i(fifo_ready_i), .data_o(fifo_data_o),
    .empty_o(fifo_empty_o)
  );
  `RS_CHECK_IN(fifo, fifo_data_i);
  `RS_CHECK_OUT(fifo, fifo_data_o, 1'b1);
`endif
