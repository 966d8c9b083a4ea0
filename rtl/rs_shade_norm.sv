// rs_shade_norm: the normalization of rs_shade, its stages A to H (part of rs_shade).
//
// N, L, V in (n_i, l_i, v_i: biased UNORM components u), each normalized out:
// a = 2 u - D, 1 / |a| from SHADE_RSQ and one Newton-Raphson step, the
// components c = round(|a| y1 2^(Vf - Rf - k)) with a's sign (rs_shade's header
// states the arithmetic and its bounds). Eight register stages; stage A loads
// when load_i[0] && en_a_i (the mode of the beat entering), stage s > 0 when
// load_i[s] && en_i (the mode of the beats inside; the stage control and the
// modes are rs_shade's).
module rs_shade_norm
  import rs_pkg::*;
  import rs_shade_pkg::*;
(
  input  logic       clk_i,
  input  logic [7:0] load_i,  // stage A .. H loads at the next edge (with en_a_i, en_i)
  input  logic       en_a_i,  // the entering beat's mode needs the vectors (Phong, toon)
  input  logic       en_i,    // the mode of the beats inside needs them
  input  shade_vec_t n_i,     // the interpolated normal, light and eye directions
  input  shade_vec_t l_i,
  input  shade_vec_t v_i,
  output vec_t       c_o [3][3]  // H: vector v (N, L, V), component i (x, y, z), Q1.Vf
);

  typedef logic [NORMAL_BITS-1:0] code_t;  // a component as it comes, biased UNORM

  localparam int unsigned MagW = Nb + SHADE_RSQ_BITS;  // |a| y1 < 2^Nb 2^(Rf+1)

  // floor(floor(log2 x) / 2) of x > 0 (0 for x = 0).
  function automatic k_t sq_log2(sq_t x);
    k_t e;
    e = '0;
    for (int unsigned i = 1; i < SHADE_SQ_BITS; i++) begin
      if (x[i]) e = k_t'(i >> 1);
    end
    return e;
  endfunction

  function automatic comp_t decode(code_t u);
    return (comp_t'({1'b0, u}) <<< 1) - comp_t'(SHADE_NORMAL_ONE);
  endfunction

  // Each stage's registers (_q) and what they load (_d), vector v, component i.
  code_t a_u_q [3][3];
  comp_t b_a_d [3][3], b_a_q [3][3];
  k_t    b_k_d [3],    b_k_q [3];
  sq_t   b_m_d [3],    b_m_q [3];
  comp_t c_a_q [3][3];
  k_t    c_k_q [3];
  sq_t   c_m_q [3];
  y_t    c_lo_d [3],   c_lo_q [3];
  y_t    c_dy_d [3],   c_dy_q [3];
  rw_t   c_w_d [3],    c_w_q [3];
  comp_t d_a_q [3][3];
  k_t    d_k_q [3];
  sq_t   d_m_q [3];
  y_t    d_y0_d [3],   d_y0_q [3];
  comp_t e_a_q [3][3];
  k_t    e_k_q [3];
  sq_t   e_m_q [3];
  y_t    e_y0_q [3];
  y_t    e_q_d [3],    e_q_q [3];
  comp_t f_a_q [3][3];
  k_t    f_k_q [3];
  y_t    f_y0_q [3];
  e_t    f_e_d [3],    f_e_q [3];
  comp_t g_a_q [3][3];
  k_t    g_k_q [3];
  y_t    g_y1_d [3],   g_y1_q [3];
  vec_t  h_c_d [3][3], h_c_q [3][3];

  // A: the components u as they come, registered below before any arithmetic
  // reads them (they are another unit's signals, which change in clocks of its
  // own: a simulator would evaluate logic on them in each of those clocks).

  // ---------------------------------------------------------------------------
  // B: a = 2 u - D and |a|^2 (a^2 <= D^2, the sum <= 3 D^2 < 2^SHADE_SQ_BITS);
  // k = floor(floor(log2 |a|^2) / 2), m = |a|^2 4^-k in [1, 4) as Q2.SqF
  // ---------------------------------------------------------------------------
  always_comb begin
    for (int unsigned v = 0; v < 3; v++) begin
      sq_t sq;
      sq = '0;
      for (int unsigned i = 0; i < 3; i++) begin
        logic signed [SHADE_SQ_BITS:0] cs;
        b_a_d[v][i] = decode(a_u_q[v][i]);
        cs          = (SHADE_SQ_BITS + 1)'(b_a_d[v][i]);
        sq          = sq + sq_t'(cs * cs);
      end
      b_k_d[v] = sq_log2(sq);
      b_m_d[v] = sq << (SqF - 2 * int'(b_k_d[v]));
    end
  end

  // ---------------------------------------------------------------------------
  // C: SHADE_RSQ at m's segment j and j + 1, the chord's weight
  // ---------------------------------------------------------------------------
  always_comb begin
    for (int unsigned v = 0; v < 3; v++) begin
      // m in [1, 4): its top SHADE_RSQ_SEG_BITS + 2 bits less 2^SHADE_RSQ_SEG_BITS.
      logic [SHADE_RSQ_SEG_BITS+1:0] top;
      int unsigned                   j;
      top       = (SHADE_RSQ_SEG_BITS + 2)'(b_m_q[v] >> (SqF - SHADE_RSQ_SEG_BITS));
      j         = int'(top) - (1 << SHADE_RSQ_SEG_BITS);
      c_lo_d[v] = y_t'(SHADE_RSQ_VAL[j]);
      c_dy_d[v] = c_lo_d[v] - y_t'(SHADE_RSQ_VAL[j + 1]);
      c_w_d[v]  = rw_t'(b_m_q[v] >> (SqF - SHADE_RSQ_SEG_BITS - SHADE_RSQ_INTERP_BITS));
    end
  end

  // ---------------------------------------------------------------------------
  // D: y0 = lo - dy w (the chord decreases)
  // ---------------------------------------------------------------------------
  always_comb begin
    for (int unsigned v = 0; v < 3; v++) begin
      logic [SHADE_RSQ_BITS+SHADE_RSQ_INTERP_BITS-1:0] p;
      p = (SHADE_RSQ_BITS + SHADE_RSQ_INTERP_BITS)'(c_dy_q[v])
          * (SHADE_RSQ_BITS + SHADE_RSQ_INTERP_BITS)'(c_w_q[v]);
      d_y0_d[v] = c_lo_q[v] - y_t'(p >> SHADE_RSQ_INTERP_BITS);
    end
  end

  // ---------------------------------------------------------------------------
  // E: q = y0^2, truncated to Q1.Rf
  // ---------------------------------------------------------------------------
  always_comb begin
    for (int unsigned v = 0; v < 3; v++) begin
      logic [2*SHADE_RSQ_BITS-1:0] p;
      p        = (2 * SHADE_RSQ_BITS)'(d_y0_q[v]) * (2 * SHADE_RSQ_BITS)'(d_y0_q[v]);
      e_q_d[v] = y_t'(p >> Rf);
    end
  end

  // ---------------------------------------------------------------------------
  // F: e = 3 - m q (m q truncated to Q.Rf)
  // ---------------------------------------------------------------------------
  always_comb begin
    for (int unsigned v = 0; v < 3; v++) begin
      logic [SHADE_SQ_BITS+SHADE_RSQ_BITS-1:0] p;
      p        = (SHADE_SQ_BITS + SHADE_RSQ_BITS)'(e_m_q[v])
                 * (SHADE_SQ_BITS + SHADE_RSQ_BITS)'(e_q_q[v]);
      f_e_d[v] = (e_t'(3) << Rf) - e_t'(p >> SqF);
    end
  end

  // ---------------------------------------------------------------------------
  // G: y1 = y0 e / 2
  // ---------------------------------------------------------------------------
  always_comb begin
    for (int unsigned v = 0; v < 3; v++) begin
      logic [2*SHADE_RSQ_BITS:0] p;
      p         = (2 * SHADE_RSQ_BITS + 1)'(f_y0_q[v]) * (2 * SHADE_RSQ_BITS + 1)'(f_e_q[v]);
      g_y1_d[v] = y_t'(p >> (Rf + 1));
    end
  end

  // ---------------------------------------------------------------------------
  // H: c = round(|a| y1 2^-(Rf + k - Vf)) with a's sign
  // ---------------------------------------------------------------------------
  always_comb begin
    for (int unsigned v = 0; v < 3; v++) begin
      int unsigned sh;
      sh = Rf - Vf + int'(g_k_q[v]);
      for (int unsigned i = 0; i < 3; i++) begin
        logic              neg;
        logic [Nb-1:0]     mag;
        logic [MagW-1:0]   p;
        vec_t              c;
        neg         = g_a_q[v][i][SHADE_COMP_BITS-1];
        mag         = Nb'(neg ? -g_a_q[v][i] : g_a_q[v][i]);
        p           = MagW'(mag) * MagW'(g_y1_q[v]);
        c           = vec_t'((p + (MagW'(1) << (sh - 1))) >> sh);
        h_c_d[v][i] = neg ? -c : c;
      end
    end
  end

  // ---------------------------------------------------------------------------
  // The stages' registers: each loads what its stage formed, the rest moves on
  // ---------------------------------------------------------------------------
  always_ff @(posedge clk_i) begin
    if (load_i[0] && en_a_i) a_u_q <= '{'{n_i.x, n_i.y, n_i.z}, '{l_i.x, l_i.y, l_i.z},
                                        '{v_i.x, v_i.y, v_i.z}};
    for (int unsigned v = 0; v < 3; v++) begin
      if (load_i[1] && en_i) begin
        b_k_q[v] <= b_k_d[v];
        b_m_q[v] <= b_m_d[v];
        b_a_q[v] <= b_a_d[v];
      end
      if (load_i[2] && en_i) begin
        c_lo_q[v] <= c_lo_d[v];
        c_dy_q[v] <= c_dy_d[v];
        c_w_q[v]  <= c_w_d[v];
        c_k_q[v]  <= b_k_q[v];
        c_m_q[v]  <= b_m_q[v];
        c_a_q[v]  <= b_a_q[v];
      end
      if (load_i[3] && en_i) begin
        d_y0_q[v] <= d_y0_d[v];
        d_k_q[v]  <= c_k_q[v];
        d_m_q[v]  <= c_m_q[v];
        d_a_q[v]  <= c_a_q[v];
      end
      if (load_i[4] && en_i) begin
        e_q_q[v]  <= e_q_d[v];
        e_y0_q[v] <= d_y0_q[v];
        e_k_q[v]  <= d_k_q[v];
        e_m_q[v]  <= d_m_q[v];
        e_a_q[v]  <= d_a_q[v];
      end
      if (load_i[5] && en_i) begin
        f_e_q[v]  <= f_e_d[v];
        f_y0_q[v] <= e_y0_q[v];
        f_k_q[v]  <= e_k_q[v];
        f_a_q[v]  <= e_a_q[v];
      end
      if (load_i[6] && en_i) begin
        g_y1_q[v] <= g_y1_d[v];
        g_k_q[v]  <= f_k_q[v];
        g_a_q[v]  <= f_a_q[v];
      end
      if (load_i[7] && en_i) h_c_q[v] <= h_c_d[v];
    end
  end

  assign c_o = h_c_q;

endmodule
