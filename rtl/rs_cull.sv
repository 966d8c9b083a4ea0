// rs_cull: face and zero-area culling on snapped screen coordinates.
//
// area2 = (X1 - X0)(Y2 - Y0) - (X2 - X0)(Y1 - Y0), exact in AREA_BITS. With Y
// pointing down the screen, a triangle that is counter-clockwise in NDC (a
// front face, as GL_CCW) has area2 < 0. Zero area is always dropped; the
// draw's cull_mode drops back faces (CullBack) or front faces (CullFront).
// Survivors leave with area2 > 0: front faces have v1 and v2 swapped, so
// setup sees one orientation only. A state token passes through in order
// and sets the cull mode of the triangles behind it (latched as it is
// taken: every triangle is judged in the clock it is taken). One register
// stage, one beat per clock. active_o: a register may change at the next
// edge (a beat is taken in or out), the enable of its clock gate in rs_core.
module rs_cull
  import rs_pkg::*;
(
  input  logic         clk_i,
  input  logic         rst_ni,
  input  logic         valid_i,
  output logic         ready_o,
  input  screen_beat_t beat_i,
  output logic         valid_o,
  input  logic         ready_i,
  output cull_beat_t   beat_o,
  output logic         drop_zero_o,  // a zero-area triangle was dropped
  // A face was dropped by the cull mode (back, or front under CullFront).
  output logic         drop_back_o,
  output logic         busy_o,
  output logic         active_o      // a beat is taken in or out at the next edge
);

  typedef logic signed [AREA_BITS-1:0] area_t;

  screen_tri_t tri_i;
  area_t       dx1, dy1, dx2, dy2, area2;
  logic        is_prim, keep, drop_face, reg_ready;
  cull_mode_e  mode_q;
  draw_state_t in_state;
  assign in_state = draw_state_t'(beat_i.body[$bits(draw_state_t)-1:0]);

  assign is_prim = beat_i.kind == BeatPrim;
  assign tri_i   = screen_tri_t'(beat_i.body[$bits(screen_tri_t)-1:0]);

  assign dx1   = area_t'(tri_i.v[1].x) - area_t'(tri_i.v[0].x);
  assign dy1   = area_t'(tri_i.v[1].y) - area_t'(tri_i.v[0].y);
  assign dx2   = area_t'(tri_i.v[2].x) - area_t'(tri_i.v[0].x);
  assign dy2   = area_t'(tri_i.v[2].y) - area_t'(tri_i.v[0].y);
  assign area2 = dx1 * dy2 - dx2 * dy1;

  // area2 > 0: a back face; area2 < 0: a front face.
  assign drop_face   = (area2 > 0 && mode_q == CullBack) || (area2 < 0 && mode_q == CullFront);
  assign keep        = !is_prim || (area2 != 0 && !drop_face);
  assign drop_zero_o = valid_i && ready_o && is_prim && area2 == 0;
  assign drop_back_o = valid_i && ready_o && is_prim && area2 != 0 && drop_face;
  // A dropped triangle is taken at once, even while the register is full.
  assign ready_o     = keep ? reg_ready : 1'b1;

  // The cull mode of the triangles behind a token, from the clock after it is taken.
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni)                               mode_q <= DRAW_STATE_RESET.cull_mode;
    else if (valid_i && ready_o && !is_prim)   mode_q <= in_state.cull_mode;
  end

  // The output register. The beat it takes is formed in its enable branch
  // (the vertices reordered for a front face): a simulator builds it only in
  // the clock a beat is taken, not in every clock one waits (docs/performance.md).
  logic valid_q;
  cull_beat_t beat_q;
  assign reg_ready = !valid_q || ready_i;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni)        valid_q <= 1'b0;
    else if (reg_ready) valid_q <= valid_i && keep;
  end

  always_ff @(posedge clk_i) begin
    if (reg_ready && valid_i && keep) begin
      automatic cull_tri_t culled;
      culled.tri_id = tri_i.tri_id;
      culled.v      = tri_i.v;
      culled.area2  = area2;
      if (area2 < 0) begin
        culled.v[1]  = tri_i.v[2];
        culled.v[2]  = tri_i.v[1];
        culled.area2 = -area2;
      end
      beat_q.kind <= beat_i.kind;
      // (if, not ?:, so that the simulator builds only the beat it sends; see rs_formats.def)
      if (is_prim) beat_q.body <= $bits(beat_q.body)'(culled);
      else         beat_q.body <= $bits(beat_q.body)'(in_state);
    end
  end

  assign valid_o = valid_q;
  assign beat_o  = beat_q;
  assign busy_o = valid_o;
  // mode_q and beat_q load only with a beat taken in; valid_q changes only
  // then or when its beat is taken out.
  assign active_o = valid_i && ready_o || valid_q && ready_i;

  // The token's fields that are other units'. A lint sink, not traced: with
  // neither reader nor trace the simulator drops it.
  /* verilator tracing_off */
  logic unused_state;
  assign unused_state = ^in_state;
  /* verilator tracing_on */

  // Cover points: each outcome of the test, for either winding.
  c_kept_front:    cover property (@(posedge clk_i) disable iff (!rst_ni)
      valid_i && ready_o && is_prim && area2 < 0 && !drop_face);
  c_kept_back:     cover property (@(posedge clk_i) disable iff (!rst_ni)
      valid_i && ready_o && is_prim && area2 > 0 && !drop_face);
  c_dropped_back:  cover property (@(posedge clk_i) disable iff (!rst_ni) drop_back_o && area2 > 0);
  c_dropped_front: cover property (@(posedge clk_i) disable iff (!rst_ni) drop_back_o && area2 < 0);
  c_dropped_zero:  cover property (@(posedge clk_i) disable iff (!rst_ni) drop_zero_o);

endmodule
