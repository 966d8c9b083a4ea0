// rs_setup_edges: the three scanline walkers of a triangle; part of rs_setup.
//
// Edge functions E(x, y) = A x + B y + C at pixel centres for the edges
// v0->v1, v1->v2, v2->v0 (positive inside), with the top-left rule as a bias:
// a sample exactly on an edge is inside only for top and left edges. Each edge
// becomes a walker (edge_t) at row y0 of the box: U0 = B y0 + C - (0 or 1),
// and for a non-horizontal edge the bound it puts on x as the exact floor
// quotient and remainder U0 / |A|, with its per-row step B / |A| likewise
// (EdgeLo for A > 0, EdgeHi for A < 0); a horizontal edge (A = 0) is EdgeRow
// with q = U0 and dq = B. Exact integer arithmetic throughout: coverage is
// decided exactly as by the sequential version before it.
//
// Pipelined at one triangle a clock: an operand stage (the products of A, B,
// C and U0, in the enable branch), then three pipelined exact dividers
// (rs_qdiv, one per edge, U0 and B sharing one reciprocal of |A|; 11 clocks at
// NUM_W / DEN_W / QUO_W = SETUP_EDGE_NUM_BITS / SETUP_EDGE_DEN_BITS /
// SETUP_EDGE_QUO_BITS = 47 / 32 / 47), 12 clocks in all. The three move in
// lockstep (asserted); divider 0 carries beside its operands
// the walkers' other fields and side_i, which leaves as side_o with its
// triangle. A stage loads when it is empty or its beat moves on, so a stall at
// the output stops the pipeline stage by stage and nothing is lost or repeated.
//
// Cost: per edge two 23 x 23 multipliers and a 31 x 13 one (C and B y0), as
// in the sequential version, and one rs_qdiv where it had two rs_divider: an
// rs_recip of 49 bits from a 2^7-entry table (three Newton-Raphson
// iterations: 19 x 10, 10 x 18, 31 x 17, 17 x 30, 32 x 29, 29 x 53) and, per
// dividend, a 47 x 49 multiplier (q0) and the low 34 bits of a 48 x 32 one
// (rem0). Registers: the operand stage 6 NUM_W + 3 DEN_W + the walkers' other
// fields (3 (2 + 2 EDGE_COEF_BITS + EDGE_BITS)) + $bits(side_t), 2,098 per
// divider, and those fields and the side bits through divider 0's eleven
// stages (12,161 flop bits in all).
module rs_setup_edges
  import rs_pkg::*;
#(
  parameter int unsigned NUM_W = SETUP_EDGE_NUM_BITS,  // signed dividends U0 and B
  parameter int unsigned DEN_W = SETUP_EDGE_DEN_BITS,  // divisor |A|
  parameter int unsigned QUO_W = SETUP_EDGE_QUO_BITS,  // quotient magnitude bits
  parameter type         side_t = logic                // carried beside the triangle, unchanged
) (
  input  logic                        clk_i,
  input  logic                        rst_ni,
  input  logic                        valid_i,  // a triangle offered; holds until taken
  output logic                        ready_o,
  input  screen_vtx_t [2:0]           v_i,      // snapped vertices, counter-clockwise on screen (area2 > 0)
  input  logic signed [SCREEN_BITS:0] y0_i,     // first row of the box
  input  side_t                       side_i,
  output logic                        valid_o,  // its walkers offered; hold until taken
  input  logic                        ready_i,
  output edge_t [2:0]                 edges_o,
  output side_t                       side_o,
  output logic                        busy_o,   // a triangle is in the pipeline
  output logic                        active_o  // a triangle enters, moves on or leaves at the next edge
);

  // ---------------------------------------------------------------------------
  // What the widths must meet (derivations in rs_formats.def)
  // ---------------------------------------------------------------------------
  if (NUM_W < 2 * SCREEN_DELTA_BITS + 3 || NUM_W > EDGE_BITS) begin : g_bad_num_w
    $fatal(1, "rs_setup_edges: NUM_W %0d is not in 2 SCREEN_DELTA_BITS + 3 = %0d .. EDGE_BITS %0d", NUM_W,
           2 * SCREEN_DELTA_BITS + 3, EDGE_BITS);
  end
  if (DEN_W < SCREEN_DELTA_BITS + SUBPIX_BITS || DEN_W > EDGE_COEF_BITS) begin : g_bad_den_w
    $fatal(1, "rs_setup_edges: DEN_W %0d is not in SCREEN_DELTA_BITS + SUBPIX_BITS = %0d .. EDGE_COEF_BITS %0d",
           DEN_W, SCREEN_DELTA_BITS + SUBPIX_BITS, EDGE_COEF_BITS);
  end
  if (QUO_W + 1 > EDGE_BITS || QUO_W < NUM_W - SUBPIX_BITS) begin : g_bad_quo_w
    $fatal(1, "rs_setup_edges: QUO_W %0d is not in NUM_W - SUBPIX_BITS = %0d .. EDGE_BITS - 1 = %0d", QUO_W,
           NUM_W - SUBPIX_BITS, EDGE_BITS - 1);
  end

  localparam int unsigned NumDiv = 2 * 3;  // per edge e: 2 e for U0 / |A|, 2 e + 1 for B / |A|

  typedef logic signed [NUM_W-1:0] num_t;

  // What travels beside the quotients, as the user bits of divider 0.
  typedef struct packed {
    side_t                                side;
    edge_kind_e [2:0]                     kind;
    logic [2:0][EDGE_COEF_BITS-1:0]       b;     // B, the step of an EdgeRow
    logic [2:0][EDGE_BITS-1:0]            u0;    // U0, the q of an EdgeRow
    logic [2:0][EDGE_COEF_BITS-1:0]       div;   // |A|
  } meta_t;

  // ---------------------------------------------------------------------------
  // The operand stage
  // ---------------------------------------------------------------------------
  logic             op_valid_q, op_adv, take;
  num_t             num_q [NumDiv];
  logic [DEN_W-1:0] den_q [3];
  meta_t            meta_q, div_meta;
  logic             div_in_ready [3];  // the divider of edge e
  logic             div_out_valid[3];
  logic             div_busy     [3];
  logic             div_active   [3];
  logic signed [QUO_W:0] div_quo [NumDiv];
  logic [DEN_W-1:0] div_rem [NumDiv];
  logic             div_ovf [NumDiv];

  assign op_adv = !op_valid_q || div_in_ready[0];
  assign take   = valid_i && op_adv;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni)     op_valid_q <= 1'b0;
    else if (op_adv) op_valid_q <= valid_i;
  end

  always_ff @(posedge clk_i) begin
    if (take) begin
      for (int e = 0; e < 3; e++) begin
        automatic int   i  = e;
        automatic int   j  = (e + 1) % 3;
        automatic num_t xi = num_t'(v_i[i].x);
        automatic num_t yi = num_t'(v_i[i].y);
        automatic num_t ex = num_t'(v_i[j].x) - xi;
        automatic num_t ey = num_t'(v_i[j].y) - yi;
        automatic num_t a  = -(ey <<< SUBPIX_BITS);
        automatic num_t b  = ex <<< SUBPIX_BITS;
        automatic num_t c  = ex * (num_t'(SUBPIX_HALF) - yi) - ey * (num_t'(SUBPIX_HALF) - xi);
        automatic logic top_left = a > 0 || (a == 0 && b > 0);
        automatic num_t u0 = b * num_t'(y0_i) + c - (top_left ? num_t'(0) : num_t'(1));
        automatic logic [DEN_W-1:0] div = DEN_W'(a < 0 ? -a : a);
        meta_q.kind[e] <= a > 0 ? EdgeLo : a < 0 ? EdgeHi : EdgeRow;
        meta_q.b[e]    <= EDGE_COEF_BITS'(b);
        meta_q.u0[e]   <= EDGE_BITS'(u0);
        meta_q.div[e]  <= EDGE_COEF_BITS'(div);
        num_q[2*e]     <= u0;
        num_q[2*e+1]   <= b;
        den_q[e]       <= a == 0 ? DEN_W'(1) : div;
      end
      meta_q.side <= side_i;
    end
  end

  // ---------------------------------------------------------------------------
  // The dividers
  // ---------------------------------------------------------------------------
  // One divider per edge, its two dividends (U0, B) sharing |A| and its reciprocal.
  for (genvar e = 0; e < 3; e++) begin : g_div
    logic [1:0][NUM_W-1:0] num;
    logic [1:0][QUO_W:0]   quo;
    logic [1:0][DEN_W-1:0] rem;
    logic [1:0]            ovf;
    for (genvar c = 0; c < 2; c++) begin : g_c
      assign num[c]           = num_q[2*e+c];
      assign div_quo[2*e+c]   = $signed(quo[c]);
      assign div_rem[2*e+c]   = rem[c];
      assign div_ovf[2*e+c]   = ovf[c];
    end
    if (e == 0) begin : g_meta
      rs_qdiv #(
        .NUM_W (NUM_W),
        .DEN_W (DEN_W),
        .QUO_W (QUO_W),
        .user_t(meta_t),
        .NUMS  (2)
      ) u_div (
        .clk_i,
        .rst_ni,
        .valid_i(op_valid_q),
        .ready_o(div_in_ready[e]),
        .num_i  (num),
        .den_i  (den_q[e]),
        .user_i (meta_q),
        .valid_o(div_out_valid[e]),
        .ready_i,
        .quo_o  (quo),
        .rem_o  (rem),
        .ovf_o  (ovf),
        .user_o (div_meta),
        .busy_o (div_busy[e]),
        .active_o(div_active[e])
      );
    end else begin : g_plain
      logic unused_user;
      rs_qdiv #(
        .NUM_W(NUM_W),
        .DEN_W(DEN_W),
        .QUO_W(QUO_W),
        .NUMS (2)
      ) u_div (
        .clk_i,
        .rst_ni,
        .valid_i(op_valid_q),
        .ready_o(div_in_ready[e]),
        .num_i  (num),
        .den_i  (den_q[e]),
        .user_i (1'b0),
        .valid_o(div_out_valid[e]),
        .ready_i,
        .quo_o  (quo),
        .rem_o  (rem),
        .ovf_o  (ovf),
        .user_o (unused_user),
        .busy_o (div_busy[e]),
        .active_o(div_active[e])
      );
    end
  end

  // ---------------------------------------------------------------------------
  // The walkers
  // ---------------------------------------------------------------------------
  always_comb begin
    for (int e = 0; e < 3; e++) begin
      edges_o[e].kind = div_meta.kind[e];
      if (div_meta.kind[e] == EdgeRow) begin
        edges_o[e].div = '0;
        edges_o[e].q   = div_meta.u0[e];
        edges_o[e].r   = '0;
        edges_o[e].dq  = div_meta.b[e];
        edges_o[e].dr  = '0;
      end else begin
        edges_o[e].div = div_meta.div[e];
        edges_o[e].q   = EDGE_BITS'(div_quo[2*e]);
        edges_o[e].r   = EDGE_COEF_BITS'(div_rem[2*e]);
        edges_o[e].dq  = EDGE_COEF_BITS'(div_quo[2*e+1]);
        edges_o[e].dr  = EDGE_COEF_BITS'(div_rem[2*e+1]);
      end
    end
  end

  assign ready_o = op_adv;
  assign valid_o = div_out_valid[0];
  assign side_o  = div_meta.side;
  assign busy_o  = op_valid_q || div_busy[0];
  assign active_o = op_adv && (valid_i || op_valid_q) || div_active[0] || div_active[1] || div_active[2];

  // ---------------------------------------------------------------------------
  // Assertions
  // ---------------------------------------------------------------------------
  // The dividers move in lockstep: one differing from divider 0 would lose or repeat a quotient.
  rs_lockstep_check #(
    .N   (3),
    .UNIT("rs_setup_edges")
  ) u_lockstep (
    .clk_i,
    .rst_ni,
    .in_ready_i ({div_in_ready[2], div_in_ready[1], div_in_ready[0]}),
    .out_valid_i({div_out_valid[2], div_out_valid[1], div_out_valid[0]})
  );

  // A lint sink, not traced: with neither reader nor trace the simulator drops it.
  /* verilator tracing_off */
  logic unused_div;
  always_comb begin
    unused_div = 1'b0;
    for (int k = 0; k < NumDiv; k++) unused_div = unused_div ^ div_ovf[k];  // never overflows
    for (int e = 1; e < 3; e++) unused_div = unused_div ^ div_busy[e];
  end
  /* verilator tracing_on */

endmodule
