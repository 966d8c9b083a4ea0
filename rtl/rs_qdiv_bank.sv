// rs_qdiv_bank: N pipelined exact dividers (rs_qdiv) behind one handshake.
// Divider d divides its NUMS dividends num_i[d] by den_i[d] (one reciprocal
// of den_i[d] for all of them); every quotient, remainder and overflow flag is
// rs_qdiv's. rs_viewport has a bank of three (one divider per vertex, four
// dividends over 2 w), rs_setup_edges one of three (one per edge, U0 and B
// over |A|).
//
// The dividers are of equal parameters and fed the same valid_i and ready_i,
// so they move in lockstep (rs_recip's rule; asserted below): divider 0's
// handshake and busy_o are the bank's, and the user bits travel through
// divider 0 alone. active_o is any divider's: each has its own stage
// registers, and its clock gate must open for any of them.
module rs_qdiv_bank #(
  parameter int unsigned N      = 3,         // dividers
  parameter int unsigned NUM_W  = 74,        // dividend bits, signed
  parameter int unsigned DEN_W  = 48,        // divisor bits, unsigned
  parameter int unsigned QUO_W  = 47,        // magnitude bits of a quotient
  parameter int unsigned NUMS   = 1,         // dividends per divider
  parameter type         user_t = logic,     // carried beside the operands, unchanged
  parameter string       UNIT   = "rs_qdiv_bank"  // named by the lockstep assertion
) (
  input  logic                              clk_i,
  input  logic                              rst_ni,
  input  logic                              valid_i,
  output logic                              ready_o,
  input  logic [N-1:0][NUMS-1:0][NUM_W-1:0] num_i,  // signed, each
  input  logic [N-1:0][DEN_W-1:0]           den_i,  // non-zero (0: ovf_o)
  input  user_t                             user_i,
  output logic                              valid_o,
  input  logic                              ready_i,
  output logic [N-1:0][NUMS-1:0][QUO_W:0]   quo_o,  // floor(num / den), signed, each
  output logic [N-1:0][NUMS-1:0][DEN_W-1:0] rem_o,  // num - quo * den
  output logic [N-1:0][NUMS-1:0]            ovf_o,  // |num| / den >= 2^QUO_W
  output user_t                             user_o,
  output logic                              busy_o,
  output logic                              active_o
);

  if (N < 1) begin : g_bad_n
    $fatal(1, "rs_qdiv_bank: N (%0d) must be at least 1", N);
  end

  logic [N-1:0] in_ready, out_valid, busy, active;

  for (genvar d = 0; d < N; d++) begin : g_div
    // Divider 0 carries the user bits; the others one constant bit (no flops
    // of user_t), left unread.
    localparam int unsigned UserW = d == 0 ? $bits(user_t) : 1;
    logic [UserW-1:0] user_in, user_out;
    if (d == 0) begin : g_user
      assign user_in = user_i;
      assign user_o  = user_t'(user_out);
    end else begin : g_no_user
      assign user_in = '0;
      /* verilator tracing_off */
      logic unused_user;
      assign unused_user = ^user_out;
      /* verilator tracing_on */
    end
    rs_qdiv #(
      .NUM_W (NUM_W),
      .DEN_W (DEN_W),
      .QUO_W (QUO_W),
      .user_t(logic [UserW-1:0]),
      .NUMS  (NUMS)
    ) u_div (
      .clk_i,
      .rst_ni,
      .valid_i,
      .ready_o (in_ready[d]),
      .num_i   (num_i[d]),
      .den_i   (den_i[d]),
      .user_i  (user_in),
      .valid_o (out_valid[d]),
      .ready_i,
      .quo_o   (quo_o[d]),
      .rem_o   (rem_o[d]),
      .ovf_o   (ovf_o[d]),
      .user_o  (user_out),
      .busy_o  (busy[d]),
      .active_o(active[d])
    );
  end

  assign ready_o  = in_ready[0];
  assign valid_o  = out_valid[0];
  assign busy_o   = busy[0];
  assign active_o = |active;

  // One divider out of step with divider 0 would lose or repeat a quotient.
  always_ff @(posedge clk_i) begin
    if (rst_ni) begin
      assert (in_ready == {N{in_ready[0]}} && out_valid == {N{out_valid[0]}})
        else $error("%s: the dividers are out of step", UNIT);
    end
  end

  /* verilator tracing_off */
  logic unused_busy;
  assign unused_busy = ^busy;  // busy[0] stands for all (lockstep)
  /* verilator tracing_on */

endmodule
