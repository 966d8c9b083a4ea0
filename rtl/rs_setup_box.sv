// rs_setup_box: the bounding box of a triangle's pixel centres, clamped to the
// viewport (the scissor); part of rs_setup.
//
//   x0 = max(ceil((Xmin - SUBPIX_HALF) / 2^SUBPIX_BITS), 0)
//   x1 = min(floor((Xmax - SUBPIX_HALF) / 2^SUBPIX_BITS), W - 1)
// and y0, y1 likewise. empty_o when no pixel centre of the box lies in the
// viewport (x0 > x1 or y0 > y1): rs_setup drops such a triangle. Exact integer
// arithmetic; combinational (min, max, two adders and a compare per bound).
module rs_setup_box
  import rs_pkg::*;
(
  input  cfg_t                       cfg_i,    // fb_w, fb_h used
  input  screen_vtx_t [2:0]          v_i,      // the triangle's vertices (their X, Y)
  output logic signed [SCREEN_BITS:0] x0_o,    // first column, >= 0
  output logic signed [SCREEN_BITS:0] x1_o,    // last column, <= W - 1
  output logic signed [SCREEN_BITS:0] y0_o,    // first row, >= 0
  output logic signed [SCREEN_BITS:0] y1_o,    // last row, <= H - 1
  output logic                       empty_o   // no pixel centre in the viewport
);

  typedef logic signed [SCREEN_BITS:0] box_t;

  box_t xmin, xmax, ymin, ymax, bx_lo, bx_hi, by_lo, by_hi;

  always_comb begin
    xmin = box_t'(v_i[0].x);
    xmax = xmin;
    ymin = box_t'(v_i[0].y);
    ymax = ymin;
    for (int i = 1; i < 3; i++) begin
      if (box_t'(v_i[i].x) < xmin) xmin = box_t'(v_i[i].x);
      if (box_t'(v_i[i].x) > xmax) xmax = box_t'(v_i[i].x);
      if (box_t'(v_i[i].y) < ymin) ymin = box_t'(v_i[i].y);
      if (box_t'(v_i[i].y) > ymax) ymax = box_t'(v_i[i].y);
    end
    bx_lo = (xmin + box_t'(SUBPIX_CEIL_BIAS)) >>> SUBPIX_BITS;
    bx_hi = (xmax - box_t'(SUBPIX_HALF)) >>> SUBPIX_BITS;
    by_lo = (ymin + box_t'(SUBPIX_CEIL_BIAS)) >>> SUBPIX_BITS;
    by_hi = (ymax - box_t'(SUBPIX_HALF)) >>> SUBPIX_BITS;
    x0_o = bx_lo < 0 ? '0 : bx_lo;
    y0_o = by_lo < 0 ? '0 : by_lo;
    x1_o = bx_hi >= box_t'(cfg_i.fb_w) ? box_t'(cfg_i.fb_w) - 1 : bx_hi;
    y1_o = by_hi >= box_t'(cfg_i.fb_h) ? box_t'(cfg_i.fb_h) - 1 : by_hi;
    empty_o = x0_o > x1_o || y0_o > y1_o;
  end

endmodule
