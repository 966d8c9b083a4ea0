// rs_qdiv: a pipelined exact floor divider, one division a clock, built on
// rs_recip.
//
// Computes what rs_divider computes, with the same parameters and ports: the
// floor quotient and the non-negative remainder of a signed dividend by a
// positive divisor, num = quo * den + rem, 0 <= rem < den, and ovf_o when the
// magnitude quotient |num| / den is 2^QUO_W or more (quo_o and rem_o then mean
// nothing). rs_divider takes a pair only when idle, one per
// ceil(QUO_W / STEPS) + 2 clocks; this one takes a pair every clock. (Its one
// port more, busy_o, may be left open where it replaces rs_divider.)
//
// Algorithm, after rs_recip has given r and shift, 1/den = r 2^-shift (1 + e)
// with -2^-(RECIP_BITS-2) < e < 0:
//   q:   q0 = floor(num r / 2^shift), a signed NUM_W x RECIP_BITS product shifted
//        right by shift (an arithmetic shift: the floor, for either sign); its low
//        QUO_W + 1 bits. The overflow test beside it, exact and independent of r,
//        as rs_divider's: (|num| >> QUO_W) >= den.
//   rem: rem0 = num - q0 den, modulo 2^(DEN_W+2) (only those bits of the product).
//   out: one correction step either way: rem0 < 0: quo = q0 - 1, rem = rem0 + den;
//        rem0 >= den: quo = q0 + 1, rem = rem0 - den; otherwise q0 and rem0.
//
// Why one step suffices. With Q = num / den, num r / 2^shift = Q (1 + e), and
// when there is no overflow |Q| < 2^QUO_W, so |Q e| < 2^QUO_W 2^-(RECIP_BITS-2)
// <= 1 for RECIP_BITS >= QUO_W + 2 (checked below). As e < 0 the estimate lies
// in (Q - 1, Q] for Q >= 0 and in [Q, Q + 1) for Q < 0: q0 is floor(Q) - 1 or
// floor(Q) in the first case, floor(Q) or floor(Q) + 1 in the second. So rem0 is
// in [-den, 2 den), which DEN_W + 2 signed bits hold exactly, q0 fits QUO_W + 1
// signed bits, and the step above lands on floor(Q) and 0 <= rem < den.
//
// NUMS dividends may share one divisor: one reciprocal, and stages q, rem and
// out for each (the results are each those of a one-dividend instance).
//
// Latency: recip_latency(RECIP_BITS, TABLE_BITS) + 3 clocks from taking a pair
// to offering its result (11 at rs_setup_edges' SETUP_EDGE_NUM_BITS /
// SETUP_EDGE_DEN_BITS / SETUP_EDGE_QUO_BITS = 47 / 32 / 47, 9 at rs_viewport's
// VP_NUM_BITS / VP_DEN_BITS / VP_QUO_BITS = 66 / 41 / 25). The parameters'
// defaults are only a wide instance's: every user gives its own widths. The
// dividend and the divisor travel beside the reciprocal as its user bits, and
// with them user_i (a unit's other fields of the same beat), which comes out as
// user_o with its quotient. Stalls propagate as in rs_recip: instances of equal
// parameters fed the same valid_i and ready_i move in lockstep.
//
// Cost beyond rs_recip: a NUM_W x RECIP_BITS multiplier and a shift of its
// product by RECIP_BITS and 0 to DEN_W - 1 places more, to QUO_W + 1 bits (q0);
// a (QUO_W + 1) x DEN_W multiplier of which only the low DEN_W + 2 bits are
// formed (rem0); |num| and the overflow compare; two DEN_W + 2-bit adders and
// a QUO_W + 1-bit incrementer and decrementer; all but the reciprocal once per
// dividend. Registers: NUMS NUM_W + DEN_W per rs_recip stage (the operands),
// then per dividend QUO_W + DEN_W + 4 (q), as many (rem) and QUO_W + DEN_W + 2
// (out), DEN_W (q, rem) once, a valid bit each, and $bits(user_t) per stage.
module rs_qdiv
  import rs_recip_pkg::*;
#(
  parameter int unsigned NUM_W      = 74,         // dividend bits, signed
  parameter int unsigned DEN_W      = 48,         // divisor bits, unsigned, >= 1, <= NUM_W, <= 64
  parameter int unsigned QUO_W      = 47,         // magnitude bits of the quotient, >= 1, <= NUM_W
  parameter int unsigned RECIP_BITS = QUO_W + 2,  // the reciprocal's bits, >= QUO_W + 2
  parameter int unsigned TABLE_BITS = recip_default_table_bits(RECIP_BITS),
  parameter type         user_t     = logic,     // carried beside the pair, unchanged
  parameter int unsigned NUMS       = 1          // dividends sharing the divisor and its reciprocal
) (
  input  logic                    clk_i,
  input  logic                    rst_ni,
  input  logic                    valid_i,  // operands offered; hold until taken
  output logic                    ready_o,  // operands taken when valid_i && ready_o
  input  logic [NUMS-1:0][NUM_W-1:0] num_i,  // signed, each
  input  logic        [DEN_W-1:0] den_i,    // must be non-zero (0: ovf_o)
  input  user_t                   user_i,
  output logic                    valid_o,  // result offered; holds until taken
  input  logic                    ready_i,
  output logic [NUMS-1:0][QUO_W:0]   quo_o,  // floor(num / den), signed, each
  output logic [NUMS-1:0][DEN_W-1:0] rem_o,  // num - quo * den
  output logic [NUMS-1:0]            ovf_o,  // |num| / den >= 2^QUO_W
  output user_t                   user_o,   // user_i of that pair
  output logic                    busy_o,   // a division is in the pipeline
  output logic                    active_o  // a beat enters, moves on or leaves at the next edge
);

  // ---------------------------------------------------------------------------
  // Parameter limits (rs_recip checks DEN_W, RECIP_BITS and TABLE_BITS itself)
  // ---------------------------------------------------------------------------
  if (QUO_W < 1) begin : g_bad_quo_w_0
    $fatal(1, "rs_qdiv: QUO_W (%0d) must be at least 1", QUO_W);
  end
  if (NUMS < 1) begin : g_bad_nums
    $fatal(1, "rs_qdiv: NUMS (%0d) must be at least 1", NUMS);
  end
  if (DEN_W > NUM_W) begin : g_bad_den_w
    $fatal(1, "rs_qdiv: DEN_W %0d is wider than NUM_W %0d", DEN_W, NUM_W);
  end
  if (QUO_W > NUM_W) begin : g_bad_quo_w
    $fatal(1, "rs_qdiv: QUO_W %0d is wider than NUM_W %0d", QUO_W, NUM_W);
  end
  if (RECIP_BITS < QUO_W + 2) begin : g_bad_recip_bits
    // One correction step needs |e| <= 2^-QUO_W (see above).
    $fatal(1, "rs_qdiv: RECIP_BITS %0d is below QUO_W + 2 = %0d", RECIP_BITS, QUO_W + 2);
  end
  if (NUM_W + RECIP_BITS > 128) begin : g_bad_product
    $fatal(1, "rs_qdiv: NUM_W + RECIP_BITS = %0d exceeds 128 (the model's product of num and r)",
           NUM_W + RECIP_BITS);
  end

  localparam int unsigned ShiftW = recip_shift_bits(DEN_W, RECIP_BITS);
  localparam int unsigned PW     = NUM_W + RECIP_BITS + 1;  // num r, signed
  localparam int unsigned RW     = DEN_W + 2;               // rem0, signed: [-den, 2 den)

  typedef struct packed {
    logic [NUMS-1:0][NUM_W-1:0] num;
    logic        [DEN_W-1:0]    den;
    user_t                   user;
  } ops_t;

  // ---------------------------------------------------------------------------
  // The reciprocal, the operands beside it
  // ---------------------------------------------------------------------------
  logic                  rcp_valid, rcp_ready, rcp_busy, rcp_active;
  logic [RECIP_BITS-1:0] rcp_r;
  logic [ShiftW-1:0]     rcp_shift;
  ops_t                  ops_in, rcp_ops;

  assign ops_in = '{num: num_i, den: den_i, user: user_i};

  rs_recip #(
    .DEN_W     (DEN_W),
    .RECIP_BITS(RECIP_BITS),
    .TABLE_BITS(TABLE_BITS),
    .user_t    (ops_t)
  ) u_recip (
    .clk_i,
    .rst_ni,
    .valid_i,
    .ready_o,
    .den_i,
    .user_i  (ops_in),
    .valid_o (rcp_valid),
    .ready_i (rcp_ready),
    .recip_o (rcp_r),
    .shift_o (rcp_shift),
    .user_o  (rcp_ops),
    .busy_o  (rcp_busy),
    .active_o(rcp_active)
  );

  // ---------------------------------------------------------------------------
  // Stage control for the three stages after it, as in rs_recip
  // ---------------------------------------------------------------------------
  localparam int unsigned Stages = 3;  // q, rem, out

  logic [Stages-1:0] load;
  logic              ctrl_busy, ctrl_active;

  rs_pipe_ctrl #(
    .STAGES(Stages)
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

  assign busy_o   = rcp_busy || ctrl_busy;
  assign active_o = rcp_active || ctrl_active;

  // ---------------------------------------------------------------------------
  // The divisor and the user bits beside the three stages
  // ---------------------------------------------------------------------------
  logic [DEN_W-1:0] q_den_q, r_den_q;
  user_t            q_user_q, r_user_q, o_user_q;

  always_ff @(posedge clk_i) begin
    if (load[0]) begin
      q_den_q  <= rcp_ops.den;
      q_user_q <= rcp_ops.user;
    end
  end

  always_ff @(posedge clk_i) begin
    if (load[1]) begin
      r_den_q  <= q_den_q;
      r_user_q <= q_user_q;
    end
  end

  always_ff @(posedge clk_i) begin
    if (load[2]) o_user_q <= r_user_q;
  end

  assign user_o = o_user_q;

  // ---------------------------------------------------------------------------
  // Each dividend: stages q, rem and out
  // ---------------------------------------------------------------------------
  for (genvar n = 0; n < NUMS; n++) begin : g_num
    // Stage q: q0 = floor(num r / 2^shift); the overflow test
    logic signed [QUO_W:0] q_q0_q;
    logic        [RW-1:0]  q_num_q;  // num's low DEN_W + 2 bits
    logic                  q_ovf_q;

    always_ff @(posedge clk_i) begin
      if (load[0]) begin
        automatic logic signed [NUM_W-1:0] num  = $signed(rcp_ops.num[n]);
        automatic logic signed [PW-1:0]    prod = PW'(num) * PW'({1'b0, rcp_r});
        automatic logic        [NUM_W-1:0] mag  = num[NUM_W-1] ? NUM_W'(-num) : NUM_W'(num);
        q_q0_q  <= (QUO_W + 1)'(prod >>> rcp_shift);
        q_num_q <= RW'(num);
        q_ovf_q <= (mag >> QUO_W) >= NUM_W'(rcp_ops.den);
      end
    end

    // Stage rem: rem0 = num - q0 den, modulo 2^(DEN_W + 2)
    logic signed [QUO_W:0] r_q0_q;
    logic signed [RW-1:0]  r_rem_q;
    logic                  r_ovf_q;

    always_ff @(posedge clk_i) begin
      if (load[1]) begin
        automatic logic [RW-1:0] qd = RW'(q_q0_q) * RW'(q_den_q);
        r_rem_q <= q_num_q - qd;
        r_q0_q  <= q_q0_q;
        r_ovf_q <= q_ovf_q;
      end
    end

    // Stage out: one correction step
    logic signed [QUO_W:0]   o_quo_q;
    logic        [DEN_W-1:0] o_rem_q;
    logic                    o_ovf_q;

    always_ff @(posedge clk_i) begin
      if (load[2]) begin
        automatic logic signed [RW-1:0] den = RW'(r_den_q);
        if (r_rem_q[RW-1]) begin  // below 0
          o_quo_q <= r_q0_q - 1'b1;
          o_rem_q <= DEN_W'(r_rem_q + den);
        end else if (r_rem_q >= den) begin
          o_quo_q <= r_q0_q + 1'b1;
          o_rem_q <= DEN_W'(r_rem_q - den);
        end else begin
          o_quo_q <= r_q0_q;
          o_rem_q <= DEN_W'(r_rem_q);
        end
        o_ovf_q <= r_ovf_q;
      end
    end

    // The estimate is within one of the quotient (module header): rem0 in [-den, 2 den), so one
    // correction step lands on the floor. A reciprocal off by more is found here.
    always_ff @(posedge clk_i) begin
      assert (!load[2] || r_ovf_q
              || r_rem_q >= -$signed(RW'(r_den_q)) && r_rem_q < $signed(RW'(r_den_q) << 1))
        else $error("rs_qdiv: dividend %0d: the estimate's remainder %0d is not in [-%0d, 2 x %0d)",
                    n, r_rem_q, r_den_q, r_den_q);
    end

    assign quo_o[n] = o_quo_q;
    assign rem_o[n] = o_rem_q;
    assign ovf_o[n] = o_ovf_q;
  end

endmodule
