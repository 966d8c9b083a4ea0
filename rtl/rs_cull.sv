// rs_cull: back-face and zero-area culling on snapped screen coordinates.
//
// area2 = (X1 - X0)(Y2 - Y0) - (X2 - X0)(Y1 - Y0), exact in AREA_BITS. With Y
// pointing down the screen, a triangle that is counter-clockwise in NDC (a
// front face, as GL_CCW) has area2 < 0. Zero area is always dropped; back
// faces are dropped when cfg_i.cull_back is set. Survivors leave with area2 > 0:
// front faces have v1 and v2 swapped, so setup sees one orientation only.
// One register stage, one triangle per clock.
module rs_cull
  import rs_pkg::*;
(
  input  logic        clk_i,
  input  logic        rst_ni,
  input  cfg_t        cfg_i,
  input  logic        valid_i,
  output logic        ready_o,
  input  screen_tri_t tri_i,
  output logic        valid_o,
  input  logic        ready_i,
  output cull_tri_t   tri_o,
  output logic        drop_zero_o,  // a zero-area triangle was dropped
  output logic        drop_back_o,  // a back face was dropped
  output logic        busy_o
);

  typedef logic signed [AREA_BITS-1:0] area_t;

  area_t     dx1, dy1, dx2, dy2, area2;
  cull_tri_t culled;
  logic      keep, reg_ready;

  assign dx1   = area_t'(tri_i.v[1].x) - area_t'(tri_i.v[0].x);
  assign dy1   = area_t'(tri_i.v[1].y) - area_t'(tri_i.v[0].y);
  assign dx2   = area_t'(tri_i.v[2].x) - area_t'(tri_i.v[0].x);
  assign dy2   = area_t'(tri_i.v[2].y) - area_t'(tri_i.v[0].y);
  assign area2 = dx1 * dy2 - dx2 * dy1;

  always_comb begin
    culled.tri_id = tri_i.tri_id;
    culled.v      = tri_i.v;
    culled.area2  = area2;
    if (area2 < 0) begin
      culled.v[1]  = tri_i.v[2];
      culled.v[2]  = tri_i.v[1];
      culled.area2 = -area2;
    end
  end

  assign keep        = area2 < 0 || (area2 > 0 && !cfg_i.cull_back);
  assign drop_zero_o = valid_i && ready_o && area2 == 0;
  assign drop_back_o = valid_i && ready_o && area2 > 0 && cfg_i.cull_back;
  // A dropped triangle is taken at once, even while the register is full.
  assign ready_o     = keep ? reg_ready : 1'b1;

  rs_stream_reg #(
    .data_t(cull_tri_t)
  ) u_reg (
    .clk_i,
    .rst_ni,
    .valid_i(valid_i && keep),
    .ready_o(reg_ready),
    .data_i (culled),
    .valid_o,
    .ready_i,
    .data_o (tri_o)
  );

  assign busy_o = valid_o;

endmodule
