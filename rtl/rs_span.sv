// rs_span: span generation, one scanline of the bounding box per clock.
//
// Each edge walker (edge_t) holds the bound that its edge puts on x at the
// current row as a floor quotient q and remainder r of U(y) / |A|; moving to
// the next row adds the precomputed step (dq, dr) and carries when r wraps:
// exact integer arithmetic, so shared edges agree pixel for pixel
// (watertight) and the top-left rule set up by rs_setup holds on every row.
// A row whose three bounds leave pixels [x0, x1] inside the box becomes a
// span with the attribute values at x0: P(y) + a (x0 - box x0), where P(y),
// the plane value at the box's left column, steps by b per row; all modulo
// 2^ATTR_BITS, which is exact because values inside the triangle fit. Empty rows
// still take their clock. The next triangle is loaded in the clock the last
// row of the current one is walked (ready_o then follows ready_i), so a
// triangle costs its rows and nothing more: one clock for a triangle of one row.
// Draws: a state token is taken only when no triangle is held after this
// clock (as a triangle is, in the clock of the last row), leaves in the next
// clock (or when ready_i lets it), and sets the rows of the triangles behind
// it: a row the draw disables (attr_en bit 0) is not stepped, and leaves with
// start and gradient 0.
module rs_span
  import rs_pkg::*;
  import rs_draw_pkg::*;
(
  input  logic        clk_i,
  input  logic        rst_ni,
  input  logic        valid_i,
  output logic        ready_o,
  input  setup_beat_t beat_i,
  output logic        valid_o,
  input  logic        ready_i,
  output span_beat_t  beat_o,
  output logic       row_o,   // a row of the bounding box was walked this clock
  output logic       busy_o
);

  typedef logic signed [EDGE_BITS:0]  bound_t;
  typedef logic signed [ATTR_BITS-1:0] attr_t;

  logic                   active_q, active_d;
  setup_tri_t             tri_q;             // edges and planes advance in place, row by row
  logic [FB_DIM_BITS-1:0] y_q;
  logic                   tok_q;             // a token waits to leave
  draw_state_t            state_q;           // the last token's state: the draw of tri_q
  setup_tri_t             tri_i;
  logic                   in_prim;
  assign tri_i   = setup_tri_t'(beat_i.body[$bits(setup_tri_t)-1:0]);
  assign in_prim = beat_i.kind == BeatPrim;

  // ---------------------------------------------------------------------------
  // This row's span
  // ---------------------------------------------------------------------------
  bound_t lo, hi;
  logic   row_ok, last_row, emit;
  logic [FB_DIM_BITS-1:0] lo_off;  // x0 of the span relative to the box
  span_t  span;
  always_comb begin
    lo     = bound_t'(tri_q.x0);
    hi     = bound_t'(tri_q.x1);
    row_ok = 1'b1;
    for (int e = 0; e < 3; e++) begin
      unique case (tri_q.edges[e].kind)
        EdgeLo:  if (-bound_t'(tri_q.edges[e].q) > lo) lo = -bound_t'(tri_q.edges[e].q);
        EdgeHi:  if (bound_t'(tri_q.edges[e].q) < hi) hi = bound_t'(tri_q.edges[e].q);
        EdgeRow: if (tri_q.edges[e].q < 0) row_ok = 1'b0;
        default: row_ok = 1'b0;
      endcase
    end
    emit     = active_q && row_ok && lo <= hi;
    lo_off   = FB_DIM_BITS'(lo) - tri_q.x0;
    last_row = y_q == tri_q.y1;

    span.tri_id = tri_q.tri_id;
    span.y      = y_q;
    span.x0     = FB_DIM_BITS'(lo);
    span.x1     = FB_DIM_BITS'(hi);
    for (int k = 0; k < NUM_ATTRS; k++) begin
      span.start[k] = '0;
      span.grad[k]  = '0;
      if (state_q.attr_en[k]) begin
        // Modulo 2^ATTR_BITS: exact, since the value at a pixel of the span fits.
        span.start[k] = tri_q.plane[k].c + tri_q.plane[k].a * attr_t'(lo_off);
        span.grad[k]  = tri_q.plane[k].a;
      end
    end
  end

  // ---------------------------------------------------------------------------
  // Row stepping and triangle loading
  // ---------------------------------------------------------------------------
  // Next row's walkers: remainder sum and its carry into the quotient.
  logic [EDGE_COEF_BITS:0] r_sum [3];
  logic                    carry [3];
  always_comb begin
    for (int e = 0; e < 3; e++) begin
      r_sum[e] = {1'b0, tri_q.edges[e].r} + {1'b0, tri_q.edges[e].dr};
      carry[e] = tri_q.edges[e].kind != EdgeRow && r_sum[e] >= {1'b0, tri_q.edges[e].div};
    end
  end

  logic advance, free;
  assign advance = active_q && (!emit || ready_i);
  // The triangle register is free for the next beat: empty, or its last row walked this clock;
  // not while a token waits to leave.
  assign free    = (!active_q || (advance && last_row)) && !tok_q;
  assign ready_o = free;

  always_comb begin
    active_d = active_q;
    if (free) active_d = valid_i && in_prim;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      active_q <= 1'b0;
      tok_q    <= 1'b0;
      state_q  <= DRAW_STATE_RESET;
    end else begin
      active_q <= active_d;
      if (ready_o && valid_i && !in_prim) begin
        tok_q   <= 1'b1;
        state_q <= draw_state_t'(beat_i.body[$bits(draw_state_t)-1:0]);
      end else if (tok_q && ready_i) begin
        tok_q <= 1'b0;
      end
    end
  end

  // The triangle when taken; its walkers and plane values a row on when advancing.
  // (The advancing branch, which reads tri_q, comes first: see rs_divider.)
  always_ff @(posedge clk_i) begin
    if (active_q && !free) begin
      if (advance) begin
        // The next row in full, then one assignment (parts of tri_q written
        // one by one and read between would each need a shadow copy).
        automatic setup_tri_t n = tri_q;
        for (int e = 0; e < 3; e++) begin
          n.edges[e].q = tri_q.edges[e].q + EDGE_BITS'(tri_q.edges[e].dq) + EDGE_BITS'(carry[e]);
          n.edges[e].r = EDGE_COEF_BITS'(carry[e] ? r_sum[e] - {1'b0, tri_q.edges[e].div} : r_sum[e]);
        end
        for (int k = 0; k < NUM_ATTRS; k++) begin
          if (state_q.attr_en[k]) n.plane[k].c = tri_q.plane[k].c + tri_q.plane[k].b;
        end
        tri_q <= n;
        y_q   <= y_q + 1'b1;
      end
    end else if (free && valid_i && in_prim) begin
      tri_q <= tri_i;
      y_q   <= tri_i.y0;
    end
  end

  // The first row is read from tri_i when the triangle is taken; the register keeps it unread.
  // A lint sink, not traced: with neither reader nor trace the simulator drops it.
  /* verilator tracing_off */
  logic unused_y0;
  assign unused_y0 = ^tri_q.y0;
  /* verilator tracing_on */

  assign row_o   = advance;
  assign valid_o = emit || tok_q;
  // (if, not ?:, so that the simulator builds only the beat it sends; see rs_formats.def)
  always_comb begin
    beat_o.kind = tok_q ? BeatState : BeatPrim;
    if (tok_q) beat_o.body = $bits(beat_o.body)'(state_q);
    else       beat_o.body = $bits(beat_o.body)'(span);
  end
  assign busy_o  = active_q || tok_q;

endmodule
