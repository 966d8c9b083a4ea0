// rs_assert_top: rs_stream_check alone, for the test that its assertions fire.
//
// The test (tests/rtl/assert_test.cpp) drives the stream directly: legal
// traffic, which must pass, and each kind of broken handshake, which must
// fail. The beat is a whole fragment (frag_t, more than 64 bits), as on the
// streams around rs_depth.
module rs_assert_top
  import rs_pkg::*;
(
  input  logic  clk_i,
  input  logic  rst_ni,
  input  logic  valid_i,
  input  logic  ready_i,
  input  frag_t data_i,
  input  logic  src_en_i
);

  rs_stream_check #(
    .data_t(frag_t)
  ) u_check (
    .clk_i, .rst_ni, .valid_i, .ready_i, .data_i, .src_en_i
  );

endmodule
