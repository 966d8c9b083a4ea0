// rs_divider: a sequential restoring divider, STEPS quotient bits per clock.
//
// Computes the floor quotient and the non-negative remainder of a signed
// dividend by a positive divisor: num = quo * den + rem, 0 <= rem < den.
// Each clock runs STEPS restoring steps in a chain (STEPS subtract-compare
// stages in series: a shorter divide for a longer path). Latency is
// ceil(QUO_W / STEPS) + 1 clocks from taking an operand pair to offering the
// result; it takes a new pair only when idle. A magnitude quotient of
// QUO_W bits or more sets ovf_o; quo_o and rem_o then mean nothing.
//
// The operand conditioning (|num|, the overflow test) is wide; it sits in the
// enable branch of the operand registers so that the simulator evaluates it
// only in the clock an operand pair is taken, not every clock.
module rs_divider #(
  parameter int unsigned NUM_W = 64,  // dividend bits, signed
  parameter int unsigned DEN_W = 48,  // divisor bits, unsigned, >= 1, <= NUM_W
  parameter int unsigned QUO_W = 48,  // magnitude bits of the quotient, >= 1; rounded up to a
                                      // multiple of STEPS, <= NUM_W
  parameter int unsigned STEPS = 1    // quotient bits per clock, >= 1
) (
  input  logic                    clk_i,
  input  logic                    rst_ni,
  input  logic                    valid_i,  // operands offered
  output logic                    ready_o,  // high while idle
  input  logic signed [NUM_W-1:0] num_i,
  input  logic        [DEN_W-1:0] den_i,    // must be non-zero
  output logic                    valid_o,  // result offered; holds until taken
  input  logic                    ready_i,
  output logic signed [QUO_W:0]   quo_o,    // floor(num / den)
  output logic        [DEN_W-1:0] rem_o,    // num - quo * den
  output logic                    ovf_o     // |num| / den >= 2^QUO_W
);

  typedef enum logic [1:0] {
    Idle,
    Busy,
    Done
  } state_e;

  // The quotient is computed over QuoP >= QUO_W bits, a whole number of clocks;
  // its bits above QUO_W are zero unless ovf_o.
  // (STEPS 0: refused below.)
  localparam int unsigned Clocks = STEPS > 0 ? (QUO_W + STEPS - 1) / STEPS : 1;
  localparam int unsigned QuoP   = Clocks * STEPS;
  localparam int unsigned CntW   = $clog2(Clocks + 1);

  // What the widths must meet: the padded quotient's bits are the dividend's
  // low QuoP bits (mag[QuoP-1:0]), and the overflow test compares the bits
  // above QUO_W with the divisor widened to NUM_W bits (a wider divisor
  // would lose its top bits there). STEPS need not divide QUO_W.
  if (STEPS < 1 || QUO_W < 1 || DEN_W < 1) begin : g_bad_zero_width
    $fatal(1, "rs_divider: STEPS (%0d), QUO_W (%0d) and DEN_W (%0d) must each be at least 1",
           STEPS, QUO_W, DEN_W);
  end
  if (QuoP > NUM_W) begin : g_bad_quo_w
    $fatal(1, "rs_divider: QUO_W %0d in steps of %0d pads the quotient to %0d bits, ",
           QUO_W, STEPS, QuoP, "more than NUM_W %0d", NUM_W);
  end
  if (DEN_W > NUM_W) begin : g_bad_den_w
    $fatal(1, "rs_divider: DEN_W %0d is wider than NUM_W %0d", DEN_W, NUM_W);
  end

  state_e           state_q, state_d;
  logic [QuoP-1:0]  low_q;       // the dividend's low QuoP magnitude bits, MSB next
  logic [DEN_W-1:0] den_q;
  logic [DEN_W-1:0] rem_q;       // partial remainder, always < den
  logic [QuoP-1:0]  quo_q;       // magnitude quotient, filled from the LSB
  logic             neg_q;
  logic             ovf_q;
  logic [CntW-1:0]  cnt_q;
  logic             take, step;
  logic signed [QUO_W:0] res_quo_q;  // the result, fixed up
  logic [DEN_W-1:0] res_rem_q;

  assign take = state_q == Idle && valid_i;
  assign step = state_q == Busy;

  // STEPS restoring steps a clock: each shifts the next dividend bit into the
  // remainder and subtracts the divisor where it fits. The chain is
  // combinational logic in front of rem_q and quo_q; it is written in the
  // step branch below so that the simulator evaluates it only in the clocks
  // the divider works, not in every clock of an idle divider.
  function automatic logic [DEN_W+STEPS-1:0] steps(logic [DEN_W-1:0] rem, logic [QuoP-1:0] low,
                                                   logic [DEN_W-1:0] den);
    logic [STEPS-1:0] bits;
    for (int s = 0; s < STEPS; s++) begin
      automatic logic [DEN_W:0] trial = {rem, low[QuoP-1-s]};
      bits[STEPS-1-s] = trial >= {1'b0, den};
      rem = bits[STEPS-1-s] ? DEN_W'(trial - {1'b0, den}) : DEN_W'(trial);
    end
    return {rem, bits};
  endfunction

  always_comb begin
    state_d = state_q;
    unique case (state_q)
      Idle:    if (valid_i) state_d = Busy;
      Busy:    if (cnt_q == CntW'(1)) state_d = Done;
      Done:    if (ready_i) state_d = Idle;
      default: state_d = Idle;
    endcase
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) state_q <= Idle;
    else         state_q <= state_d;
  end

  // The step branch comes first and reads every register before any is
  // written: written so, the simulator needs no shadow copies of them (a
  // register read after an assignment to it in its block, in text order,
  // costs a copy every clock). take and step are never high together.
  always_ff @(posedge clk_i) begin
    if (step) begin
      automatic logic [DEN_W+STEPS-1:0] st = steps(rem_q, low_q, den_q);
      automatic logic [STEPS-1:0] quo_bits = st[STEPS-1:0];
      automatic logic [DEN_W-1:0] rem_next = st[DEN_W+STEPS-1:STEPS];
      automatic logic [QuoP-1:0] quo_next = (quo_q << STEPS) | QuoP'(quo_bits);
      automatic logic last = cnt_q == CntW'(1);
      low_q <= low_q << STEPS;
      rem_q <= rem_next;
      quo_q <= quo_next;
      cnt_q <= cnt_q - 1'b1;
      if (last) begin
        // Last step: the floor fix-up for a negative dividend, -(q, r) is
        // (-q - 1, den - r) unless r = 0, registered once for the result.
        // (The padding bits above QUO_W are zero unless ovf_o.)
        automatic logic signed [QUO_W:0] qs = {1'b0, QUO_W'(quo_next)};
        if (!neg_q) begin
          res_quo_q <= qs;
          res_rem_q <= rem_next;
        end else if (rem_next == '0) begin
          res_quo_q <= -qs;
          res_rem_q <= '0;
        end else begin
          res_quo_q <= -qs - 1'b1;
          res_rem_q <= den_q - rem_next;
        end
      end
    end else if (take) begin
      // The bits above the quotient start the remainder; they must be below the divisor.
      automatic logic [NUM_W-1:0] mag  = num_i[NUM_W-1] ? NUM_W'(-num_i) : NUM_W'(num_i);
      automatic logic [NUM_W-1:0] high = mag >> QUO_W;
      low_q <= mag[QuoP-1:0];
      den_q <= den_i;
      rem_q <= DEN_W'(mag >> QuoP);
      quo_q <= '0;
      neg_q <= num_i[NUM_W-1];
      ovf_q <= high >= NUM_W'(den_i);
      cnt_q <= CntW'(Clocks);
    end
  end

  assign quo_o = res_quo_q;
  assign rem_o = res_rem_q;

  assign ready_o = state_q == Idle;
  assign valid_o = state_q == Done;

  // Bits of the padded quotient above QUO_W are zero whenever ovf_o is low.
  // A lint sink, not traced: with neither reader nor trace the simulator drops it.
  if (QuoP > QUO_W) begin : g_unused_pad
    /* verilator tracing_off */
    logic unused_pad;
    assign unused_pad = ^quo_q[QuoP-1:QUO_W];
    /* verilator tracing_on */
  end
  assign ovf_o   = ovf_q;

  // Restoring division keeps the partial remainder below the divisor at every step (when the
  // quotient fits: an overflowing one is flagged, its bits meaningless).
  always_ff @(posedge clk_i) begin
    assert (state_q != Busy || ovf_q || rem_q < den_q)
      else $error("rs_divider: partial remainder %0d is not below the divisor %0d", rem_q, den_q);
  end

endmodule
