// rs_stream_check: protocol assertions on one valid/ready stream.
//
// Watches a stream (it drives nothing) and checks the contract every unit
// keeps: a beat moves in a clock where valid and ready are both high, and a
// valid, once raised, holds with its data unchanged until the beat is taken.
//
//   * Hold: after a clock with valid high and ready low, valid is high in the
//     next clock with the same data.
//   * Known: valid and ready are never X or Z, nor is data while valid.
//
// Nothing is checked while rst_ni is low; the first clock after reset has no
// beat waiting. Cost, for simulation speed: the waiting beat is copied once,
// in the first clock it waits, and compared only in the clocks after one it
// waited in; a stream whose beats flow costs a one-bit register.
//
// src_en_i: high in a clock in which a register the beat is made of may be
// written at the next edge. For a beat whose registers all sit behind one
// clock gate (rs_clock_gate) it is that gate's enable: in a clock with the
// gate closed no flop of the beat gets an edge, so the beat after that edge
// is the beat before it, already compared, and the compare is left out. Tie
// it to 1 for a beat from registers of the core clock or from a port. The
// check stays exact for everything the design does; a register written from
// outside the design (a harness forcing a flop behind a closed gate) goes
// unseen. Before, the waiting beats (up to 3000 bits, on six to eight
// streams of a front end whose triangles wait behind the span generator)
// were compared in every clock: a fifth of the sphere's simulated time.
module rs_stream_check #(
  parameter type data_t = logic
) (
  input logic  clk_i,
  input logic  rst_ni,
  input logic  valid_i,
  input logic  ready_i,
  input data_t data_i,
  input logic  src_en_i   // the beat's registers may change at the next edge
);

  logic  wait_q;  // last clock: a beat offered and not taken
  data_t data_q;  // that beat, copied in the first clock it waited

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) wait_q <= 1'b0;
    else         wait_q <= valid_i && !ready_i;
  end

  logic src_q;  // the beat's registers were clocked at the last edge
  always_ff @(posedge clk_i) src_q <= src_en_i;

  // While it waits the beat equals the copy (or the check below fails), so one copy suffices.
  always_ff @(posedge clk_i) begin
    if (valid_i && !ready_i && !wait_q) data_q <= data_i;
  end

  // Hold. Clocked immediate assertions: they read the values before the
  // edge, as a concurrent assertion samples them, and compare data only
  // after a clock in which a beat waited and its registers were clocked.
  // Concurrent ones (`assert property`, with `|=>` and $stable or on the
  // copy above) work in Verilator 5.006, but it copies every signal they
  // read, the whole beat included, in every evaluation: the core simulated
  // at about two thirds of its speed, and the copy of the 1334-bit
  // setup_tri_t came out as C++ that does not compile (a loop over an
  // undeclared __Vilp) unless --reloop-limit is raised.
  always @(posedge clk_i) begin
    if (rst_ni && wait_q) begin
      assert (valid_i)
        else $error(
          "valid fell before its beat was taken (a beat waiting for ready must stay offered)");
      if (src_q) begin
        assert (data_i == data_q)
          else $error("data changed while its beat waited for ready: was %h, now %h",
                      data_q, data_i);
      end
    end
  end

  // Known. Verilator simulates two states: there is no X or Z, $isunknown is
  // always false and these fold away to nothing. They are meaningful in a
  // four-state simulator, where an X on valid or ready is a bug in the
  // handshake and an X in an offered beat a bug in the datapath.
  assert property (@(posedge clk_i) disable iff (!rst_ni) !$isunknown(valid_i))
    else $error("valid is unknown (X or Z)");
  assert property (@(posedge clk_i) disable iff (!rst_ni) !$isunknown(ready_i))
    else $error("ready is unknown (X or Z)");
  assert property (@(posedge clk_i) disable iff (!rst_ni) !valid_i || !$isunknown(data_i))
    else $error("data is unknown (X or Z) in an offered beat");

endmodule
