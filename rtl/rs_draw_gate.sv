// rs_draw_gate: puts a unit with plain primitive ports on the union streams of a draw.
//
// Between an input stream of in_beat_t (a primitive or a draw's state token,
// rs_pkg's tagged unions) and a unit that takes in_prim_t and gives
// out_prim_t. A primitive goes into the unit; a state token waits at the
// gate until the unit is empty (unit_busy_i low and no output beat pending),
// is then taken into the gate's token register, which updates the draw state
// the unit reads (state_o), and leaves on the output stream, which muxes the
// unit's primitives and the token. While the token is in the gate no
// primitive enters, so the state applies exactly to the primitives behind the
// token and the output keeps the input's order. A token costs the stream the
// unit's drain and one clock.
//
// The gate may be clocked with its unit through one clock gate: active_o
// says its token register is loaded or emptied at the next edge. Then the
// output beat is a function of that clock's registers alone (the unit's
// output and the token), and a simulator evaluates the wide mux only in the
// clocks the unit is clocked in, not in every clock that a beat waits.
module rs_draw_gate
  import rs_pkg::*;
#(
  parameter type in_beat_t  = logic,  // a union of beat_kind_e: in_prim_t or draw_state_t
  parameter type in_prim_t  = logic,
  parameter type out_beat_t = logic,  // a union of beat_kind_e: out_prim_t or draw_state_t
  parameter type out_prim_t = logic
) (
  input  logic        clk_i,
  input  logic        rst_ni,
  // the union stream in
  input  logic        valid_i,
  output logic        ready_o,
  input  in_beat_t    beat_i,
  // the unit's input
  output logic        unit_valid_o,
  input  logic        unit_ready_i,
  output in_prim_t    unit_prim_o,
  // the unit's output
  input  logic        unit_valid_i,
  output logic        unit_ready_o,
  input  out_prim_t   unit_prim_i,
  input  logic        unit_busy_i,   // the unit holds a primitive
  // the union stream out
  output logic        valid_o,
  input  logic        ready_i,
  output out_beat_t   beat_o,
  output draw_state_t state_o,       // the state of the last token through
  output logic        busy_o,        // a token in the gate
  output logic        active_o       // the token register changes at the next edge
);

  logic        tok_valid_q;
  draw_state_t tok_q;
  logic        is_token, take_token;

  assign is_token    = beat_i.kind == BeatState;
  assign take_token  = valid_i && is_token && !tok_valid_q && !unit_busy_i && !unit_valid_i;

  assign unit_valid_o = valid_i && !is_token && !tok_valid_q;
  assign unit_prim_o  = in_prim_t'(beat_i.body[$bits(in_prim_t)-1:0]);
  assign ready_o      = is_token ? take_token : unit_ready_i && !tok_valid_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni)             tok_valid_q <= 1'b0;
    else if (take_token)     tok_valid_q <= 1'b1;
    else if (ready_i)        tok_valid_q <= 1'b0;
  end

  // The token's state, kept as the unit's draw state after it leaves.
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni)         tok_q <= DRAW_STATE_RESET;
    else if (take_token) tok_q <= draw_state_t'(beat_i.body[$bits(draw_state_t)-1:0]);
  end

  // The body above a member is zero; a primitive of the body's width fills
  // it. The unit's primitive is the default and the token, rare, overrides
  // it: a simulator copies the wide primitive once, where a choice between
  // two whole beats costs it a temporary of each in every clock
  // (docs/performance.md).
  localparam int unsigned BodyW = $bits(beat_o.body);
  always_comb begin
    beat_o.kind = tok_valid_q ? BeatState : BeatPrim;
    beat_o.body = BodyW'(unit_prim_i);
    if (tok_valid_q) beat_o.body = BodyW'(tok_q);
  end

  assign valid_o      = tok_valid_q || unit_valid_i;
  assign unit_ready_o = ready_i && !tok_valid_q;
  assign state_o      = tok_q;
  assign busy_o       = tok_valid_q;
  assign active_o     = take_token || tok_valid_q && ready_i;

  // The body above the member's bits is zero by construction; the input's is not read.
  /* verilator tracing_off */
  logic unused_body;
  assign unused_body = ^beat_i.body;
  /* verilator tracing_on */

endmodule
