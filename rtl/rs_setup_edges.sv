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
// SETUP_EDGE_QUO_BITS = 47 / 32 / 47; rs_qdiv_bank), 12 clocks in all. The
// three move in lockstep (asserted); divider 0 carries beside its operands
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
  // The snapped vertices, counter-clockwise on screen (area2 > 0).
  input  screen_vtx_t [2:0]           v_i,
  input  logic signed [SCREEN_BITS:0] y0_i,     // first row of the box
  input  side_t                       side_i,
  output logic                        valid_o,  // its walkers offered; hold until taken
  input  logic                        ready_i,
  output edge_t [2:0]                 edges_o,
  output side_t                       side_o,
  output logic                        busy_o,   // a triangle is in the pipeline
  output logic                        active_o  // a triangle moves in, on or out at the next edge
);

  // ---------------------------------------------------------------------------
  // What the widths must meet (derivations in rs_formats.def)
  // ---------------------------------------------------------------------------
  if (NUM_W < 2 * SCREEN_DELTA_BITS + 3 || NUM_W > EDGE_BITS) begin : g_bad_num_w
    $fatal(1, "rs_setup_edges: NUM_W %0d is not in 2 SCREEN_DELTA_BITS + 3 = %0d .. EDGE_BITS %0d",
           NUM_W, 2 * SCREEN_DELTA_BITS + 3, EDGE_BITS);
  end
  if (DEN_W < SCREEN_DELTA_BITS + SUBPIX_BITS || DEN_W > EDGE_COEF_BITS) begin : g_bad_den_w
    $fatal(1, "rs_setup_edges: DEN_W %0d is not in SCREEN_DELTA_BITS + SUBPIX_BITS = %0d ",
           DEN_W, SCREEN_DELTA_BITS + SUBPIX_BITS, ".. EDGE_COEF_BITS %0d", EDGE_COEF_BITS);
  end
  if (QUO_W + 1 > EDGE_BITS || QUO_W < NUM_W - SUBPIX_BITS) begin : g_bad_quo_w
    $fatal(1, "rs_setup_edges: QUO_W %0d is not in NUM_W - SUBPIX_BITS = %0d ",
           QUO_W, NUM_W - SUBPIX_BITS, ".. EDGE_BITS - 1 = %0d", EDGE_BITS - 1);
  end

  localparam int unsigned DivU0 = 0;  // the dividends of edge e's divider: U0 / |A|
  localparam int unsigned DivB  = 1;  // and B / |A|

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
  logic                        op_valid, op_active, take;
  logic [2:0][1:0][NUM_W-1:0]  num_q;     // edge e: U0, B
  logic [2:0][DEN_W-1:0]       den_q;     // edge e: |A| (1 for a horizontal edge)
  meta_t                       meta_q, div_meta;
  logic                        div_in_ready;  // the dividers take an operand set
  logic [2:0][1:0][QUO_W:0]    div_quo;
  logic [2:0][1:0][DEN_W-1:0]  div_rem;
  logic [2:0][1:0]             div_ovf;
  logic                        div_busy, div_active;

  rs_op_stage u_op (
    .clk_i,
    .rst_ni,
    .valid_i,
    .ready_o,
    .take_o  (take),
    .valid_o (op_valid),
    .ready_i (div_in_ready),
    .active_o(op_active)
  );

  // The operands, registered when a triangle is taken (products: evaluated only then).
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
        meta_q.kind[e]    <= a > 0 ? EdgeLo : a < 0 ? EdgeHi : EdgeRow;
        meta_q.b[e]       <= EDGE_COEF_BITS'(b);
        meta_q.u0[e]      <= EDGE_BITS'(u0);
        meta_q.div[e]     <= EDGE_COEF_BITS'(div);
        num_q[e][DivU0]   <= u0;
        num_q[e][DivB]    <= b;
        den_q[e]          <= a == 0 ? DEN_W'(1) : div;
      end
      meta_q.side <= side_i;
    end
  end

  // ---------------------------------------------------------------------------
  // The dividers: one per edge, its two dividends (U0, B) sharing |A| and its reciprocal
  // ---------------------------------------------------------------------------
  rs_qdiv_bank #(
    .N     (3),
    .NUM_W (NUM_W),
    .DEN_W (DEN_W),
    .QUO_W (QUO_W),
    .NUMS  (2),
    .user_t(meta_t),
    .UNIT  ("rs_setup_edges")
  ) u_div (
    .clk_i,
    .rst_ni,
    .valid_i (op_valid),
    .ready_o (div_in_ready),
    .num_i   (num_q),
    .den_i   (den_q),
    .user_i  (meta_q),
    .valid_o,
    .ready_i,
    .quo_o   (div_quo),
    .rem_o   (div_rem),
    .ovf_o   (div_ovf),
    .user_o  (div_meta),
    .busy_o  (div_busy),
    .active_o(div_active)
  );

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
        edges_o[e].q   = EDGE_BITS'($signed(div_quo[e][DivU0]));
        edges_o[e].r   = EDGE_COEF_BITS'(div_rem[e][DivU0]);
        edges_o[e].dq  = EDGE_COEF_BITS'($signed(div_quo[e][DivB]));
        edges_o[e].dr  = EDGE_COEF_BITS'(div_rem[e][DivB]);
      end
    end
  end

  assign side_o   = div_meta.side;
  assign busy_o   = op_valid || div_busy;
  assign active_o = op_active || div_active;

  // A lint sink, not traced: with neither reader nor trace the simulator drops it.
  /* verilator tracing_off */
  logic unused_ovf;
  assign unused_ovf = ^div_ovf;  // never overflows
  /* verilator tracing_on */

endmodule
