// rs_clipper: clipping in homogeneous coordinates, before the division.
//
// Inside means w >= CLIP_W_MIN, -w <= z <= w (near, far) and -G w <= x, y <= G w,
// G = CLIP_GUARD (the guard band: x and y are clipped only where the
// rasterizer's range needs it). The planes are taken in the order of
// clip_plane_e, the W plane first. Outcodes first, work only where needed:
// * trivial accept: every vertex inside every clipping plane. The triangle
//   passes through the output register in the clock it is taken: no
//   clipping cycles, one triangle per clock.
// * trivial reject: all three vertices outside one plane of the view volume
//   (w < CLIP_W_MIN, near, far, x, y at +-w): dropped in the clock it is taken.
// * otherwise Sutherland-Hodgman, plane by plane, on a polygon of up to
//   CLIP_MAX_VERTS vertices. A crossing from the inside vertex I to the
//   outside vertex O has t = d(I) / (d(I) - d(O)) from a sequential divider
//   (CLIP_T_BITS fraction bits); every coordinate and every attribute of
//   source SrcVertex is interpolated at t, looping over the attribute table
//   (rs_pkg's ATTR_*), and the plane's own coordinate is set on the plane exactly (w =
//   CLIP_W_MIN for the W plane). Taking I first makes an edge clip to the
//   same point in either triangle that shares it, whichever way round it is
//   stored, so meshes stay watertight.
//   The polygon leaves as a fan (v0, vk, vk+1) with the parent's tri_id.
// The W plane is what keeps w > 0 out of the clipper: the clip-space origin
// (0, 0, 0, 0), the apex where all the other planes meet, lies on every one
// of them, and a near crossing can round onto it. Taken first, it leaves
// every later plane two ends with w >= CLIP_W_MIN to interpolate between,
// and a rounded interpolation of w lies between its ends: every vertex out
// has w >= CLIP_W_MIN, and rs_viewport never sees w <= 0.
// Attributes of source SrcViewport (depth, 1/w: rs_viewport's) are don't-care
// at the input: every vertex leaves with 0 in their slots.
// Draws: a state token is taken only while the engine is idle, passes
// through the output register in order (as an accepted triangle does) and
// sets the attributes of the triangles behind it: a row the draw disables
// (attr_en bit 0) leaves as 0 and is not interpolated at a crossing.
module rs_clipper
  import rs_pkg::*;
#(
  parameter int unsigned DIST_W = CLIP_DIST_BITS,    // signed plane distance
  parameter int unsigned NUM_W  = CLIP_DIV_NUM_BITS, // signed dividend d(I) 2^CLIP_T_BITS
  parameter int unsigned LERP_W = CLIP_LERP_BITS     // signed (O - I) t at a crossing
) (
  input  logic      clk_i,
  input  logic      rst_ni,
  input  logic      valid_i,
  output logic      ready_o,
  input  clip_beat_t beat_i,
  // Trivial accept and reject (0: every triangle through the engine, to measure them).
  input  logic      trivial_i,
  output logic      valid_o,
  input  logic      ready_i,
  output clip_beat_t beat_o,
  output logic      accept_o,    // a triangle was trivially accepted
  output logic      reject_o,    // a triangle was trivially rejected
  output logic      clip_o,      // a triangle went to the clipping engine
  output logic      clip_busy_o, // the clipping engine works this clock
  output logic      busy_o,
  // A beat taken, the engine working or the output register emptying at the next edge.
  output logic      active_o
);

  localparam int unsigned DistW    = DIST_W;
  localparam int unsigned TW       = CLIP_T_BITS;
  localparam int unsigned NumW     = NUM_W;
  localparam int unsigned DivSteps = CLIP_DIV_STEPS;
  localparam int unsigned IdxW     = $clog2(CLIP_MAX_VERTS + 1);
  localparam int unsigned PlaneW   = $clog2(CLIP_PLANES + 1);

  typedef logic signed [DistW-1:0]  dist_t;
  typedef logic signed [LERP_W-1:0] prod_t;

  // What the widths must meet: |x + G w| < (G + 1) 2^(CLIP_BITS-1) for any input,
  // the dividend is d(I) 2^CLIP_T_BITS, and a crossing's product (O - I) t and its
  // rounding half stay below 2^(CLIP_BITS + CLIP_T_BITS + 1). An attribute is
  // interpolated as a non-negative CLIP_BITS+1-bit value.
  if (DIST_W < CLIP_BITS + $clog2(CLIP_GUARD + 1)) begin : g_bad_dist_w
    $fatal(1, "rs_clipper: DIST_W %0d is below CLIP_BITS + clog2(CLIP_GUARD + 1) = %0d", DIST_W,
           CLIP_BITS + $clog2(CLIP_GUARD + 1));
  end
  if (NUM_W < DIST_W + CLIP_T_BITS) begin : g_bad_num_w
    $fatal(1, "rs_clipper: NUM_W %0d is below DIST_W + CLIP_T_BITS = %0d", NUM_W,
           DIST_W + CLIP_T_BITS);
  end
  if (LERP_W < CLIP_BITS + CLIP_T_BITS + 2) begin : g_bad_lerp_w
    $fatal(1, "rs_clipper: LERP_W %0d is below CLIP_BITS + CLIP_T_BITS + 2 = %0d", LERP_W,
           CLIP_BITS + CLIP_T_BITS + 2);
  end
  if (VTX_ATTR_BITS > CLIP_BITS) begin : g_bad_attr_bits
    $fatal(1, "rs_clipper: VTX_ATTR_BITS %0d is wider than CLIP_BITS %0d", VTX_ATTR_BITS,
           CLIP_BITS);
  end

  typedef enum logic [2:0] {
    Idle,
    PlaneStart,
    Edge,
    Cross,
    PlaneEnd,
    Emit
  } state_e;

  // ---------------------------------------------------------------------------
  // Plane distances, inside when >= 0
  // ---------------------------------------------------------------------------
  // The distances read the position only, not the attributes (waived in lint_waivers.vlt).
  // p is past PlaneTop only once the last plane is done (p_q in Emit and
  // Idle), where no distance is used: the default is 0.
  function automatic dist_t clip_dist(clip_plane_e p, clip_vtx_t v);
    dist_t x = dist_t'(v.x), y = dist_t'(v.y), z = dist_t'(v.z), w = dist_t'(v.w);
    dist_t gw = w * dist_t'(CLIP_GUARD);
    unique case (p)
      PlaneWMin:   return w - dist_t'(CLIP_W_MIN);
      PlaneNear:   return z + w;
      PlaneFar:    return w - z;
      PlaneLeft:   return x + gw;
      PlaneRight:  return gw - x;
      PlaneBottom: return y + gw;
      PlaneTop:    return gw - y;
      default:     return '0;
    endcase
  endfunction

  // ---------------------------------------------------------------------------
  // Classification of the offered triangle
  // ---------------------------------------------------------------------------
  // Outcodes: bit p is set where a vertex lies outside plane p (clip_plane_e
  // order, PlaneWMin in bit 0), against the guard band (clip_dist's sums) for
  // trivial accept and against the view volume (x, y at +-w) for trivial
  // reject; the W plane, near and far are the same in both, as nothing below
  // the W plane is ever drawn. This logic follows the core's input, which the
  // simulator settles twice a clock, so each outcode is one expression of the
  // coordinates, and its sums are taken in a machine word: they need DistW
  // bits (none overflows there), and 64 spare the simulator masking and sign
  // extension of every 42-bit sum; the signs, and so the outcodes, are the same.
  typedef logic signed [63:0] sum_t;

  clip_tri_t              tri_i;
  logic                   in_prim;
  draw_state_t            in_state;
  assign in_state = draw_state_t'(beat_i.body[$bits(draw_state_t)-1:0]);
  assign tri_i   = clip_tri_t'(beat_i.body[$bits(clip_tri_t)-1:0]);
  assign in_prim = beat_i.kind == BeatPrim;

  logic [CLIP_PLANES-1:0] clip_out [3], view_out [3];
  logic                   in_accept, in_reject;
  always_comb begin
    for (int i = 0; i < 3; i++) begin
      automatic sum_t x  = sum_t'(tri_i.v[i].x), y = sum_t'(tri_i.v[i].y);
      automatic sum_t z  = sum_t'(tri_i.v[i].z), w = sum_t'(tri_i.v[i].w);
      automatic sum_t gw = w * sum_t'(CLIP_GUARD);
      clip_out[i] = {gw - y < 0, y + gw < 0, gw - x < 0, x + gw < 0,
                     w - z < 0, z + w < 0, w - sum_t'(CLIP_W_MIN) < 0};
      view_out[i] = {w - y < 0, y + w < 0, w - x < 0, x + w < 0, clip_out[i][PlaneFar:PlaneWMin]};
    end
    // Outside the view volume is dropped even where the guard band would take it.
    // A token goes the accepted triangles' way, through the output register.
    in_reject = in_prim && trivial_i && |(view_out[0] & view_out[1] & view_out[2]);
    in_accept = !in_prim
                || (trivial_i && !(|(clip_out[0] | clip_out[1] | clip_out[2])) && !in_reject);
  end

  // The concatenations above list the planes from PlaneTop down to PlaneWMin.
  if (PlaneWMin != 0 || PlaneNear != 1 || PlaneFar != 2 || PlaneLeft != 3 || PlaneRight != 4 ||
      PlaneBottom != 5 || PlaneTop != 6 || CLIP_PLANES != 7) begin : g_bad_plane_order
    $fatal(1, "rs_clipper: the outcodes expect clip_plane_e in the order ",
           "W, near, far, left, right, bottom, top");
  end

  // ---------------------------------------------------------------------------
  // State
  // ---------------------------------------------------------------------------
  state_e                 state_q, state_d;
  logic [TRI_ID_BITS-1:0] id_q;
  clip_vtx_t              poly_q [CLIP_MAX_VERTS];  // the polygon being clipped
  clip_vtx_t              next_q [CLIP_MAX_VERTS];  // the polygon the plane leaves
  logic [IdxW-1:0]        n_q, m_q;                  // vertices in poly_q, in next_q
  logic [IdxW-1:0]        i_q;                       // edge poly_q[i] -> poly_q[i + 1]
  logic [PlaneW-1:0]      p_q;                       // the plane being clipped, clip_plane_e order
  logic                   out_valid_q;
  clip_beat_t             out_q;
  logic [NUM_ATTRS-1:0]   attr_en_q;                 // the draw's rows (its token's attr_en)

  logic out_ready;
  assign out_ready = !out_valid_q || ready_i;

  // The current edge and its crossing. Only the clipping states read them
  // (any_out in PlaneStart; the edge in Edge and Cross), and only there are
  // they evaluated: an idle clipper costs the simulation nothing here.
  clip_plane_e plane;
  clip_vtx_t   cur, nxt;
  logic        cur_in, nxt_in, any_out, last_edge;
  always_comb begin
    plane     = clip_plane_e'(p_q);
    last_edge = i_q == n_q - 1'b1;
    cur       = '0;
    nxt       = '0;
    cur_in    = 1'b0;
    nxt_in    = 1'b0;
    any_out   = 1'b0;
    if (state_q == Edge || state_q == Cross) begin
      cur    = poly_q[i_q];
      nxt    = poly_q[last_edge ? '0 : i_q + 1'b1];
      cur_in = clip_dist(plane, cur) >= 0;
      nxt_in = clip_dist(plane, nxt) >= 0;
    end
    if (state_q == PlaneStart) begin
      for (int k = 0; k < CLIP_MAX_VERTS; k++) begin
        if (k < n_q && clip_dist(plane, poly_q[k]) < 0) any_out = 1'b1;
      end
    end
  end

  // ---------------------------------------------------------------------------
  // The divider for t = d(I) / (d(I) - d(O))
  // ---------------------------------------------------------------------------
  logic                   div_valid, div_in_ready, div_out_valid, div_ready, div_ovf;
  logic signed [NumW-1:0] div_num;
  logic [DistW-1:0]       div_den;
  logic signed [TW+1:0]   div_quo;
  logic [DistW-1:0]       div_rem;

  always_ff @(posedge clk_i) begin
    if (state_q == Edge && cur_in != nxt_in) begin
      automatic dist_t di = clip_dist(plane, cur_in ? cur : nxt);
      automatic dist_t dn = clip_dist(plane, cur_in ? nxt : cur);
      div_num <= NumW'(di) <<< TW;
      div_den <= DistW'(di - dn);
    end
  end

  rs_divider #(
    .NUM_W(NumW),
    .DEN_W(DistW),
    .QUO_W(TW + 1),
    .STEPS(DivSteps)
  ) u_div (
    .clk_i,
    .rst_ni,
    .valid_i(div_valid),
    .ready_o(div_in_ready),
    .num_i  (div_num),
    .den_i  (div_den),
    .valid_o(div_out_valid),
    .ready_i(div_ready),
    .quo_o  (div_quo),
    .rem_o  (div_rem),
    .ovf_o  (div_ovf)
  );

  // The crossing: I + round((O - I) t), then the plane's coordinate exactly on the plane.
  function automatic logic signed [CLIP_BITS-1:0] lerp(logic signed [CLIP_BITS:0] a,
                                                      logic signed [CLIP_BITS:0] b,
                                                      logic signed [TW+1:0] t);
    prod_t d = (prod_t'(b) - prod_t'(a)) * prod_t'(t) + (prod_t'(1) <<< (TW - 1));
    return CLIP_BITS'(prod_t'(a) + (d >>> TW));
  endfunction

  function automatic clip_vtx_t crossing(clip_plane_e p, clip_vtx_t i, clip_vtx_t o,
                                         logic signed [TW+1:0] t);
    clip_vtx_t r;
    logic signed [CLIP_BITS+1:0] gw;
    r.x = lerp((CLIP_BITS+1)'(i.x), (CLIP_BITS+1)'(o.x), t);
    r.y = lerp((CLIP_BITS+1)'(i.y), (CLIP_BITS+1)'(o.y), t);
    r.z = lerp((CLIP_BITS+1)'(i.z), (CLIP_BITS+1)'(o.z), t);
    r.w = lerp((CLIP_BITS+1)'(i.w), (CLIP_BITS+1)'(o.w), t);
    for (int k = 0; k < NUM_ATTRS; k++) begin
      if (ATTR_SOURCE[k] == SrcVertex && attr_en_q[k]) begin
        r.attr[k] = VTX_ATTR_BITS'(lerp((CLIP_BITS+1)'({1'b0, i.attr[k]}),
                                        (CLIP_BITS+1)'({1'b0, o.attr[k]}), t));
      end else begin
        r.attr[k] = '0;
      end
    end
    gw = (CLIP_BITS+2)'(r.w) * (CLIP_BITS+2)'(CLIP_GUARD);
    unique case (p)
      PlaneWMin:   r.w = CLIP_BITS'(CLIP_W_MIN);
      PlaneNear:   r.z = -r.w;
      PlaneFar:    r.z = r.w;
      PlaneLeft:   r.x = CLIP_BITS'(-gw);
      PlaneRight:  r.x = CLIP_BITS'(gw);
      PlaneBottom: r.y = CLIP_BITS'(-gw);
      PlaneTop:    r.y = CLIP_BITS'(gw);
      default:     ;
    endcase
    return r;
  endfunction

  // A vertex as taken: the slots of SrcViewport attributes and of the rows the
  // draw disables are don't-care in, 0 out.
  function automatic clip_vtx_t taken_vtx(clip_vtx_t v, logic [NUM_ATTRS-1:0] en);
    clip_vtx_t r = v;
    for (int k = 0; k < NUM_ATTRS; k++) begin
      if (ATTR_SOURCE[k] != SrcVertex || !en[k]) r.attr[k] = '0;
    end
    return r;
  endfunction

  // ---------------------------------------------------------------------------
  // Control
  // ---------------------------------------------------------------------------
  logic take, pass, emit_last;
  assign take      = state_q == Idle && valid_i && ready_o;
  assign pass      = take && in_accept;
  assign emit_last = {1'b0, i_q} + 2 == {1'b0, n_q};  // fan triangle (v0, v_i, v_i+1), i from 1

  always_comb begin
    state_d   = state_q;
    div_valid = 1'b0;
    div_ready = 1'b0;
    ready_o   = 1'b0;
    unique case (state_q)
      Idle: begin
        ready_o = in_accept ? out_ready : 1'b1;
        if (valid_i && !in_accept && !in_reject) state_d = PlaneStart;
      end
      PlaneStart: begin
        if (!any_out) state_d = p_q == PlaneW'(CLIP_PLANES - 1) ? Emit : PlaneStart;
        else          state_d = Edge;
      end
      Edge: begin
        if (cur_in != nxt_in) state_d = Cross;
        else if (last_edge)   state_d = PlaneEnd;
      end
      Cross: begin
        div_valid = div_in_ready;
        if (div_out_valid) begin
          div_ready = 1'b1;
          state_d   = last_edge ? PlaneEnd : Edge;
        end
      end
      PlaneEnd: begin
        if (m_q < 3)                                state_d = Idle;
        else if (p_q == PlaneW'(CLIP_PLANES - 1))   state_d = Emit;
        else                                        state_d = PlaneStart;
      end
      Emit: begin
        if (out_ready && emit_last) state_d = Idle;
      end
      default: state_d = Idle;
    endcase
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q     <= Idle;
      out_valid_q <= 1'b0;
    end else begin
      state_q <= state_d;
      if (out_ready) out_valid_q <= pass || (state_q == Emit);
    end
  end

  // Datapath registers (the wide crossing arithmetic is evaluated only when loaded).
  always_ff @(posedge clk_i) begin
    unique case (state_q)
      Idle: begin
        if (take && !in_accept && !in_reject) begin
          id_q <= tri_i.tri_id;
          for (int k = 0; k < 3; k++) poly_q[k] <= taken_vtx(tri_i.v[k], attr_en_q);
          n_q <= IdxW'(3);
          p_q <= '0;
        end
      end
      PlaneStart: begin
        // Nothing outside this plane: on to the next one, or to the fan after the last.
        i_q <= !any_out && p_q == PlaneW'(CLIP_PLANES - 1) ? IdxW'(1) : '0;
        m_q <= '0;
        if (!any_out) p_q <= p_q + 1'b1;
      end
      Edge: begin
        if (cur_in) begin
          next_q[m_q] <= cur;
          m_q         <= m_q + 1'b1;
        end
        if (cur_in == nxt_in) i_q <= i_q + 1'b1;
      end
      Cross: begin
        if (div_out_valid) begin
          next_q[m_q] <= crossing(plane, cur_in ? cur : nxt, cur_in ? nxt : cur, div_quo);
          m_q         <= m_q + 1'b1;
          i_q         <= i_q + 1'b1;
        end
      end
      PlaneEnd: begin
        poly_q <= next_q;
        n_q    <= m_q;
        p_q    <= p_q + 1'b1;
        i_q    <= IdxW'(1);
      end
      Emit: begin
        if (out_ready) i_q <= i_q + 1'b1;
      end
      default: ;
    endcase
    if (out_ready) begin
      if (pass && !in_prim) begin
        out_q <= beat_i;
      end else if (pass) begin
        automatic clip_tri_t t;
        t.tri_id = tri_i.tri_id;
        for (int k = 0; k < 3; k++) t.v[k] = taken_vtx(tri_i.v[k], attr_en_q);
        out_q.kind <= BeatPrim;
        out_q.body <= $bits(out_q.body)'(t);
      end else if (state_q == Emit) begin
        automatic clip_tri_t t;
        t.tri_id = id_q;
        t.v[0]   = poly_q[0];
        t.v[1]   = poly_q[i_q];
        t.v[2]   = poly_q[i_q + 1'b1];
        out_q.kind <= BeatPrim;
        out_q.body <= $bits(out_q.body)'(t);
      end
    end
  end

  // The draw's rows, from the clock after its token is taken (in Idle: the
  // triangles before it have left the engine).
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni)               attr_en_q <= DRAW_STATE_RESET.attr_en;
    else if (pass && !in_prim) attr_en_q <= in_state.attr_en;
  end

  assign valid_o     = out_valid_q;
  assign beat_o      = out_q;
  assign accept_o    = pass && in_prim;
  assign reject_o    = take && in_reject;
  assign clip_o      = take && !in_accept && !in_reject;
  // Not waiting on the output.
  assign clip_busy_o = state_q != Idle && !(state_q == Emit && !out_ready);
  assign busy_o      = state_q != Idle || out_valid_q;
  // Nothing changes at the edge without: a beat taken (passed, rejected or
  // clipped; a token's attribute enables with it), the engine out of Idle (its
  // registers and the divider), or the output register emptying. Idle with its
  // beat waiting on the output, the clipper is still: the enable of its clock
  // gate (rs_core).
  assign active_o    = take || state_q != Idle || out_valid_q && out_ready;

  // The polygon fits its registers: a plane adds at most one vertex, from 3 to CLIP_MAX_VERTS
  // after the last plane, so no vertex is ever written past next_q's last.
  always_ff @(posedge clk_i) begin
    assert (!(state_q == Edge && cur_in || state_q == Cross && div_out_valid)
            || m_q < IdxW'(CLIP_MAX_VERTS))
      else $error("rs_clipper: triangle %0d, plane %0d: the polygon grows past %0d vertices", id_q,
                  p_q, CLIP_MAX_VERTS);
  end

  // Every vertex out is in front of the W plane: rs_viewport divides by w.
  always_ff @(posedge clk_i) begin
    if (out_valid_q && out_q.kind == BeatPrim) begin  // reset low
      automatic clip_tri_t t = clip_tri_t'(out_q.body[$bits(clip_tri_t)-1:0]);
      for (int k = 0; k < 3; k++) begin
        assert (t.v[k].w >= $signed(CLIP_BITS'(CLIP_W_MIN)))
          else $error("rs_clipper: triangle %0d leaves with vertex %0d at w = %0d, below %0d",
                      t.tri_id, k, t.v[k].w, CLIP_W_MIN);
      end
    end
  end

  // A lint sink, not traced: with neither reader nor trace the simulator drops it.
  /* verilator tracing_off */
  logic unused_div;
  assign unused_div = ^{div_rem, div_ovf};
  /* verilator tracing_on */

  // The token's fields that are other units'. A lint sink, not traced: with
  // neither reader nor trace the simulator drops it.
  /* verilator tracing_off */
  logic unused_state;
  assign unused_state = ^in_state;
  /* verilator tracing_on */

  // Cover points (docs/testing.md, coverage): trivial accept and reject, a crossing of each
  // plane, and a vertex beyond both planes of each side corner of the guard band.
  c_accept: cover property (@(posedge clk_i) disable iff (!rst_ni) accept_o);
  c_reject: cover property (@(posedge clk_i) disable iff (!rst_ni) reject_o);
  c_clip:   cover property (@(posedge clk_i) disable iff (!rst_ni) clip_o);
  c_cross_wmin: cover property (@(posedge clk_i) disable iff (!rst_ni)
      state_q == Cross && div_out_valid && p_q == PlaneW'(PlaneWMin));
  c_cross_near: cover property (@(posedge clk_i) disable iff (!rst_ni)
      state_q == Cross && div_out_valid && p_q == PlaneW'(PlaneNear));
  c_cross_far: cover property (@(posedge clk_i) disable iff (!rst_ni)
      state_q == Cross && div_out_valid && p_q == PlaneW'(PlaneFar));
  c_cross_left: cover property (@(posedge clk_i) disable iff (!rst_ni)
      state_q == Cross && div_out_valid && p_q == PlaneW'(PlaneLeft));
  c_cross_right: cover property (@(posedge clk_i) disable iff (!rst_ni)
      state_q == Cross && div_out_valid && p_q == PlaneW'(PlaneRight));
  c_cross_bottom: cover property (@(posedge clk_i) disable iff (!rst_ni)
      state_q == Cross && div_out_valid && p_q == PlaneW'(PlaneBottom));
  c_cross_top: cover property (@(posedge clk_i) disable iff (!rst_ni)
      state_q == Cross && div_out_valid && p_q == PlaneW'(PlaneTop));
  logic [3:0] corner;  // a vertex of the triangle entering the engine beyond both planes
  always_comb begin
    corner = '0;
    for (int i = 0; i < 3; i++) begin
      corner[0] |= clip_out[i][PlaneLeft] && clip_out[i][PlaneBottom];
      corner[1] |= clip_out[i][PlaneLeft] && clip_out[i][PlaneTop];
      corner[2] |= clip_out[i][PlaneRight] && clip_out[i][PlaneBottom];
      corner[3] |= clip_out[i][PlaneRight] && clip_out[i][PlaneTop];
    end
  end
  c_corner_left_bottom: cover property (@(posedge clk_i) disable iff (!rst_ni) clip_o && corner[0]);
  c_corner_left_top: cover property (@(posedge clk_i) disable iff (!rst_ni) clip_o && corner[1]);
  c_corner_right_bottom: cover property (@(posedge clk_i) disable iff (!rst_ni)
      clip_o && corner[2]);
  c_corner_right_top: cover property (@(posedge clk_i) disable iff (!rst_ni) clip_o && corner[3]);

endmodule
