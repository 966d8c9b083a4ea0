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
// integrates the unit); the stages read it as the beat passes. user_i travels beside
// each beat unchanged.
//
// Pipeline: 18 stages, each a register with a valid bit, taking a beat when empty or
// when its own moves on (a stall at the output propagates back stage by stage;
// ready_o depends combinationally on ready_i). Each stage's arithmetic sits in the
// enable branch of its registers, evaluated only for the modes that need it (none
// in Gouraud, the x^s and colour stages only in Phong):
//   A  a = 2 u - D and |a|^2 (N, L, V)       J  N.L, |N.V| to Q1.16, the toon flags;
//   B  k and m (leading one, shift)             log2 inputs normalized (leading one)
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
//   Multipliers: A 9 squarers 11; D 3 of 23 x 14; E 3 squarers 29; F 3 of 22 x 29;
//     G 3 of 29 x 30; H 9 of 10 x 29; I 6 of 26 x 26 and 3 squarers 27; L 2 of 17 x 16;
//     M 1 of 30 x 8; O 1 of 18 x 14; P 6 of 8 x 17; Q 3 of 25 x 8 (52 in all; 255 2^16 ka La
//     by a shift and a subtraction).
//   Leading-one detectors and shifters: 3 of 22 bits (B), 2 of 52 bits (J); right
//   shifts: 9 of 40 bits by k (H), 1 of 25 bits by floor(u) (O). Adders: the sums of
//   the dot products (I), the log2s' and t (L), the 1/255 series (R).
//   Flops: about 2970 of arithmetic: A 165, B 177, C 393, D 264, E 351, F 288, G 198,
//   H 234, I 206, J 80, K 164, L 50, M 58, N 89, O 36, P 77, Q 104, R 32; plus 18 valid
//   bits, 17 base colours (544) and 18 x user_t.
module rs_shade
  import rs_pkg::*;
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

  localparam int unsigned Stages = SHADE_LATENCY;
  localparam int unsigned Nb     = NORMAL_BITS;
  localparam int unsigned SqF    = SHADE_SQ_FRAC_BITS;
  localparam int unsigned Rf     = SHADE_RSQ_FRAC_BITS;
  localparam int unsigned Vf     = SHADE_VEC_FRAC_BITS;
  localparam int unsigned Lin    = SHADE_LOG_IN_BITS;
  localparam int unsigned Lf     = SHADE_LOG_FRAC_BITS;
  localparam int unsigned Ef     = SHADE_EXP_FRAC_BITS;
  localparam int unsigned Pf     = SHADE_POW_FRAC_BITS;
  // The mantissa bits a log2 reads, the fraction bits exp2 reads.
  localparam int unsigned LogMW  = SHADE_LOG_SEG_BITS + SHADE_LOG_INTERP_BITS;
  localparam int unsigned ExpFW  = SHADE_EXP_SEG_BITS + SHADE_EXP_INTERP_BITS;
  localparam int unsigned LogW   = Lf + SHADE_LOG_E_BITS + 1;  // log2 X < 2^SHADE_LOG_E_BITS
  localparam int unsigned TsW    = LogW + 2;                   // t, signed, before its clamp
  // The largest floor(u) whose 2^-u rounds to non-zero.
  localparam int unsigned IMax   = Pf + 1;
  localparam int unsigned IW     = $clog2(IMax + 1);           // floor(u) when x^s is not flushed
  localparam int unsigned ColorOne = (1 << COLOR_BITS) - 1;

  typedef logic signed [SHADE_COMP_BITS-1:0] comp_t;  // a = 2 u - D
  typedef logic        [SHADE_SQ_BITS-1:0]   sq_t;    // |a|^2, and m = |a|^2 / 4^k (Q2.SqF)
  typedef logic        [SHADE_K_BITS-1:0]    k_t;
  typedef logic        [SHADE_RSQ_BITS-1:0]  y_t;     // y0, y0^2, y1: Q1.Rf, <= 1.0
  typedef logic        [SHADE_RSQ_BITS:0]    e_t;     // 3 - m y0^2, < 3.0
  typedef logic        [SHADE_RSQ_INTERP_BITS-1:0] rw_t;  // the 1 / sqrt chord's weight
  typedef logic signed [SHADE_VEC_BITS-1:0]  vec_t;   // a normalized component, Q1.Vf
  typedef logic signed [SHADE_DOT_BITS-1:0]  dot_t;   // N.L, N.V
  typedef logic signed [SHADE_NH_BITS-1:0]   nh_t;    // N.(L + V)
  typedef logic        [SHADE_HH_BITS-1:0]   hh_t;    // |L + V|^2
  typedef logic        [Lin-1:0]             lin_t;   // a log2 input
  typedef logic        [SHADE_LOG_E_BITS-1:0] le_t;   // floor(log2 X)
  typedef logic        [LogMW-1:0]           lm_t;    // the bits below X's leading one, for log2
  typedef logic        [SHADE_LOG_INTERP_BITS-1:0] lw_t;
  typedef logic        [Lf:0]                lv_t;    // a SHADE_LOG2 entry or difference, <= 2^Lf
  typedef logic        [LogW-1:0]            log_t;   // log2 X in 2^-Lf units
  typedef logic        [SHADE_POW_T_BITS-1:0] t_t;    // t, 2^-(Lf + 1) units
  typedef logic        [SHADE_POW_U_BITS-1:0] u_t;    // u = s t
  typedef logic        [IW-1:0]              i_t;     // floor(u)
  typedef logic        [SHADE_EXP_INTERP_BITS-1:0] ew_t;
  typedef logic        [Ef:0]                ev_t;    // a SHADE_EXP2 entry or difference, <= 2^Ef
  typedef logic        [SHADE_NL_FRAC_BITS:0] q16_t;  // Q1.16 in [0, 1]
  typedef logic        [SHADE_W_BITS-1:0]    w_t;
  typedef logic        [SHADE_X_BITS-1:0]    x_t;
  typedef logic        [SHADE_OUT_BITS-1:0]  out_t;
  typedef logic        [COLOR_BITS-1:0]      chan_t;

  // The modes' needs: the vectors and dot products for Phong and toon, x^s and
  // the colour sums for Phong alone.
  logic phong, shading;
  assign phong   = state_i.mode == ShadePhong;
  assign shading = phong || state_i.mode == ShadeToon;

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
  // Helpers
  // ---------------------------------------------------------------------------
  // floor(log2 x) of x > 0 (0 for x = 0).
  function automatic k_t sq_log2(sq_t x);
    k_t e;
    e = '0;
    for (int unsigned i = 1; i < SHADE_SQ_BITS; i++) begin
      if (x[i]) e = k_t'(i >> 1);
    end
    return e;
  endfunction

  function automatic le_t in_log2(lin_t x);
    le_t e;
    e = '0;
    for (int unsigned i = 1; i < Lin; i++) begin
      if (x[i]) e = le_t'(i);
    end
    return e;
  endfunction

  // N, L, V as arrays (0: N, 1: L, 2: V) of components (0: x, 1: y, 2: z).
  function automatic comp_t decode(logic [NORMAL_BITS-1:0] u);
    return (comp_t'({1'b0, u}) <<< 1) - comp_t'(SHADE_NORMAL_ONE);
  endfunction

  // ---------------------------------------------------------------------------
  // A: a = 2 u - D and |a|^2
  // ---------------------------------------------------------------------------
  comp_t a_a_q [3][3];
  sq_t   a_sq_q [3];

  always_ff @(posedge clk_i) begin
    if (load[0] && shading) begin
      automatic shade_vec_t vin [3] = '{n_i, l_i, v_i};
      for (int unsigned v = 0; v < 3; v++) begin
        automatic comp_t c [3] = '{decode(vin[v].x), decode(vin[v].y), decode(vin[v].z)};
        automatic sq_t   sq = '0;
        for (int unsigned i = 0; i < 3; i++) begin
          // a^2 <= D^2, the sum <= 3 D^2 < 2^SHADE_SQ_BITS.
          automatic logic signed [SHADE_SQ_BITS:0] cs = (SHADE_SQ_BITS + 1)'(c[i]);
          sq = sq + sq_t'(cs * cs);
          a_a_q[v][i] <= c[i];
        end
        a_sq_q[v] <= sq;
      end
    end
  end

  // ---------------------------------------------------------------------------
  // B: k = floor(floor(log2 |a|^2) / 2), m = |a|^2 4^-k in [1, 4) as Q2.SqF
  // ---------------------------------------------------------------------------
  comp_t b_a_q [3][3];
  k_t    b_k_q [3];
  sq_t   b_m_q [3];

  always_ff @(posedge clk_i) begin
    if (load[1] && shading) begin
      for (int unsigned v = 0; v < 3; v++) begin
        automatic k_t k = sq_log2(a_sq_q[v]);
        b_k_q[v] <= k;
        b_m_q[v] <= a_sq_q[v] << (SqF - 2 * int'(k));
        b_a_q[v] <= a_a_q[v];
      end
    end
  end

  // ---------------------------------------------------------------------------
  // C: SHADE_RSQ at m's segment j and j + 1, the chord's weight
  // ---------------------------------------------------------------------------
  comp_t c_a_q [3][3];
  k_t    c_k_q [3];
  sq_t   c_m_q [3];
  y_t    c_lo_q [3], c_dy_q [3];
  rw_t   c_w_q [3];

  always_ff @(posedge clk_i) begin
    if (load[2] && shading) begin
      for (int unsigned v = 0; v < 3; v++) begin
        // m in [1, 4): its top SHADE_RSQ_SEG_BITS + 2 bits less 2^SHADE_RSQ_SEG_BITS.
        automatic logic [SHADE_RSQ_SEG_BITS+1:0] top =
            (SHADE_RSQ_SEG_BITS + 2)'(b_m_q[v] >> (SqF - SHADE_RSQ_SEG_BITS));
        automatic int unsigned j = int'(top) - (1 << SHADE_RSQ_SEG_BITS);
        automatic y_t lo = y_t'(SHADE_RSQ_VAL[j]);
        c_lo_q[v] <= lo;
        c_dy_q[v] <= lo - y_t'(SHADE_RSQ_VAL[j + 1]);
        c_w_q[v]  <= rw_t'(b_m_q[v] >> (SqF - SHADE_RSQ_SEG_BITS - SHADE_RSQ_INTERP_BITS));
        c_k_q[v]  <= b_k_q[v];
        c_m_q[v]  <= b_m_q[v];
        c_a_q[v]  <= b_a_q[v];
      end
    end
  end

  // ---------------------------------------------------------------------------
  // D: y0 = lo - dy w (the chord decreases)
  // ---------------------------------------------------------------------------
  comp_t d_a_q [3][3];
  k_t    d_k_q [3];
  sq_t   d_m_q [3];
  y_t    d_y0_q [3];

  always_ff @(posedge clk_i) begin
    if (load[3] && shading) begin
      for (int unsigned v = 0; v < 3; v++) begin
        automatic logic [SHADE_RSQ_BITS+SHADE_RSQ_INTERP_BITS-1:0] p =
            (SHADE_RSQ_BITS + SHADE_RSQ_INTERP_BITS)'(c_dy_q[v])
            * (SHADE_RSQ_BITS + SHADE_RSQ_INTERP_BITS)'(c_w_q[v]);
        d_y0_q[v] <= c_lo_q[v] - y_t'(p >> SHADE_RSQ_INTERP_BITS);
        d_k_q[v]  <= c_k_q[v];
        d_m_q[v]  <= c_m_q[v];
        d_a_q[v]  <= c_a_q[v];
      end
    end
  end

  // ---------------------------------------------------------------------------
  // E: q = y0^2, truncated to Q1.Rf
  // ---------------------------------------------------------------------------
  comp_t e_a_q [3][3];
  k_t    e_k_q [3];
  sq_t   e_m_q [3];
  y_t    e_y0_q [3], e_q_q [3];

  always_ff @(posedge clk_i) begin
    if (load[4] && shading) begin
      for (int unsigned v = 0; v < 3; v++) begin
        automatic logic [2*SHADE_RSQ_BITS-1:0] p =
            (2 * SHADE_RSQ_BITS)'(d_y0_q[v]) * (2 * SHADE_RSQ_BITS)'(d_y0_q[v]);
        e_q_q[v]  <= y_t'(p >> Rf);
        e_y0_q[v] <= d_y0_q[v];
        e_k_q[v]  <= d_k_q[v];
        e_m_q[v]  <= d_m_q[v];
        e_a_q[v]  <= d_a_q[v];
      end
    end
  end

  // ---------------------------------------------------------------------------
  // F: e = 3 - m q (m q truncated to Q.Rf)
  // ---------------------------------------------------------------------------
  comp_t f_a_q [3][3];
  k_t    f_k_q [3];
  y_t    f_y0_q [3];
  e_t    f_e_q [3];

  always_ff @(posedge clk_i) begin
    if (load[5] && shading) begin
      for (int unsigned v = 0; v < 3; v++) begin
        automatic logic [SHADE_SQ_BITS+SHADE_RSQ_BITS-1:0] p =
            (SHADE_SQ_BITS + SHADE_RSQ_BITS)'(e_m_q[v])
            * (SHADE_SQ_BITS + SHADE_RSQ_BITS)'(e_q_q[v]);
        f_e_q[v]  <= (e_t'(3) << Rf) - e_t'(p >> SqF);
        f_y0_q[v] <= e_y0_q[v];
        f_k_q[v]  <= e_k_q[v];
        f_a_q[v]  <= e_a_q[v];
      end
    end
  end

  // ---------------------------------------------------------------------------
  // G: y1 = y0 e / 2
  // ---------------------------------------------------------------------------
  comp_t g_a_q [3][3];
  k_t    g_k_q [3];
  y_t    g_y1_q [3];

  always_ff @(posedge clk_i) begin
    if (load[6] && shading) begin
      for (int unsigned v = 0; v < 3; v++) begin
        automatic logic [2*SHADE_RSQ_BITS:0] p =
            (2 * SHADE_RSQ_BITS + 1)'(f_y0_q[v]) * (2 * SHADE_RSQ_BITS + 1)'(f_e_q[v]);
        g_y1_q[v] <= y_t'(p >> (Rf + 1));
        g_k_q[v]  <= f_k_q[v];
        g_a_q[v]  <= f_a_q[v];
      end
    end
  end

  // ---------------------------------------------------------------------------
  // H: c = round(|a| y1 2^-(Rf + k - Vf)) with a's sign
  // ---------------------------------------------------------------------------
  localparam int unsigned MagW = Nb + SHADE_RSQ_BITS;  // |a| y1 < 2^Nb 2^(Rf+1)

  vec_t h_c_q [3][3];

  always_ff @(posedge clk_i) begin
    if (load[7] && shading) begin
      for (int unsigned v = 0; v < 3; v++) begin
        automatic int unsigned sh = Rf - Vf + int'(g_k_q[v]);
        for (int unsigned i = 0; i < 3; i++) begin
          automatic comp_t a = g_a_q[v][i];
          automatic logic [Nb-1:0] mag = Nb'(a[SHADE_COMP_BITS-1] ? -a : a);
          automatic logic [MagW-1:0] p = MagW'(mag) * MagW'(g_y1_q[v]);
          automatic vec_t c = vec_t'((p + (MagW'(1) << (sh - 1))) >> sh);
          h_c_q[v][i] <= a[SHADE_COMP_BITS-1] ? -c : c;
        end
      end
    end
  end

  // ---------------------------------------------------------------------------
  // I: N.L, N.V, N.(L + V) and |L + V|^2, exact
  // ---------------------------------------------------------------------------
  typedef logic signed [SHADE_HH_BITS:0] hs_t;  // a square h^2 < 2^(2 Vf + 2) and the sum, signed

  dot_t i_nl_q, i_nv_q;
  nh_t  i_nh_q;
  hh_t  i_hh_q;

  always_ff @(posedge clk_i) begin
    if (load[8] && shading) begin
      automatic dot_t nl = '0, nv = '0;
      automatic hs_t  hh = '0;
      for (int unsigned i = 0; i < 3; i++) begin
        automatic hs_t h = hs_t'(h_c_q[1][i]) + hs_t'(h_c_q[2][i]);
        nl = nl + dot_t'(h_c_q[0][i]) * dot_t'(h_c_q[1][i]);
        nv = nv + dot_t'(h_c_q[0][i]) * dot_t'(h_c_q[2][i]);
        hh = hh + h * h;
      end
      i_nl_q <= nl;
      i_nv_q <= nv;
      i_nh_q <= nh_t'(nl) + nh_t'(nv);
      i_hh_q <= hh_t'(hh);
    end
  end

  // ---------------------------------------------------------------------------
  // J: max(N.L, 0) and |N.V| in Q1.16, the toon flags; the log2 inputs normalized
  // ---------------------------------------------------------------------------
  localparam int unsigned DotSh = SHADE_DOT_FRAC_BITS - SHADE_NL_FRAC_BITS;
  typedef logic [SHADE_DOT_BITS-1:0] dmag_t;  // |N.L|, |N.V| and their roundings

  q16_t j_nl_q;
  logic j_lit_q, j_outline_q, j_zero_q;
  le_t  j_en_q, j_eh_q;
  lm_t  j_mn_q, j_mh_q;

  // The LogMW bits below x's leading one (e = floor(log2 x)).
  function automatic lm_t log_mant(lin_t x, le_t e);
    lin_t m;
    m = x << (Lin - 1 - int'(e));
    return lm_t'(m >> (Lin - 1 - LogMW));
  endfunction

  always_ff @(posedge clk_i) begin
    if (load[9] && shading) begin
      automatic dmag_t rnd = dmag_t'(1) << (DotSh - 1);
      automatic dmag_t nl  = i_nl_q[SHADE_DOT_BITS-1] || i_nl_q == '0
                             ? '0 : (dmag_t'(i_nl_q) + rnd) >> DotSh;
      automatic dmag_t nv  = (dmag_t'(i_nv_q[SHADE_DOT_BITS-1] ? -i_nv_q : i_nv_q) + rnd) >> DotSh;
      automatic q16_t  nlc = nl > dmag_t'(1 << SHADE_NL_FRAC_BITS) ? q16_t'(1 << SHADE_NL_FRAC_BITS)
                                                                   : q16_t'(nl);
      automatic lin_t  xn  = lin_t'(i_nh_q);
      automatic lin_t  xh  = lin_t'(i_hh_q);
      automatic le_t   en  = in_log2(xn), eh = in_log2(xh);
      j_nl_q      <= nlc;
      j_lit_q     <= nlc > q16_t'(SHADE_TOON_LIT);
      j_outline_q <= nv < dmag_t'(SHADE_TOON_EDGE);
      j_zero_q    <= i_nh_q[SHADE_NH_BITS-1] || i_nh_q == '0 || i_hh_q < hh_t'(SHADE_HH_MIN);
      j_en_q      <= en;
      j_eh_q      <= eh;
      j_mn_q      <= log_mant(xn, en);
      j_mh_q      <= log_mant(xh, eh);
    end
  end

  // ---------------------------------------------------------------------------
  // K: SHADE_LOG2 at each mantissa's segment and the next, the chords' weights
  // ---------------------------------------------------------------------------
  // The flags and N.L travel with every shaded beat (toon reads them at R); the
  // x^s registers load in Phong only.
  q16_t k_nl_q, l_nl_q, m_nl_q, n_nl_q, o_nl_q;
  logic k_lit_q, l_lit_q, m_lit_q, n_lit_q, o_lit_q, p_lit_q, q_lit_q;
  logic k_outline_q, l_outline_q, m_outline_q, n_outline_q, o_outline_q, p_outline_q, q_outline_q;
  logic k_zero_q, l_zero_q, m_zero_q;

  always_ff @(posedge clk_i) begin
    if (shading) begin
      if (load[10]) begin
        {k_nl_q, k_lit_q, k_outline_q, k_zero_q} <= {j_nl_q, j_lit_q, j_outline_q, j_zero_q};
      end
      if (load[11]) begin
        {l_nl_q, l_lit_q, l_outline_q, l_zero_q} <= {k_nl_q, k_lit_q, k_outline_q, k_zero_q};
      end
      if (load[12]) begin
        {m_nl_q, m_lit_q, m_outline_q, m_zero_q} <= {l_nl_q, l_lit_q, l_outline_q, l_zero_q};
      end
      if (load[13]) {n_nl_q, n_lit_q, n_outline_q} <= {m_nl_q, m_lit_q, m_outline_q};
      if (load[14]) {o_nl_q, o_lit_q, o_outline_q} <= {n_nl_q, n_lit_q, n_outline_q};
      if (load[15]) {p_lit_q, p_outline_q} <= {o_lit_q, o_outline_q};
      if (load[16]) {q_lit_q, q_outline_q} <= {p_lit_q, p_outline_q};
    end
  end

  le_t k_en_q, k_eh_q;
  lv_t k_lon_q, k_loh_q, k_dn_q, k_dh_q;
  lw_t k_wn_q, k_wh_q;

  always_ff @(posedge clk_i) begin
    if (load[10] && phong) begin
      automatic int unsigned i_n = int'(j_mn_q) >> SHADE_LOG_INTERP_BITS;
      automatic int unsigned ih  = int'(j_mh_q) >> SHADE_LOG_INTERP_BITS;
      k_lon_q <= lv_t'(SHADE_LOG2_VAL[i_n]);
      k_dn_q  <= lv_t'(SHADE_LOG2_VAL[i_n + 1] - SHADE_LOG2_VAL[i_n]);
      k_loh_q <= lv_t'(SHADE_LOG2_VAL[ih]);
      k_dh_q  <= lv_t'(SHADE_LOG2_VAL[ih + 1] - SHADE_LOG2_VAL[ih]);
      k_wn_q  <= lw_t'(j_mn_q);
      k_wh_q  <= lw_t'(j_mh_q);
      k_en_q  <= j_en_q;
      k_eh_q  <= j_eh_q;
    end
  end

  // ---------------------------------------------------------------------------
  // L: log2 X = e + lo + d w of each; t = log2 |L + V|^2 + 2 Vf - 2 log2 N.(L + V),
  // in 2^-(Lf + 1) units of t, clamped to [0, 2^SHADE_POW_T_BITS)
  // ---------------------------------------------------------------------------
  t_t l_t_q;

  function automatic log_t log_chord(le_t e, lv_t lo, lv_t d, lw_t w);
    logic [Lf+SHADE_LOG_INTERP_BITS:0] p;
    p = (Lf + SHADE_LOG_INTERP_BITS + 1)'(d) * (Lf + SHADE_LOG_INTERP_BITS + 1)'(w);
    return (log_t'(e) << Lf) + log_t'(lo) + log_t'(p >> SHADE_LOG_INTERP_BITS);
  endfunction

  always_ff @(posedge clk_i) begin
    if (load[11] && phong) begin
      automatic logic signed [TsW-1:0] ln = TsW'(log_chord(k_en_q, k_lon_q, k_dn_q, k_wn_q));
      automatic logic signed [TsW-1:0] lh = TsW'(log_chord(k_eh_q, k_loh_q, k_dh_q, k_wh_q));
      automatic logic signed [TsW-1:0] t  = lh + (TsW'(2 * Vf) <<< Lf) - (ln <<< 1);
      l_t_q <= t[TsW-1] ? '0 : t >= (TsW'(1) <<< SHADE_POW_T_BITS) ? '1 : t_t'(t);
    end
  end

  // ---------------------------------------------------------------------------
  // M: u = s t
  // ---------------------------------------------------------------------------
  u_t m_u_q;

  always_ff @(posedge clk_i) begin
    if (load[12] && phong) m_u_q <= u_t'(l_t_q) * u_t'(state_i.shine);
  end

  // ---------------------------------------------------------------------------
  // N: floor(u) and SHADE_EXP2 at the segment of u's fraction and the next
  // ---------------------------------------------------------------------------
  logic n_flush_q;
  i_t   n_i_q;
  ev_t  n_lo_q, n_d_q;
  ew_t  n_w_q;

  always_ff @(posedge clk_i) begin
    if (load[13] && phong) begin
      automatic u_t ui = m_u_q >> (Lf + 1);
      automatic logic [ExpFW-1:0] f = ExpFW'(m_u_q >> (Lf + 1 - ExpFW));
      automatic int unsigned j = int'(f) >> SHADE_EXP_INTERP_BITS;
      n_flush_q <= m_zero_q || ui > u_t'(IMax);
      n_i_q     <= i_t'(ui);
      n_lo_q    <= ev_t'(SHADE_EXP2_VAL[j]);
      n_d_q     <= ev_t'(SHADE_EXP2_VAL[j] - SHADE_EXP2_VAL[j + 1]);
      n_w_q     <= ew_t'(f);
    end
  end

  // ---------------------------------------------------------------------------
  // O: 2^-f = lo - d w, shifted right by floor(u) and rounded: x^s in Q1.16
  // ---------------------------------------------------------------------------
  q16_t o_p_q;

  always_ff @(posedge clk_i) begin
    if (load[14] && phong) begin
      automatic logic [Ef+SHADE_EXP_INTERP_BITS:0] p =
          (Ef + SHADE_EXP_INTERP_BITS + 1)'(n_d_q) * (Ef + SHADE_EXP_INTERP_BITS + 1)'(n_w_q);
      automatic ev_t ev = n_lo_q - ev_t'(p >> SHADE_EXP_INTERP_BITS);
      automatic int unsigned sh = Ef - Pf + int'(n_i_q);
      automatic logic [Ef+1:0] r = (Ef + 2)'(ev) + ((Ef + 2)'(1) << (sh - 1));
      o_p_q <= n_flush_q ? '0 : q16_t'(r >> sh);
    end
  end

  // ---------------------------------------------------------------------------
  // P: W = kd nl + ks p per channel
  // ---------------------------------------------------------------------------
  // kd of a channel: the base colour's channel (kd_from_base) or the state's.
  function automatic chan_t kd_of(chan_t base_c, chan_t state_c);
    return state_i.kd_from_base ? base_c : state_c;
  endfunction

  w_t p_w_q [3];

  always_ff @(posedge clk_i) begin
    if (load[15] && phong) begin
      automatic chan_t ks [3] = '{state_i.ks.r, state_i.ks.g, state_i.ks.b};
      automatic chan_t kd [3] = '{kd_of(base_q[14].r, state_i.kd.r),
                                  kd_of(base_q[14].g, state_i.kd.g),
                                  kd_of(base_q[14].b, state_i.kd.b)};
      for (int unsigned c = 0; c < 3; c++) begin
        p_w_q[c] <= w_t'(kd[c]) * w_t'(o_nl_q) + w_t'(ks[c]) * w_t'(o_p_q);
      end
    end
  end

  // ---------------------------------------------------------------------------
  // Q: X = W Le + 255 2^16 ka La per channel
  // ---------------------------------------------------------------------------
  x_t q_x_q [3];

  always_ff @(posedge clk_i) begin
    if (load[16] && phong) begin
      automatic chan_t le [3]  = '{state_i.le.r, state_i.le.g, state_i.le.b};
      automatic chan_t amb [3] = '{state_i.ambient.r, state_i.ambient.g, state_i.ambient.b};
      for (int unsigned c = 0; c < 3; c++) begin
        automatic x_t a = x_t'(amb[c]) << SHADE_NL_FRAC_BITS;
        q_x_q[c] <= x_t'(p_w_q[c]) * x_t'(le[c]) + (a << COLOR_BITS) - a;
      end
    end
  end

  // ---------------------------------------------------------------------------
  // R: the channel (Phong: round(X / (255 2^16)) clamped; toon: 0, kd or kd / 2
  // rounded up; Gouraud: the base), alpha the base's
  // ---------------------------------------------------------------------------
  rgba8_t r_color_q;

  always_ff @(posedge clk_i) begin
    if (load[17]) begin
      automatic chan_t out [3];
      automatic rgba8_t base = base_q[16];
      automatic chan_t bc [3] = '{base.r, base.g, base.b};
      automatic chan_t sc [3] = '{state_i.kd.r, state_i.kd.g, state_i.kd.b};
      for (int unsigned c = 0; c < 3; c++) begin
        automatic x_t   x = q_x_q[c];
        automatic x_t   y = x + (x >> COLOR_BITS) + (x >> (2 * COLOR_BITS))
                            + (x >> (3 * COLOR_BITS));
        automatic out_t q = out_t'((y + (x_t'(1) << (SHADE_OUT_SHIFT - 1))) >> SHADE_OUT_SHIFT);
        automatic chan_t kd = kd_of(bc[c], sc[c]);
        automatic chan_t half = (kd >> 1) + chan_t'(kd[0]);  // (kd + 1) >> 1
        if (phong)        out[c] = q > out_t'(ColorOne) ? chan_t'(ColorOne) : chan_t'(q);
        else if (shading) out[c] = q_outline_q ? '0 : q_lit_q ? kd : half;
        else              out[c] = bc[c];
      end
      r_color_q <= '{a: base.a, b: out[2], g: out[1], r: out[0]};
    end
  end

  assign color_o = r_color_q;
  assign user_o  = g_user[Stages-1].q;

endmodule
