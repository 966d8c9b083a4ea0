// rs_setup: triangle setup, everything the span generator and the span
// interpolator need, from a culled triangle with area2 > 0; three submodules.
//
// * rs_setup_box: bounding box of pixel centres, clamped to the viewport (the
//   scissor); a triangle whose box is empty there is dropped (drop_o).
// * rs_setup_edges: edge functions E(x, y) = A x + B y + C at pixel centres,
//   positive inside, with the top-left rule; each edge becomes a scanline
//   walker (edge_t) by exact pipelined floor division. Coverage is exact.
// * rs_setup_planes: for every row of the attribute table the plane gradients
//   a = dA/dx, b = dA/dy per pixel with ATTR_FRAC_BITS fraction bits and c, the
//   value at the centre of pixel (x0, y0), from ONE reciprocal of area2 shared
//   by every gradient (gradient = numerator x reciprocal); the error bound is
//   in its header and in rs_formats.def (SETUP_RECIP_ERR_FRAC_BITS).
//
// Pipelined at one triangle a clock: an input register, then the edges and
// the planes side by side (a fork: each takes the triangle only when both
// can), an output that takes their results together (a join) into a spill
// register (the output register and one entry behind it). The
// planes get PadStages register stages so that both have the same latency
// (12 clocks) and move in lockstep; the join keeps the results paired even if
// they did not. A triangle with an empty box goes through with them and takes
// its place in the output as a mark without data (drop_o pulses while it is
// at the head; it leaves at the edge), so drops and triangles kept leave in
// input order. Latency 1 + 12 + 1 = 14 clocks from taking a triangle to
// offering it. A stalled output stops every stage once the spill entry is
// full; busy_o is high while any stage holds a triangle.
//
// Cost, beside the sequential version before it (18 rs_divider in the default
// table, 6 + 2 NUM_ATTRS: 30 in wide; one triangle per 17 clocks; 19,271
// flop bits): three pipelined exact dividers (rs_qdiv, two dividends each) for
// the edge walkers and one pipelined reciprocal (rs_recip) for all attribute
// gradients, whatever the table (26,913 flop bits in the six-row default set
// of then; the output's spill entry adds a setup_tri_t, 3,091 bits in all
// with the box's frame size and the mark bits, 146,780 in today's 17 rows);
// the multipliers and registers of each submodule in its header, the sums in
// docs/front-end.md (Cost).
module rs_setup
  import rs_pkg::*;
  import rs_recip_pkg::*;
#(
  parameter int unsigned EDGE_NUM_W = SETUP_EDGE_NUM_BITS,   // signed dividend of the edge walkers
  parameter int unsigned GRAD_NUM_W = SETUP_GRAD_NUM_BITS,   // signed numerator of a gradient
  parameter int unsigned GRAD_PROD_W = SETUP_GRAD_PROD_BITS  // signed numerator x reciprocal
) (
  input  logic       clk_i,
  input  logic       rst_ni,
  input  cfg_t       cfg_i,
  // The rows the draw uses: the others get no plane work and leave as 0.
  input  logic [NUM_ATTRS-1:0] attr_en_i,
  input  logic       valid_i,
  output logic       ready_o,
  input  cull_tri_t  tri_i,
  output logic       valid_o,
  input  logic       ready_i,
  output setup_tri_t tri_o,
  output logic       drop_o,   // a triangle with no pixel centre in the viewport box was dropped
  output logic       busy_o,
  output logic       active_o  // a triangle enters, moves on or leaves at the next edge
);

  // The latencies of the two paths: rs_qdiv at the edge widths, and the planes'
  // operand stage, rs_recip and two stages; the planes get the difference as pad stages.
  localparam int unsigned EdgeRecipBits = SETUP_EDGE_QUO_BITS + 2;
  localparam int unsigned EdgeLatency   =
      1 + recip_latency(EdgeRecipBits, recip_default_table_bits(EdgeRecipBits)) + 3;
  localparam int unsigned PlaneLatency  =
      1 + recip_latency(AREA_RECIP_BITS, recip_default_table_bits(AREA_RECIP_BITS)) + 2;
  localparam int unsigned PadStages     =
      EdgeLatency > PlaneLatency ? EdgeLatency - PlaneLatency : 0;

  typedef logic signed [SCREEN_BITS:0] box_t;

  // What travels beside the edge walkers: the triangle's id and its box.
  typedef struct packed {
    logic [TRI_ID_BITS-1:0] tri_id;
    logic [FB_DIM_BITS-1:0] x0;
    logic [FB_DIM_BITS-1:0] x1;
    logic [FB_DIM_BITS-1:0] y0;
    logic [FB_DIM_BITS-1:0] y1;
    logic                   empty;  // no pixel centre in the viewport: dropped, as a mark
  } side_t;

  // ---------------------------------------------------------------------------
  // Input register and the bounding box
  // ---------------------------------------------------------------------------
  logic      in_valid, in_take, in_active;
  cull_tri_t in_q;
  box_t      bx0, bx1, by0, by1;
  logic      box_empty;
  side_t     side_in, side_out;
  logic      edges_ready_o, planes_ready_o;

  // In front of the fork into rs_setup_edges and rs_setup_planes: its triangle
  // moves on when both take it.
  rs_op_stage u_in (
    .clk_i,
    .rst_ni,
    .valid_i,
    .ready_o,
    .take_o  (in_take),
    .valid_o (in_valid),
    .ready_i (edges_ready_o && planes_ready_o),
    .active_o(in_active)
  );

  always_ff @(posedge clk_i) begin
    if (in_take) in_q <= tri_i;
  end

  // The frame state the box reads (the viewport's size), registered with the
  // triangle the input register takes (cfg_i is static while triangles
  // flow). The box then reads registers of this clock alone, and a simulator
  // evaluates it only in the clocks this unit runs.
  logic [$bits(cfg_i.fb_w)-1:0] box_w_q;  // cfg_t's widths (rs_formats.def), not restated
  logic [$bits(cfg_i.fb_h)-1:0] box_h_q;
  cfg_t                         box_cfg;
  always_ff @(posedge clk_i) begin
    if (in_take) begin
      box_w_q <= cfg_i.fb_w;
      box_h_q <= cfg_i.fb_h;
    end
  end
  always_comb begin
    box_cfg      = '0;
    box_cfg.fb_w = box_w_q;
    box_cfg.fb_h = box_h_q;
  end

  rs_setup_box u_box (
    .cfg_i  (box_cfg),
    .v_i    (in_q.v),
    .x0_o   (bx0),
    .x1_o   (bx1),
    .y0_o   (by0),
    .y1_o   (by1),
    .empty_o(box_empty)
  );

  assign side_in = '{
    tri_id: in_q.tri_id,
    x0:     FB_DIM_BITS'(bx0),
    x1:     FB_DIM_BITS'(bx1),
    y0:     FB_DIM_BITS'(by0),
    y1:     FB_DIM_BITS'(by1),
    empty:  box_empty
  };

  // ---------------------------------------------------------------------------
  // Edges and planes side by side: fork
  // ---------------------------------------------------------------------------
  logic                   edges_valid_i, edges_valid_o, edges_ready_i, edges_busy, edges_active;
  logic                   planes_valid_i, planes_valid_o, planes_ready_i, planes_busy,
                          planes_active;
  edge_t [2:0]            edges;
  plane_t [NUM_ATTRS-1:0] planes;

  assign edges_valid_i  = in_valid && planes_ready_o;
  assign planes_valid_i = in_valid && edges_ready_o;

  rs_setup_edges #(
    .NUM_W (EDGE_NUM_W),
    .side_t(side_t)
  ) u_edges (
    .clk_i,
    .rst_ni,
    .valid_i(edges_valid_i),
    .ready_o(edges_ready_o),
    .v_i    (in_q.v),
    .y0_i   (by0),
    .side_i (side_in),
    .valid_o(edges_valid_o),
    .ready_i(edges_ready_i),
    .edges_o(edges),
    .side_o (side_out),
    .busy_o (edges_busy),
    .active_o(edges_active)
  );

  rs_setup_planes #(
    .NUM_W     (GRAD_NUM_W),
    .PROD_W    (GRAD_PROD_W),
    .PAD_STAGES(PadStages)
  ) u_planes (
    .clk_i,
    .rst_ni,
    .valid_i(planes_valid_i),
    .ready_o(planes_ready_o),
    .v_i    (in_q.v),
    .area2_i(in_q.area2),
    .x0_i   (bx0),
    .y0_i   (by0),
    .attr_en_i,
    .valid_o(planes_valid_o),
    .ready_i(planes_ready_i),
    .plane_o(planes),
    .busy_o (planes_busy),
    .active_o(planes_active)
  );

  // ---------------------------------------------------------------------------
  // Join, and the output: a spill register
  // ---------------------------------------------------------------------------
  // Two entries: the output register (out_q, at the head: the beat offered)
  // and the spill entry behind it (spill_q), which takes a joined triangle
  // while the output waits. The join takes whenever the spill entry is free,
  // which is a register: no combinational path runs from ready_i (the span
  // generator's ready) into the pipeline above, and so none through rs_cull,
  // rs_viewport and rs_clipper to the input port. Without it the span
  // generator's ready was one AND-OR path through every stage of the front
  // end (the edges' and planes' stages among them), the longest path of the
  // core; and a simulator re-evaluated that whole path in every clock of the
  // span generator's clock, the front end idle or not. The cost: one more
  // triangle of flops (setup_tri_t). Rate and latency are those of one output
  // register: the join takes a triangle a clock while the output is taken a
  // beat a clock.
  //
  // A dropped triangle takes its place in the entries as a mark without data
  // (*_drop_q): at the head it pulses drop_o and leaves at the edge, ready_i
  // or not. So drops and kept triangles leave in input order, a clock a
  // triangle.
  logic       out_valid_q, out_drop_q, spill_valid_q, spill_drop_q;
  logic       out_adv, out_load, both, take, keep, drop;
  setup_tri_t out_q, spill_q, joined;
  assign out_adv        = !(spill_valid_q || spill_drop_q);
  assign out_load       = !out_valid_q || ready_i;  // the head empty, a drop, or taken at the edge
  assign both           = edges_valid_o && planes_valid_o;
  assign edges_ready_i  = out_adv && planes_valid_o;
  assign planes_ready_i = out_adv && edges_valid_o;
  assign take           = both && out_adv;
  assign keep           = take && !side_out.empty;
  assign drop           = take && side_out.empty;
  assign joined = '{
    tri_id: side_out.tri_id,
    x0:     side_out.x0,
    x1:     side_out.x1,
    y0:     side_out.y0,
    y1:     side_out.y1,
    edges:  edges,
    plane:  planes
  };
  // The spill entry is filled only while a kept triangle at the head waits,
  // and moves to the head when that one is taken (the join, stopped then,
  // takes nothing).
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      out_valid_q   <= 1'b0;
      out_drop_q    <= 1'b0;
      spill_valid_q <= 1'b0;
      spill_drop_q  <= 1'b0;
    end else if (out_load) begin
      out_valid_q   <= spill_valid_q || keep;
      out_drop_q    <= spill_drop_q || drop;
      spill_valid_q <= 1'b0;
      spill_drop_q  <= 1'b0;
    end else if (take) begin
      spill_valid_q <= keep;
      spill_drop_q  <= drop;
    end
  end
  always_ff @(posedge clk_i) begin
    if (out_load && spill_valid_q) out_q   <= spill_q;
    else if (out_load && keep)     out_q   <= joined;
    if (!out_load && keep)         spill_q <= joined;
  end
  assign drop_o = out_drop_q;
  assign valid_o = out_valid_q;
  assign tri_o   = out_q;
  assign busy_o  = in_valid || edges_busy || planes_busy || out_valid_q || out_drop_q
                || spill_valid_q || spill_drop_q;
  // Nothing changes at the edge without: the input register taking or emptying, a
  // beat moving in the edges or the planes (a triangle kept or dropped at the join
  // is one leaving both), the head of the output leaving (a drop always does;
  // the spill entry moves up only then). While every triangle here waits on the
  // output (the spill entry full, a kept triangle at the head, no stage above
  // with a bubble to move into), none of these holds: the enable of the unit's
  // clock gate (rs_core), which then stops a stalled setup too.
  assign active_o = in_active || edges_active || planes_active || out_valid_q && ready_i
                 || out_drop_q;

  // A kept box lies in the viewport: x1, y1 fit FB_DIM_BITS (x0, y0 are read whole by the
  // submodules).
  // A lint sink, not traced: with neither reader nor trace the simulator drops it.
  /* verilator tracing_off */
  logic unused_box_hi;
  assign unused_box_hi = ^{bx1[SCREEN_BITS:FB_DIM_BITS], by1[SCREEN_BITS:FB_DIM_BITS]};
  /* verilator tracing_on */

  // ---------------------------------------------------------------------------
  // Assertions
  // ---------------------------------------------------------------------------
  // Equal latencies keep the two paths in lockstep: a result waiting alone at the
  // join would mean they drifted apart (no beat is lost, but throughput would be).
  always_ff @(posedge clk_i) begin
    if (rst_ni) begin
      assert (edges_valid_o == planes_valid_o)
      else $error("rs_setup: edges and planes out of step");
    end
  end

endmodule
