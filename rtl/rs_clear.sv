// rs_clear: clears the colour and depth buffers over the viewport, one pixel
// per clock, row by row. Started by a beat on its command stream; the
// command is taken (ready_o) when the last pixel is written.
module rs_clear
  import rs_pkg::*;
(
  input  logic                    clk_i,
  input  logic                    rst_ni,
  input  cfg_t                    cfg_i,      // fb_w, fb_h, clear_color, clear_depth
  input  logic                    valid_i,    // clear requested
  output logic                    ready_o,    // the clear is done
  output logic                    wr_en_o,
  output logic [FB_ADDR_BITS-1:0] wr_addr_o,
  output logic [31:0]             color_o,
  output logic [DEPTH_BITS-1:0]   depth_o,
  output logic                    busy_o
);

  logic [FB_DIM_BITS-1:0] x_q, x_d, y_q, y_d;
  logic                   last_x, last_y;

  assign last_x    = {1'b0, x_q} == cfg_i.fb_w - 1'b1;
  assign last_y    = {1'b0, y_q} == cfg_i.fb_h - 1'b1;
  assign wr_en_o   = valid_i;
  assign wr_addr_o = {y_q, x_q};
  assign color_o   = cfg_i.clear_color;
  assign depth_o   = cfg_i.clear_depth;
  assign ready_o   = valid_i && last_x && last_y;
  assign busy_o    = valid_i;

  always_comb begin
    x_d = x_q;
    y_d = y_q;
    if (valid_i) begin
      if (last_x) begin
        x_d = '0;
        y_d = last_y ? '0 : y_q + 1'b1;
      end else begin
        x_d = x_q + 1'b1;
      end
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      x_q <= '0;
      y_q <= '0;
    end else begin
      x_q <= x_d;
      y_q <= y_d;
    end
  end

endmodule
