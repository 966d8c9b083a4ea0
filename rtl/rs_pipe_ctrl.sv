// rs_pipe_ctrl: the stage control of a pipeline of STAGES registers with a
// valid/ready stream at each end, one beat a clock, no bubble kept.
//
// Stage s loads a beat at the next edge
// (load_o[s], the enable of the stage's data registers) when one is offered
// to it (valid_i for stage 0, the stage before holding one for the others)
// and it is free to move: empty, or its beat moves on. A beat moves on
// unless every stage from it to the output holds a beat and the output
// waits, so a stall stops only the stages behind the last empty one. The
// free bits are the empty bits smeared towards stage 0 in log2(STAGES) steps
// of a word, not a chain through the stages.
//
// active_o: some stage changes at the next edge (it may move with a beat
// offered to it or in it); with it low the pipeline would be the same after
// the edge (every beat waits on the output, or none is there), so it is the
// enable of a clock gate (rs_clock_gate) in front of the unit. Used by
// rs_recip, rs_qdiv, rs_tex_coord and rs_shade.
module rs_pipe_ctrl #(
  parameter int unsigned STAGES = 2
) (
  input  logic              clk_i,
  input  logic              rst_ni,
  input  logic              valid_i,        // a beat offered to stage 0
  output logic              ready_o,        // ... taken at the next edge
  output logic              valid_o,        // the last stage's beat offered on
  input  logic              ready_i,        // ... taken at the next edge
  output logic [STAGES-1:0] load_o,         // stage s loads a beat at the next edge
  output logic              busy_o,         // some stage holds a beat
  output logic              active_o        // some stage changes at the next edge
);

  if (STAGES < 2) begin : g_bad_stages
    $fatal(1, "rs_pipe_ctrl: STAGES must be at least 2, not %0d", STAGES);
  end

  logic [STAGES-1:0] valid_q, offer, adv;

  assign offer = {valid_q[STAGES-2:0], valid_i};

  always_comb begin
    logic [STAGES-1:0] hole;
    hole = ~valid_q;
    for (int unsigned k = 0; k < $clog2(STAGES); k++) hole = hole | (hole >> (1 << k));
    adv = hole | {STAGES{ready_i}};
  end

  assign load_o = offer & adv;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) valid_q <= '0;
    else         valid_q <= load_o | (valid_q & ~adv);
  end

  assign ready_o  = adv[0];
  assign valid_o  = valid_q[STAGES-1];
  assign busy_o   = |valid_q;
  assign active_o = |((offer | valid_q) & adv);

endmodule
