// rs_clock_gate: an integrated clock gate (ICG), the cell a unit's clock
// passes through so that the unit is clocked only in the clocks it has work.
//
//   en_i || !rst_ni --> latch (open while clk_i is low) --> en_q --+
//   clk_i ------------------------------------------------------- AND --> clk_o
//
// The enable is sampled while the clock is low and held while it is high, so
// clk_o has no glitch whatever en_i does after the rising edge, and clk_o
// rises with clk_i in every clock whose en_i was high before the edge. The
// flops behind clk_o see the same edge as the flops on clk_i: a beat crosses
// between the two domains as between any two flops of one clock. The clock
// runs while the reset is asserted: a reset that is low from the start has no
// falling edge, so the flops behind clk_o take their reset values in the
// edges during it.
//
// Who integrates it states the rule that makes it safe: in a clock with en_i
// low no flop behind clk_o would have changed (an empty unit with no beat
// offered to it: every valid bit stays 0 and every data register loads only
// with a beat).
//
// Why rs_core gates its units: a gated-off unit costs no power in silicon,
// and in the verilated model a block behind clk_o is not evaluated in a clock
// in which clk_o does not rise (Verilator schedules the logic of each clock
// apart), so a unit a draw does not use costs the simulation nothing.
//
// edges_q counts the rising edges of clk_o since reset: a statistic of the
// simulation (the harness reads it by name, CoreSim::unit_clocks), which
// nothing in the design reads and synthesis drops.
module rs_clock_gate (
  input  logic clk_i,
  input  logic rst_ni,
  input  logic en_i,   // clock the next rising edge
  output logic clk_o
);

  logic en_q;

  // The gate's latch: transparent while the clock is low.
  always_latch begin
    if (!clk_i) en_q = en_i || !rst_ni;
  end

  assign clk_o = clk_i && en_q;

  logic [63:0] edges_q /*verilator public_flat_rd*/;
  always_ff @(posedge clk_o or negedge rst_ni) begin
    if (!rst_ni) edges_q <= '0;
    else         edges_q <= edges_q + 1'b1;
  end

  // Cover points: the gate opening and closing (its enable as sampled at each edge).
  logic en_prev_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) en_prev_q <= 1'b1;
    else         en_prev_q <= en_i;
  end
  c_open:  cover property (@(posedge clk_i) disable iff (!rst_ni) en_i && !en_prev_q);
  c_close: cover property (@(posedge clk_i) disable iff (!rst_ni) !en_i && en_prev_q);

endmodule
