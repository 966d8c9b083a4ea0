// rs_shade: the fragment shading unit. Per fragment three interpolated vectors
// N, L, V (world space, not unit length) and a base colour in (the fragment's,
// Gouraud-interpolated or from the texture unit), its shaded colour out:
//   ShadeGouraud: the base colour unchanged (nothing evaluated);
//   ShadePhong:   c = ka La + (kd max(N.L, 0) + ks max(N.H, 0)^shine) Le per
//                 channel R, G, B, clamped to 1, on N, L, V renormalized per
//                 fragment, H = normalize(L + V) (Blinn-Phong);
//   ShadeToon:    0 (the outline) where |N.V| < 0.2, else y kd, y = 1 where
//                 N.L > 1/2, else 1/2.
// kd is the base colour (state_i.kd_from_base) or the state's constant kd; alpha
// is the base's, unchanged. The mode code 3 (not yet defined) acts as Gouraud.
//
// Formats (rtl/rs_formats.def, "Shading"). n_i, l_i, v_i: shade_vec_t, each
//   component u a biased UNORM of NORMAL_BITS bits (10 to 16), n = 2 u / D - 1,
//   D = 2^NORMAL_BITS - 1. base_i, color_o: rgba8_t. state_i: shade_state_t, its
//   colours ambient (ka La premultiplied), kd, ks, le (Le) UNORM8 RGB standing for
//   value / 255, shine an integer s in 0 .. 255 (0: x^0 = 1 where N.H > 0).
//
// Arithmetic, fixed point throughout (every width a .def constant of NORMAL_BITS):
//   Normalizing n is normalizing a = 2 u - D, odd, so |a|^2 >= 3: no input vector
//   has length 0 (the middle codes give a = +-1, the direction (+-1, +-1, +-1)).
//   1 / |a|: k = floor(floor(log2 |a|^2) / 2), m = |a|^2 / 4^k in [1, 4) (exact),
//     y0 = the chord of m^-1/2 between entries j, j + 1 of SHADE_RSQ (96 segments of
//     2^-5; above m^-1/2 by at most 2^-13.4 relatively), y1 = y0 (3 - m y0^2) / 2
//     (one Newton-Raphson step: 1.5 eps0^2 < 2^-26.2, plus the truncations):
//     |y1 sqrt(m) - 1| < 2^-25 (measured 2^-25.95 over every |a|^2 of 10 bits).
//   c = round(|a| y1 2^(24 - 28 - k)) with a's sign: Q1.24 components within
//     2^-24 of a / |a| (measured 2^-24.5), a and -a giving c and -c.
//   N.L, N.V, N.(L + V) = N.L + N.V and |L + V|^2: exact sums of the components'
//     products, 48 fraction bits; N.L, N.V within 2^-22 of the exact cosines
//     (measured 2^-23.4). max(N.L, 0) and |N.V| rounded to Q1.16.
//   x^s, x = N.H = N.(L + V) / |L + V|, as 2^-u, u = s t, t = -log2 x =
//     (log2 |L + V|^2) / 2 + 24 - log2 N.(L + V) (dot units: no division, no second
//     square root), clamped to [0, 32). log2 X = floor(log2 X) + the chord of
//     log2(1 + f) over 256 segments (SHADE_LOG2; below it by at most 2^-18.5),
//     2^-u = 2^-floor(u) times the chord of 2^-f over 64 segments (SHADE_EXP2; above
//     it by at most 2^-15 relatively), rounded to Q1.16. x^s is off by at most
//     s x^s ln 2 (2^-18.5 + 2^-23) + 2^-15 x^s + 2^-17: 0.12 LSB at shine 255, 0.06
//     at 128 (measured 0.120 and 0.061). N.(L + V) <= 0 gives 0, and so does
//     |L + V| < 2^-20 (L = -V up to rounding: H undefined).
//   Per channel, in integers: W = kd nl + ks p (nl, p in Q1.16), X = W Le + 255 2^16
//     ka La = 255 2^16 (255 c), the channel round(X / (255 2^16)) by
//     (X + X >> 8 + X >> 16 + X >> 24 + 2^23) >> 24 (within 2^-20 LSB of the exact
//     quotient), clamped to 255.
//   Toon: y kd with y = 1 where the Q1.16 N.L > SHADE_TOON_LIT (1/2), (kd + 1) >> 1
//     otherwise, 0 where the Q1.16 |N.V| < SHADE_TOON_EDGE (13107 = 0.2 - 3.05e-6).
//
// Accuracy (tests/precision/shade_test.cpp), against the formula in double precision
// on the same decoded inputs, |L + V| >= 2^-8: the error before the final rounding is
// below 0.25 LSB (x^s 0.12, the rest < 0.01), so every channel is within 0.75 LSB of
// 255 c (the spec: 1 LSB on 99.9 %, 2 LSB on all; measured max 0.554 LSB, every
// channel within 1 LSB, shine 1 .. 255). Where L is within 2^-8 of -V (0.2 degrees)
// the direction of L + V is ill-conditioned (its components' 2^-24 over |L + V|) and
// no bound is claimed; the channel stays in [0, 255] (no overflow: every width holds
// its range). Toon: the Q1.16 N.L and |N.V| are within 2^-17 + 2^-22 of the exact
// ones and SHADE_TOON_EDGE within 3.05e-6 of 0.2, so a fragment whose exact N.L or
// |N.V| is within 2^-16 of its threshold may go either way; every other one is
// decided as the exact values decide it, its channel within 1/2 LSB of y kd.
//
// state_i is static while busy_o is high (the draw's state, latched by whoever
// integrates the unit); a register loads it with each beat that enters, and the
// stages read that register. user_i travels beside each beat unchanged.
//
// Pipeline: 18 stages, each a register with a valid bit, taking a beat when empty or
// when its own moves on (a stall at the output propagates back stage by stage;
// ready_o depends combinationally on ready_i). Stage A registers the vectors as they
// come; each later stage's arithmetic is an always_comb in front of its registers,
// which load only for the modes that need them (none in Gouraud, the x^s and colour
// stages only in Phong). Three parts are
// submodules, the stage control (rs_pipe_ctrl), the beat's travelling fields and the
// colour stages P to R are here:
//   rs_shade_norm  A .. H, normalizing N, L, V
//   rs_shade_dot   I, J, the dot products, N.L in Q1.16 and the toon flags
//   rs_shade_pow   J .. O, x^s by log2 and exp2
//   A  the components u (N, L, V)            J  N.L, |N.V| to Q1.16, the toon flags;
//   B  a = 2 u - D, |a|^2; k and m              log2 inputs normalized (leading one)
//   C  SHADE_RSQ: the chord's ends            K  SHADE_LOG2: the chords' ends (2)
//   D  y0, the chord                          L  the chords, t
//   E  y0^2                                   M  u = s t
//   F  3 - m y0^2                             N  SHADE_EXP2: the chord's ends
//   G  y1                                     O  the chord, shift: x^s in Q1.16
//   H  the components c = a y1 2^-k           P  W = kd nl + ks p
//   I  the dot products, |L + V|^2            Q  X = W Le + 255 2^16 ka La
//                                             R  the rounding, clamp, toon, mode
// One fragment a clock sustained. Latency 18 clocks (tests/rtl/shade_test.cpp checks both).
//
// Cost, at NORMAL_BITS = 10 (widths in bits):
//   Tables: SHADE_RSQ 97 x 29 (read at two neighbouring entries, three times a clock:
//     one copy per vector), SHADE_LOG2 257 x 25 (two lookups of two entries),
//     SHADE_EXP2 65 x 25 (one lookup of two); 12.8 kbit as ROMs split even / odd.
//   Multipliers: B 9 squarers 11; D 3 of 23 x 14; E 3 squarers 29; F 3 of 22 x 29;
//     G 3 of 29 x 30; H 9 of 10 x 29; I 6 of 26 x 26 and 3 squarers 27; L 2 of 17 x 16;
//     M 1 of 30 x 8; O 1 of 18 x 14; P 6 of 8 x 17; Q 3 of 25 x 8 (52 in all; 255 2^16 ka La
//     by a shift and a subtraction).
//   Leading-one detectors and shifters: 3 of 22 bits (B), 2 of 52 bits (J); right
//   shifts: 9 of 40 bits by k (H), 1 of 25 bits by floor(u) (O). Adders: the sums of
//   the dot products (I), the log2s' and t (L), the 1/255 series (R).
//   Flops: about 2890 of arithmetic: A 90, B 177, C 393, D 264, E 351, F 288, G 198,
//   H 234, I 206, J 80, K 164, L 50, M 58, N 89, O 36, P 77, Q 104, R 32; plus 18 valid
//   bits, 17 base colours (544), the state (107) and 18 x user_t.
module rs_shade
  import rs_pkg::*;
  import rs_shade_pkg::*;
#(
  parameter type user_t = logic  // carried beside each beat, unchanged
) (
  input  logic         clk_i,
  input  logic         rst_ni,

  input  shade_state_t state_i,  // static while busy_o

  input  logic         valid_i,  // holds with n_i, l_i, v_i, base_i, user_i until taken
  output logic         ready_o,  // taken when valid_i && ready_o
  input  shade_vec_t   n_i,      // the interpolated normal
  input  shade_vec_t   l_i,      // the interpolated direction to the light
  input  shade_vec_t   v_i,      // the interpolated direction to the eye
  input  rgba8_t       base_i,   // the fragment's colour (Gouraud, or the texture unit's)
  input  user_t        user_i,

  output logic         valid_o,  // the shaded colour offered; holds until taken
  input  logic         ready_i,
  output rgba8_t       color_o,
  output user_t        user_o,

  output logic         busy_o    // a beat in the pipeline
);

  // ---------------------------------------------------------------------------
  // Widths: what the arithmetic below assumes of the package's constants.
  // ---------------------------------------------------------------------------
  if (NORMAL_BITS < 10 || NORMAL_BITS > 16) begin : g_bad_normal_bits
    $fatal(1, "rs_shade: NORMAL_BITS (%0d) must be 10 to 16", NORMAL_BITS);
  end
  if (SHADE_NORMAL_ONE != (1 << NORMAL_BITS) - 1 || SHADE_COMP_BITS != NORMAL_BITS + 1
      || SHADE_SQ_BITS != 2 * NORMAL_BITS + 2 || SHADE_SQ_FRAC_BITS != 2 * NORMAL_BITS
      || (1 << SHADE_K_BITS) <= NORMAL_BITS) begin : g_bad_vec_widths
    $fatal(1, "rs_shade: SHADE_COMP_BITS %0d, SHADE_SQ_BITS %0d, SHADE_SQ_FRAC_BITS %0d ",
           SHADE_COMP_BITS, SHADE_SQ_BITS, SHADE_SQ_FRAC_BITS,
           "or SHADE_K_BITS %0d do not fit NORMAL_BITS %0d", SHADE_K_BITS, NORMAL_BITS);
  end
  if (SHADE_RSQ_ENTRIES != (3 << SHADE_RSQ_SEG_BITS) + 1
      || SHADE_SQ_FRAC_BITS < SHADE_RSQ_SEG_BITS + SHADE_RSQ_INTERP_BITS
      || SHADE_RSQ_BITS != SHADE_RSQ_FRAC_BITS + 1 || SHADE_RSQ_FRAC_BITS <= SHADE_VEC_FRAC_BITS
      || SHADE_SQ_BITS + SHADE_RSQ_BITS > 64) begin : g_bad_rsq
    $fatal(1, "rs_shade: SHADE_RSQ (%0d entries, %0d segment bits, %0d weight bits, ",
           SHADE_RSQ_ENTRIES, SHADE_RSQ_SEG_BITS, SHADE_RSQ_INTERP_BITS,
           "%0d fraction bits) does not fit m's %0d fraction bits", SHADE_RSQ_FRAC_BITS,
           SHADE_SQ_FRAC_BITS);
  end
  if (SHADE_VEC_BITS < SHADE_VEC_FRAC_BITS + 2 || SHADE_DOT_FRAC_BITS != 2 * SHADE_VEC_FRAC_BITS
      || SHADE_DOT_BITS < SHADE_DOT_FRAC_BITS + 3 || SHADE_NH_BITS < SHADE_DOT_FRAC_BITS + 4
      || SHADE_HH_BITS < SHADE_DOT_FRAC_BITS + 4 || SHADE_LOG_IN_BITS < SHADE_HH_BITS
      || SHADE_LOG_IN_BITS < SHADE_NH_BITS || (1 << SHADE_LOG_E_BITS) < SHADE_LOG_IN_BITS)
  begin : g_bad_dots
    $fatal(1, "rs_shade: the dot product widths (%0d, %0d, %0d, %0d) ",
           SHADE_DOT_BITS, SHADE_NH_BITS, SHADE_HH_BITS, SHADE_LOG_IN_BITS,
           "do not hold Q1.%0d components' products", SHADE_VEC_FRAC_BITS);
  end
  if (SHADE_LOG2_ENTRIES != (1 << SHADE_LOG_SEG_BITS) + 1
      || SHADE_EXP2_ENTRIES != (1 << SHADE_EXP_SEG_BITS) + 1
      || SHADE_LOG_IN_BITS - 1 < SHADE_LOG_SEG_BITS + SHADE_LOG_INTERP_BITS
      || SHADE_LOG_FRAC_BITS + 1 < SHADE_EXP_SEG_BITS + SHADE_EXP_INTERP_BITS
      || SHADE_POW_T_BITS != SHADE_POW_T_INT_BITS + SHADE_LOG_FRAC_BITS + 1
      || SHADE_POW_U_BITS != SHADE_POW_T_BITS + SHADE_SHINE_BITS
      || SHADE_EXP_FRAC_BITS < SHADE_POW_FRAC_BITS || SHADE_POW_FRAC_BITS != SHADE_NL_FRAC_BITS
      || SHADE_LOG_FRAC_BITS > 28 || SHADE_EXP_FRAC_BITS > 29) begin : g_bad_pow
    $fatal(1, "rs_shade: the x^s widths (SHADE_LOG2 %0d entries, SHADE_EXP2 %0d, ",
           SHADE_LOG2_ENTRIES, SHADE_EXP2_ENTRIES,
           "t %0d bits, u %0d bits) do not fit", SHADE_POW_T_BITS, SHADE_POW_U_BITS);
  end
  if (SHADE_W_BITS < COLOR_BITS + SHADE_NL_FRAC_BITS + 1
      || SHADE_X_BITS < 2 * COLOR_BITS + SHADE_NL_FRAC_BITS + 2
      || SHADE_OUT_SHIFT != COLOR_BITS + SHADE_NL_FRAC_BITS || SHADE_OUT_BITS < COLOR_BITS + 2)
  begin : g_bad_colour
    $fatal(1, "rs_shade: SHADE_W_BITS %0d, SHADE_X_BITS %0d, SHADE_OUT_SHIFT %0d ",
           SHADE_W_BITS, SHADE_X_BITS, SHADE_OUT_SHIFT,
           "or SHADE_OUT_BITS %0d do not fit COLOR_BITS %0d", SHADE_OUT_BITS, COLOR_BITS);
  end

  localparam int unsigned Stages   = SHADE_LATENCY;
  localparam int unsigned ColorOne = (1 << COLOR_BITS) - 1;

  typedef logic [SHADE_W_BITS-1:0]   w_t;
  typedef logic [SHADE_X_BITS-1:0]   x_t;
  typedef logic [SHADE_OUT_BITS-1:0] out_t;
  typedef logic [COLOR_BITS-1:0]     chan_t;

  // The modes' needs: the vectors and dot products for Phong and toon, x^s and
  // the colour sums for Phong alone. The stages read the state as state_q holds
  // it, loaded with each beat that enters (state_i is static while busy_o, so
  // every beat inside has that state); only stage A and state_q read state_i.
  // Then every stage's logic changes only in this unit's clocks: a simulator
  // evaluates logic that reads another clock's register in each of its clocks.
  shade_state_t state_q;
  logic         enter_shading, phong, shading;
  assign enter_shading = state_i.mode == ShadePhong || state_i.mode == ShadeToon;
  assign phong         = state_q.mode == ShadePhong;
  assign shading       = phong || state_q.mode == ShadeToon;

  // ---------------------------------------------------------------------------
  // Stage control (rs_pipe_ctrl): stage s loads its registers when load[s].
  // ---------------------------------------------------------------------------
  logic [Stages-1:0] load;
  logic              ctrl_active;

  rs_pipe_ctrl #(
    .STAGES(Stages)
  ) u_ctrl (
    .clk_i,
    .rst_ni,
    .valid_i,
    .ready_o,
    .valid_o,
    .ready_i,
    .load_o  (load),
    .busy_o,
    .active_o(ctrl_active)
  );

  // A lint sink, not traced: rs_shading gates this unit by its busy and the offered beat.
  /* verilator tracing_off */
  logic unused_ctrl_active;
  assign unused_ctrl_active = ctrl_active;
  /* verilator tracing_on */

  // The user bits beside every stage, the base colour beside every stage up to the
  // last (R, whose colour register holds what it became).
  // The user bits a register of their own per stage (g_user[s].q): in an
  // array written element by element, a simulator clears a wide copy of each
  // element's next value in every clock (docs/performance.md).
  rgba8_t base_q [Stages-1];

  always_ff @(posedge clk_i) begin
    if (load[0]) state_q <= state_i;
  end

  always_ff @(posedge clk_i) begin
    if (load[0]) base_q[0] <= base_i;
    for (int unsigned s = 1; s < Stages - 1; s++) begin
      if (load[s]) base_q[s] <= base_q[s-1];
    end
  end

  for (genvar s = 0; s < Stages; s++) begin : g_user
    user_t q;
    if (s == 0) begin : g_first
      always_ff @(posedge clk_i) begin
        if (load[s]) q <= user_i;
      end
    end else begin : g_next
      always_ff @(posedge clk_i) begin
        if (load[s]) q <= g_user[s-1].q;
      end
    end
  end

  // ---------------------------------------------------------------------------
  // A .. H: N, L, V normalized
  // ---------------------------------------------------------------------------
  vec_t h_c [3][3];

  rs_shade_norm u_norm (
    .clk_i,
    .load_i(load[7:0]),
    .en_a_i(enter_shading),
    .en_i  (shading),
    .n_i,
    .l_i,
    .v_i,
    .c_o   (h_c)
  );

  // ---------------------------------------------------------------------------
  // I, J: the dot products; N.L in Q1.16 and the toon flags
  // ---------------------------------------------------------------------------
  nh_t  i_nh;
  hh_t  i_hh;
  q16_t j_nl;
  logic j_lit, j_outline;

  rs_shade_dot u_dot (
    .clk_i,
    .load_i   (load[9:8]),
    .en_i     (shading),
    .c_i      (h_c),
    .nh_o     (i_nh),
    .hh_o     (i_hh),
    .nl_o     (j_nl),
    .lit_o    (j_lit),
    .outline_o(j_outline)
  );

  // ---------------------------------------------------------------------------
  // J .. O: x^s
  // ---------------------------------------------------------------------------
  q16_t o_p;

  rs_shade_pow u_pow (
    .clk_i,
    .load_i (load[14:9]),
    .en_i   (phong),
    .nh_i   (i_nh),
    .hh_i   (i_hh),
    .shine_i(state_q.shine),
    .p_o    (o_p)
  );

  // ---------------------------------------------------------------------------
  // K .. Q: N.L and the toon flags travel with every shaded beat (toon reads the
  // flags at R, Phong N.L at P)
  // ---------------------------------------------------------------------------
  q16_t k_nl_q, l_nl_q, m_nl_q, n_nl_q, o_nl_q;
  logic k_lit_q, l_lit_q, m_lit_q, n_lit_q, o_lit_q, p_lit_q, q_lit_q;
  logic k_outline_q, l_outline_q, m_outline_q, n_outline_q, o_outline_q, p_outline_q, q_outline_q;

  always_ff @(posedge clk_i) begin
    if (shading) begin
      if (load[10]) {k_nl_q, k_lit_q, k_outline_q} <= {j_nl, j_lit, j_outline};
      if (load[11]) {l_nl_q, l_lit_q, l_outline_q} <= {k_nl_q, k_lit_q, k_outline_q};
      if (load[12]) {m_nl_q, m_lit_q, m_outline_q} <= {l_nl_q, l_lit_q, l_outline_q};
      if (load[13]) {n_nl_q, n_lit_q, n_outline_q} <= {m_nl_q, m_lit_q, m_outline_q};
      if (load[14]) {o_nl_q, o_lit_q, o_outline_q} <= {n_nl_q, n_lit_q, n_outline_q};
      if (load[15]) {p_lit_q, p_outline_q} <= {o_lit_q, o_outline_q};
      if (load[16]) {q_lit_q, q_outline_q} <= {p_lit_q, p_outline_q};
    end
  end

  // ---------------------------------------------------------------------------
  // P: W = kd nl + ks p per channel; kd of a channel is the base colour's
  // (kd_from_base) or the state's
  // ---------------------------------------------------------------------------
  function automatic chan_t kd_of(logic from_base, chan_t base_c, chan_t state_c);
    return from_base ? base_c : state_c;
  endfunction

  w_t p_w_d [3], p_w_q [3];

  always_comb begin
    chan_t ks [3], kd [3];
    ks = '{state_q.ks.r, state_q.ks.g, state_q.ks.b};
    kd = '{kd_of(state_q.kd_from_base, base_q[14].r, state_q.kd.r),
           kd_of(state_q.kd_from_base, base_q[14].g, state_q.kd.g),
           kd_of(state_q.kd_from_base, base_q[14].b, state_q.kd.b)};
    for (int unsigned c = 0; c < 3; c++) begin
      p_w_d[c] = w_t'(kd[c]) * w_t'(o_nl_q) + w_t'(ks[c]) * w_t'(o_p);
    end
  end

  // ---------------------------------------------------------------------------
  // Q: X = W Le + 255 2^16 ka La per channel
  // ---------------------------------------------------------------------------
  x_t q_x_d [3], q_x_q [3];

  always_comb begin
    chan_t le [3], amb [3];
    le  = '{state_q.le.r, state_q.le.g, state_q.le.b};
    amb = '{state_q.ambient.r, state_q.ambient.g, state_q.ambient.b};
    for (int unsigned c = 0; c < 3; c++) begin
      x_t a;
      a        = x_t'(amb[c]) << SHADE_NL_FRAC_BITS;
      q_x_d[c] = x_t'(p_w_q[c]) * x_t'(le[c]) + (a << COLOR_BITS) - a;
    end
  end

  // ---------------------------------------------------------------------------
  // R: the channel (Phong: round(X / (255 2^16)) clamped; toon: 0, kd or kd / 2
  // rounded up; Gouraud: the base), alpha the base's
  // ---------------------------------------------------------------------------
  rgba8_t r_color_d, r_color_q;

  always_comb begin
    chan_t  out [3], bc [3], sc [3];
    rgba8_t base;
    base = base_q[16];
    bc   = '{base.r, base.g, base.b};
    sc   = '{state_q.kd.r, state_q.kd.g, state_q.kd.b};
    for (int unsigned c = 0; c < 3; c++) begin
      x_t    x, y;
      out_t  q;
      chan_t kd, half;
      x    = q_x_q[c];
      y    = x + (x >> COLOR_BITS) + (x >> (2 * COLOR_BITS)) + (x >> (3 * COLOR_BITS));
      q    = out_t'((y + (x_t'(1) << (SHADE_OUT_SHIFT - 1))) >> SHADE_OUT_SHIFT);
      kd   = kd_of(state_q.kd_from_base, bc[c], sc[c]);
      half = (kd >> 1) + chan_t'(kd[0]);  // (kd + 1) >> 1
      if (phong)        out[c] = q > out_t'(ColorOne) ? chan_t'(ColorOne) : chan_t'(q);
      else if (shading) out[c] = q_outline_q ? '0 : q_lit_q ? kd : half;
      else              out[c] = bc[c];
    end
    r_color_d = '{a: base.a, b: out[2], g: out[1], r: out[0]};
  end

  always_ff @(posedge clk_i) begin
    if (load[15] && phong) p_w_q <= p_w_d;
    if (load[16] && phong) q_x_q <= q_x_d;
    if (load[17])          r_color_q <= r_color_d;
  end

  assign color_o = r_color_q;
  assign user_o  = g_user[Stages-1].q;

  // Cover points: the toon result on each side of both thresholds (N.L > 1/2; |N.V| < 0.2).
  c_toon_lit:     cover property (@(posedge clk_i) disable iff (!rst_ni)
      load[17] && state_q.mode == ShadeToon && !q_outline_q && q_lit_q);
  c_toon_half:    cover property (@(posedge clk_i) disable iff (!rst_ni)
      load[17] && state_q.mode == ShadeToon && !q_outline_q && !q_lit_q);
  c_toon_outline: cover property (@(posedge clk_i) disable iff (!rst_ni)
      load[17] && state_q.mode == ShadeToon && q_outline_q);

endmodule
