// rs_upset_top: the units whose assertions watch their own state, each with an upset.
//
// The test (tests/rtl/upset_test.cpp) drives a unit with a few legal beats and raises one
// upset_*_i: at the falling edge of that clock, the top writes a wrong value into one of the
// unit's registers (a single-event upset, or the state a bug would leave), once the unit holds
// what the upset needs. The unit's own assertion must then fire, with its message; the same
// beats without the upset must pass. The writes name the units' registers (u_fifo.wr_ptr_q,
// ...): a renamed register fails this model's build, not silently its test. Written between
// the rising edges, an upset never races the unit's own flops.
//
// The units, their port prefixes and their upsets:
//   fifo_*    rs_fifo (32-bit beats, DEPTH 4); upset_fifo_i: the write pointer a beat on
//   sreg_*    rs_stream_reg (32-bit beats); upset_sreg_i: a waiting beat's valid dropped
//   span_*    rs_span; upset_span_i: edge 0's remainder set to its divisor
//   interp_*  rs_interp; upset_interp_i: the X counter past the span's end
//   clip_*    rs_clipper (trivial accept on); upset_clip_m_i: the polygon's vertex count at
//             CLIP_MAX_VERTS while it is built; upset_clip_w_i: vertex 0 at w = 0 as it is
//             emitted
//   div_*     rs_divider (32 / 16 / 16, a bit a clock); upset_div_i: the partial remainder at
//             the divisor
//   qd_*      rs_qdiv (32 / 16 / 16); upset_qd_i: the estimate's remainder at twice the divisor
//   clr_*     rs_clear; upset_clr_i: the tile column past the viewport's last
//   depth_*   rs_depth (memory read 0, its flags a port); no upset: a clear (flush_i) over a
//             fragment is an input that trips it
//   rop_*     rs_rop (memory read 0, its flags a port); upset_rop_live_i: the in-flight table
//             emptied with fragments in flight; upset_rop_addr_i: the oldest slot's pixel
//             changed
//   tex_*     rs_tex_addr; upset_tex_i: every bank's word of the first level at the level's end
module rs_upset_top
  import rs_pkg::*;
(
  input  logic clk_i,
  input  logic rst_ni,

  input  logic fifo_valid_i, output logic fifo_ready_o, input  logic [31:0] fifo_data_i,
  output logic fifo_valid_o, input  logic fifo_ready_i, output logic [31:0] fifo_data_o,
  input  logic upset_fifo_i,

  input  logic sreg_valid_i, output logic sreg_ready_o, input  logic [31:0] sreg_data_i,
  output logic sreg_valid_o, input  logic sreg_ready_i, output logic [31:0] sreg_data_o,
  input  logic upset_sreg_i,

  input  logic span_valid_i, output logic span_ready_o, input  setup_beat_t span_beat_i,
  output logic span_valid_o, input  logic span_ready_i, output span_beat_t  span_beat_o,
  input  logic upset_span_i,

  input  logic interp_valid_i, output logic interp_ready_o, input  span_beat_t   interp_beat_i,
  output logic interp_valid_o, input  logic interp_ready_i, output interp_beat_t interp_beat_o,
  input  logic upset_interp_i,

  input  logic clip_valid_i, output logic clip_ready_o, input  clip_beat_t clip_beat_i,
  output logic clip_valid_o, input  logic clip_ready_i, output clip_beat_t clip_beat_o,
  input  logic upset_clip_m_i, upset_clip_w_i,

  input  logic div_valid_i, output logic div_ready_o,
  input  logic signed [31:0] div_num_i, input logic [15:0] div_den_i,
  output logic div_valid_o, input  logic div_ready_i,
  output logic signed [16:0] div_quo_o, output logic [15:0] div_rem_o, output logic div_ovf_o,
  input  logic upset_div_i,

  input  logic qd_valid_i, output logic qd_ready_o,
  input  logic [31:0] qd_num_i, input logic [15:0] qd_den_i,
  output logic qd_valid_o, input  logic qd_ready_i,
  output logic [16:0] qd_quo_o, output logic [15:0] qd_rem_o, output logic qd_ovf_o,
  input  logic upset_qd_i,

  input  cfg_t clr_cfg_i, input logic clr_valid_i, output logic clr_ready_o,
  input  logic upset_clr_i,

  input  logic depth_valid_i, output logic depth_ready_o, input  frag_beat_t depth_beat_i,
  output logic depth_valid_o, input  logic depth_ready_i, output frag_beat_t depth_beat_o,
  input  logic depth_flush_i,
  input  logic [CLEAR_WORD_BITS-1:0] depth_rd_flags_i,  // the flag word read (0: not written)

  input  logic rop_valid_i, output logic rop_ready_o, input  frag_beat_t rop_beat_i,
  output logic rop_valid_o, input  logic rop_ready_i, output frag_beat_t rop_beat_o,
  input  logic upset_rop_live_i, upset_rop_addr_i,
  input  logic [COLOR_CHANNELS*CLEAR_WORD_BITS-1:0] rop_rd_flags_i,

  input  logic                         tex_desc_wr_en_i,
  input  logic [TEX_DESC_IDX_BITS-1:0] tex_desc_wr_idx_i,
  input  tex_desc_t                    tex_desc_wr_i,
  input  logic tex_valid_i, output logic tex_ready_o, input tex_req_t tex_req_i,
  output logic tex_valid_o, input  logic tex_ready_i,
  input  logic upset_tex_i
);

  // ---------------------------------------------------------------------------
  // The units
  // ---------------------------------------------------------------------------
  rs_fifo #(.data_t(logic [31:0]), .DEPTH(4)) u_fifo (
    .clk_i, .rst_ni,
    .valid_i(fifo_valid_i), .ready_o(fifo_ready_o), .data_i(fifo_data_i),
    .valid_o(fifo_valid_o), .ready_i(fifo_ready_i), .data_o(fifo_data_o), .empty_o()
  );

  rs_stream_reg #(.data_t(logic [31:0])) u_sreg (
    .clk_i, .rst_ni,
    .valid_i(sreg_valid_i), .ready_o(sreg_ready_o), .data_i(sreg_data_i),
    .valid_o(sreg_valid_o), .ready_i(sreg_ready_i), .data_o(sreg_data_o)
  );

  rs_span u_span (
    .clk_i, .rst_ni,
    .valid_i(span_valid_i), .ready_o(span_ready_o), .beat_i(span_beat_i),
    .valid_o(span_valid_o), .ready_i(span_ready_i), .beat_o(span_beat_o),
    .row_o(), .busy_o()
  );

  rs_interp u_interp (
    .clk_i, .rst_ni,
    .valid_i(interp_valid_i), .ready_o(interp_ready_o), .beat_i(interp_beat_i),
    .valid_o(interp_valid_o), .ready_i(interp_ready_i), .beat_o(interp_beat_o),
    .busy_o(), .fault_flip_i(1'b0)
  );

  rs_clipper u_clipper (
    .clk_i, .rst_ni,
    .valid_i(clip_valid_i), .ready_o(clip_ready_o), .beat_i(clip_beat_i), .trivial_i(1'b1),
    .valid_o(clip_valid_o), .ready_i(clip_ready_i), .beat_o(clip_beat_o),
    .accept_o(), .reject_o(), .clip_o(), .clip_busy_o(), .busy_o(), .active_o()
  );

  rs_divider #(.NUM_W(32), .DEN_W(16), .QUO_W(16), .STEPS(1)) u_div (
    .clk_i, .rst_ni,
    .valid_i(div_valid_i), .ready_o(div_ready_o), .num_i(div_num_i), .den_i(div_den_i),
    .valid_o(div_valid_o), .ready_i(div_ready_i),
    .quo_o(div_quo_o), .rem_o(div_rem_o), .ovf_o(div_ovf_o)
  );

  rs_qdiv #(.NUM_W(32), .DEN_W(16), .QUO_W(16)) u_qdiv (
    .clk_i, .rst_ni,
    .valid_i(qd_valid_i), .ready_o(qd_ready_o), .num_i(qd_num_i), .den_i(qd_den_i),
    .user_i(1'b0), .valid_o(qd_valid_o), .ready_i(qd_ready_i),
    .quo_o(qd_quo_o), .rem_o(qd_rem_o), .ovf_o(qd_ovf_o), .user_o(), .busy_o(), .active_o()
  );

  rs_clear u_clear (
    .clk_i, .rst_ni, .cfg_i(clr_cfg_i), .valid_i(clr_valid_i), .ready_o(clr_ready_o),
    .wr_en_o(), .wr_addr_o(), .color_o(), .depth_o(), .busy_o()
  );

  rs_depth u_depth (
    .clk_i, .rst_ni,
    .valid_i(depth_valid_i), .ready_o(depth_ready_o), .beat_i(depth_beat_i),
    .valid_o(depth_valid_o), .ready_i(depth_ready_i), .beat_o(depth_beat_o),
    .rd_en_o(), .rd_addr_o(), .rd_data_i('0), .wr_en_o(), .wr_addr_o(), .wr_data_o(),
    .rd_flags_i(depth_rd_flags_i), .wr_flags_o(), .clear_depth_i('1), .flush_i(depth_flush_i),
    .pass_o(), .fail_o(), .busy_o(), .fault_flip_i(1'b0)
  );

  rs_rop u_rop (
    .clk_i, .rst_ni,
    .valid_i(rop_valid_i), .ready_o(rop_ready_o), .beat_i(rop_beat_i),
    .valid_o(rop_valid_o), .ready_i(rop_ready_i), .beat_o(rop_beat_o),
    .rd_en_o(), .rd_addr_o(), .rd_data_i('0), .rd_flags_i(rop_rd_flags_i), .clear_color_i('0),
    .interlocks_o(), .busy_o()
  );

  rs_tex_addr u_tex (
    .clk_i, .rst_ni,
    .desc_wr_en_i(tex_desc_wr_en_i), .desc_wr_idx_i(tex_desc_wr_idx_i),
    .desc_wr_i(tex_desc_wr_i),
    .valid_i(tex_valid_i), .ready_o(tex_ready_o), .req_i(tex_req_i), .user_i(1'b0),
    .valid_o(tex_valid_o), .ready_i(tex_ready_i),
    .word_o(), .en_o(), .sel_o(), .wx_o(), .wy_o(), .f_o(), .first_o(), .second_o(),
    .user_o(), .busy_o()
  );

  // ---------------------------------------------------------------------------
  // The upsets, each once the unit holds what it needs (states by their encoding: rs_clipper's
  // Edge is 2 and Emit 5, rs_divider's Busy 1)
  // ---------------------------------------------------------------------------
  always @(negedge clk_i) begin
    if (upset_fifo_i) u_fifo.wr_ptr_q <= u_fifo.wr_ptr_q + 1'b1;
    if (upset_sreg_i && u_sreg.valid_q && !sreg_ready_i) u_sreg.valid_q <= 1'b0;
    if (upset_span_i && u_span.active_q) u_span.tri_q.edges[0].r <= u_span.tri_q.edges[0].div;
    if (upset_interp_i && u_interp.busy_q && !u_interp.tok_q) begin
      u_interp.x_q <= u_interp.x_end_q + 1'b1;
    end
    if (upset_clip_m_i && u_clipper.state_q == 3'd2) begin
      u_clipper.m_q <= $bits(u_clipper.m_q)'(CLIP_MAX_VERTS);
    end
    if (upset_clip_w_i && u_clipper.state_q == 3'd5) u_clipper.poly_q[0].w <= '0;
    if (upset_div_i && u_div.state_q == 2'd1) u_div.rem_q <= u_div.den_q;
    if (upset_qd_i) u_qdiv.g_num[0].r_rem_q <= $bits(u_qdiv.g_num[0].r_rem_q)'(2 * u_qdiv.r_den_q);
    if (upset_clr_i && clr_valid_i) begin
      u_clear.tx_q <= $bits(u_clear.tx_q)'(u_clear.w_last[FB_DIM_BITS-1:CLEAR_TILE_BITS]) + 1'b1;
    end
    if (upset_rop_live_i) u_rop.live_q <= '0;
    if (upset_rop_addr_i) u_rop.slot_addr_q[u_rop.head_q] <= ~u_rop.slot_addr_q[u_rop.head_q];
    if (upset_tex_i && u_tex.a_valid_q) begin
      for (int b = 0; b < TEX_BANKS; b++) begin
        u_tex.a_word_q[0][b] <= TEX_BANK_ADDR_BITS'(u_tex.a_hi_q[0]);
      end
    end
  end


endmodule
