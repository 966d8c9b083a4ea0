// A stand-in rs_core for the taps test: one register stage between two
// streams, whose output waits on ready_i. The generated rs_core_taps binds
// to it by the signal names of the tap list (first_valid, first_ready,
// first_beat, second_*, stage_busy), the link's (inner_*) and idle_o; its
// idle_o is the generated rs_core_busy's, as rs_core's, and its streams go
// through the generated stall injectors (rs_core_stalls) to their consumers.
module rs_core
  import rs_pkg::*;
(
  input  logic  clk_i,
  input  logic  rst_ni,
  input  logic  valid_i,
  output logic  ready_o,
  input  item_t item_i,
  input  logic [NUM_TAPS-1:0] tap_stall_i,
  output logic  valid_o,
  input  logic  ready_i,
  output item_t item_o,
  output logic  idle_o
);
  logic  first_valid, first_ready, second_valid, second_ready, stage_busy;
  // The consumers' sides, through the generated stall injectors (as in rs_core).
  logic  first_valid_c, first_ready_c, second_valid_c, second_ready_c;
  rs_core_stalls u_stalls (.*);
  item_t first_beat, second_beat;

  assign first_valid = valid_i;
  assign first_beat  = item_i;
  assign ready_o     = first_ready;

  logic  full_q;
  item_t held_q;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) begin
      full_q <= 1'b0;
      held_q <= '0;
    end else begin
      if (second_valid && second_ready) full_q <= 1'b0;
      if (first_valid_c && first_ready_c) begin
        full_q <= 1'b1;
        held_q <= '{tag: first_beat.tag, value: first_beat.value + 1};
      end
    end
  end
  assign first_ready_c  = !full_q || second_ready;
  assign second_valid   = full_q;
  assign second_beat    = held_q;
  assign second_ready_c = ready_i;
  assign stage_busy     = full_q;
  assign valid_o        = second_valid_c;
  assign item_o       = second_beat;
  // Idle: nothing offered on a tap or the link, the stage not busy (the
  // generated rs_core_busy, connected by name as rs_core does).
  logic  pipeline_busy;
  rs_core_busy u_busy (.*);
  assign idle_o       = !pipeline_busy;

  // The link: the stage's input seen again (checked, not reported).
  logic  inner_valid, inner_ready;
  item_t inner_beat;
  assign inner_valid = first_valid;
  assign inner_ready = first_ready;
  assign inner_beat  = first_beat;
endmodule
