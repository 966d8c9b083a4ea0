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
// start and gradient 0. Each span also carries the y gradients (plane b) of
// the rows rs_texture reads (TEX_ROW_U, _V, _Q; 0 where disabled), which
// its level of detail needs (span_t.tex_b).
module rs_span
  import rs_pkg::*;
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

  if (TEX_ROW_U < 0 || TEX_ROW_V < 0 || TEX_ROW_Q < 0) begin : g_no_tex_rows
    $fatal(1, "rs_span: the attribute table has no rows U, V and RHW (TEX_ROW_U, _V, _Q) ",
           "for rs_texture");
  end
  localparam int unsigned TexRow [TEX_PLANES] = '{TEX_ROW_U, TEX_ROW_V, TEX_ROW_Q};

  logic                   active_q, active_d;
  setup_tri_t             tri_q;             // edges and planes advance in place, row by row
  logic [FB_DIM_BITS-1:0] y_q;
  logic                   tok_q;             // a token waits to leave
  logic [NUM_ATTRS-1:0]   attr_en_q;         // the last token's rows: the draw of tri_q
  setup_tri_t             tri_i;
  logic                   in_prim;
  assign tri_i   = setup_tri_t'(beat_i.body[$bits(setup_tri_t)-1:0]);
  assign in_prim = beat_i.kind == BeatPrim;
  draw_state_t            in_state;          // the token offered
  assign in_state = draw_state_t'(beat_i.body[$bits(draw_state_t)-1:0]);

  // ---------------------------------------------------------------------------
  // The current row's span, computed when the row is loaded or stepped to
  // ---------------------------------------------------------------------------
  // Registers, not logic after tri_q: a simulator evaluates them only in the
  // clock a triangle is taken or a row advances, not in every clock a span
  // waits (the same flops and adders, in front of their enable; docs/performance.md).
  logic       emit_q;      // this row has pixels: its span is in beat_q
  logic       last_row_q;  // this row is the triangle's last
  span_beat_t beat_q;      // the span of this row, or the token waiting to leave
  logic       emit, last_row;
  assign emit     = active_q && emit_q;
  assign last_row = last_row_q;

  // ---------------------------------------------------------------------------
  // Row stepping and triangle loading
  // ---------------------------------------------------------------------------
  logic advance, free, step_row, take_tri, take_tok;
  assign advance  = active_q && (!emit || ready_i);
  // The triangle register is free for the next beat: empty, or its last row walked this clock;
  // not while a token waits to leave.
  assign free     = (!active_q || (advance && last_row)) && !tok_q;
  assign ready_o  = free;
  assign step_row = active_q && !free && advance;
  assign take_tri = free && valid_i && in_prim;
  assign take_tok = free && valid_i && !in_prim;

  always_comb begin
    active_d = active_q;
    if (free) active_d = valid_i && in_prim;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      active_q  <= 1'b0;
      tok_q     <= 1'b0;
      attr_en_q <= DRAW_STATE_RESET.attr_en;
    end else begin
      active_q <= active_d;
      if (take_tok) begin
        tok_q     <= 1'b1;
        attr_en_q <= in_state.attr_en;
      end else if (tok_q && ready_i) begin
        tok_q <= 1'b0;
      end
    end
  end

  // The triangle when taken, or its walkers and plane values a row on when
  // advancing; then that row's bounds and span. Each walker holds the bound
  // its edge puts on x at the row; the row's pixels are [lo, hi] within the box.
  always_ff @(posedge clk_i) begin
    if (step_row || take_tri) begin
      // The row in full, then one assignment each (parts of tri_q written one
      // by one and read between would each need a shadow copy).
      automatic setup_tri_t             n;
      automatic logic [FB_DIM_BITS-1:0] ny;
      automatic bound_t                 lo, hi;
      automatic logic                   row_ok;
      automatic logic [FB_DIM_BITS-1:0] lo_off;  // x0 of the span relative to the box
      automatic span_t                  span;
      if (take_tri) begin
        n  = tri_i;
        ny = tri_i.y0;
      end else begin
        n  = tri_q;
        ny = y_q + 1'b1;
        for (int e = 0; e < 3; e++) begin
          // Next row's walker: remainder sum and its carry into the quotient.
          automatic logic [EDGE_COEF_BITS:0] r_sum =
              {1'b0, tri_q.edges[e].r} + {1'b0, tri_q.edges[e].dr};
          automatic logic carry =
              tri_q.edges[e].kind != EdgeRow && r_sum >= {1'b0, tri_q.edges[e].div};
          n.edges[e].q = tri_q.edges[e].q + EDGE_BITS'(tri_q.edges[e].dq) + EDGE_BITS'(carry);
          n.edges[e].r = EDGE_COEF_BITS'(carry ? r_sum - {1'b0, tri_q.edges[e].div} : r_sum);
        end
        for (int k = 0; k < NUM_ATTRS; k++) begin
          if (attr_en_q[k]) n.plane[k].c = tri_q.plane[k].c + tri_q.plane[k].b;
        end
      end
      lo     = bound_t'(n.x0);
      hi     = bound_t'(n.x1);
      row_ok = 1'b1;
      for (int e = 0; e < 3; e++) begin
        unique case (n.edges[e].kind)
          EdgeLo:  if (-bound_t'(n.edges[e].q) > lo) lo = -bound_t'(n.edges[e].q);
          EdgeHi:  if (bound_t'(n.edges[e].q) < hi) hi = bound_t'(n.edges[e].q);
          EdgeRow: if (n.edges[e].q < 0) row_ok = 1'b0;
          default: row_ok = 1'b0;
        endcase
      end
      lo_off      = FB_DIM_BITS'(lo) - n.x0;
      span.tri_id = n.tri_id;
      span.y      = ny;
      span.x0     = FB_DIM_BITS'(lo);
      span.x1     = FB_DIM_BITS'(hi);
      for (int k = 0; k < NUM_ATTRS; k++) begin
        span.start[k] = '0;
        span.grad[k]  = '0;
        if (attr_en_q[k]) begin
          // Modulo 2^ATTR_BITS: exact, since the value at a pixel of the span fits.
          span.start[k] = n.plane[k].c + n.plane[k].a * attr_t'(lo_off);
          span.grad[k]  = n.plane[k].a;
        end
      end
      // The y gradients of rs_texture's planes, for its level of detail (constant over the
      // triangle).
      for (int i = 0; i < TEX_PLANES; i++) begin
        span.tex_b[i] = '0;
        if (attr_en_q[TexRow[i]]) span.tex_b[i] = n.plane[TexRow[i]].b;
      end
      tri_q       <= n;
      y_q         <= ny;
      emit_q      <= row_ok && lo <= hi;
      last_row_q  <= ny == n.y1;
      beat_q.kind <= BeatPrim;
      beat_q.body <= $bits(beat_q.body)'(span);
    end else if (take_tok) begin
      beat_q.kind <= BeatState;
      beat_q.body <= $bits(beat_q.body)'(in_state);
    end
  end

  // The walkers stay exact: each remainder and its step below the divisor (0 <= r < |A|, the
  // carry then at most 1 a row), and the row never past the box's last.
  always_ff @(posedge clk_i) begin
    if (active_q) begin  // reset low
      for (int e = 0; e < 3; e++) begin
        assert (tri_q.edges[e].kind == EdgeRow
                || tri_q.edges[e].r < tri_q.edges[e].div && tri_q.edges[e].dr < tri_q.edges[e].div)
          else $error("rs_span: triangle %0d row %0d: edge %0d's remainder %0d or step %0d %s %0d",
                      tri_q.tri_id, y_q, e, tri_q.edges[e].r, tri_q.edges[e].dr,
                      "is not below its divisor", tri_q.edges[e].div);
      end
      assert (y_q <= tri_q.y1)
        else $error("rs_span: triangle %0d: row %0d is past the box's last row %0d", tri_q.tri_id,
                    y_q, tri_q.y1);
    end
  end

  assign row_o   = advance;
  assign valid_o = emit || tok_q;
  assign beat_o  = beat_q;
  assign busy_o  = active_q || tok_q;

  // Cover points: a row walked with a pixel centre exactly on an edge, for each kind of edge,
  // where the top-left rule decides (rs_setup_edges' bias): on a left edge (EdgeLo, remainder 0:
  // pixel -q, inside), on a right edge (EdgeHi, remainder |A| - 1: pixel q + 1, outside), on a
  // horizontal top edge (EdgeRow rising, q = 0: the row inside) and bottom edge (falling,
  // q = -1: outside); the pixel within the box.
  logic tie_lo, tie_hi, tie_top, tie_bottom;
  always_comb begin
    tie_lo     = 1'b0;
    tie_hi     = 1'b0;
    tie_top    = 1'b0;
    tie_bottom = 1'b0;
    for (int e = 0; e < 3; e++) begin
      automatic bound_t q     = bound_t'(tri_q.edges[e].q);
      automatic bound_t lo    = -q, hi = q + 1'b1;
      automatic logic   in_lo = lo >= bound_t'(tri_q.x0) && lo <= bound_t'(tri_q.x1);
      automatic logic   in_hi = hi >= bound_t'(tri_q.x0) && hi <= bound_t'(tri_q.x1);
      automatic logic   row   = tri_q.edges[e].kind == EdgeRow;
      tie_lo     |= tri_q.edges[e].kind == EdgeLo && tri_q.edges[e].r == '0 && in_lo;
      tie_hi     |= tri_q.edges[e].kind == EdgeHi && in_hi
                    && tri_q.edges[e].r == tri_q.edges[e].div - 1'b1;
      tie_top    |= row && $signed(tri_q.edges[e].dq) > 0 && q == '0;
      tie_bottom |= row && $signed(tri_q.edges[e].dq) < 0 && q == '1;
    end
  end
  c_tie_left:   cover property (@(posedge clk_i) disable iff (!rst_ni) advance && tie_lo);
  c_tie_right:  cover property (@(posedge clk_i) disable iff (!rst_ni) advance && tie_hi);
  c_tie_top:    cover property (@(posedge clk_i) disable iff (!rst_ni) advance && tie_top);
  c_tie_bottom: cover property (@(posedge clk_i) disable iff (!rst_ni) advance && tie_bottom);

endmodule
