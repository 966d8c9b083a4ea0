// rs_viewport: homogeneous division and viewport transform with snapping.
//
// For each vertex of a clip-space triangle (fixed point, CLIP_FRAC_BITS
// fraction bits) it computes, with pipelined exact dividers,
//   X   = round((x / w + 1) * W / 2 * 2^SUBPIX_BITS)   16.8 snapped, row 0 at the top for Y:
//   Y   = round((1 - y / w) * H / 2 * 2^SUBPIX_BITS)
//   Z   = round((z / w + 1) / 2 * (2^DEPTH_BITS - 1))  UNORM24
//   rhw = round(2^RHW_FRAC_BITS * w_min / w)           1.23, w_min the least w of the triangle
// exactly (round half up of the exact rational), so a snapped coordinate is
// within half a subpixel of the exact projection of the fixed-point input,
// and the nearest vertex has rhw = 1.0 exactly. The per-triangle scale w_min
// cancels in every perspective-correct quotient (a / w) / (1 / w) downstream;
// it keeps the far vertex's rhw at a relative precision of 2^-23 w_far / w_min.
// The attribute array is filled by looping over the attribute table:
// AttrDepth rows get Z, AttrRhw rows rhw (their source is SrcViewport);
// SrcVertex rows keep the clipper's value a, or, if InterpPersp, become
// round(a rhw / 2^RHW_FRAC_BITS) in the same format (a / w, scaled by w_min),
// unless the draw interpolates screen-linearly (affine_i: a draw whose
// tex.proj is TexAffine), when they keep a as well.
// Pipelined at one triangle a clock: an operand stage forms the twelve
// dividends (four per vertex: X, Y, Z, rhw) and the divisors 2 w; three
// pipelined exact dividers (rs_qdiv, one per vertex, its four dividends
// sharing one reciprocal of 2 w; 9 clocks at VP_NUM_BITS / VP_DEN_BITS /
// VP_QUO_BITS) divide them, their floor quotients the same as rs_divider's, so
// every result is what the sequential version gave; the output stage checks
// the ranges, forms the products of the InterpPersp rows and holds the
// triangle. Latency 1 + 9 + 1 = 11 clocks from taking a triangle to offering
// it. A stalled output stops the pipeline stage by stage (each stage loads
// when it is empty or its beat moves on), so no beat is lost or repeated; the
// tri_id and the clipper's values travel as the user bits of divider 0.
// busy_o is high while any stage holds a triangle.
// A triangle with
// w <= 0 or a vertex outside the guard band or the depth range is dropped
// (drop_o pulses, in the clock it would enter the output stage: drops and
// triangles kept leave in input order). That is a defensive check, counted but never met behind
// rs_clipper: every vertex the clipper passes on has w >= CLIP_W_MIN (its W
// plane), -w <= z <= w and x, y within the guard band up to a few LSB of
// rounding, which keeps X, Y inside the accepted range for any viewport up
// to MAX_FB_DIM.
//
// Cost (the sequential version before it: twelve rs_divider, 4 quotient bits
// a clock, one triangle per 11 clocks, 6,854 flop bits): three rs_qdiv, each
// an rs_recip of 27 bits (VP_QUO_BITS + 2) from a 2^7-entry table with two
// Newton-Raphson iterations (20 x 10, 10 x 19, 32 x 18, 18 x 31) and, per
// dividend, a 66 x 27 multiplier (q0) and the low 43 bits of a 26 x 41 one
// (rem0): 36 multipliers; the nine operand products and the 3 per InterpPersp
// row (VTX_ATTR_BITS x RHW_FRAC_BITS + 1) as before. Registers (15,814 flop
// bits in the default set): the operand stage 12 VP_NUM_BITS + 3 VP_DEN_BITS +
// the side bits (1 + TRI_ID_BITS + 3 NUM_ATTRS VTX_ATTR_BITS), 3,061 per
// divider (most of them its four dividends carried beside the reciprocal), the
// side bits through divider 0's nine stages, and the output triangle.
module rs_viewport
  import rs_pkg::*;
#(
  parameter int unsigned NUM_W = VP_NUM_BITS,  // signed dividend
  parameter int unsigned DEN_W = VP_DEN_BITS,  // divisor 2 w
  parameter int unsigned QUO_W = VP_QUO_BITS   // quotient magnitude bits
) (
  input  logic        clk_i,
  input  logic        rst_ni,
  input  cfg_t        cfg_i,      // fb_w, fb_h used; static while triangles flow
  input  logic        affine_i,   // the draw's InterpPersp rows screen-linear (static while busy_o)
  input  logic        valid_i,
  output logic        ready_o,
  input  clip_tri_t   tri_i,
  output logic        valid_o,
  input  logic        ready_i,
  output screen_tri_t tri_o,
  output logic        drop_o,     // a triangle outside the accepted range was dropped
  output logic        busy_o,     // holds a triangle
  output logic        active_o    // a triangle enters, moves on or leaves at the next edge
);

  localparam int          XyLimit   = GUARD_BAND_PIXELS << SUBPIX_BITS;
  localparam int          DepthMax  = (1 << DEPTH_BITS) - 1;
  // The dividends of vertex i's divider: [i][DivX] .. [i][DivRhw].
  localparam int unsigned DivX      = 0;
  localparam int unsigned DivY      = 1;
  localparam int unsigned DivZ      = 2;
  localparam int unsigned DivRhw    = 3;
  localparam int unsigned DivPerVtx = 4;

  typedef logic signed [NUM_W-1:0]         num_t;
  typedef logic        [VP_PERSP_BITS-1:0] persp_t;

  // ---------------------------------------------------------------------------
  // What the widths and the attribute table must meet
  // ---------------------------------------------------------------------------
  function automatic int unsigned rows_of(attr_group_e g);
    int unsigned n = 0;
    for (int k = 0; k < NUM_ATTRS; k++) begin
      if (ATTR_GROUP[k] == g) n++;
    end
    return n;
  endfunction
  localparam int unsigned RhwRows = rows_of(AttrRhw);

  // The dividends: |x + w| < 2^CLIP_BITS times a scale of up to
  // FB_DIM_BITS + SUBPIX_BITS, DEPTH_BITS or RHW_FRAC_BITS + 1 bits, plus w.
  if (NUM_W < CLIP_BITS + 2 + FB_DIM_BITS + SUBPIX_BITS || NUM_W < CLIP_BITS + 2 + DEPTH_BITS
      || NUM_W < CLIP_BITS + 2 + RHW_FRAC_BITS) begin : g_bad_num_w
    $fatal(1, "rs_viewport: NUM_W %0d is below CLIP_BITS + 2 + max(%s)", NUM_W,
           "FB_DIM_BITS + SUBPIX_BITS, DEPTH_BITS, RHW_FRAC_BITS");
  end
  if (DEN_W < CLIP_BITS) begin : g_bad_den_w
    $fatal(1, "rs_viewport: DEN_W %0d is below CLIP_BITS %0d (the divisor 2 w)", DEN_W, CLIP_BITS);
  end
  // Every accepted quotient is a quotient, not an overflow; the range checks compare it as an int.
  if (QUO_W < DEPTH_BITS || QUO_W < RHW_FRAC_BITS + 1 || QUO_W < SCREEN_DELTA_BITS || QUO_W > 31)
  begin : g_bad_quo_w
    $fatal(1, "rs_viewport: QUO_W %0d is not in ", QUO_W,
           "max(DEPTH_BITS, RHW_FRAC_BITS + 1, SCREEN_DELTA_BITS) .. 31");
  end
  if (RHW_FRAC_BITS + 1 > VTX_ATTR_BITS) begin : g_bad_rhw_bits
    $fatal(1, "rs_viewport: rhw = 1.0 needs RHW_FRAC_BITS + 1 = %0d bits, ", RHW_FRAC_BITS + 1,
           "more than VTX_ATTR_BITS %0d", VTX_ATTR_BITS);
  end
  for (genvar k = 0; k < NUM_ATTRS; k++) begin : g_check_attr
    if ((ATTR_SOURCE[k] == SrcViewport) != (ATTR_GROUP[k] == AttrDepth || ATTR_GROUP[k] == AttrRhw))
    begin : g_bad_source
      $fatal(1, "rs_viewport: attribute row %0d: %s", k,
             "the viewport computes exactly the AttrDepth and AttrRhw rows (source SrcViewport)");
    end
    if (ATTR_SOURCE[k] == SrcViewport && ATTR_INTERP[k] != InterpLinear) begin : g_bad_interp
      $fatal(1, "rs_viewport: attribute row %0d: depth and rhw are interpolated InterpLinear", k);
    end
    if (ATTR_GROUP[k] == AttrDepth
        && (ATTR_VTX_FRAC[k] != VTX_Z_FRAC_BITS || ATTR_OUT_BITS[k] != DEPTH_BITS))
    begin : g_bad_depth
      $fatal(1, "rs_viewport: attribute row %0d: ", k,
             "depth is vtx_frac VTX_Z_FRAC_BITS, out_bits DEPTH_BITS");
    end
    if (ATTR_GROUP[k] == AttrRhw && ATTR_VTX_FRAC[k] + ATTR_OUT_BITS[k] != RHW_FRAC_BITS + 1)
    begin : g_bad_rhw
      $fatal(1, "rs_viewport: attribute row %0d: ", k,
             "rhw (up to 2^RHW_FRAC_BITS) needs vtx_frac + out_bits = %0d", RHW_FRAC_BITS + 1);
    end
    if (ATTR_INTERP[k] == InterpPersp && RhwRows == 0) begin : g_bad_persp
      $fatal(1, "rs_viewport: attribute row %0d is InterpPersp, ", k,
             "but no row is AttrRhw (nothing to divide by)");
    end
  end

  // ---------------------------------------------------------------------------
  // The pipeline: an operand stage, the dividers (rs_qdiv, QdivLatency clocks),
  // an output stage. A stage loads when it is empty or its beat moves on.
  // ---------------------------------------------------------------------------
  // What travels beside the quotients, as the user bits of divider 0.
  typedef struct packed {
    logic                                       w_pos;   // w > 0 at every vertex
    logic [TRI_ID_BITS-1:0]                     tri_id;
    logic [2:0][NUM_ATTRS-1:0][VTX_ATTR_BITS-1:0] attr;  // the clipper's values, vertex i, row k
  } side_t;

  logic                                op_valid;     // the operand stage holds a triangle
  logic [2:0][DivPerVtx-1:0][NUM_W-1:0] num_q;       // vertex i: its four dividends
  logic [2:0][DEN_W-1:0]                den_q;       // vertex i: 2 w, its dividends' divisor
  side_t                               side_q, div_side;
  logic                                div_in_ready;  // the dividers take an operand set
  logic                                div_out_valid;
  logic                                div_ready;     // the output stage takes a quotient set
  logic                                div_busy, div_active;
  logic [2:0][DivPerVtx-1:0][QUO_W:0]   div_quo;       // signed, each
  logic [2:0][DivPerVtx-1:0][DEN_W-1:0] div_rem;
  logic [2:0][DivPerVtx-1:0]            div_ovf;
  logic                                take, op_active, out_take, in_range, keep;
  logic                                out_valid_q;
  screen_tri_t                         out_q;

  rs_op_stage u_op (
    .clk_i,
    .rst_ni,
    .valid_i,
    .ready_o,
    .take_o  (take),
    .valid_o (op_valid),
    .ready_i (div_in_ready),
    .active_o(op_active)
  );

  // The operands, registered when a triangle is taken (wide products: evaluated only then).
  always_ff @(posedge clk_i) begin
    if (take) begin
      // w_min, the scale of rhw: the nearest vertex gets exactly 2^RHW_FRAC_BITS.
      automatic num_t w_min = num_t'(tri_i.v[0].w);
      for (int i = 1; i < 3; i++) begin
        if (num_t'(tri_i.v[i].w) < w_min) w_min = num_t'(tri_i.v[i].w);
      end
      for (int i = 0; i < 3; i++) begin
        automatic num_t x = num_t'(tri_i.v[i].x);
        automatic num_t y = num_t'(tri_i.v[i].y);
        automatic num_t z = num_t'(tri_i.v[i].z);
        automatic num_t w = num_t'(tri_i.v[i].w);
        // round(n / d) = floor((2 n + d) / (2 d)); the factor 2 is folded into the scales.
        num_q[i][DivX]   <= (x + w) * num_t'({cfg_i.fb_w, SUBPIX_BITS'(0)}) + w;
        num_q[i][DivY]   <= (w - y) * num_t'({cfg_i.fb_h, SUBPIX_BITS'(0)}) + w;
        num_q[i][DivZ]   <= (z + w) * num_t'(DepthMax) + w;
        num_q[i][DivRhw] <= (w_min <<< (RHW_FRAC_BITS + 1)) + w;
        den_q[i] <= DEN_W'(tri_i.v[i].w) << 1;
        for (int k = 0; k < NUM_ATTRS; k++) side_q.attr[i][k] <= tri_i.v[i].attr[k];
      end
      // Never false behind rs_clipper (w >= CLIP_W_MIN there); kept for any other source.
      side_q.w_pos  <= tri_i.v[0].w > 0 && tri_i.v[1].w > 0 && tri_i.v[2].w > 0;
      side_q.tri_id <= tri_i.tri_id;
    end
  end

  // Three dividers, one per vertex, each dividing its four dividends by the vertex's 2 w
  // (one reciprocal), in lockstep behind one handshake (rs_qdiv_bank).
  rs_qdiv_bank #(
    .N     (3),
    .NUM_W (NUM_W),
    .DEN_W (DEN_W),
    .QUO_W (QUO_W),
    .NUMS  (DivPerVtx),
    .user_t(side_t),
    .UNIT  ("rs_viewport")
  ) u_div (
    .clk_i,
    .rst_ni,
    .valid_i (op_valid),
    .ready_o (div_in_ready),
    .num_i   (num_q),
    .den_i   (den_q),
    .user_i  (side_q),
    .valid_o (div_out_valid),
    .ready_i (div_ready),
    .quo_o   (div_quo),
    .rem_o   (div_rem),
    .ovf_o   (div_ovf),
    .user_o  (div_side),
    .busy_o  (div_busy),
    .active_o(div_active)
  );

  // ---------------------------------------------------------------------------
  // Results: range checks and the screen-space triangle
  // ---------------------------------------------------------------------------
  // rhw <= 2^RHW_FRAC_BITS always (w_min <= w): it needs no range check.
  always_comb begin
    in_range = div_side.w_pos;
    if (|div_ovf) in_range = 1'b0;
    for (int i = 0; i < 3; i++) begin
      automatic int qx = int'($signed(div_quo[i][DivX]));
      automatic int qy = int'($signed(div_quo[i][DivY]));
      automatic int qz = int'($signed(div_quo[i][DivZ]));
      if (qx < -XyLimit || qx >= XyLimit) in_range = 1'b0;
      if (qy < -XyLimit || qy >= XyLimit) in_range = 1'b0;
      if (qz < 0 || qz > DepthMax) in_range = 1'b0;
    end
  end

  // The output stage takes the dividers' beat when it is empty or its own beat is taken;
  // a beat out of range is dropped there (drop_o), in order with the triangles kept.
  assign div_ready = !out_valid_q || ready_i;
  assign out_take  = div_out_valid && div_ready;
  assign keep      = out_take && in_range;
  assign drop_o    = out_take && !in_range;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni)        out_valid_q <= 1'b0;
    else if (div_ready) out_valid_q <= keep;
  end

  // The output triangle: the divided positions, depth and rhw, the clipper's
  // values, and the InterpPersp products a rhw (evaluated only for a kept triangle).
  always_ff @(posedge clk_i) begin
    if (keep) begin
      automatic screen_tri_t n;
      n = '0;
      n.tri_id = div_side.tri_id;
      for (int i = 0; i < 3; i++) begin
        automatic persp_t rhw = persp_t'($signed(div_quo[i][DivRhw]));
        n.v[i].x = SCREEN_BITS'($signed(div_quo[i][DivX]));
        n.v[i].y = SCREEN_BITS'($signed(div_quo[i][DivY]));
        for (int k = 0; k < NUM_ATTRS; k++) begin
          if (ATTR_GROUP[k] == AttrDepth) begin
            n.v[i].attr[k] = VTX_ATTR_BITS'($signed(div_quo[i][DivZ]));
          end else if (ATTR_GROUP[k] == AttrRhw) begin
            n.v[i].attr[k] = VTX_ATTR_BITS'(rhw);
          end else if (ATTR_INTERP[k] == InterpPersp && !affine_i) begin
            // round(a rhw / 2^RHW_FRAC_BITS), half up; at most a (rhw <= 1.0).
            n.v[i].attr[k] = VTX_ATTR_BITS'((persp_t'(div_side.attr[i][k]) * rhw
                                             + (persp_t'(1) << (RHW_FRAC_BITS - 1)))
                                            >> RHW_FRAC_BITS);
          end else begin
            n.v[i].attr[k] = div_side.attr[i][k];
          end
        end
      end
      out_q <= n;
    end
  end

  assign valid_o = out_valid_q;
  assign tri_o   = out_q;
  assign busy_o  = op_valid || div_busy || out_valid_q;
  // Nothing changes at the edge without: the operand stage taking or emptying, a
  // divider's beat moving (a triangle kept or dropped is one leaving the dividers),
  // the output register emptying. The enable of the unit's clock gate (rs_core).
  assign active_o = op_active || div_active || div_ready && out_valid_q;

  // The remainders are not needed: rounding is folded into the dividends.
  // A lint sink, not traced: with neither reader nor trace the simulator drops it.
  /* verilator tracing_off */
  logic unused_rem;
  assign unused_rem = ^div_rem;
  /* verilator tracing_on */

endmodule
