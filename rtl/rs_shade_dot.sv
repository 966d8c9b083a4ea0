// rs_shade_dot: the dot products of rs_shade, its stages I and J (part of rs_shade).
//
// The normalized N, L, V in (c_i, from rs_shade_norm); out the exact sums N.L,
// N.V, N.(L + V) = N.L + N.V and |L + V|^2 (stage I: nh_o, hh_o, for the
// power), then max(N.L, 0) in Q1.16 and the toon flags from N.L and |N.V|
// (stage J: nl_o, lit_o, outline_o). Stage s loads when load_i[s] && en_i.
module rs_shade_dot
  import rs_pkg::*;
  import rs_shade_pkg::*;
(
  input  logic       clk_i,
  input  logic [1:0] load_i,     // stage I, J loads at the next edge (with en_i)
  input  logic       en_i,       // the draw's mode needs the dot products (Phong, toon)
  input  vec_t       c_i [3][3], // vector v (N, L, V), component i (x, y, z), Q1.Vf
  output nh_t        nh_o,       // I: N.(L + V), dot units (2 Vf fraction bits)
  output hh_t        hh_o,       // I: |L + V|^2, dot units
  output q16_t       nl_o,       // J: max(N.L, 0), Q1.16
  output logic       lit_o,      // J: N.L > SHADE_TOON_LIT
  output logic       outline_o   // J: |N.V| < SHADE_TOON_EDGE
);

  localparam int unsigned DotSh = SHADE_DOT_FRAC_BITS - SHADE_NL_FRAC_BITS;

  typedef logic signed [SHADE_HH_BITS:0] hs_t;    // a square h^2 < 2^(2 Vf + 2) and the sum, signed
  typedef logic [SHADE_DOT_BITS-1:0]     dmag_t;  // |N.L|, |N.V| and their roundings

  dot_t i_nl_d, i_nl_q, i_nv_d, i_nv_q;
  nh_t  i_nh_d, i_nh_q;
  hh_t  i_hh_d, i_hh_q;
  q16_t j_nl_d, j_nl_q;
  logic j_lit_d, j_lit_q, j_outline_d, j_outline_q;

  // ---------------------------------------------------------------------------
  // I: N.L, N.V, N.(L + V) and |L + V|^2, exact
  // ---------------------------------------------------------------------------
  always_comb begin
    hs_t hh;
    i_nl_d = '0;
    i_nv_d = '0;
    hh     = '0;
    for (int unsigned i = 0; i < 3; i++) begin
      hs_t h;
      h      = hs_t'(c_i[1][i]) + hs_t'(c_i[2][i]);
      i_nl_d = i_nl_d + dot_t'(c_i[0][i]) * dot_t'(c_i[1][i]);
      i_nv_d = i_nv_d + dot_t'(c_i[0][i]) * dot_t'(c_i[2][i]);
      hh     = hh + h * h;
    end
    i_nh_d = nh_t'(i_nl_d) + nh_t'(i_nv_d);
    i_hh_d = hh_t'(hh);
  end

  // ---------------------------------------------------------------------------
  // J: max(N.L, 0) and |N.V| in Q1.16, the toon flags
  // ---------------------------------------------------------------------------
  always_comb begin
    dmag_t rnd, nl, nv;
    rnd         = dmag_t'(1) << (DotSh - 1);
    nl          = i_nl_q[SHADE_DOT_BITS-1] || i_nl_q == '0
                  ? '0 : (dmag_t'(i_nl_q) + rnd) >> DotSh;
    nv          = (dmag_t'(i_nv_q[SHADE_DOT_BITS-1] ? -i_nv_q : i_nv_q) + rnd) >> DotSh;
    j_nl_d      = nl > dmag_t'(1 << SHADE_NL_FRAC_BITS) ? q16_t'(1 << SHADE_NL_FRAC_BITS)
                                                        : q16_t'(nl);
    j_lit_d     = j_nl_d > q16_t'(SHADE_TOON_LIT);
    j_outline_d = nv < dmag_t'(SHADE_TOON_EDGE);
  end

  always_ff @(posedge clk_i) begin
    if (load_i[0] && en_i) begin
      i_nl_q <= i_nl_d;
      i_nv_q <= i_nv_d;
      i_nh_q <= i_nh_d;
      i_hh_q <= i_hh_d;
    end
    if (load_i[1] && en_i) begin
      j_nl_q      <= j_nl_d;
      j_lit_q     <= j_lit_d;
      j_outline_q <= j_outline_d;
    end
  end

  assign nh_o      = i_nh_q;
  assign hh_o      = i_hh_q;
  assign nl_o      = j_nl_q;
  assign lit_o     = j_lit_q;
  assign outline_o = j_outline_q;

endmodule
