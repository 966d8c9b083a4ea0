// rs_op_stage: the control of an operand stage, the register stage in front of a
// sequential or pipelined consumer (a divider bank, a reciprocal, a fork into two).
//
// It holds the stage's valid bit and tells the unit when a new operand set may be
// taken: take_o, when one is offered and the stage is empty or its set moves into
// the consumer at the same edge, so the stage and its consumer move a set a clock
// with no bubble. ready_o depends combinationally on ready_i (it is not a spill
// register): the handshake of rs_stream_reg, without its data register.
//
// The operand registers stay in the unit, written in the enable branch of its
// always_ff when take_o, with the products that form them computed there
// (docs/units.md, RTL conventions): a data port here would need the operands
// formed in front of it, logic a simulator evaluates in every clock, and would
// gather registers that a unit keeps apart (rs_setup_planes has one per
// attribute row, in the row's generate block).
//
// active_o: the stage changes at the next edge (it takes a set or empties), the
// stage's part of its unit's active_o (the enable of the unit's clock gate).
module rs_op_stage (
  input  logic clk_i,
  input  logic rst_ni,
  input  logic valid_i,   // an operand set offered; holds until taken
  output logic ready_o,   // taken when valid_i && ready_o
  output logic take_o,    // valid_i && ready_o: load the operand registers at the next edge
  output logic valid_o,   // the stage holds a set, offered to the consumer
  input  logic ready_i,   // the consumer takes it at the next edge
  output logic active_o   // the stage takes a set or empties at the next edge
);

  logic valid_q, valid_d;

  assign ready_o = !valid_q || ready_i;
  assign take_o  = valid_i && ready_o;
  assign valid_d = ready_o ? valid_i : valid_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) valid_q <= 1'b0;
    else         valid_q <= valid_d;
  end

  assign valid_o  = valid_q;
  assign active_o = ready_o && (valid_i || valid_q);

endmodule
