// rs_divider: a sequential restoring divider, one quotient bit per clock.
//
// Computes the floor quotient and the non-negative remainder of a signed
// dividend by a positive divisor: num = quo * den + rem, 0 <= rem < den.
// Latency is QUO_W + 1 clocks from taking an operand pair to offering the
// result; it takes a new pair only when idle. A magnitude quotient of
// QUO_W bits or more sets ovf_o; quo_o and rem_o then mean nothing.
module rs_divider #(
  parameter int unsigned NUM_W = 64,  // dividend bits, signed
  parameter int unsigned DEN_W = 48,  // divisor bits, unsigned, > 0
  parameter int unsigned QUO_W = 48   // magnitude bits of the quotient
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

  localparam int unsigned CntW = $clog2(QUO_W + 1);

  state_e           state_q, state_d;
  logic [NUM_W-1:0] mag_q, mag_d;     // |num|, shifted left one bit per step
  logic [DEN_W-1:0] den_q, den_d;
  logic [DEN_W-1:0] rem_q, rem_d;     // partial remainder, always < den
  logic [QUO_W-1:0] quo_q, quo_d;     // magnitude quotient, filled from the LSB
  logic             neg_q, neg_d;
  logic             ovf_q, ovf_d;
  logic [CntW-1:0]  cnt_q, cnt_d;

  // Operand conditioning: magnitude of the dividend, and the overflow test on
  // the bits above the quotient (they must be smaller than the divisor).
  logic [NUM_W-1:0] num_mag;
  logic [NUM_W-1:0] num_high;
  assign num_mag  = num_i[NUM_W-1] ? NUM_W'(-num_i) : NUM_W'(num_i);
  assign num_high = num_mag >> QUO_W;

  // One restoring step: shift the next dividend bit into the remainder.
  logic [DEN_W:0] trial;
  assign trial = {rem_q, mag_q[NUM_W-1]};

  always_comb begin
    state_d = state_q;
    mag_d   = mag_q;
    den_d   = den_q;
    rem_d   = rem_q;
    quo_d   = quo_q;
    neg_d   = neg_q;
    ovf_d   = ovf_q;
    cnt_d   = cnt_q;
    unique case (state_q)
      Idle: begin
        if (valid_i) begin
          mag_d   = num_mag << (NUM_W - QUO_W);
          den_d   = den_i;
          rem_d   = DEN_W'(num_high);
          quo_d   = '0;
          neg_d   = num_i[NUM_W-1];
          ovf_d   = num_high >= NUM_W'(den_i);
          cnt_d   = CntW'(QUO_W);
          state_d = Busy;
        end
      end
      Busy: begin
        mag_d = mag_q << 1;
        if (trial >= {1'b0, den_q}) begin
          rem_d = DEN_W'(trial - {1'b0, den_q});
          quo_d = {quo_q[QUO_W-2:0], 1'b1};
        end else begin
          rem_d = DEN_W'(trial);
          quo_d = {quo_q[QUO_W-2:0], 1'b0};
        end
        cnt_d = cnt_q - 1'b1;
        if (cnt_q == CntW'(1)) state_d = Done;
      end
      Done: begin
        if (ready_i) state_d = Idle;
      end
      default: state_d = Idle;
    endcase
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q <= Idle;
      mag_q   <= '0;
      den_q   <= '0;
      rem_q   <= '0;
      quo_q   <= '0;
      neg_q   <= 1'b0;
      ovf_q   <= 1'b0;
      cnt_q   <= '0;
    end else begin
      state_q <= state_d;
      mag_q   <= mag_d;
      den_q   <= den_d;
      rem_q   <= rem_d;
      quo_q   <= quo_d;
      neg_q   <= neg_d;
      ovf_q   <= ovf_d;
      cnt_q   <= cnt_d;
    end
  end

  // Floor fix-up for a negative dividend: -(q, r) is (-q - 1, den - r) unless r = 0.
  always_comb begin
    if (!neg_q) begin
      quo_o = {1'b0, quo_q};
      rem_o = rem_q;
    end else if (rem_q == '0) begin
      quo_o = -{1'b0, quo_q};
      rem_o = '0;
    end else begin
      quo_o = -{1'b0, quo_q} - 1'b1;
      rem_o = den_q - rem_q;
    end
  end

  assign ready_o = state_q == Idle;
  assign valid_o = state_q == Done;
  assign ovf_o   = ovf_q;

endmodule
