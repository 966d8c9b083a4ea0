// rs_fifo: a first-in first-out buffer of DEPTH beats on valid/ready streams.
//
// Decouples a producer that works in bursts from a consumer that works at its
// own pace (the span generator emits a span per clock; the interpolator takes
// a span every span-length clocks). Output is read straight from the array.
module rs_fifo #(
  parameter type         data_t = logic,
  parameter int unsigned DEPTH  = 4     // beats; a power of two, at least 2
) (
  input  logic  clk_i,
  input  logic  rst_ni,
  input  logic  valid_i,
  output logic  ready_o,   // low when full
  input  data_t data_i,
  output logic  valid_o,   // high when not empty
  input  logic  ready_i,
  output data_t data_o,
  output logic  empty_o
);

  localparam int unsigned PtrW = $clog2(DEPTH);

  // The pointers wrap at 2^PtrW: with any other depth they would run past the
  // array. A depth of 1 leaves them no bits.
  if (DEPTH < 2 || (DEPTH & (DEPTH - 1)) != 0) begin : g_bad_depth
    $fatal(1, "rs_fifo: DEPTH must be a power of two and at least 2, not %0d", DEPTH);
  end

  data_t          mem_q [DEPTH];
  logic [PtrW-1:0] rd_ptr_q, rd_ptr_d, wr_ptr_q, wr_ptr_d;
  logic [PtrW:0]   count_q, count_d;
  logic            push, pop;

  assign ready_o = count_q != DEPTH[PtrW:0];
  assign valid_o = count_q != '0;
  assign empty_o = count_q == '0;
  assign data_o  = mem_q[rd_ptr_q];
  assign push    = valid_i && ready_o;
  assign pop     = valid_o && ready_i;

  always_comb begin
    rd_ptr_d = rd_ptr_q;
    wr_ptr_d = wr_ptr_q;
    count_d  = count_q;
    if (push) wr_ptr_d = wr_ptr_q + 1'b1;
    if (pop)  rd_ptr_d = rd_ptr_q + 1'b1;
    if (push && !pop) count_d = count_q + 1'b1;
    if (pop && !push) count_d = count_q - 1'b1;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      rd_ptr_q <= '0;
      wr_ptr_q <= '0;
      count_q  <= '0;
    end else begin
      rd_ptr_q <= rd_ptr_d;
      wr_ptr_q <= wr_ptr_d;
      count_q  <= count_d;
    end
  end

  always_ff @(posedge clk_i) begin
    if (push) mem_q[wr_ptr_q] <= data_i;
  end

  // The count and the pointers agree: at most DEPTH beats, the write pointer the count ahead of
  // the read pointer. A push when full (or a pop when empty) would leave them apart: the beat
  // overwritten (or the stale one read) is found here, in the clock after.
  always_ff @(posedge clk_i) begin
    assert (count_q <= DEPTH[PtrW:0] && wr_ptr_q - rd_ptr_q == count_q[PtrW-1:0])
      else $error("rs_fifo: %0d beats counted between read pointer %0d and write pointer %0d",
                  count_q, rd_ptr_q, wr_ptr_q);
  end

  // Cover points: full (the producer held back), and emptied by a pop.
  c_full:    cover property (@(posedge clk_i) disable iff (!rst_ni) valid_i && !ready_o);
  c_drained: cover property (@(posedge clk_i) disable iff (!rst_ni) pop && !push && count_q == 1);

endmodule
