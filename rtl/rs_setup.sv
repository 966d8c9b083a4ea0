// rs_setup: triangle setup, everything the span generator and the span
// interpolator need, from a culled triangle with area2 > 0.
//
// * Bounding box of pixel centres, clamped to the viewport (the scissor);
//   a triangle whose box is empty there is dropped (drop_o).
// * Edge functions E(x, y) = A x + B y + C at pixel centres for the edges
//   v0->v1, v1->v2, v2->v0 (positive inside), with the top-left rule as a
//   bias: a sample exactly on an edge is inside only for top and left edges.
//   Each edge becomes a scanline walker (edge_t): the bound it puts on x at
//   row y0 as a floor quotient and remainder, and its per-row step.
// * Attribute planes (SEED section 5): for every row of the attribute table
//   the gradients a = dA/dx and b = dA/dy per pixel, correctly rounded with
//   ATTR_FRAC_BITS fraction bits, and c, the value at the centre of pixel
//   (x0, y0); a vertex value is shifted to plane units by ATTR_FRAC_BITS -
//   ATTR_VTX_FRAC[k].
// 6 + 2 NUM_ATTRS sequential dividers run in parallel (two per edge, two per
// attribute: 18 for the default table's six attributes; SETUP_EDGE_QUO_BITS
// quotients four bits per clock, SETUP_ATTR_QUO_BITS quotients six bits per
// clock), so a triangle takes ceil(SETUP_ATTR_QUO_BITS / SETUP_ATTR_DIV_STEPS) + 5 = 17
// clocks, whatever the table.
module rs_setup
  import rs_pkg::*;
#(
  parameter int unsigned NUM_W      = SETUP_NUM_BITS,       // signed dividend of every divider
  parameter int unsigned ATTR_QUO_W = SETUP_ATTR_QUO_BITS,  // gradient magnitude bits
  parameter int unsigned WIDE_W     = SETUP_WIDE_BITS       // signed, every product here
) (
  input  logic       clk_i,
  input  logic       rst_ni,
  input  cfg_t       cfg_i,
  input  logic       valid_i,
  output logic       ready_o,
  input  cull_tri_t  tri_i,
  output logic       valid_o,
  input  logic       ready_i,
  output setup_tri_t tri_o,
  output logic       drop_o,   // a triangle with no pixel centre in the viewport box was dropped
  output logic       busy_o
);

  localparam int unsigned NumW       = NUM_W;
  localparam int unsigned DenW       = AREA_BITS;
  localparam int unsigned EdgeQuoW   = SETUP_EDGE_QUO_BITS;
  localparam int unsigned EdgeSteps  = SETUP_EDGE_DIV_STEPS;  // quotient bits per clock
  localparam int unsigned AttrQuoW   = ATTR_QUO_W;
  localparam int unsigned AttrSteps  = SETUP_ATTR_DIV_STEPS;
  localparam int unsigned NumEdgeDiv = 2 * 3;
  localparam int unsigned NumAttrDiv = 2 * NUM_ATTRS;
  localparam int unsigned NumDiv     = NumEdgeDiv + NumAttrDiv;
  localparam int unsigned WideW      = WIDE_W;

  // ---------------------------------------------------------------------------
  // What the widths must meet, row by row: a vertex value in plane units has
  // VTX_ATTR_BITS + ATTR_FRAC_BITS - vtx_frac bits, numA = da1 dy2 - da2 dy1
  // one more than it and a coordinate difference (SCREEN_DELTA_BITS); the
  // gradient 2^SUBPIX_BITS numA / area2, rounded, one more than that; the
  // dividend 2^(SUBPIX_BITS+1) numA + area2 and its sign two more. The corner
  // value a dX + b dY needs the gradient's bits and SCREEN_BITS, summed and signed.
  // ---------------------------------------------------------------------------
  for (genvar k = 0; k < NUM_ATTRS; k++) begin : g_check_attr
    localparam int unsigned PlaneBits = VTX_ATTR_BITS + ATTR_FRAC_BITS - ATTR_VTX_FRAC[k];
    if (ATTR_VTX_FRAC[k] > ATTR_FRAC_BITS) begin : g_bad_vtx_frac
      $fatal(1, "rs_setup: attribute row %0d: vtx_frac %0d is above ATTR_FRAC_BITS %0d", k, ATTR_VTX_FRAC[k],
             ATTR_FRAC_BITS);
    end
    if (PlaneBits + 1 > ATTR_BITS) begin : g_bad_plane
      $fatal(1, "rs_setup: attribute row %0d: a vertex value needs %0d plane bits, ATTR_BITS is %0d", k,
             PlaneBits + 1, ATTR_BITS);
    end
    if (NUM_W < PlaneBits + SCREEN_DELTA_BITS + SUBPIX_BITS + 4) begin : g_bad_num_w
      $fatal(1, "rs_setup: NUM_W %0d is below %0d, the dividend of attribute row %0d", NUM_W,
             PlaneBits + SCREEN_DELTA_BITS + SUBPIX_BITS + 4, k);
    end
    if (ATTR_QUO_W < PlaneBits + SCREEN_DELTA_BITS + SUBPIX_BITS + 2) begin : g_bad_quo_w
      $fatal(1, "rs_setup: ATTR_QUO_W %0d is below %0d, the gradient of attribute row %0d", ATTR_QUO_W,
             PlaneBits + SCREEN_DELTA_BITS + SUBPIX_BITS + 2, k);
    end
  end
  if (WIDE_W < ATTR_QUO_W + SCREEN_BITS + 3 || WIDE_W < NUM_W) begin : g_bad_wide_w
    $fatal(1, "rs_setup: WIDE_W %0d is below ATTR_QUO_W + SCREEN_BITS + 3 = %0d or NUM_W %0d", WIDE_W,
           ATTR_QUO_W + SCREEN_BITS + 3, NUM_W);
  end

  typedef logic signed [NumW-1:0]  num_t;
  typedef logic signed [WideW-1:0] wide_t;
  typedef logic signed [SCREEN_BITS:0] box_t;

  typedef enum logic [2:0] {
    Idle,
    Start,
    Div,
    Busy,
    Out
  } state_e;

  state_e     state_q, state_d;
  cull_tri_t  in_q;
  setup_tri_t out_q;

  // ---------------------------------------------------------------------------
  // Bounding box of pixel centres: x_lo = ceil((Xmin - SUBPIX_HALF) / 2^SUBPIX_BITS),
  // x_hi = floor((Xmax - SUBPIX_HALF) / 2^SUBPIX_BITS)
  // ---------------------------------------------------------------------------
  box_t xmin, xmax, ymin, ymax, bx_lo, bx_hi, by_lo, by_hi, bx0, bx1, by0, by1;
  logic box_empty;
  always_comb begin
    xmin = box_t'(in_q.v[0].x);
    xmax = xmin;
    ymin = box_t'(in_q.v[0].y);
    ymax = ymin;
    for (int i = 1; i < 3; i++) begin
      if (box_t'(in_q.v[i].x) < xmin) xmin = box_t'(in_q.v[i].x);
      if (box_t'(in_q.v[i].x) > xmax) xmax = box_t'(in_q.v[i].x);
      if (box_t'(in_q.v[i].y) < ymin) ymin = box_t'(in_q.v[i].y);
      if (box_t'(in_q.v[i].y) > ymax) ymax = box_t'(in_q.v[i].y);
    end
    bx_lo = (xmin + box_t'(SUBPIX_CEIL_BIAS)) >>> SUBPIX_BITS;
    bx_hi = (xmax - box_t'(SUBPIX_HALF)) >>> SUBPIX_BITS;
    by_lo = (ymin + box_t'(SUBPIX_CEIL_BIAS)) >>> SUBPIX_BITS;
    by_hi = (ymax - box_t'(SUBPIX_HALF)) >>> SUBPIX_BITS;
    bx0 = bx_lo < 0 ? '0 : bx_lo;
    by0 = by_lo < 0 ? '0 : by_lo;
    bx1 = bx_hi >= box_t'(cfg_i.fb_w) ? box_t'(cfg_i.fb_w) - 1 : bx_hi;
    by1 = by_hi >= box_t'(cfg_i.fb_h) ? box_t'(cfg_i.fb_h) - 1 : by_hi;
    box_empty = bx0 > bx1 || by0 > by1;
  end

  // ---------------------------------------------------------------------------
  // Division jobs: per edge floor(U0 / |A|) and floor(B / |A|); per attribute
  // round(2^SUBPIX_BITS numA / area2) and round(2^SUBPIX_BITS numB / area2). The wide operands are
  // registered in the Start clock (evaluated only then).
  // ---------------------------------------------------------------------------
  num_t                     num_q [NumDiv];
  logic [DenW-1:0]          den_q [NumDiv];
  logic                     div_valid, div_ready, all_done;
  logic                     div_in_ready [NumDiv];
  logic                     div_out_valid[NumDiv];
  logic signed [EdgeQuoW:0] edge_quo [NumEdgeDiv];
  logic signed [AttrQuoW:0] attr_quo [NumAttrDiv];
  logic [DenW-1:0]          div_rem [NumDiv];
  logic                     div_ovf [NumDiv];

  edge_kind_e                edge_kind_q [3];
  logic signed [EDGE_COEF_BITS-1:0] edge_b_q [3];
  logic signed [EDGE_BITS-1:0]      edge_u0_q [3];
  logic [EDGE_COEF_BITS-1:0] edge_div_q [3];

  always_ff @(posedge clk_i) begin
    if (state_q == Start) begin
      for (int e = 0; e < 3; e++) begin
        automatic int    i  = e;
        automatic int    j  = (e + 1) % 3;
        automatic wide_t xi = wide_t'(in_q.v[i].x);
        automatic wide_t yi = wide_t'(in_q.v[i].y);
        automatic wide_t ex = wide_t'(in_q.v[j].x) - xi;
        automatic wide_t ey = wide_t'(in_q.v[j].y) - yi;
        automatic wide_t a  = -(ey <<< SUBPIX_BITS);
        automatic wide_t b  = ex <<< SUBPIX_BITS;
        automatic wide_t c  = ex * (wide_t'(SUBPIX_HALF) - yi) - ey * (wide_t'(SUBPIX_HALF) - xi);
        automatic logic  top_left = a > 0 || (a == 0 && b > 0);
        automatic num_t  u0 = num_t'(b * wide_t'(by0) + c - (top_left ? wide_t'(0) : wide_t'(1)));
        automatic logic [EDGE_COEF_BITS-1:0] div = EDGE_COEF_BITS'(a < 0 ? -a : a);
        edge_kind_q[e] <= a > 0 ? EdgeLo : a < 0 ? EdgeHi : EdgeRow;
        edge_b_q[e]    <= EDGE_COEF_BITS'(b);
        edge_u0_q[e]   <= EDGE_BITS'(u0);
        edge_div_q[e]  <= div;
        num_q[2*e]     <= u0;
        num_q[2*e+1]   <= num_t'(b);
        den_q[2*e]     <= a == 0 ? DenW'(1) : DenW'(div);
        den_q[2*e+1]   <= a == 0 ? DenW'(1) : DenW'(div);
      end
      for (int k = 0; k < NUM_ATTRS; k++) begin
        automatic int    shift = ATTR_FRAC_BITS - ATTR_VTX_FRAC[k];  // vertex value to plane units
        automatic wide_t a0  = wide_t'(in_q.v[0].attr[k]) <<< shift;
        automatic wide_t da1 = (wide_t'(in_q.v[1].attr[k]) <<< shift) - a0;
        automatic wide_t da2 = (wide_t'(in_q.v[2].attr[k]) <<< shift) - a0;
        automatic wide_t dx1 = wide_t'(in_q.v[1].x) - wide_t'(in_q.v[0].x);
        automatic wide_t dy1 = wide_t'(in_q.v[1].y) - wide_t'(in_q.v[0].y);
        automatic wide_t dx2 = wide_t'(in_q.v[2].x) - wide_t'(in_q.v[0].x);
        automatic wide_t dy2 = wide_t'(in_q.v[2].y) - wide_t'(in_q.v[0].y);
        automatic wide_t area2 = wide_t'(in_q.area2);
        // round(n / d) = floor((2 n + d) / (2 d)), with 2 2^SUBPIX_BITS = 2^(SUBPIX_BITS + 1).
        num_q[NumEdgeDiv+2*k]   <= num_t'(((da1 * dy2 - da2 * dy1) <<< (SUBPIX_BITS + 1)) + area2);
        num_q[NumEdgeDiv+2*k+1] <= num_t'(((dx1 * da2 - dx2 * da1) <<< (SUBPIX_BITS + 1)) + area2);
        den_q[NumEdgeDiv+2*k]   <= DenW'(area2 <<< 1);
        den_q[NumEdgeDiv+2*k+1] <= DenW'(area2 <<< 1);
      end
    end
  end

  for (genvar k = 0; k < NumEdgeDiv; k++) begin : g_edge_div
    rs_divider #(
      .NUM_W(NumW),
      .DEN_W(DenW),
      .QUO_W(EdgeQuoW),
      .STEPS(EdgeSteps)
    ) u_div (
      .clk_i,
      .rst_ni,
      .valid_i(div_valid),
      .ready_o(div_in_ready[k]),
      .num_i  (num_q[k]),
      .den_i  (den_q[k]),
      .valid_o(div_out_valid[k]),
      .ready_i(div_ready),
      .quo_o  (edge_quo[k]),
      .rem_o  (div_rem[k]),
      .ovf_o  (div_ovf[k])
    );
  end

  for (genvar k = 0; k < NumAttrDiv; k++) begin : g_attr_div
    rs_divider #(
      .NUM_W(NumW),
      .DEN_W(DenW),
      .QUO_W(AttrQuoW),
      .STEPS(AttrSteps)
    ) u_div (
      .clk_i,
      .rst_ni,
      .valid_i(div_valid),
      .ready_o(div_in_ready[NumEdgeDiv+k]),
      .num_i  (num_q[NumEdgeDiv+k]),
      .den_i  (den_q[NumEdgeDiv+k]),
      .valid_o(div_out_valid[NumEdgeDiv+k]),
      .ready_i(div_ready),
      .quo_o  (attr_quo[k]),
      .rem_o  (div_rem[NumEdgeDiv+k]),
      .ovf_o  (div_ovf[NumEdgeDiv+k])
    );
  end

  always_comb begin
    all_done = 1'b1;
    for (int k = 0; k < NumDiv; k++) all_done = all_done && div_out_valid[k];
  end

  // ---------------------------------------------------------------------------
  // Results, registered in the clock the dividers finish (wide products: evaluated only then)
  // ---------------------------------------------------------------------------
  always_ff @(posedge clk_i) begin
    if (state_q == Busy && all_done) begin
      out_q.tri_id <= in_q.tri_id;
      out_q.x0     <= FB_DIM_BITS'(bx0);
      out_q.x1     <= FB_DIM_BITS'(bx1);
      out_q.y0     <= FB_DIM_BITS'(by0);
      out_q.y1     <= FB_DIM_BITS'(by1);
      for (int e = 0; e < 3; e++) begin
        out_q.edges[e].kind <= edge_kind_q[e];
        if (edge_kind_q[e] == EdgeRow) begin
          out_q.edges[e].div <= '0;
          out_q.edges[e].q   <= edge_u0_q[e];
          out_q.edges[e].r   <= '0;
          out_q.edges[e].dq  <= edge_b_q[e];
          out_q.edges[e].dr  <= '0;
        end else begin
          out_q.edges[e].div <= edge_div_q[e];
          out_q.edges[e].q   <= EDGE_BITS'(edge_quo[2*e]);
          out_q.edges[e].r   <= EDGE_COEF_BITS'(div_rem[2*e]);
          out_q.edges[e].dq  <= EDGE_COEF_BITS'(edge_quo[2*e+1]);
          out_q.edges[e].dr  <= EDGE_COEF_BITS'(div_rem[2*e+1]);
        end
      end
      for (int k = 0; k < NUM_ATTRS; k++) begin
        automatic int    shift = ATTR_FRAC_BITS - ATTR_VTX_FRAC[k];  // vertex value to plane units
        // The whole rounded gradient, however steep; a, b and c keep its low
        // ATTR_BITS, which are exact wherever the plane's value fits them.
        automatic wide_t ga = wide_t'(attr_quo[2*k]);
        automatic wide_t gb = wide_t'(attr_quo[2*k+1]);
        automatic wide_t half = wide_t'(SUBPIX_HALF);
        automatic wide_t cx = (ga * ((wide_t'(bx0) <<< SUBPIX_BITS) + half - wide_t'(in_q.v[0].x))
            + gb * ((wide_t'(by0) <<< SUBPIX_BITS) + half - wide_t'(in_q.v[0].y)) + half) >>> SUBPIX_BITS;
        out_q.plane[k].a <= ATTR_BITS'(ga);
        out_q.plane[k].b <= ATTR_BITS'(gb);
        out_q.plane[k].c <= ATTR_BITS'((wide_t'(in_q.v[0].attr[k]) <<< shift) + cx);
      end
    end
  end

  // ---------------------------------------------------------------------------
  // Control
  // ---------------------------------------------------------------------------
  always_comb begin
    state_d   = state_q;
    div_valid = 1'b0;
    div_ready = 1'b0;
    drop_o    = 1'b0;
    unique case (state_q)
      Idle: begin
        if (valid_i) state_d = Start;
      end
      Start: begin
        if (box_empty) begin
          drop_o  = 1'b1;
          state_d = Idle;
        end else begin
          state_d = Div;
        end
      end
      Div: begin
        div_valid = 1'b1;
        state_d   = Busy;
      end
      Busy: begin
        if (all_done) begin
          div_ready = 1'b1;
          state_d   = Out;
        end
      end
      Out: begin
        if (ready_i) state_d = Idle;
      end
      default: state_d = Idle;
    endcase
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) state_q <= Idle;
    else         state_q <= state_d;
  end

  always_ff @(posedge clk_i) begin
    if (state_q == Idle && valid_i) in_q <= tri_i;
  end

  assign ready_o = state_q == Idle;
  assign valid_o = state_q == Out;
  assign tri_o   = out_q;
  assign busy_o  = state_q != Idle;

  // A lint sink, not traced: with neither reader nor trace the simulator drops it.
  /* verilator tracing_off */
  logic unused_div;
  always_comb begin
    unused_div = 1'b0;
    for (int k = 0; k < NumDiv; k++) unused_div = unused_div ^ div_in_ready[k];
    for (int k = 0; k < NumDiv; k++) unused_div = unused_div ^ div_ovf[k];  // cannot overflow
    for (int k = NumEdgeDiv; k < NumDiv; k++) unused_div = unused_div ^ (^div_rem[k]);
  end
  /* verilator tracing_on */

endmodule
