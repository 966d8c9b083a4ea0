// rs_setup_planes: the attribute planes of a triangle; part of rs_setup.
//
// For every row k of the attribute table (SEED section 5), with vertex values
// in plane units A_i = attr_i << (ATTR_FRAC_BITS - ATTR_VTX_FRAC[k]) and
// da1 = A_1 - A_0, da2 = A_2 - A_0, dx, dy the snapped vertex differences:
//   numA = da1 dy2 - da2 dy1,  numB = dx1 da2 - dx2 da1,
//   a = round(numA r 2^SUBPIX_BITS / 2^shift),  b likewise (half up),
//   c = A_0 + ((a dX + b dY + SUBPIX_HALF) >> SUBPIX_BITS),
// the gradients per pixel and the value at the centre of pixel (x0, y0) of the
// box (dX, dY: that centre minus vertex 0, in subpixels), all modulo
// 2^ATTR_BITS. r, shift come from ONE reciprocal of the doubled area, shared
// by every gradient: rs_recip gives 1 / area2 = r 2^-shift (1 - e) with
// 0 < e < 2^-AREA_RECIP_ERR_BITS. So a = a_exact (1 - e) + d_a, |d_a| <= 1/2
// unit (2^-ATTR_FRAC_BITS LSB), b likewise with the same e, and at a pixel
// centre P inside the triangle the plane's value is
//   A_0 + (1 - e) (A(P) - A_0) + d_a (Px - X0) + d_b (Py - Y0) + d_c:
// the shared e scales the plane's rise from vertex 0, which inside the triangle
// is below the row's value range 2^(VTX_ATTR_BITS - vtx_frac) LSB, however steep
// the plane; the roundings are those of exactly rounded gradients. The bound:
// 3/16 LSB + 2^-SETUP_RECIP_ERR_FRAC_BITS LSB (rs_formats.def, docs/formats.md,
// tests/precision/interp_test.cpp). The sequential version before it divided
// twice per attribute, exactly rounded (3/16 LSB).
//
// Only the low SETUP_GRAD_KEEP_BITS = ATTR_BITS + SUBPIX_BITS bits of a and b
// are kept past the gradient stage: c's products are formed modulo
// 2^SETUP_GRAD_KEEP_BITS, which gives c's low ATTR_BITS exactly.
//
// Pipelined at one triangle a clock: an operand stage (numA, numB, A_0 of
// every row, dX, dY), the reciprocal (rs_recip, 6 clocks at AREA_RECIP_BITS)
// with those operands as its user bits, a gradient stage, a value stage, and
// PAD_STAGES register stages (rs_stream_reg), so that the latency,
// 1 + 6 + 2 + PAD_STAGES, can equal rs_setup_edges' and both move in lockstep.
// The operands and gradients of a row are one generate block (g_attr[k]), so a
// row can be left out or gated by itself; the value stage is a loop over the
// rows into one register (the pad stages' input as it is).
//
// Cost per row: four 41 x 23 multipliers and two subtractors (numA, numB),
// two 64 x 33 (a, b: numerator x reciprocal), two 56 x 25 (c, modulo 2^56);
// and one rs_recip of AREA_BITS / AREA_RECIP_BITS = 48 / 33 bits (a 2^9-entry
// table, two Newton-Raphson iterations: 23 x 12, 12 x 22, 38 x 21, 21 x 37) for
// all rows, where the sequential version had two dividers per row. Registers:
// the operand stage and each of the reciprocal's six stages 2 SETUP_GRAD_NUM_BITS
// + ATTR_BITS per row plus 2 (SCREEN_BITS + 1); the gradient stage
// 2 SETUP_GRAD_KEEP_BITS + ATTR_BITS per row; the value stage and each pad stage
// 3 ATTR_BITS per row (docs/front-end.md, Cost: the sums).
module rs_setup_planes
  import rs_pkg::*;
  import rs_recip_pkg::*;
#(
  parameter int unsigned NUM_W      = SETUP_GRAD_NUM_BITS,   // signed numA, numB
  parameter int unsigned PROD_W     = SETUP_GRAD_PROD_BITS,  // signed numA r + rounding
  parameter int unsigned KEEP_W     = SETUP_GRAD_KEEP_BITS,  // low bits of a, b kept for c
  parameter int unsigned PAD_STAGES = 0                      // stages after the value stage
) (
  input  logic                        clk_i,
  input  logic                        rst_ni,
  input  logic                        valid_i,  // a triangle offered; holds until taken
  output logic                        ready_o,
  input  screen_vtx_t [2:0]           v_i,      // snapped vertices and their attributes
  input  logic signed [AREA_BITS-1:0] area2_i,  // twice the signed area, > 0
  input  logic signed [SCREEN_BITS:0] x0_i,     // the box corner: pixel (x0, y0)
  input  logic signed [SCREEN_BITS:0] y0_i,
  // The rows the draw uses (static while a triangle is inside).
  input  logic [NUM_ATTRS-1:0]        attr_en_i,
  output logic                        valid_o,  // its planes offered; hold until taken
  input  logic                        ready_i,
  output plane_t [NUM_ATTRS-1:0]      plane_o,
  output logic                        busy_o,   // a triangle is in the pipeline
  output logic                        active_o  // a triangle moves in, on or out at the next edge
);

  localparam int unsigned RecipBits = AREA_RECIP_BITS;
  localparam int unsigned TableBits = recip_default_table_bits(RecipBits);
  localparam int unsigned ShiftW    = recip_shift_bits(AREA_BITS, RecipBits);
  localparam int unsigned DW        = SCREEN_BITS + 1;  // dX, dY, signed

  // ---------------------------------------------------------------------------
  // What the widths must meet, row by row: a vertex value in plane units has
  // VTX_ATTR_BITS + ATTR_FRAC_BITS - vtx_frac bits, numA one more than it and a
  // coordinate difference (SCREEN_DELTA_BITS), and its sign.
  // ---------------------------------------------------------------------------
  for (genvar k = 0; k < NUM_ATTRS; k++) begin : g_check_attr
    localparam int unsigned PlaneBits = VTX_ATTR_BITS + ATTR_FRAC_BITS - ATTR_VTX_FRAC[k];
    if (ATTR_VTX_FRAC[k] > ATTR_FRAC_BITS) begin : g_bad_vtx_frac
      $fatal(1, "rs_setup: attribute row %0d: vtx_frac %0d is above ATTR_FRAC_BITS %0d", k,
             ATTR_VTX_FRAC[k], ATTR_FRAC_BITS);
    end
    if (PlaneBits + 1 > ATTR_BITS) begin : g_bad_plane
      $fatal(1, "rs_setup: attribute row %0d: a vertex value needs %0d plane bits, ", k,
             PlaneBits + 1, "ATTR_BITS is %0d", ATTR_BITS);
    end
    if (NUM_W < PlaneBits + SCREEN_DELTA_BITS + 2) begin : g_bad_num_w
      $fatal(1, "rs_setup_planes: NUM_W %0d is below %0d, the numerator of attribute row %0d",
             NUM_W, PlaneBits + SCREEN_DELTA_BITS + 2, k);
    end
  end
  if (PROD_W < NUM_W + RecipBits + 1) begin : g_bad_prod_w
    $fatal(1, "rs_setup_planes: PROD_W %0d is below NUM_W + AREA_RECIP_BITS + 1 = %0d", PROD_W,
           NUM_W + RecipBits + 1);
  end
  if (KEEP_W < ATTR_BITS + SUBPIX_BITS) begin : g_bad_keep_w
    $fatal(1, "rs_setup_planes: KEEP_W %0d is below ATTR_BITS + SUBPIX_BITS = %0d", KEEP_W,
           ATTR_BITS + SUBPIX_BITS);
  end
  if (RecipBits < SUBPIX_BITS + 2) begin : g_bad_recip_bits
    $fatal(1, "rs_setup_planes: AREA_RECIP_BITS %0d leaves no rounding bit below SUBPIX_BITS %0d",
           RecipBits, SUBPIX_BITS);
  end
  if (SETUP_RECIP_ERR_FRAC_BITS < 3) begin : g_bad_recip_err
    // 3/16 + 2^-SETUP_RECIP_ERR_FRAC_BITS must stay below 1/2 LSB for the 1 LSB promise.
    $fatal(1, "rs_setup_planes: SETUP_RECIP_ERR_FRAC_BITS %0d: ", SETUP_RECIP_ERR_FRAC_BITS,
           "the reciprocal is too coarse for the 1 LSB bound");
  end

  typedef logic signed [NUM_W-1:0]  num_t;
  typedef logic signed [PROD_W-1:0] prod_t;
  typedef logic        [KEEP_W-1:0] keep_t;
  typedef logic signed [KEEP_W-1:0] skeep_t;
  typedef logic signed [DW-1:0]     d_t;

  // The operands of one row, and of the triangle, as the reciprocal's user bits.
  typedef struct packed {
    num_t                na;
    num_t                nb;
    logic [ATTR_BITS-1:0] a0;  // A_0, modulo 2^ATTR_BITS
  } row_ops_t;
  typedef struct packed {
    row_ops_t [NUM_ATTRS-1:0] row;
    d_t                       dx;  // centre of pixel (x0, y0) minus vertex 0, subpixels
    d_t                       dy;
  } ops_t;

  // ---------------------------------------------------------------------------
  // The operand stage
  // ---------------------------------------------------------------------------
  logic                 op_valid, op_active, take;
  ops_t                 ops_q, rcp_ops;
  row_ops_t [NUM_ATTRS-1:0] op_rows;  // each row's operand registers (g_attr[k].op_q)
  d_t                   dx_q, dy_q;
  logic [AREA_BITS-1:0] den_q;
  logic                 rcp_in_ready, rcp_valid, rcp_ready, rcp_busy, rcp_active;
  logic [RecipBits-1:0] rcp_r;
  logic [ShiftW-1:0]    rcp_shift;

  rs_op_stage u_op (
    .clk_i,
    .rst_ni,
    .valid_i,
    .ready_o,
    .take_o  (take),
    .valid_o (op_valid),
    .ready_i (rcp_in_ready),
    .active_o(op_active)
  );

  // The triangle's operands, registered when it is taken; each row's are in g_attr[k].
  always_ff @(posedge clk_i) begin
    if (take) begin
      den_q <= AREA_BITS'(area2_i);
      dx_q  <= d_t'((x0_i <<< SUBPIX_BITS) + d_t'(SUBPIX_HALF) - d_t'(v_i[0].x));
      dy_q  <= d_t'((y0_i <<< SUBPIX_BITS) + d_t'(SUBPIX_HALF) - d_t'(v_i[0].y));
    end
  end

  assign ops_q = '{row: op_rows, dx: dx_q, dy: dy_q};

  // ---------------------------------------------------------------------------
  // The reciprocal of area2, the operands beside it
  // ---------------------------------------------------------------------------
  rs_recip #(
    .DEN_W     (AREA_BITS),
    .RECIP_BITS(RecipBits),
    .TABLE_BITS(TableBits),
    .user_t    (ops_t)
  ) u_recip (
    .clk_i,
    .rst_ni,
    .valid_i(op_valid),
    .ready_o(rcp_in_ready),
    .den_i  (den_q),
    .user_i (ops_q),
    .valid_o(rcp_valid),
    .ready_i(rcp_ready),
    .recip_o(rcp_r),
    .shift_o(rcp_shift),
    .user_o (rcp_ops),
    .busy_o (rcp_busy),
    .active_o(rcp_active)
  );

  // ---------------------------------------------------------------------------
  // Gradient and value stages: control
  // ---------------------------------------------------------------------------
  logic g_valid_q, g_adv, g_load, c_valid_q, c_adv, c_load, pad_ready;
  d_t   g_dx_q, g_dy_q;

  assign c_adv     = !c_valid_q || pad_ready;
  assign g_adv     = !g_valid_q || c_adv;
  assign rcp_ready = g_adv;
  assign g_load    = rcp_valid && g_adv;
  assign c_load    = g_valid_q && c_adv;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      g_valid_q <= 1'b0;
      c_valid_q <= 1'b0;
    end else begin
      if (g_adv) g_valid_q <= rcp_valid;
      if (c_adv) c_valid_q <= g_valid_q;
    end
  end

  always_ff @(posedge clk_i) begin
    if (g_load) begin
      g_dx_q <= rcp_ops.dx;
      g_dy_q <= rcp_ops.dy;
    end
  end

  // ---------------------------------------------------------------------------
  // Row by row: operands, gradients, value at the box corner
  // ---------------------------------------------------------------------------
  // The gradient stage's registers, a row each (written by g_attr[k]); the
  // value stage reads them for every row at once.
  keep_t                ga_q  [NUM_ATTRS];
  keep_t                gb_q  [NUM_ATTRS];
  logic [ATTR_BITS-1:0] ga0_q [NUM_ATTRS];

  for (genvar k = 0; k < NUM_ATTRS; k++) begin : g_attr
    localparam int Shift = ATTR_FRAC_BITS - ATTR_VTX_FRAC[k];  // vertex value to plane units

    row_ops_t             op_q;

    // numA, numB and A_0 (products evaluated only when a triangle is taken).
    // A row the draw does not use is not computed (its registers load 0) and leaves as 0.
    always_ff @(posedge clk_i) begin
      if (take && !attr_en_i[k]) begin
        op_q <= '0;
      end else if (take) begin
        automatic num_t a0  = num_t'(v_i[0].attr[k]) <<< Shift;
        automatic num_t da1 = (num_t'(v_i[1].attr[k]) <<< Shift) - a0;
        automatic num_t da2 = (num_t'(v_i[2].attr[k]) <<< Shift) - a0;
        automatic num_t dx1 = num_t'(v_i[1].x) - num_t'(v_i[0].x);
        automatic num_t dy1 = num_t'(v_i[1].y) - num_t'(v_i[0].y);
        automatic num_t dx2 = num_t'(v_i[2].x) - num_t'(v_i[0].x);
        automatic num_t dy2 = num_t'(v_i[2].y) - num_t'(v_i[0].y);
        op_q.na <= da1 * dy2 - da2 * dy1;
        op_q.nb <= dx1 * da2 - dx2 * da1;
        op_q.a0 <= ATTR_BITS'(a0);
      end
    end

    assign op_rows[k] = op_q;

    // a, b = round(num r / 2^(shift - SUBPIX_BITS)), half up; their low KEEP_W bits.
    always_ff @(posedge clk_i) begin
      if (g_load && !attr_en_i[k]) begin
        ga_q[k]  <= '0;
        gb_q[k]  <= '0;
        ga0_q[k] <= '0;
      end else if (g_load) begin
        automatic int unsigned sh   = int'(rcp_shift) - SUBPIX_BITS;
        automatic prod_t       half = prod_t'(1) <<< (sh - 1);
        automatic prod_t       pa   = prod_t'(rcp_ops.row[k].na) * prod_t'({1'b0, rcp_r}) + half;
        automatic prod_t       pb   = prod_t'(rcp_ops.row[k].nb) * prod_t'({1'b0, rcp_r}) + half;
        ga_q[k]  <= KEEP_W'(pa >>> sh);
        gb_q[k]  <= KEEP_W'(pb >>> sh);
        ga0_q[k] <= rcp_ops.row[k].a0;
      end
    end
  end

  // ---------------------------------------------------------------------------
  // The value stage: c = A_0 + ((a dX + b dY + SUBPIX_HALF) >> SUBPIX_BITS),
  // modulo 2^ATTR_BITS, every row's plane in one register
  // ---------------------------------------------------------------------------
  // One register of all rows, formed in its enable branch, that the first pad
  // stage reads as it is: rows in registers of their own would be gathered into
  // the pad stage's input by logic that a simulator evaluates in every clock
  // (docs/performance.md).
  typedef plane_t [NUM_ATTRS-1:0] planes_t;
  planes_t c_plane;

  always_ff @(posedge clk_i) begin
    if (c_load) begin
      automatic planes_t p;
      for (int k = 0; k < NUM_ATTRS; k++) begin
        p[k] = '0;
        if (attr_en_i[k]) begin
          // Signed, modulo 2^KEEP_W: the low bits of a dX + b dY + SUBPIX_HALF, exact.
          automatic skeep_t s = skeep_t'(ga_q[k]) * skeep_t'(g_dx_q)
                                + skeep_t'(gb_q[k]) * skeep_t'(g_dy_q) + skeep_t'(SUBPIX_HALF);
          p[k].a = ATTR_BITS'(ga_q[k]);
          p[k].b = ATTR_BITS'(gb_q[k]);
          p[k].c = ga0_q[k] + ATTR_BITS'(keep_t'(s) >> SUBPIX_BITS);
        end
      end
      c_plane <= p;
    end
  end

  // ---------------------------------------------------------------------------
  // Pad stages
  // ---------------------------------------------------------------------------
  // A chain of rs_stream_reg, each stage's planes a signal of its own block
  // (in an array of the stages' planes a simulator copies every element in
  // every clock; docs/performance.md).
  logic pad_valid[PAD_STAGES+1];
  logic pad_rdy  [PAD_STAGES+1];

  assign pad_valid[0] = c_valid_q;
  assign pad_ready    = pad_rdy[0];

  for (genvar s = 0; s < PAD_STAGES; s++) begin : g_pad
    planes_t data;  // the planes out of this stage
    if (s == 0) begin : g_first
      rs_stream_reg #(
        .data_t(planes_t)
      ) u_reg (
        .clk_i,
        .rst_ni,
        .valid_i(pad_valid[s]),
        .ready_o(pad_rdy[s]),
        .data_i (c_plane),
        .valid_o(pad_valid[s+1]),
        .ready_i(pad_rdy[s+1]),
        .data_o (data)
      );
    end else begin : g_next
      rs_stream_reg #(
        .data_t(planes_t)
      ) u_reg (
        .clk_i,
        .rst_ni,
        .valid_i(pad_valid[s]),
        .ready_o(pad_rdy[s]),
        .data_i (g_pad[s-1].data),
        .valid_o(pad_valid[s+1]),
        .ready_i(pad_rdy[s+1]),
        .data_o (data)
      );
    end
  end

  assign pad_rdy[PAD_STAGES] = ready_i;
  assign valid_o = pad_valid[PAD_STAGES];
  if (PAD_STAGES == 0) begin : g_no_pad
    assign plane_o = c_plane;
  end else begin : g_pad_out
    assign plane_o = g_pad[PAD_STAGES-1].data;
  end

  logic pad_busy;
  always_comb begin
    pad_busy = 1'b0;
    for (int s = 1; s <= PAD_STAGES; s++) pad_busy = pad_busy || pad_valid[s];
  end
  assign busy_o = op_valid || rcp_busy || g_valid_q || c_valid_q || pad_busy;

  // Each stage changes only where it may move with a beat offered to it or in it
  // (a pad stage, rs_stream_reg: ready_o with valid_i or its own beat).
  logic pad_active;
  always_comb begin
    pad_active = 1'b0;
    for (int s = 0; s < PAD_STAGES; s++) begin
      pad_active = pad_active || pad_rdy[s] && (pad_valid[s] || pad_valid[s+1]);
    end
  end
  assign active_o = op_active || rcp_active
                    || g_adv && (rcp_valid || g_valid_q) || c_adv && (g_valid_q || c_valid_q)
                    || pad_active;

endmodule
