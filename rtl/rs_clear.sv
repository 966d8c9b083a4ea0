// rs_clear: the fast clear. Rather than filling the colour and depth buffers
// pixel by pixel, it zeroes the "written since the clear" flags of every
// tile the viewport touches: one flag word (a tile of CLEAR_TILE_DIM x
// CLEAR_TILE_DIM pixels) per clock, tile row by tile row, the same word
// address in the depth and the colour flag memories, ceil(W / DIM) x
// ceil(H / DIM) clocks in all. It keeps the clear values of the render state
// it cleared with (color_o, depth_o): what a pixel whose flag is 0 holds, for
// the depth test and the read-back, until the next clear. Started by a beat
// on its command stream; the command is taken (ready_o) with the last word.
module rs_clear
  import rs_pkg::*;
(
  input  logic                       clk_i,
  input  logic                       rst_ni,
  input  cfg_t                       cfg_i,      // fb_w, fb_h, clear_color, clear_depth
  input  logic                       valid_i,    // clear requested
  output logic                       ready_o,    // the clear is done
  output logic                       wr_en_o,    // zero the flag word at wr_addr_o (both memories)
  output logic [CLEAR_ADDR_BITS-1:0] wr_addr_o,  // {ty, tx}
  output logic [31:0]                color_o,    // the clear values of the last clear
  output logic [DEPTH_BITS-1:0]      depth_o,
  output logic                       busy_o
);

  logic [CLEAR_TILE_DIM_BITS-1:0] tx_q, tx_d, ty_q, ty_d;
  logic [FB_DIM_BITS:0]           w_last, h_last;  // the last pixel's x, y
  logic                           last_x, last_y;
  logic [31:0]                    color_q;
  logic [DEPTH_BITS-1:0]          depth_q;

  assign w_last    = cfg_i.fb_w - 1'b1;
  assign h_last    = cfg_i.fb_h - 1'b1;
  assign last_x    = tx_q == w_last[FB_DIM_BITS-1:CLEAR_TILE_BITS];
  assign last_y    = ty_q == h_last[FB_DIM_BITS-1:CLEAR_TILE_BITS];
  assign wr_en_o   = valid_i;
  assign wr_addr_o = {ty_q, tx_q};
  assign color_o   = color_q;
  assign depth_o   = depth_q;
  assign ready_o   = valid_i && last_x && last_y;
  assign busy_o    = valid_i;

  // A lint sink, not traced: with neither reader nor trace the simulator drops it.
  /* verilator tracing_off */
  // fb_w, fb_h <= MAX_FB_DIM: the top bit of the last index is 0; the pixel in the tile is not
  // needed.
  logic unused_last;
  assign unused_last = ^{w_last[FB_DIM_BITS], w_last[CLEAR_TILE_BITS-1:0], h_last[FB_DIM_BITS],
                         h_last[CLEAR_TILE_BITS-1:0]};
  /* verilator tracing_on */

  always_comb begin
    tx_d = tx_q;
    ty_d = ty_q;
    if (valid_i) begin
      if (last_x) begin
        tx_d = '0;
        ty_d = last_y ? '0 : ty_q + 1'b1;
      end else begin
        tx_d = tx_q + 1'b1;
      end
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      tx_q <= '0;
      ty_q <= '0;
    end else begin
      tx_q <= tx_d;
      ty_q <= ty_d;
    end
  end

  // The clear values, taken while clearing (the render state is static then).
  always_ff @(posedge clk_i) begin
    if (valid_i) begin
      color_q <= cfg_i.clear_color;
      depth_q <= cfg_i.clear_depth;
    end
  end

  // Every flag word cleared lies in the viewport's tiles (the frame state is static while
  // clearing): a counter past them would clear the whole tile space.
  logic [CLEAR_TILE_DIM_BITS-1:0] tx_last, ty_last;
  assign tx_last = w_last[FB_DIM_BITS-1:CLEAR_TILE_BITS];
  assign ty_last = h_last[FB_DIM_BITS-1:CLEAR_TILE_BITS];
  always_ff @(posedge clk_i) begin
    assert (!valid_i || tx_q <= tx_last && ty_q <= ty_last)
      else $error("rs_clear: tile (%0d, %0d) is outside the viewport's last tile (%0d, %0d)", tx_q,
                  ty_q, tx_last, ty_last);
  end

endmodule
