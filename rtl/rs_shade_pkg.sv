// rs_shade_pkg: the widths and number formats of rs_shade's arithmetic, shared by
// rs_shade and its three parts (rs_shade_norm, rs_shade_dot, rs_shade_pow).
//
// Every width is derived from the constants of rs_pkg (rtl/rs_formats.def,
// "Shading"); what rs_shade assumes of those constants, it checks at elaboration.
// The formats are those of rs_shade's header (Q1.Rf, Q1.Vf, dot units, Q1.16).
package rs_shade_pkg;
  import rs_pkg::*;

  // A top without rs_shade (the stream checker's bench) reads none of these.
  // verilator lint_off UNUSEDPARAM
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
  // verilator lint_on UNUSEDPARAM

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
  typedef logic        [SHADE_SHINE_BITS-1:0] shine_t;  // the exponent s

endpackage
