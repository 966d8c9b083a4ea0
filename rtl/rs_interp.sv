// rs_interp: the span interpolator, the lecture's Z-interpolation hardware.
//
// An X counter and one register per row of the attribute table; each clock
// that a fragment leaves, the counter steps and every register adds its
// gradient: Z(X + 1, Y) = Z(X, Y) + a. Additions are exact in ATTR_BITS, so
// the only error is the gradient's rounding times the step count. The next
// span is loaded in the clock the last fragment of the current one leaves:
// one fragment per clock, no clock lost between spans.
// Fragments carry each attribute rounded to nearest and clamped to the UNORM
// range of its ATTR_OUT_BITS: (v + 2^(ATTR_FRAC_BITS - 1)) >> ATTR_FRAC_BITS,
// in an element of FRAG_ATTR_BITS (zero above). An InterpPersp row holds a / w
// scaled by w_min (rs_viewport); its divide by the AttrRhw row is the consumer's.
// In a draw that textures (tex_combine != TexOff), each fragment also carries
// rs_texture's planes (interp_frag_t.tex): the rows TEX_ROW_U, _V, _Q rounded
// to TEX_IN_FRAC_BITS more fraction bits, clamp(round(v / 2^(ATTR_FRAC_BITS -
// TEX_IN_FRAC_BITS)), 0, 2^TEX_IN_BITS - 1), their x gradients (the span's
// grad) and y gradients (the span's tex_b); 0 otherwise (and for a row the
// draw disables), and not computed.
// Draws: a state token is loaded as a span is (when the last fragment of the
// span before it leaves, or while empty), leaves as the next beat, and sets
// the rows of the spans behind it: a row the draw disables (attr_en bit 0) is
// neither loaded nor stepped, and leaves as 0.
// Fault injection (fault_flip_i, tied low but in the harness's tests of its
// checks): high in a clock, it flips bit FaultBit of the red row's register
// at that clock's edge, an upset in one flop. The harness raises it in a
// clock in which the interpolator steps, so the rest of the span carries the
// upset. It is one XOR in front of that flop, which a tie to 0 removes in
// synthesis; nothing else reads it.
module rs_interp
  import rs_pkg::*;
(
  input  logic       clk_i,
  input  logic       rst_ni,
  input  logic       valid_i,
  output logic       ready_o,
  input  span_beat_t beat_i,
  output logic       valid_o,
  input  logic       ready_i,
  output interp_beat_t beat_o,
  output logic       busy_o,
  input  logic       fault_flip_i
);

  typedef logic signed [ATTR_BITS-1:0] attr_t;

  localparam int unsigned FaultBit = ATTR_FRAC_BITS + 6;  // 64 output LSBs: UNORM8 red 64 steps off

  if (TEX_ROW_U < 0 || TEX_ROW_V < 0 || TEX_ROW_Q < 0) begin : g_no_tex_rows
    $fatal(1, "rs_interp: the attribute table has no rows U, V and RHW (TEX_ROW_U, _V, _Q) ",
           "for rs_texture");
  end

  // A rounded value plus its rounding half fits ATTR_BITS + 1 bits; the clamp bound 2^bits - 1 too.
  for (genvar k = 0; k < NUM_ATTRS; k++) begin : g_check_attr
    if (ATTR_OUT_BITS[k] > FRAG_ATTR_BITS || ATTR_OUT_BITS[k] + ATTR_FRAC_BITS >= ATTR_BITS)
    begin : g_bad_out_bits
      $fatal(1, "rs_interp: attribute row %0d: out_bits %0d is above FRAG_ATTR_BITS %0d or %s", k,
             ATTR_OUT_BITS[k], FRAG_ATTR_BITS, "leaves no room in ATTR_BITS");
    end
  end

  logic                   busy_q, busy_d;
  logic                   tok_q, tok_d;      // the beat held is a token
  draw_state_t            state_q, state_d;  // the last token's state: the draw of the span held
  logic                   in_prim;
  assign in_prim = beat_i.kind == BeatPrim;
  logic [TRI_ID_BITS-1:0] tri_q, tri_d;
  logic [FB_DIM_BITS-1:0] y_q, y_d;
  logic [FB_DIM_BITS-1:0] x_q, x_d;      // the X counter
  logic [FB_DIM_BITS-1:0] x_end_q, x_end_d;
  attr_t                  val_q  [NUM_ATTRS];
  attr_t                  val_d  [NUM_ATTRS];
  attr_t                  grad_q [NUM_ATTRS];
  attr_t                  grad_d [NUM_ATTRS];
  attr_t                  tex_b_q [TEX_PLANES];  // the span's tex_b: rs_texture's y gradients
  attr_t                  tex_b_d [TEX_PLANES];

  logic last, take_out;
  assign last     = tok_q || x_q == x_end_q;
  assign take_out = busy_q && ready_i;
  assign ready_o  = !busy_q || (ready_i && last);

  always_comb begin
    busy_d  = busy_q;
    tok_d   = tok_q;
    state_d = state_q;
    tri_d   = tri_q;
    y_d     = y_q;
    x_d     = x_q;
    x_end_d = x_end_q;
    val_d   = val_q;
    grad_d  = grad_q;
    tex_b_d = tex_b_q;
    if (take_out && !last) begin
      x_d = x_q + 1'b1;
      for (int k = 0; k < NUM_ATTRS; k++) begin
        if (state_q.attr_en[k]) val_d[k] = val_q[k] + grad_q[k];
      end
    end else if (ready_o) begin
      busy_d = valid_i;
      tok_d  = valid_i && !in_prim;
      if (valid_i && !in_prim) begin
        state_d = draw_state_t'(beat_i.body[$bits(draw_state_t)-1:0]);
      end else if (valid_i) begin
        // The span is read out of the beat only as it is loaded.
        automatic span_t span_i = span_t'(beat_i.body[$bits(span_t)-1:0]);
        tri_d   = span_i.tri_id;
        y_d     = span_i.y;
        x_d     = span_i.x0;
        x_end_d = span_i.x1;
        for (int k = 0; k < NUM_ATTRS; k++) begin
          if (state_q.attr_en[k]) begin
            val_d[k]  = span_i.start[k];
            grad_d[k] = span_i.grad[k];
          end
        end
        if (state_q.tex_combine != TexOff) begin
          for (int i = 0; i < TEX_PLANES; i++) tex_b_d[i] = span_i.tex_b[i];
        end
      end
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      busy_q  <= 1'b0;
      tok_q   <= 1'b0;
      state_q <= DRAW_STATE_RESET;
    end else begin
      busy_q  <= busy_d;
      tok_q   <= tok_d;
      state_q <= state_d;
    end
  end

  always_ff @(posedge clk_i) begin
    tri_q   <= tri_d;
    y_q     <= y_d;
    x_q     <= x_d;
    x_end_q <= x_end_d;
    // (fault_flip_i flips bit FaultBit of the red row; every other bit is val_d's)
    for (int k = 0; k < NUM_ATTRS; k++)
      val_q[k] <= val_d[k] ^ (attr_t'(k == ATTR_R && fault_flip_i) << FaultBit);
    grad_q  <= grad_d;
    tex_b_q <= tex_b_d;
  end

  // ---------------------------------------------------------------------------
  // Output: round to nearest, clamp to the UNORM range
  // ---------------------------------------------------------------------------
  function automatic logic [FRAG_ATTR_BITS-1:0] to_unorm(attr_t v, int unsigned bits);
    logic signed [ATTR_BITS:0] r;  // one bit more: the rounding add cannot overflow
    logic signed [ATTR_BITS:0] max_v;
    r     = ((ATTR_BITS+1)'(v) + (ATTR_BITS+1)'(64'sd1 <<< (ATTR_FRAC_BITS - 1)))
            >>> ATTR_FRAC_BITS;
    max_v = ((ATTR_BITS+1)'(1) <<< bits) - 1;
    if (r < 0) r = '0;
    if (r > max_v) r = max_v;
    return FRAG_ATTR_BITS'(r);
  endfunction

  // A texture plane's value with TEX_IN_FRAC_BITS fraction bits below its vertex LSB.
  localparam int unsigned TexSh = ATTR_FRAC_BITS - TEX_IN_FRAC_BITS;
  function automatic logic [TEX_IN_BITS-1:0] to_tex_in(attr_t v);
    logic signed [ATTR_BITS:0] r;
    r = ((ATTR_BITS+1)'(v) + (ATTR_BITS+1)'(64'sd1 <<< (TexSh - 1))) >>> TexSh;
    if (r < 0) r = '0;
    if (r > (ATTR_BITS+1)'({TEX_IN_BITS{1'b1}})) r = (ATTR_BITS+1)'({TEX_IN_BITS{1'b1}});
    return TEX_IN_BITS'(r);
  endfunction

  frag_t     frag;
  tex_frag_t tex;
  always_comb begin
    frag.tri_id = tri_q;
    frag.x      = x_q;
    frag.y      = y_q;
    for (int k = 0; k < NUM_ATTRS; k++) begin
      frag.attr[k] = '0;
      if (state_q.attr_en[k]) frag.attr[k] = to_unorm(val_q[k], ATTR_OUT_BITS[k]);
    end
    tex = '0;
    // (a row the draw disables gives 0, as it does in frag.attr)
    if (state_q.tex_combine != TexOff && state_q.attr_en[TEX_ROW_U]) begin
      tex.u    = to_tex_in(val_q[TEX_ROW_U]);
      tex.u_dx = grad_q[TEX_ROW_U];
      tex.u_dy = tex_b_q[0];
    end
    if (state_q.tex_combine != TexOff && state_q.attr_en[TEX_ROW_V]) begin
      tex.v    = to_tex_in(val_q[TEX_ROW_V]);
      tex.v_dx = grad_q[TEX_ROW_V];
      tex.v_dy = tex_b_q[1];
    end
    if (state_q.tex_combine != TexOff && state_q.attr_en[TEX_ROW_Q]) begin
      tex.q    = to_tex_in(val_q[TEX_ROW_Q]);
      tex.q_dx = grad_q[TEX_ROW_Q];
      tex.q_dy = tex_b_q[2];
    end
    // (if, not ?:, so that the simulator builds only the beat it sends; see rs_formats.def)
    beat_o.kind = tok_q ? BeatState : BeatPrim;
    if (tok_q) beat_o.body = $bits(beat_o.body)'(state_q);
    else       beat_o.body = $bits(beat_o.body)'({frag, tex});  // interp_frag_t
  end

  assign valid_o = busy_q;
  assign busy_o  = busy_q;

  // The X counter never runs past the span's end: the span's last fragment loads the next beat.
  always_ff @(posedge clk_i) begin
    assert (!busy_q || tok_q || x_q <= x_end_q)
      else $error("rs_interp: triangle %0d row %0d: the X counter %0d is past the span's end %0d",
                  tri_q, y_q, x_q, x_end_q);
  end

  // Cover points: spans of one pixel and of the widest viewport's row.
  span_t in_span;
  assign in_span = span_t'(beat_i.body[$bits(span_t)-1:0]);
  // A lint sink, not traced: with neither reader nor trace the simulator drops it.
  /* verilator tracing_off */
  logic unused_in_span;
  assign unused_in_span = ^in_span;
  /* verilator tracing_on */
  c_span_1:    cover property (@(posedge clk_i) disable iff (!rst_ni)
      ready_o && valid_i && in_prim && in_span.x1 == in_span.x0);
  c_span_4096: cover property (@(posedge clk_i) disable iff (!rst_ni)
      ready_o && valid_i && in_prim && in_span.x0 == '0 && in_span.x1 == '1);

endmodule
