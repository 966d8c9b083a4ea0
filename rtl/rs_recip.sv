// rs_recip: a pipelined reciprocal, one divisor a clock.
//
// For an unsigned d in [1, 2^DEN_W) it gives a RECIP_BITS-bit mantissa r, top
// bit set, and a shift such that, with R = 2^shift / d,
//
//     0 < R - r < 2,   i.e.   1/d = r 2^-shift (1 + e),   -2^-(RECIP_BITS-2) < e < 0:
//
// r lies below 2^shift / d by less than two units of its last place (R is in
// (2^(RECIP_BITS-1), 2^RECIP_BITS], so |e| < 2 / R). shift = RECIP_BITS +
// floor(log2 d). d = 0 gives shift = RECIP_BITS and an r that means nothing
// (the model gives the same bits). user_i travels beside d, unchanged.
//
// Algorithm (rs_recip_pkg computes the plan; K = TABLE_BITS, N iterations)
//   Stage 0, normalize: lz = leading zeros of d (DEN_W - 1 for d = 0), m = d << lz,
//     M = m 2^-(DEN_W-1) in [1, 2); shift = RECIP_BITS + DEN_W - 1 - lz. Only m's top
//     MW bits go on: as many as the table index and any iteration use.
//   Stage 1, table: x0 = T[i] 2^-E, i the K bits of m below its leading one, E = K + 3,
//     T[i] = round(2^E / c), c the centre of M's interval [1 + i 2^-K, 1 + (i+1) 2^-K),
//     elaborated from rs_recip_pkg::recip_table_entry(). 2^K entries of K + 2 stored
//     bits (each entry's top bit is set and not stored).
//   Iterations j = 1..N, Newton-Raphson x' = x (2 - M x), two stages each:
//     a: p = M_j x_{j-1} truncated to G_j fraction bits, y = ~p = 2 - p - 2^-G_j (the
//        ones' complement over 1 + G_j bits); M_j is m's top J_j bits plus one unit of
//        the last (M_j = M when J_j = DEN_W);
//     b: x_j = x_{j-1} y truncated to F_j fraction bits.
//   The last x_N has F_N = RECIP_BITS fraction bits: r = x_N 2^RECIP_BITS, or
//   2^(RECIP_BITS-1) where that came out below it.
//
// Widths. b_j, the precision iteration j < N reaches (eps_j < 2^-b_j), is
// worked out backwards from the result: need(N) = RECIP_BITS + 1, b_j =
// ceil(need(j+1) / 2), need(j) = b_j + 1, and N is the least count with
// need(1) <= 2K + 1, what the table gives. Iteration j < N: J = b_j + 5,
// G = F = b_j + 4; iteration N: J = RECIP_BITS + 4, G = RECIP_BITS + 3,
// F = RECIP_BITS; J at most DEN_W. The default TABLE_BITS is the least that
// needs no more iterations than a table of 2^10 entries.
//
// Proof of the bound. Write x = (1 - eps) / M.
//   Table: on [a, a + 2^-K), |1 - M c| <= 2^-K / (2a + 2^-K) < 2^-(K+1); rounding
//     the entry adds M 2^-(E+1) < 2^-E = 2^-(K+3). So |eps0| < 1.25 2^-(K+1) <= 1/4
//     (K >= 2) and eps0^2 < 1.5625 2^-(2K+2) < 2^-(2K+1). x0 < 1 (as T[i] < 2^E).
//   One iteration from x < 1: M_j - M is in [0, 2^-(J-1)], p = M_j x - t1 with
//     0 <= t1 < 2^-G, and p < 2, so y = 2 - M x - eta, where
//     eta = (M_j - M) x + 2^-G - t1 is in (0, 2^-(J-1) + 2^-G) (the first term 0 when
//     J = DEN_W). Then x y = (1 - eps^2) / M - x eta, x' = x y - t2 with 0 <= t2 < 2^-F:
//         eps' = 1 - M x' = eps^2 + (1 - eps) eta + M t2.                        (*)
//     Every term is >= 0 and the second > 0: eps' > 0, x' < 1/M <= 1. So from the
//     first iteration on 0 < eps < 1, and 1 - eps <= 5/4 in the first as well.
//   Iteration j < N: eps^2 < 2^-need(j) = 2^-(b+1) = 16/32 2^-b, (1 - eps) eta <
//     5/4 (2^-(b+4) + 2^-(b+4)) = 5/32 2^-b, M t2 < 2 2^-(b+4) = 4/32 2^-b: by (*)
//     eps_j < 25/32 2^-b < 2^-b.
//   Iteration N, in units of r: R = 2^RECIP_BITS / M and r = (1 - eps_N) R, so by (*)
//         R - r = R (eps^2 + (1 - eps) eta) + 2^RECIP_BITS t2
//               < 2^RB (2^-(RB+1) + 5/4 2^-(RB+2)) + 1 = 1 + 13/16 < 2,   R - r > 0
//     (RB = RECIP_BITS). Raising r to 2^(RB-1) < R keeps both. QED.
//   Measured, tests/precision/recip_test.cpp: R - r < 1.35 over every d of 16 bits
//   and over millions of 48-bit ones.
//
// Pipeline: 2 N + 2 stages, each a register with a valid bit; latency 2 N + 2
// clocks from taking d to offering its result (rs_recip_pkg::recip_latency).
// A stage takes a beat when it is empty or its own beat moves on in the same
// clock, so a stall at the output propagates back stage by stage and bubbles
// close up; ready_o depends combinationally on ready_i (through one AND-OR per
// stage), as rs_stream_reg's does. Each stage's arithmetic sits in the enable
// branch of its registers: a simulator evaluates it only in the clock a beat
// moves in.
//
// Cost: a table of 2^K x (K + 2) bits; per iteration j two multipliers,
// (J_j + 1) x F_{j-1} (J_j x F_{j-1} when J_j = DEN_W) and F_{j-1} x (G_j + 1),
// of which only the top bits are kept; registers per stage: MW bits of m (up to
// the last iteration's stage a), the shift, the user bits, and the stage's x or y
// (docs/front-end.md, rs_recip: the figures at the front end's widths).
module rs_recip
  import rs_recip_pkg::*;
#(
  parameter int unsigned DEN_W      = 48,    // divisor bits, unsigned, 1 to 64
  parameter int unsigned RECIP_BITS = 33,    // bits of r, 2 to 64: |e| < 2^-(RECIP_BITS-2)
  parameter int unsigned TABLE_BITS = recip_default_table_bits(RECIP_BITS),  // 2 to 12
  parameter type         user_t     = logic  // carried beside d, unchanged
) (
  input  logic                    clk_i,
  input  logic                    rst_ni,
  input  logic                    valid_i,  // d offered; holds with den_i and user_i until taken
  output logic                    ready_o,  // d taken when valid_i && ready_o
  input  logic [DEN_W-1:0]        den_i,    // d, non-zero
  input  user_t                   user_i,
  output logic                    valid_o,  // result offered; holds until taken
  input  logic                    ready_i,
  output logic [RECIP_BITS-1:0]   recip_o,  // r, top bit set: 1/d = r 2^-shift (1 + e)
  output logic [recip_shift_bits(DEN_W, RECIP_BITS)-1:0] shift_o,  // RECIP_BITS + floor(log2 d)
  output user_t                   user_o,   // user_i of that d
  output logic                    busy_o,   // a d is in the pipeline
  output logic                    active_o  // a beat enters, moves on or leaves at the next edge
);

  // ---------------------------------------------------------------------------
  // Parameter limits
  // ---------------------------------------------------------------------------
  // DEN_W and RECIP_BITS up to 64: the model holds d and r in 64 bits and every
  // product of an iteration in 128 (the widest: 68 x 37 bits at 64 and 64).
  // TABLE_BITS at least 2 for |eps0| <= 1/4 (the proof), at most 12 (4096 entries).
  if (DEN_W < 1 || DEN_W > 64) begin : g_bad_den_w
    $fatal(1, "rs_recip: DEN_W (%0d) must be 1 to 64", DEN_W);
  end
  if (RECIP_BITS < 2 || RECIP_BITS > 64) begin : g_bad_recip_bits
    $fatal(1, "rs_recip: RECIP_BITS (%0d) must be 2 to 64", RECIP_BITS);
  end
  if (!recip_table_bits_ok(TABLE_BITS)) begin : g_bad_table_bits
    $fatal(1, "rs_recip: TABLE_BITS (%0d) must be 2 to 12", TABLE_BITS);
  end

  // The plan, from the parameters held inside their limits (so that elaboration
  // reaches the messages above instead of a plan that never ends).
  localparam int unsigned Dw = DEN_W < 1 ? 1 : DEN_W > 64 ? 64 : DEN_W;
  localparam int unsigned Rb = RECIP_BITS < 2 ? 2 : RECIP_BITS > 64 ? 64 : RECIP_BITS;
  localparam int unsigned Kt = TABLE_BITS < RecipMinTableBits ? RecipMinTableBits
                             : TABLE_BITS > RecipMaxTableBits ? RecipMaxTableBits : TABLE_BITS;

  localparam int unsigned Iters   = recip_iters(Rb, Kt);
  localparam int unsigned Stages  = recip_latency(Rb, Kt);  // 2 Iters + 2
  localparam int unsigned EntryW  = recip_entry_bits(Kt);   // E
  localparam int unsigned Entries = 1 << Kt;
  localparam int unsigned MW      = recip_carry_m_bits(Dw, Rb, Kt);
  localparam int unsigned ShiftW  = recip_shift_bits(Dw, Rb);
  localparam int unsigned LzW     = Dw > 1 ? $clog2(Dw) : 1;

  // ---------------------------------------------------------------------------
  // Stage control (rs_pipe_ctrl): stage s loads its registers when load[s].
  // ---------------------------------------------------------------------------
  logic [Stages-1:0] load;

  rs_pipe_ctrl #(
    .STAGES(Stages)
  ) u_ctrl (
    .clk_i,
    .rst_ni,
    .valid_i,
    .ready_o,
    .valid_o,
    .ready_i,
    .load_o(load),
    .busy_o,
    .active_o
  );

  // ---------------------------------------------------------------------------
  // Stage 0: normalize
  // ---------------------------------------------------------------------------
  logic [MW-1:0]     s0_m_q;      // top MW bits of d << lz
  logic [ShiftW-1:0] s0_shift_q;  // RECIP_BITS + DEN_W - 1 - lz

  // Leading zeros of d; DEN_W - 1 for d = 0 (as for d = 1).
  function automatic logic [LzW-1:0] lzc(logic [Dw-1:0] d);
    logic [LzW-1:0] n;
    n = LzW'(Dw - 1);
    for (int unsigned i = 0; i < Dw; i++) begin
      if (d[i]) n = LzW'(Dw - 1 - i);
    end
    return n;
  endfunction

  always_ff @(posedge clk_i) begin
    if (load[0]) begin
      automatic logic [LzW-1:0] lz = lzc(Dw'(den_i));
      s0_m_q     <= MW'((Dw'(den_i) << lz) >> (Dw - MW));
      s0_shift_q <= ShiftW'(Rb + Dw - 1) - ShiftW'(lz);
    end
  end

  // ---------------------------------------------------------------------------
  // Stage 1: the table
  // ---------------------------------------------------------------------------
  typedef logic [Entries-1:0][EntryW-2:0] table_t;

  function automatic table_t make_table();
    table_t t;
    for (int unsigned i = 0; i < Entries; i++) t[i] = (EntryW - 1)'(recip_table_entry(Kt, i));
    return t;
  endfunction

  localparam table_t Table = make_table();

  logic [EntryW-1:0] s1_x_q;  // x0, E fraction bits
  logic [MW-1:0]     s1_m_q;

  always_ff @(posedge clk_i) begin
    if (load[1]) begin
      // The K bits below m's leading one (zeros below m's end where MW <= K).
      automatic logic [Kt-1:0] idx = Kt'(((MW + Kt)'(s0_m_q) << Kt) >> (MW - 1));
      s1_x_q <= {1'b1, Table[idx]};
      s1_m_q <= s0_m_q;
    end
  end

  // ---------------------------------------------------------------------------
  // Newton-Raphson iterations, stages 2j (a) and 2j + 1 (b)
  // ---------------------------------------------------------------------------
  for (genvar j = 1; j <= Iters; j++) begin : g_iter
    localparam int unsigned J    = recip_m_bits(Dw, Rb, Kt, j);
    localparam int unsigned G    = recip_p_bits(Rb, Kt, j);
    localparam int unsigned F    = recip_x_bits(Rb, Kt, j);
    localparam int unsigned FIn  = recip_x_bits(Rb, Kt, j - 1);
    localparam bit          Up   = J < Dw;            // M_j: m's top J bits plus one unit
    localparam int          PS   = int'(J) - 1 + int'(FIn) - int'(G);  // p = prod >> PS
    localparam int unsigned PadL = PS < 0 ? -PS : 0;
    localparam int unsigned PadR = PS > 0 ? PS : 0;
    localparam int unsigned PW   = J + int'(Up) + FIn + PadL;  // M_j x, shifted left by PadL
    localparam int unsigned XW   = FIn + G + 1;                // x y
    localparam bit          Last = j == Iters;

    logic [FIn-1:0] x_in;  // x_{j-1}
    logic [MW-1:0]  m_in;
    logic [G:0]     y_q;   // stage a: 2 - p - 2^-G, G fraction bits
    logic [FIn-1:0] xa_q;  // stage a: x_{j-1} for stage b
    logic [F-1:0]   xb_q;  // stage b: x_j, F fraction bits (the result r when Last)

    if (j == 1) begin : g_first
      assign x_in = s1_x_q;
      assign m_in = s1_m_q;
    end else begin : g_next
      assign x_in = g_iter[j-1].xb_q;
      assign m_in = g_iter[j-1].g_m.mb_q;
    end

    always_ff @(posedge clk_i) begin
      if (load[2*j]) begin
        automatic logic [PW-1:0] mj   = PW'(m_in[MW-1-:J]) + PW'(Up);
        automatic logic [PW-1:0] prod = (mj * PW'(x_in)) << PadL;
        automatic logic [G:0]    p    = (G + 1)'(prod >> PadR);
        y_q  <= ~p;
        xa_q <= x_in;
      end
    end

    always_ff @(posedge clk_i) begin
      if (load[2*j+1]) begin
        automatic logic [XW-1:0] prod = XW'(xa_q) * XW'(y_q);
        automatic logic [F-1:0]  x    = F'(prod >> (FIn + G - F));
        if (Last && !x[F-1]) xb_q <= F'(1) << (F - 1);
        else                 xb_q <= x;
      end
    end

    // m goes on to the next iteration.
    if (!Last) begin : g_m
      logic [MW-1:0] ma_q, mb_q;
      always_ff @(posedge clk_i) begin
        if (load[2*j]) ma_q <= m_in;
      end
      always_ff @(posedge clk_i) begin
        if (load[2*j+1]) mb_q <= ma_q;
      end
    end else begin : g_no_m
      logic unused_m_low;  // the last iteration reads m's top J bits
      assign unused_m_low = ^m_in;
    end
  end

  // ---------------------------------------------------------------------------
  // The shift and the user bits, stage by stage beside the data
  // ---------------------------------------------------------------------------
  for (genvar s = 0; s < Stages; s++) begin : g_side
    user_t             user_q;
    logic [ShiftW-1:0] shift_q;
    if (s == 0) begin : g_in
      always_ff @(posedge clk_i) begin
        if (load[0]) user_q <= user_i;
      end
      assign shift_q = s0_shift_q;
    end else begin : g_on
      always_ff @(posedge clk_i) begin
        if (load[s]) begin
          user_q  <= g_side[s-1].user_q;
          shift_q <= g_side[s-1].shift_q;
        end
      end
    end
  end

  assign recip_o = RECIP_BITS'(g_iter[Iters].xb_q);
  assign shift_o = g_side[Stages-1].shift_q;
  assign user_o  = g_side[Stages-1].user_q;

endmodule
