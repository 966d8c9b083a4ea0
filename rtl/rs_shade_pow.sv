// rs_shade_pow: the power x^s of rs_shade by log and exp, its stages J to O
// (part of rs_shade).
//
// x = N.H = N.(L + V) / |L + V| from the dot products (nh_i, hh_i, stage I's), x^s
// out (p_o, Q1.16) as 2^-u, u = s t, t = -log2 x = (log2 |L + V|^2) / 2 + 24 -
// log2 N.(L + V), with log2 from SHADE_LOG2 and 2^-f from SHADE_EXP2 (rs_shade's
// header states the arithmetic and its bounds); N.(L + V) <= 0 or |L + V|^2 below
// SHADE_HH_MIN give 0. Six register stages; stage s loads when load_i[s] && en_i
// (Phong: the only mode that reads x^s).
module rs_shade_pow
  import rs_pkg::*;
  import rs_shade_pkg::*;
(
  input  logic       clk_i,
  input  logic [5:0] load_i,   // stage J .. O loads at the next edge (with en_i)
  input  logic       en_i,     // the draw's mode needs x^s (Phong)
  input  nh_t        nh_i,     // N.(L + V), dot units (stage I's register)
  input  hh_t        hh_i,     // |L + V|^2, dot units
  input  shine_t     shine_i,  // s (static while rs_shade is busy)
  output q16_t       p_o       // O: x^s, Q1.16
);

  // floor(log2 x) of x > 0 (0 for x = 0).
  function automatic le_t in_log2(lin_t x);
    le_t e;
    e = '0;
    for (int unsigned i = 1; i < Lin; i++) begin
      if (x[i]) e = le_t'(i);
    end
    return e;
  endfunction

  // The LogMW bits below x's leading one (e = floor(log2 x)).
  function automatic lm_t log_mant(lin_t x, le_t e);
    lin_t m;
    m = x << (Lin - 1 - int'(e));
    return lm_t'(m >> (Lin - 1 - LogMW));
  endfunction

  // log2 X = e + lo + d w, in 2^-Lf units.
  function automatic log_t log_chord(le_t e, lv_t lo, lv_t d, lw_t w);
    logic [Lf+SHADE_LOG_INTERP_BITS:0] p;
    p = (Lf + SHADE_LOG_INTERP_BITS + 1)'(d) * (Lf + SHADE_LOG_INTERP_BITS + 1)'(w);
    return (log_t'(e) << Lf) + log_t'(lo) + log_t'(p >> SHADE_LOG_INTERP_BITS);
  endfunction

  logic j_zero_d, j_zero_q, k_zero_q, l_zero_q, m_zero_q;  // x^s = 0: N.H <= 0 or H undefined
  le_t  j_en_d, j_en_q, j_eh_d, j_eh_q, k_en_q, k_eh_q;
  lm_t  j_mn_d, j_mn_q, j_mh_d, j_mh_q;
  lv_t  k_lon_d, k_lon_q, k_loh_d, k_loh_q, k_dn_d, k_dn_q, k_dh_d, k_dh_q;
  lw_t  k_wn_q, k_wh_q;
  t_t   l_t_d, l_t_q;
  u_t   m_u_d, m_u_q;
  logic n_flush_d, n_flush_q;
  i_t   n_i_d, n_i_q;
  ev_t  n_lo_d, n_lo_q, n_d_d, n_d_q;
  ew_t  n_w_d, n_w_q;
  q16_t o_p_d, o_p_q;

  // ---------------------------------------------------------------------------
  // J: the log2 inputs N.(L + V) and |L + V|^2 normalized (leading one)
  // ---------------------------------------------------------------------------
  always_comb begin
    lin_t xn, xh;
    xn       = lin_t'(nh_i);
    xh       = lin_t'(hh_i);
    j_en_d   = in_log2(xn);
    j_eh_d   = in_log2(xh);
    j_mn_d   = log_mant(xn, j_en_d);
    j_mh_d   = log_mant(xh, j_eh_d);
    j_zero_d = nh_i[SHADE_NH_BITS-1] || nh_i == '0 || hh_i < hh_t'(SHADE_HH_MIN);
  end

  // ---------------------------------------------------------------------------
  // K: SHADE_LOG2 at each mantissa's segment and the next, the chords' weights
  // (the weights are the mantissas' low bits, read at L)
  // ---------------------------------------------------------------------------
  always_comb begin
    int unsigned i_n, ih;
    i_n     = int'(j_mn_q) >> SHADE_LOG_INTERP_BITS;
    ih      = int'(j_mh_q) >> SHADE_LOG_INTERP_BITS;
    k_lon_d = lv_t'(SHADE_LOG2_VAL[i_n]);
    k_dn_d  = lv_t'(SHADE_LOG2_VAL[i_n + 1] - SHADE_LOG2_VAL[i_n]);
    k_loh_d = lv_t'(SHADE_LOG2_VAL[ih]);
    k_dh_d  = lv_t'(SHADE_LOG2_VAL[ih + 1] - SHADE_LOG2_VAL[ih]);
  end

  // ---------------------------------------------------------------------------
  // L: log2 X = e + lo + d w of each; t = log2 |L + V|^2 + 2 Vf - 2 log2 N.(L + V),
  // in 2^-(Lf + 1) units of t, clamped to [0, 2^SHADE_POW_T_BITS)
  // ---------------------------------------------------------------------------
  always_comb begin
    logic signed [TsW-1:0] ln, lh, t;
    ln    = TsW'(log_chord(k_en_q, k_lon_q, k_dn_q, k_wn_q));
    lh    = TsW'(log_chord(k_eh_q, k_loh_q, k_dh_q, k_wh_q));
    t     = lh + (TsW'(2 * Vf) <<< Lf) - (ln <<< 1);
    l_t_d = t[TsW-1] ? '0 : t >= (TsW'(1) <<< SHADE_POW_T_BITS) ? '1 : t_t'(t);
  end

  // ---------------------------------------------------------------------------
  // M: u = s t
  // ---------------------------------------------------------------------------
  assign m_u_d = u_t'(l_t_q) * u_t'(shine_i);

  // ---------------------------------------------------------------------------
  // N: floor(u) and SHADE_EXP2 at the segment of u's fraction and the next
  // ---------------------------------------------------------------------------
  always_comb begin
    u_t                 ui;
    logic [ExpFW-1:0]   f;
    int unsigned        j;
    ui        = m_u_q >> (Lf + 1);
    f         = ExpFW'(m_u_q >> (Lf + 1 - ExpFW));
    j         = int'(f) >> SHADE_EXP_INTERP_BITS;
    n_flush_d = m_zero_q || ui > u_t'(IMax);
    n_i_d     = i_t'(ui);
    n_lo_d    = ev_t'(SHADE_EXP2_VAL[j]);
    n_d_d     = ev_t'(SHADE_EXP2_VAL[j] - SHADE_EXP2_VAL[j + 1]);
    n_w_d     = ew_t'(f);
  end

  // ---------------------------------------------------------------------------
  // O: 2^-f = lo - d w, shifted right by floor(u) and rounded: x^s in Q1.16
  // ---------------------------------------------------------------------------
  always_comb begin
    logic [Ef+SHADE_EXP_INTERP_BITS:0] p;
    ev_t                               ev;
    int unsigned                       sh;
    logic [Ef+1:0]                     r;
    p     = (Ef + SHADE_EXP_INTERP_BITS + 1)'(n_d_q) * (Ef + SHADE_EXP_INTERP_BITS + 1)'(n_w_q);
    ev    = n_lo_q - ev_t'(p >> SHADE_EXP_INTERP_BITS);
    sh    = Ef - Pf + int'(n_i_q);
    r     = (Ef + 2)'(ev) + ((Ef + 2)'(1) << (sh - 1));
    o_p_d = n_flush_q ? '0 : q16_t'(r >> sh);
  end

  always_ff @(posedge clk_i) begin
    if (en_i) begin
      if (load_i[0]) begin
        j_en_q   <= j_en_d;
        j_eh_q   <= j_eh_d;
        j_mn_q   <= j_mn_d;
        j_mh_q   <= j_mh_d;
        j_zero_q <= j_zero_d;
      end
      if (load_i[1]) begin
        k_lon_q  <= k_lon_d;
        k_dn_q   <= k_dn_d;
        k_loh_q  <= k_loh_d;
        k_dh_q   <= k_dh_d;
        k_wn_q   <= lw_t'(j_mn_q);
        k_wh_q   <= lw_t'(j_mh_q);
        k_en_q   <= j_en_q;
        k_eh_q   <= j_eh_q;
        k_zero_q <= j_zero_q;
      end
      if (load_i[2]) begin
        l_t_q    <= l_t_d;
        l_zero_q <= k_zero_q;
      end
      if (load_i[3]) begin
        m_u_q    <= m_u_d;
        m_zero_q <= l_zero_q;
      end
      if (load_i[4]) begin
        n_flush_q <= n_flush_d;
        n_i_q     <= n_i_d;
        n_lo_q    <= n_lo_d;
        n_d_q     <= n_d_d;
        n_w_q     <= n_w_d;
      end
      if (load_i[5]) o_p_q <= o_p_d;
    end
  end

  assign p_o = o_p_q;

endmodule
