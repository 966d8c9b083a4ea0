// span_*: rs_span (rtl_span_test) with its union streams (setup_beat_t in, span_beat_t out).
`ifdef RS_BENCH_PORTS
  , `RS_SINK(span),   input  setup_beat_t span_tri_i
  , `RS_SOURCE(span), output span_beat_t  span_span_o
  , output logic span_row_o, span_busy_o
`else
  rs_span u_span (
    .clk_i, .rst_ni,
    .valid_i(span_valid_i), .ready_o(span_ready_o), .beat_i(span_tri_i),
    .valid_o(span_valid_o), .ready_i(span_ready_i), .beat_o(span_span_o),
    .row_o  (span_row_o), .busy_o(span_busy_o)
  );
  `RS_CHECK_IN(span, span_tri_i);
  `RS_CHECK_OUT(span, span_span_o, 1'b1);
`endif
