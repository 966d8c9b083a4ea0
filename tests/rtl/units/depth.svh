// depth_*: rs_depth (rtl_depth_test, rtl_write_test) with its union streams (frag_beat_t), its
// depth memory (rs_ram at FB_ADDR_BITS), its flag memory (rs_ram_bw, a word per tile) and an
// rs_clear of them, wired as in rs_core, plus a back door: a write port (a depth word and its
// flag, as a depth write sets them) and a read-back port (as rs_core's: the clear depth where the
// flag is 0).
`ifdef RS_BENCH_PORTS
  , input  cfg_t depth_cfg_i
  , `RS_SINK(depth),   input  frag_beat_t depth_frag_i
  , `RS_SOURCE(depth), output frag_beat_t depth_frag_o
  , `RS_IN_LOW(depth_flush_i)
  , output logic depth_pass_o, depth_fail_o, depth_busy_o
  , `RS_IN_LOW(depth_clear_valid_i)  // a clear by rs_clear (depth_cfg_i's viewport and values)
  , output logic depth_clear_ready_o
  , `RS_IN_LOW(depth_mem_wr_en_i)    // back door write (word and flag); raise flush_i with it
  , input  logic [FB_ADDR_BITS-1:0] depth_mem_wr_addr_i
  , input  logic [DEPTH_BITS-1:0]   depth_mem_wr_data_i
  , `RS_IN_LOW(depth_rb_en_i)        // read-back, while the unit is idle
  , input  logic [FB_ADDR_BITS-1:0] depth_rb_addr_i
  , output logic [DEPTH_BITS-1:0]   depth_rb_data_o  // one clock after depth_rb_en_i
`else
  logic                       z_rd_en, z_wr_en, z_clr_wr_en, z_clr_busy;
  logic [FB_ADDR_BITS-1:0]    z_rd_addr, z_wr_addr, z_fb_rd_addr;
  logic [DEPTH_BITS-1:0]      z_rd_data, z_wr_data, z_clr_depth;
  logic [CLEAR_ADDR_BITS-1:0] z_clr_addr;
  logic [CLEAR_WORD_BITS-1:0] z_rd_flags, z_wr_flags;
  logic [CLEAR_PIX_BITS-1:0]  z_rb_bit_q;
  logic [31:0]                z_clr_color;

  rs_depth u_depth (
    .clk_i, .rst_ni,
    .valid_i(depth_valid_i), .ready_o(depth_ready_o), .beat_i(depth_frag_i),
    .valid_o(depth_valid_o), .ready_i(depth_ready_i), .beat_o(depth_frag_o),
    .rd_en_o(z_rd_en), .rd_addr_o(z_rd_addr), .rd_data_i(z_rd_data),
    .wr_en_o(z_wr_en), .wr_addr_o(z_wr_addr), .wr_data_o(z_wr_data),
    .rd_flags_i(z_rd_flags), .wr_flags_o(z_wr_flags), .clear_depth_i(z_clr_depth),
    .flush_i(depth_flush_i || z_clr_busy), .pass_o(depth_pass_o), .fail_o(depth_fail_o),
    .busy_o (depth_busy_o), .fault_flip_i(1'b0)
  );
  `RS_CHECK_IN(depth, depth_frag_i);
  `RS_CHECK_OUT(depth, depth_frag_o, 1'b1);

  rs_clear u_depth_clear (
    .clk_i, .rst_ni, .cfg_i(depth_cfg_i),
    .valid_i(depth_clear_valid_i), .ready_o(depth_clear_ready_o),
    .wr_en_o(z_clr_wr_en), .wr_addr_o(z_clr_addr), .color_o(z_clr_color),
    .depth_o(z_clr_depth), .busy_o (z_clr_busy)
  );

  assign z_fb_rd_addr = depth_rb_en_i ? depth_rb_addr_i : z_rd_addr;

  rs_ram #(
    .WIDTH    (DEPTH_BITS),
    .ADDR_BITS(FB_ADDR_BITS)
  ) u_depth_ram (
    .clk_i,
    .rd_en_i  (z_rd_en || depth_rb_en_i),
    .rd_addr_i(z_fb_rd_addr),
    .rd_data_o(z_rd_data),
    .wr_en_i  (z_wr_en || depth_mem_wr_en_i),
    .wr_addr_i(depth_mem_wr_en_i ? depth_mem_wr_addr_i : z_wr_addr),
    .wr_data_i(depth_mem_wr_en_i ? depth_mem_wr_data_i : z_wr_data)
  );

  rs_ram_bw #(
    .WIDTH    (CLEAR_WORD_BITS),
    .ADDR_BITS(CLEAR_ADDR_BITS)
  ) u_depth_flags (
    .clk_i,
    .rd_en_i  (z_rd_en || depth_rb_en_i),
    .rd_addr_i(tile_word(z_fb_rd_addr)),
    .rd_data_o(z_rd_flags),
    .wr_en_i  (z_wr_en || depth_mem_wr_en_i || z_clr_wr_en),
    .wr_addr_i(z_clr_wr_en ? z_clr_addr
               : tile_word(depth_mem_wr_en_i ? depth_mem_wr_addr_i : z_wr_addr)),
    .wr_data_i(z_clr_wr_en ? '0 : '1),
    .wr_mask_i(z_clr_wr_en ? '1 : depth_mem_wr_en_i ? tile_mask(depth_mem_wr_addr_i) : z_wr_flags)
  );

  always_ff @(posedge clk_i) begin
    if (depth_rb_en_i) z_rb_bit_q <= tile_bit(depth_rb_addr_i);
  end
  assign depth_rb_data_o = z_rd_flags[z_rb_bit_q] ? z_rd_data : z_clr_depth;

  logic unused_depth_clear;  // the depth bench has no colour buffer
  assign unused_depth_clear = ^z_clr_color;
`endif
