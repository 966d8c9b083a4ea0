// rs_viewport: homogeneous division and viewport transform with snapping.
//
// For each vertex of a clip-space triangle (fixed point, CLIP_FRAC_BITS
// fraction bits) it computes, with real sequential dividers,
//   X = round((x / w + 1) * W / 2 * 2^SUBPIX_BITS)   16.8 snapped, row 0 at the top for Y:
//   Y = round((1 - y / w) * H / 2 * 2^SUBPIX_BITS)
//   Z = round((z / w + 1) / 2 * (2^DEPTH_BITS - 1))  UNORM24
// exactly (round half up of the exact rational), so a snapped coordinate is
// within half a subpixel of the exact projection of the fixed-point input.
// Nine dividers work in parallel, one per coordinate, four quotient bits per
// clock: a triangle takes ceil(25 / 4) + 4 = 11 clocks. A triangle with
// w <= 0 or a vertex outside the guard band or the depth range is dropped
// (drop_o pulses). That is a defensive check, counted but never met behind
// rs_clipper: every vertex the clipper passes on has w >= CLIP_W_MIN (its W
// plane), -w <= z <= w and x, y within the guard band up to a few LSB of
// rounding, which keeps X, Y inside the accepted range for any viewport up
// to MAX_FB_DIM.
module rs_viewport
  import rs_pkg::*;
(
  input  logic        clk_i,
  input  logic        rst_ni,
  input  cfg_t        cfg_i,      // fb_w, fb_h used; static while triangles flow
  input  logic        valid_i,
  output logic        ready_o,
  input  clip_tri_t   tri_i,
  output logic        valid_o,
  input  logic        ready_i,
  output screen_tri_t tri_o,
  output logic        drop_o,     // a triangle outside the accepted range was dropped
  output logic        busy_o      // holds a triangle
);

  localparam int unsigned NumW      = 2 * CLIP_BITS - 14;  // 66: (z + w) * (2^24 - 1) + w
  localparam int unsigned DenW      = CLIP_BITS + 1;       // 2 w
  localparam int unsigned DivQuoW   = 25;                  // |X|, |Y| < 2^21, Z < 2^24
  localparam int unsigned DivSteps = 4;  // quotient bits per clock in each divider
  localparam int          XyLimit   = GUARD_BAND_PIXELS << SUBPIX_BITS;
  localparam int          DepthMax  = (1 << DEPTH_BITS) - 1;

  typedef logic signed [NumW-1:0] num_t;
  typedef enum logic [1:0] {
    Idle,
    Start,
    Busy,
    Out
  } state_e;

  state_e      state_q, state_d;
  screen_tri_t out_q;

  // ---------------------------------------------------------------------------
  // Dividends and divisors, 3 coordinates x 3 vertices, registered when a
  // triangle is taken (wide products: evaluated only then)
  // ---------------------------------------------------------------------------
  num_t                    num_q [9];
  logic        [DenW-1:0]  den_q [9];
  logic                    w_pos;
  logic                    div_valid, div_ready, all_done;
  logic                    div_in_ready [9];
  logic                    div_out_valid[9];
  logic signed [DivQuoW:0] div_quo [9];
  logic        [DenW-1:0]  div_rem [9];
  logic                    div_ovf [9];

  // Never false behind rs_clipper (w >= CLIP_W_MIN there); kept for any other source.
  assign w_pos = tri_i.v[0].w > 0 && tri_i.v[1].w > 0 && tri_i.v[2].w > 0;

  always_ff @(posedge clk_i) begin
    if (state_q == Idle && valid_i) begin
      for (int i = 0; i < 3; i++) begin
        automatic num_t x = num_t'(tri_i.v[i].x);
        automatic num_t y = num_t'(tri_i.v[i].y);
        automatic num_t z = num_t'(tri_i.v[i].z);
        automatic num_t w = num_t'(tri_i.v[i].w);
        // round(n / d) = floor((2 n + d) / (2 d)); the factor 2 is folded into the scales.
        num_q[3*i+0] <= (x + w) * num_t'({cfg_i.fb_w, 8'b0}) + w;
        num_q[3*i+1] <= (w - y) * num_t'({cfg_i.fb_h, 8'b0}) + w;
        num_q[3*i+2] <= (z + w) * num_t'(DepthMax) + w;
        for (int c = 0; c < 3; c++) den_q[3*i+c] <= DenW'(tri_i.v[i].w) << 1;
      end
    end
  end

  for (genvar k = 0; k < 9; k++) begin : g_div
    rs_divider #(
      .NUM_W(NumW),
      .DEN_W(DenW),
      .QUO_W(DivQuoW),
      .STEPS(DivSteps)
    ) u_div (
      .clk_i,
      .rst_ni,
      .valid_i(div_valid),
      .ready_o(div_in_ready[k]),
      .num_i  (num_q[k]),
      .den_i  (den_q[k]),
      .valid_o(div_out_valid[k]),
      .ready_i(div_ready),
      .quo_o  (div_quo[k]),
      .rem_o  (div_rem[k]),
      .ovf_o  (div_ovf[k])
    );
  end

  // ---------------------------------------------------------------------------
  // Results: range checks and the screen-space triangle
  // ---------------------------------------------------------------------------
  logic in_range;
  screen_tri_t result;
  always_comb begin
    in_range = 1'b1;
    all_done = 1'b1;
    result   = out_q;
    for (int k = 0; k < 9; k++) begin
      all_done = all_done && div_out_valid[k];
      if (div_ovf[k]) in_range = 1'b0;
    end
    for (int i = 0; i < 3; i++) begin
      if (int'(div_quo[3*i+0]) < -XyLimit || int'(div_quo[3*i+0]) >= XyLimit) in_range = 1'b0;
      if (int'(div_quo[3*i+1]) < -XyLimit || int'(div_quo[3*i+1]) >= XyLimit) in_range = 1'b0;
      if (int'(div_quo[3*i+2]) < 0 || int'(div_quo[3*i+2]) > DepthMax) in_range = 1'b0;
      result.v[i].x       = SCREEN_BITS'(div_quo[3*i+0]);
      result.v[i].y       = SCREEN_BITS'(div_quo[3*i+1]);
      result.v[i].attr[0] = VTX_ATTR_BITS'(div_quo[3*i+2]);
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
        if (valid_i) begin
          if (w_pos) state_d = Start;
          else       drop_o  = 1'b1;
        end
      end
      Start: begin
        div_valid = 1'b1;
        state_d   = Busy;
      end
      Busy: begin
        if (all_done) begin
          div_ready = 1'b1;
          if (in_range) begin
            state_d = Out;
          end else begin
            drop_o  = 1'b1;
            state_d = Idle;
          end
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

  // The output triangle: id and colours when a triangle is taken, the
  // divided positions and depth when they are in range.
  always_ff @(posedge clk_i) begin
    if (state_q == Idle && valid_i) begin
      out_q.tri_id <= tri_i.tri_id;
      for (int i = 0; i < 3; i++) begin
        for (int c = 0; c < 4; c++) out_q.v[i].attr[1+c] <= tri_i.v[i].rgba[c];
      end
    end else if (state_q == Busy && all_done && in_range) begin
      out_q <= result;
    end
  end

  assign ready_o = state_q == Idle;
  assign valid_o = state_q == Out;
  assign tri_o   = out_q;
  assign busy_o  = state_q != Idle;

  // The remainders are not needed: rounding is folded into the dividends.
  // A lint sink, not traced: with neither reader nor trace the simulator drops it.
  /* verilator tracing_off */
  logic unused_div;
  always_comb begin
    unused_div = 1'b0;
    for (int k = 0; k < 9; k++) unused_div = unused_div ^ (^div_rem[k]) ^ div_in_ready[k];
  end
  /* verilator tracing_on */

endmodule
