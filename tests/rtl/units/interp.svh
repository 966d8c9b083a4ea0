// interp_*: rs_interp (rtl_interp_test) with its union streams (span_beat_t in, interp_beat_t
// out); no fault injected (fault_flip_i low).
`ifdef RS_BENCH_PORTS
  , `RS_SINK(interp),   input  span_beat_t   interp_span_i
  , `RS_SOURCE(interp), output interp_beat_t interp_frag_o
  , output logic interp_busy_o
`else
  rs_interp u_interp (
    .clk_i, .rst_ni,
    .valid_i(interp_valid_i), .ready_o(interp_ready_o), .beat_i(interp_span_i),
    .valid_o(interp_valid_o), .ready_i(interp_ready_i), .beat_o(interp_frag_o),
    .busy_o (interp_busy_o), .fault_flip_i(1'b0)
  );
  `RS_CHECK_IN(interp, interp_span_i);
  `RS_CHECK_OUT(interp, interp_frag_o, 1'b1);
`endif
