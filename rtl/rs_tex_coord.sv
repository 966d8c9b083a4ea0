// rs_tex_coord: the texture coordinate unit, one fragment a clock.
//
// Per fragment, from the planes of the rows U, V and RHW at the pixel (U', V',
// Q: tex_frag_t) and their gradients, the normalized texture coordinate u, v
// (s5.19, saturated to [-16, 16)) and the level of detail lambda (8.8, bias
// added, clamped): tex_coord_t, for the sampler. Not yet wired into rs_core.
//
// Formats (rs_formats.def, "Texturing"). A texture coordinate row's vertex value
// is ub = (u + 16) 2^19, unsigned 5.19; rs_viewport multiplies it by rhw =
// 2^23 w_min / w, so the plane of U is U' = ub rhw / 2^23 (and Q = rhw), both
// with TEX_IN_FRAC_BITS (F) fraction bits below the vertex LSB in tex_frag_t;
// the gradients are the planes' a, b with ATTR_FRAC_BITS (16) fraction bits.
//
// Perspective division (TexPersp): ub = round(2^23 U' / Q) by one reciprocal of Q
// (rs_recip, TEX_RECIP_BITS: 1/Q = r 2^-shift (1 + e), -2^-28 < e < 0):
//     ub = (U' r + 2^(shift-24)) >> (shift - 23), saturated to [0, 2^24 - 1], u = ub - 2^23.
// Affine (TexAffine): Q is taken as exactly 1.0 (2^(23+F)) and its gradients as 0, so
// u = U' (rounded to the vertex LSB): U', V' must be the rows interpolated without the
// rhw factor (screen-linear u, v; what rs_viewport must then leave out for the draw).
// Q = 0 (a pixel whose rhw rounds to 0) is taken as one LSB.
//
// Level of detail. With the quotient rule (U' = ub Q / 2^23):
//     du/dx = 2^(F-16-19) N_ux / Q,   N_ux = 2^23 Ux - ub Qx   (likewise dv/dx, du/dy, dv/dy),
// exact integers (TEX_NUM_BITS, signed), scaled to texels by 2^log2_w (u) and 2^log2_h (v):
//     a_x = |N_ux| 2^log2_w,  b_x = |N_vx| 2^log2_h,  rho_x = max(a_x, b_x) + min(a_x, b_x) / 2,
// within Vulkan's max(|du/dx|, |dv/dx|) <= rho_x <= sqrt(2) (|du/dx| + |dv/dx|) (max + min / 2
// <= sqrt(2) (max + min)), at most 12 % above the length sqrt(a^2 + b^2); rho = max(rho_x,
// rho_y), and
//     lambda = log2 rho + log2 r - shift + (F - 16 - 19),
// each log2 as floor(log2) (a leading-one detector) plus the chord of log2 over the
// mantissa's segment (table TEX_LOG2: 33 entries of 2^-16; the chord is below log2 by at
// most 11.5 units), 16 fraction bits, then rounded half up to 8: |lambda - log2(rho 2^-31 / Q)|
// <= 0.62 LSB of 2^-8 (docs/texture.md, "Level of detail"). lambda + lod_bias is clamped to
// lod_min, then to lod_max (lod_max wins where lod_min > lod_max); rho = 0 (no change of u, v:
// magnification) gives lod_min.
//
// Pipeline: rs_recip (its stages carry the fragment's other fields and user_i as user
// bits), then stage A (the quotients, log2 of 1/Q), stage B (numerators, rho), stage C
// (lambda, bias, clamp; the output register): latency recip_latency + 3 = 9 clocks, one
// fragment a clock. A stage loads when it is empty or its beat moves on, so a stall
// propagates back stage by stage and bubbles close up. state_i is read at the input
// (proj), stage B (log2_w, log2_h) and stage C (bias, clamp): it must stay still while
// busy_o is high (the draw's state, latched by whoever integrates the unit).
module rs_tex_coord
  import rs_pkg::*;
  import rs_recip_pkg::*;
#(
  parameter type user_t = logic  // carried beside each fragment, unchanged
) (
  input  logic       clk_i,
  input  logic       rst_ni,
  input  tex_state_t state_i,  // static while busy_o
  input  logic       valid_i,  // a fragment offered; holds with frag_i and user_i until taken
  output logic       ready_o,  // taken when valid_i && ready_o
  input  tex_frag_t  frag_i,
  input  user_t      user_i,
  output logic       valid_o,  // a result offered; holds until taken
  input  logic       ready_i,
  output tex_coord_t tex_o,
  output user_t      user_o,   // user_i of that fragment
  output logic       busy_o    // a fragment is in the pipeline
);

  // ---------------------------------------------------------------------------
  // Parameter and format limits
  // ---------------------------------------------------------------------------
  // The formats this unit's arithmetic is written for (rs_formats.def). TEX_RECIP_BITS >= 30:
  // the reciprocal's error e ub < 2^24 2^-(TEX_RECIP_BITS-2) is then at most 1/16 LSB of ub;
  // at most 64 - TEX_IN_BITS, the model's 64-bit product U' r.
  if (TEX_RECIP_BITS < 30 || TEX_RECIP_BITS + TEX_IN_BITS > 64) begin : g_bad_recip_bits
    $fatal(1, "rs_tex_coord: TEX_RECIP_BITS %0d is not in 30 .. 64 - TEX_IN_BITS = %0d",
           TEX_RECIP_BITS, 64 - TEX_IN_BITS);
  end
  if (TEXCOORD_BITS != TEX_COORD_INT_BITS + TEX_COORD_FRAC_BITS) begin : g_bad_texcoord
    $fatal(1, "rs_tex_coord: TEXCOORD_BITS %0d is not TEX_COORD_INT_BITS + TEX_COORD_FRAC_BITS",
           TEXCOORD_BITS);
  end
  if (TEX_LOG2_ENTRIES != (1 << TEX_LOG2_SEG_BITS) + 1) begin : g_bad_log2_table
    $fatal(1, "rs_tex_coord: TEX_LOG2 has %0d entries, not 2^TEX_LOG2_SEG_BITS + 1",
           TEX_LOG2_ENTRIES);
  end

  localparam int unsigned Rb      = TEX_RECIP_BITS;
  localparam int unsigned ShiftW  = recip_shift_bits(TEX_IN_BITS, Rb);
  localparam int unsigned ProdW   = TEX_IN_BITS + Rb + 1;  // U' r plus its rounding half
  localparam int unsigned MantW   = TEX_LOG2_SEG_BITS + TEX_LOG2_INTERP_BITS;
  localparam int unsigned LogW    = 32;                     // signed log2 values, 2^-16 units
  localparam int unsigned MagW    = TEX_NUM_BITS - 1;       // |N|
  localparam int          Scale   = TEX_IN_FRAC_BITS - ATTR_FRAC_BITS - TEX_COORD_FRAC_BITS;
  localparam int unsigned LodDrop = TEX_LOG2_FRAC_BITS - LOD_FRAC_BITS;

  typedef logic        [TEXCOORD_BITS-1:0] coord_t;   // ub = (u + 16) 2^19
  typedef logic signed [ATTR_BITS-1:0]     grad_t;
  typedef logic signed [LogW-1:0]          log_t;
  typedef logic        [TEX_RHO_BITS-1:0]  rho_t;

  // What travels through the reciprocal beside Q.
  typedef struct packed {
    user_t                  user;
    logic [TEX_IN_BITS-1:0] u;
    logic [TEX_IN_BITS-1:0] v;
    grad_t                  u_dx, u_dy, v_dx, v_dy, q_dx, q_dy;
  } carry_t;

  // ---------------------------------------------------------------------------
  // The log2 of x > 0 in 2^-16 units: floor(log2 x) and the chord over its mantissa
  // (rs_tex_log2() in the model). 0 for x = 0.
  // ---------------------------------------------------------------------------
  function automatic log_t log2_fix(rho_t x);
    int unsigned                     p;
    logic [MantW-1:0]                m;  // the mantissa below its leading one
    logic [TEX_LOG2_SEG_BITS-1:0]    idx;
    logic [TEX_LOG2_INTERP_BITS-1:0] f;
    int                              lo, hi;
    p = 0;
    for (int unsigned i = 0; i < TEX_RHO_BITS; i++) begin
      if (x[i]) p = i;
    end
    if (p >= MantW) m = MantW'(x >> (p - MantW));
    else            m = MantW'(x << (MantW - p));
    idx = m[MantW-1 -: TEX_LOG2_SEG_BITS];
    f   = m[TEX_LOG2_INTERP_BITS-1:0];
    lo  = TEX_LOG2_VAL[int'(idx)];
    hi  = TEX_LOG2_VAL[int'(idx) + 1];
    return (log_t'(p) <<< TEX_LOG2_FRAC_BITS) + log_t'(lo)
         + log_t'(((hi - lo) * int'({1'b0, f})) >>> TEX_LOG2_INTERP_BITS);
  endfunction

  // ---------------------------------------------------------------------------
  // Input: the divisor (1.0 in affine mode, 0 as one LSB) into the reciprocal
  // ---------------------------------------------------------------------------
  logic                   affine;
  logic [TEX_IN_BITS-1:0] den;
  carry_t                 carry_in;
  assign affine = state_i.proj == TexAffine;

  always_comb begin
    den = frag_i.q == '0 ? TEX_IN_BITS'(1) : frag_i.q;
    if (affine) den = TEX_IN_BITS'(1) << (RHW_FRAC_BITS + TEX_IN_FRAC_BITS);
    carry_in.user = user_i;
    carry_in.u    = frag_i.u;
    carry_in.v    = frag_i.v;
    carry_in.u_dx = frag_i.u_dx;
    carry_in.u_dy = frag_i.u_dy;
    carry_in.v_dx = frag_i.v_dx;
    carry_in.v_dy = frag_i.v_dy;
    carry_in.q_dx = affine ? '0 : frag_i.q_dx;
    carry_in.q_dy = affine ? '0 : frag_i.q_dy;
  end

  logic              rcp_valid, rcp_ready, rcp_busy, rcp_active;
  logic [Rb-1:0]     rcp_r;
  logic [ShiftW-1:0] rcp_shift;
  carry_t            rcp_carry;

  rs_recip #(
    .DEN_W     (TEX_IN_BITS),
    .RECIP_BITS(Rb),
    .user_t    (carry_t)
  ) u_recip (
    .clk_i,
    .rst_ni,
    .valid_i (valid_i),
    .ready_o (ready_o),
    .den_i   (den),
    .user_i  (carry_in),
    .valid_o (rcp_valid),
    .ready_i (rcp_ready),
    .recip_o (rcp_r),
    .shift_o (rcp_shift),
    .user_o  (rcp_carry),
    .busy_o  (rcp_busy),
    .active_o(rcp_active)
  );

  // ---------------------------------------------------------------------------
  // Stage control of A, B, C (rs_pipe_ctrl): stage s loads when offered and free to
  // move (empty, or its beat moves on).
  // ---------------------------------------------------------------------------
  logic [2:0] load;
  logic       ctrl_busy, ctrl_active;

  rs_pipe_ctrl #(
    .STAGES(3)
  ) u_ctrl (
    .clk_i,
    .rst_ni,
    .valid_i (rcp_valid),
    .ready_o (rcp_ready),
    .valid_o,
    .ready_i,
    .load_o  (load),
    .busy_o  (ctrl_busy),
    .active_o(ctrl_active)
  );

  assign busy_o = rcp_busy || ctrl_busy;

  // A lint sink, not traced: the activity of the reciprocal and the stages
  // (rs_texture gates this unit by busy_o).
  /* verilator tracing_off */
  logic unused_activity;
  assign unused_activity = rcp_active ^ ctrl_active;
  /* verilator tracing_on */

  // ---------------------------------------------------------------------------
  // Stage A: ub = round(2^23 U' / Q), vb likewise, saturated; log2(1/Q) = log2 r - shift
  // ---------------------------------------------------------------------------
  coord_t a_ub_q, a_vb_q;
  log_t   a_lrq_q;
  grad_t  a_u_dx_q, a_u_dy_q, a_v_dx_q, a_v_dy_q, a_q_dx_q, a_q_dy_q;
  user_t  a_user_q;

  function automatic coord_t quotient(logic [TEX_IN_BITS-1:0] num, logic [Rb-1:0] r,
                                      logic [ShiftW-1:0] shift);
    logic [ProdW-1:0] p;
    int unsigned      sh;
    sh = int'(shift) - RHW_FRAC_BITS;
    p  = (ProdW'(num) * ProdW'(r) + (ProdW'(1) << (sh - 1))) >> sh;
    if (p > ProdW'({TEXCOORD_BITS{1'b1}})) return '1;
    return coord_t'(p);
  endfunction

  always_ff @(posedge clk_i) begin
    if (load[0]) begin
      a_ub_q   <= quotient(rcp_carry.u, rcp_r, rcp_shift);
      a_vb_q   <= quotient(rcp_carry.v, rcp_r, rcp_shift);
      a_lrq_q  <= log2_fix(rho_t'(rcp_r)) - (log_t'(rcp_shift) <<< TEX_LOG2_FRAC_BITS);
      a_u_dx_q <= rcp_carry.u_dx;
      a_u_dy_q <= rcp_carry.u_dy;
      a_v_dx_q <= rcp_carry.v_dx;
      a_v_dy_q <= rcp_carry.v_dy;
      a_q_dx_q <= rcp_carry.q_dx;
      a_q_dy_q <= rcp_carry.q_dy;
      a_user_q <= rcp_carry.user;
    end
  end

  // ---------------------------------------------------------------------------
  // Stage B: N = 2^23 U'_d - ub Q_d for the four derivatives, scaled by the sides; rho
  // ---------------------------------------------------------------------------
  coord_t b_ub_q, b_vb_q;
  log_t   b_lrq_q;
  rho_t   b_rho_q;
  user_t  b_user_q;

  // |2^23 g - c qd|, |N| < 2^(TEX_NUM_BITS-1).
  function automatic logic [MagW-1:0] num_mag(grad_t g, coord_t c, grad_t qd);
    logic signed [TEX_NUM_BITS-1:0] n;
    n = (TEX_NUM_BITS'(g) <<< RHW_FRAC_BITS)
      - TEX_NUM_BITS'($signed({1'b0, c})) * TEX_NUM_BITS'(qd);
    return MagW'(n[TEX_NUM_BITS-1] ? -n : n);
  endfunction

  // rho of one axis: max(a, b) + min(a, b) / 2, a = |N_u| 2^log2_w, b = |N_v| 2^log2_h.
  function automatic rho_t axis_rho(logic [MagW-1:0] nu, logic [MagW-1:0] nv);
    rho_t a, b;
    a = rho_t'(nu) << state_i.log2_w;
    b = rho_t'(nv) << state_i.log2_h;
    return a > b ? a + (b >> 1) : b + (a >> 1);
  endfunction

  always_ff @(posedge clk_i) begin
    if (load[1]) begin
      automatic rho_t rx = axis_rho(num_mag(a_u_dx_q, a_ub_q, a_q_dx_q),
                                    num_mag(a_v_dx_q, a_vb_q, a_q_dx_q));
      automatic rho_t ry = axis_rho(num_mag(a_u_dy_q, a_ub_q, a_q_dy_q),
                                    num_mag(a_v_dy_q, a_vb_q, a_q_dy_q));
      b_rho_q  <= rx > ry ? rx : ry;
      b_ub_q   <= a_ub_q;
      b_vb_q   <= a_vb_q;
      b_lrq_q  <= a_lrq_q;
      b_user_q <= a_user_q;
    end
  end

  // ---------------------------------------------------------------------------
  // Stage C: lambda = log2 rho + log2(1/Q) + Scale, rounded to 8.8; bias; clamp
  // ---------------------------------------------------------------------------
  tex_coord_t c_tex_q;
  user_t      c_user_q;

  always_ff @(posedge clk_i) begin
    if (load[2]) begin
      automatic log_t l16 = log2_fix(b_rho_q) + b_lrq_q + (log_t'(Scale) <<< TEX_LOG2_FRAC_BITS);
      automatic log_t lam = (l16 + (log_t'(1) <<< (LodDrop - 1))) >>> LodDrop;
      automatic log_t lo  = log_t'(state_i.lod_min);
      automatic log_t hi  = log_t'(state_i.lod_max);
      automatic log_t lod = lam + log_t'(state_i.lod_bias);
      if (b_rho_q == '0 || lod < lo) lod = lo;
      if (lod > hi) lod = hi;
      c_tex_q.u   <= $signed({1'b0, b_ub_q}) - (TEX_COORD_BITS)'(TEX_COORD_BIAS);
      c_tex_q.v   <= $signed({1'b0, b_vb_q}) - (TEX_COORD_BITS)'(TEX_COORD_BIAS);
      c_tex_q.lod <= LOD_BITS'(lod);
      c_user_q    <= b_user_q;
    end
  end

  assign tex_o  = c_tex_q;
  assign user_o = c_user_q;

endmodule
