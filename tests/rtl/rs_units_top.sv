// rs_units_top: every RTL unit side by side, for the unit benches.
//
// One verilated model serves all unit benches (tests/rtl/*_test.cpp): each
// unit has its own ports, named with a prefix per unit, and only clk_i and
// rst_ni are shared. A bench drives one unit and leaves the others idle.
//
//   div_edge_*  rs_divider as rs_setup's edge walkers have it (NUM_W SETUP_NUM_BITS, DEN_W AREA_BITS,
//               QUO_W SETUP_EDGE_QUO_BITS, STEPS SETUP_EDGE_DIV_STEPS)
//   div_attr_*  rs_divider as rs_setup's attribute planes have it (QUO_W SETUP_ATTR_QUO_BITS,
//               STEPS SETUP_ATTR_DIV_STEPS)
//   div_vp_*    rs_divider as rs_viewport has it (NUM_W VP_NUM_BITS, DEN_W VP_DEN_BITS,
//               QUO_W VP_QUO_BITS, STEPS VP_DIV_STEPS)
//   clip_*    rs_clipper
//   vp_*      rs_viewport
//   cull_*    rs_cull
//   setup_*   rs_setup
//   span_*    rs_span
//   interp_*  rs_interp
//   depth_*   rs_depth with its depth memory (rs_ram at FB_ADDR_BITS), its flag
//             memory (rs_ram_bw, a word per tile) and an rs_clear of them, wired
//             as in rs_core, plus a back door: a write port (a depth word and
//             its flag, as a depth write sets them) and a read-back port (as
//             rs_core's: the clear depth where the flag is 0)
//   cw_*      rs_color_write, its write port brought out (no memory)
//   clr_*     rs_clear, its flag-word write port brought out (no memories)
//   fifo_*    rs_fifo (32-bit beats, DEPTH 4 as rs_core's span FIFO)
//   sreg_*    rs_stream_reg (32-bit beats)
//   rcp48_*   rs_recip for the doubled area (DEN_W AREA_BITS, RECIP_BITS AREA_RECIP_BITS),
//             a 16-bit tag as its user bits
//   qd74_*    rs_qdiv as the edge walkers will use it (NUM_W 74, DEN_W 48, QUO_W 47)
//   qd66_*    rs_qdiv as the viewport will use it (NUM_W 66, DEN_W 41, QUO_W 25)
//   tc_*      rs_tex_coord, a 16-bit tag as its user bits
//   tex_*     rs_tex_sample with its texel memory and descriptor table (the host's write
//             ports brought out), a 16-bit tag as its user bits, banks of
//             2^TEX_BENCH_BANK_ADDR_BITS words (the full 2^TEX_BANK_ADDR_BITS would
//             add 32 MiB to reset to every bench's model)
//   blend_*   rs_blend, a 32-bit tag as its user bits
//   shade_*   rs_shade, a 32-bit tag as its user bits
//
// The units that take draws' state tokens (rs_clipper, rs_cull, rs_span,
// rs_interp, rs_depth, rs_color_write) have their union streams here
// (clip_beat_t .. frag_beat_t): a bench sends a token to set a unit's draw
// state and takes it back out.
//
// rs_stream_check watches both streams of every unit (u_check_<prefix>_in,
// u_check_<prefix>_out): a bench that breaks the valid/ready rule on an
// input, or a unit that breaks it on an output, fails an assertion. The
// outputs of the units clocked through a gate (their output registers) are
// compared after the clocks their gate ran in (src_en_i, as in rs_core).
module rs_units_top
  import rs_pkg::*;
  import rs_tile_pkg::*;
(
  input  logic                    clk_i,
  input  logic                    rst_ni,

  // rs_divider, rs_setup's edge walker widths
  input  logic                              div_edge_valid_i,
  output logic                              div_edge_ready_o,
  input  logic signed [SETUP_NUM_BITS-1:0]  div_edge_num_i,
  input  logic        [AREA_BITS-1:0]       div_edge_den_i,
  output logic                              div_edge_valid_o,
  input  logic                              div_edge_ready_i,
  output logic signed [SETUP_EDGE_QUO_BITS:0] div_edge_quo_o,
  output logic        [AREA_BITS-1:0]       div_edge_rem_o,
  output logic                              div_edge_ovf_o,

  // rs_divider, rs_setup's attribute widths
  input  logic                              div_attr_valid_i,
  output logic                              div_attr_ready_o,
  input  logic signed [SETUP_NUM_BITS-1:0]  div_attr_num_i,
  input  logic        [AREA_BITS-1:0]       div_attr_den_i,
  output logic                              div_attr_valid_o,
  input  logic                              div_attr_ready_i,
  output logic signed [SETUP_ATTR_QUO_BITS:0] div_attr_quo_o,
  output logic        [AREA_BITS-1:0]       div_attr_rem_o,
  output logic                              div_attr_ovf_o,

  // rs_divider, rs_viewport's widths
  input  logic                              div_vp_valid_i,
  output logic                              div_vp_ready_o,
  input  logic signed [VP_NUM_BITS-1:0]     div_vp_num_i,
  input  logic        [VP_DEN_BITS-1:0]     div_vp_den_i,
  output logic                              div_vp_valid_o,
  input  logic                              div_vp_ready_i,
  output logic signed [VP_QUO_BITS:0]       div_vp_quo_o,
  output logic        [VP_DEN_BITS-1:0]     div_vp_rem_o,
  output logic                              div_vp_ovf_o,

  // rs_clipper
  input  logic                    clip_valid_i,
  output logic                    clip_ready_o,
  input  clip_beat_t              clip_tri_i,
  output logic                    clip_valid_o,
  input  logic                    clip_ready_i,
  output clip_beat_t              clip_tri_o,
  output logic                    clip_accept_o,
  output logic                    clip_reject_o,
  output logic                    clip_clip_o,
  output logic                    clip_clip_busy_o,
  output logic                    clip_busy_o,

  // rs_viewport
  input  cfg_t                    vp_cfg_i,
  input  logic                    vp_valid_i,
  output logic                    vp_ready_o,
  input  clip_tri_t               vp_tri_i,
  output logic                    vp_valid_o,
  input  logic                    vp_ready_i,
  output screen_tri_t             vp_tri_o,
  output logic                    vp_drop_o,
  output logic                    vp_busy_o,

  // rs_cull
  input  logic                    cull_valid_i,
  output logic                    cull_ready_o,
  input  screen_beat_t            cull_tri_i,
  output logic                    cull_valid_o,
  input  logic                    cull_ready_i,
  output cull_beat_t              cull_tri_o,
  output logic                    cull_drop_zero_o,
  output logic                    cull_drop_back_o,
  output logic                    cull_busy_o,

  // rs_setup
  input  cfg_t                    setup_cfg_i,
  input  logic                    setup_valid_i,
  output logic                    setup_ready_o,
  input  cull_tri_t               setup_tri_i,
  output logic                    setup_valid_o,
  input  logic                    setup_ready_i,
  output setup_tri_t              setup_tri_o,
  output logic                    setup_drop_o,
  output logic                    setup_busy_o,

  // rs_span
  input  logic                    span_valid_i,
  output logic                    span_ready_o,
  input  setup_beat_t             span_tri_i,
  output logic                    span_valid_o,
  input  logic                    span_ready_i,
  output span_beat_t              span_span_o,
  output logic                    span_row_o,
  output logic                    span_busy_o,

  // rs_interp
  input  logic                    interp_valid_i,
  output logic                    interp_ready_o,
  input  span_beat_t              interp_span_i,
  output logic                    interp_valid_o,
  input  logic                    interp_ready_i,
  output interp_beat_t            interp_frag_o,
  output logic                    interp_busy_o,

  // rs_depth and its memory
  input  cfg_t                    depth_cfg_i,
  input  logic                    depth_valid_i,
  output logic                    depth_ready_o,
  input  frag_beat_t              depth_frag_i,
  output logic                    depth_valid_o,
  input  logic                    depth_ready_i,
  output frag_beat_t              depth_frag_o,
  input  logic                    depth_flush_i,
  output logic                    depth_pass_o,
  output logic                    depth_fail_o,
  output logic                    depth_busy_o,
  input  logic                    depth_clear_valid_i, // a clear by rs_clear (depth_cfg_i's viewport and values)
  output logic                    depth_clear_ready_o,
  input  logic                    depth_mem_wr_en_i,   // back door write (word and flag); raise flush_i with it
  input  logic [FB_ADDR_BITS-1:0] depth_mem_wr_addr_i,
  input  logic [DEPTH_BITS-1:0]   depth_mem_wr_data_i,
  input  logic                    depth_rb_en_i,       // read-back, while the unit is idle
  input  logic [FB_ADDR_BITS-1:0] depth_rb_addr_i,
  output logic [DEPTH_BITS-1:0]   depth_rb_data_o,     // one clock after depth_rb_en_i

  // rs_fifo
  input  logic                    fifo_valid_i,
  output logic                    fifo_ready_o,
  input  logic [31:0]             fifo_data_i,
  output logic                    fifo_valid_o,
  input  logic                    fifo_ready_i,
  output logic [31:0]             fifo_data_o,
  output logic                    fifo_empty_o,

  // rs_color_write (its write port, without a memory)
  input  logic                    cw_stall_i,
  input  logic                    cw_valid_i,
  output logic                    cw_ready_o,
  input  frag_beat_t              cw_frag_i,
  output logic                    cw_wr_en_o,
  output logic [FB_ADDR_BITS-1:0] cw_wr_addr_o,
  output logic [31:0]             cw_wr_data_o,
  output logic [31:0]             cw_wr_mask_o,
  output logic [COLOR_CHANNELS*CLEAR_WORD_BITS-1:0] cw_wr_flags_o,

  // rs_clear (its write port, without memories)
  input  cfg_t                    clr_cfg_i,
  input  logic                    clr_valid_i,
  output logic                    clr_ready_o,
  output logic                    clr_wr_en_o,
  output logic [CLEAR_ADDR_BITS-1:0] clr_wr_addr_o,
  output logic [31:0]             clr_color_o,
  output logic [DEPTH_BITS-1:0]   clr_depth_o,
  output logic                    clr_busy_o,

  // rs_stream_reg
  input  logic                    sreg_valid_i,
  output logic                    sreg_ready_o,
  input  logic [31:0]             sreg_data_i,
  output logic                    sreg_valid_o,
  input  logic                    sreg_ready_i,
  output logic [31:0]             sreg_data_o,

  // The pipelined arithmetic of a front end at one triangle a clock, at the widths it
  // will use; the port widths set the instances' parameters.
  // rs_recip, 1 / area2: DEN_W AREA_BITS, RECIP_BITS AREA_RECIP_BITS (error < 2^-31)
  input  logic                       rcp48_valid_i,
  output logic                       rcp48_ready_o,
  input  logic [AREA_BITS-1:0]       rcp48_den_i,
  input  logic [15:0]                rcp48_tag_i,    // user bits
  output logic                       rcp48_valid_o,
  input  logic                       rcp48_ready_i,
  output logic [AREA_RECIP_BITS-1:0] rcp48_recip_o,
  output logic [rs_recip_pkg::recip_shift_bits(AREA_BITS, AREA_RECIP_BITS)-1:0] rcp48_shift_o,
  output logic [15:0]                rcp48_tag_o,
  output logic                       rcp48_busy_o,
  output logic                       rcp48_active_o,

  // rs_qdiv, the edge walkers' floor quotients: NUM_W 74 (rs_setup's NumW, which has no
  // rs_pkg constant: 512 numA + area2), DEN_W AREA_BITS, QUO_W EDGE_BITS - 1
  input  logic                       qd74_valid_i,
  output logic                       qd74_ready_o,
  input  logic signed [73:0]         qd74_num_i,
  input  logic [AREA_BITS-1:0]       qd74_den_i,
  output logic                       qd74_valid_o,
  input  logic                       qd74_ready_i,
  output logic signed [EDGE_BITS-1:0] qd74_quo_o,
  output logic [AREA_BITS-1:0]       qd74_rem_o,
  output logic                       qd74_ovf_o,
  output logic                       qd74_busy_o,
  output logic                       qd74_active_o,

  // rs_qdiv, the viewport's: NUM_W 2 CLIP_BITS - 14 ((z + w) (2^24 - 1) + w), DEN_W
  // CLIP_BITS + 1 (2 w), QUO_W DEPTH_BITS + 1 (Z < 2^24, |X|, |Y| < 2^21), as rs_viewport's
  input  logic                       qd66_valid_i,
  output logic                       qd66_ready_o,
  input  logic signed [2*CLIP_BITS-15:0] qd66_num_i,
  input  logic [CLIP_BITS:0]         qd66_den_i,
  output logic                       qd66_valid_o,
  input  logic                       qd66_ready_i,
  output logic signed [DEPTH_BITS+1:0] qd66_quo_o,
  output logic [CLIP_BITS:0]         qd66_rem_o,
  output logic                       qd66_ovf_o,
  output logic                       qd66_busy_o,
  output logic                       qd66_active_o,

  // rs_tex_coord
  input  tex_state_t                 tc_state_i,
  input  logic                       tc_valid_i,
  output logic                       tc_ready_o,
  input  tex_frag_t                  tc_frag_i,
  input  logic [15:0]                tc_tag_i,       // user bits
  output logic                       tc_valid_o,
  input  logic                       tc_ready_i,
  output tex_coord_t                 tc_tex_o,
  output logic [15:0]                tc_tag_o,
  output logic                       tc_busy_o,
  // rs_tex_sample
  input  logic                         tex_desc_wr_en_i,
  input  logic [TEX_DESC_IDX_BITS-1:0] tex_desc_wr_idx_i,
  input  tex_desc_t                    tex_desc_wr_i,
  input  logic                         tex_mem_wr_en_i,
  input  logic [TEX_MEM_ADDR_BITS-1:0] tex_mem_wr_addr_i,
  input  rgba8_t                       tex_mem_wr_data_i,
  input  logic                         tex_valid_i,
  output logic                         tex_ready_o,
  input  tex_req_t                     tex_req_i,
  input  logic [15:0]                  tex_tag_i,      // user bits
  output logic                         tex_valid_o,
  input  logic                         tex_ready_i,
  output rgba8_t                       tex_texel_o,
  output logic [15:0]                  tex_tag_o,
  output logic                         tex_busy_o,
  output logic [TEX_COUNT_BITS-1:0]    tex_texels_o,
  output logic [TEX_COUNT_BITS-1:0]    tex_stalls_o,

  // rs_blend
  input  blend_state_t               blend_state_i,
  input  logic                       blend_valid_i,
  output logic                       blend_ready_o,
  input  rgba8_t                     blend_src_i,
  input  rgba8_t                     blend_dst_i,
  input  logic [31:0]                blend_tag_i,    // user bits
  output logic                       blend_valid_o,
  input  logic                       blend_ready_i,
  output rgba8_t                     blend_color_o,
  output logic [31:0]                blend_tag_o,
  output logic                       blend_busy_o,

  // rs_shade
  input  shade_state_t               shade_state_i,
  input  logic                       shade_valid_i,
  output logic                       shade_ready_o,
  input  shade_vec_t                 shade_n_i,
  input  shade_vec_t                 shade_l_i,
  input  shade_vec_t                 shade_v_i,
  input  rgba8_t                     shade_base_i,
  input  logic [31:0]                shade_tag_i,    // user bits
  output logic                       shade_valid_o,
  input  logic                       shade_ready_i,
  output rgba8_t                     shade_color_o,
  output logic [31:0]                shade_tag_o,
  output logic                       shade_busy_o
);

  // The dividers as rs_setup and rs_viewport instantiate them (rs_pkg's widths).
  rs_divider #(
    .NUM_W(SETUP_NUM_BITS),
    .DEN_W(AREA_BITS),
    .QUO_W(SETUP_EDGE_QUO_BITS),
    .STEPS(SETUP_EDGE_DIV_STEPS)
  ) u_div_edge (
    .clk_i, .rst_ni,
    .valid_i(div_edge_valid_i), .ready_o(div_edge_ready_o), .num_i(div_edge_num_i), .den_i(div_edge_den_i),
    .valid_o(div_edge_valid_o), .ready_i(div_edge_ready_i),
    .quo_o  (div_edge_quo_o), .rem_o(div_edge_rem_o), .ovf_o(div_edge_ovf_o)
  );

  rs_divider #(
    .NUM_W(SETUP_NUM_BITS),
    .DEN_W(AREA_BITS),
    .QUO_W(SETUP_ATTR_QUO_BITS),
    .STEPS(SETUP_ATTR_DIV_STEPS)
  ) u_div_attr (
    .clk_i, .rst_ni,
    .valid_i(div_attr_valid_i), .ready_o(div_attr_ready_o), .num_i(div_attr_num_i), .den_i(div_attr_den_i),
    .valid_o(div_attr_valid_o), .ready_i(div_attr_ready_i),
    .quo_o  (div_attr_quo_o), .rem_o(div_attr_rem_o), .ovf_o(div_attr_ovf_o)
  );

  rs_divider #(
    .NUM_W(VP_NUM_BITS),
    .DEN_W(VP_DEN_BITS),
    .QUO_W(VP_QUO_BITS),
    .STEPS(VP_DIV_STEPS)
  ) u_div_vp (
    .clk_i, .rst_ni,
    .valid_i(div_vp_valid_i), .ready_o(div_vp_ready_o), .num_i(div_vp_num_i), .den_i(div_vp_den_i),
    .valid_o(div_vp_valid_o), .ready_i(div_vp_ready_i),
    .quo_o  (div_vp_quo_o), .rem_o(div_vp_rem_o), .ovf_o(div_vp_ovf_o)
  );

  // rs_clipper, rs_viewport, rs_cull, rs_setup and the reciprocal and dividers below are
  // clocked as rs_core clocks its geometry units: through a clock gate enabled
  // by their active_o, so that every bench, with its stalls, also shows that
  // nothing would have changed in a clock their active_o leaves out.
  logic clip_clk, clip_active;
  rs_clock_gate u_clip_cg (.clk_i, .rst_ni, .en_i(clip_active), .clk_o(clip_clk));

  rs_clipper u_clipper (
    .clk_i(clip_clk), .rst_ni,
    .valid_i(clip_valid_i), .ready_o(clip_ready_o), .beat_i(clip_tri_i), .trivial_i(1'b1),
    .valid_o(clip_valid_o), .ready_i(clip_ready_i), .beat_o(clip_tri_o),
    .accept_o(clip_accept_o), .reject_o(clip_reject_o), .clip_o(clip_clip_o),
    .clip_busy_o(clip_clip_busy_o), .busy_o(clip_busy_o), .active_o(clip_active)
  );

  logic vp_clk, vp_active, setup_clk, setup_active, rcp48_clk, qd74_clk, qd66_clk;
  rs_clock_gate u_vp_cg (.clk_i, .rst_ni, .en_i(vp_active), .clk_o(vp_clk));
  rs_clock_gate u_setup_cg (.clk_i, .rst_ni, .en_i(setup_active), .clk_o(setup_clk));
  rs_clock_gate u_rcp48_cg (.clk_i, .rst_ni, .en_i(rcp48_active_o), .clk_o(rcp48_clk));
  rs_clock_gate u_qd74_cg (.clk_i, .rst_ni, .en_i(qd74_active_o), .clk_o(qd74_clk));
  rs_clock_gate u_qd66_cg (.clk_i, .rst_ni, .en_i(qd66_active_o), .clk_o(qd66_clk));

  rs_viewport u_viewport (
    .clk_i(vp_clk), .rst_ni, .cfg_i(vp_cfg_i), .affine_i(1'b0),  // the affine path: the frame tests
    .valid_i(vp_valid_i), .ready_o(vp_ready_o), .tri_i(vp_tri_i),
    .valid_o(vp_valid_o), .ready_i(vp_ready_i), .tri_o(vp_tri_o),
    .drop_o (vp_drop_o), .busy_o(vp_busy_o), .active_o(vp_active)
  );

  logic cull_clk, cull_active;
  rs_clock_gate u_cull_cg (.clk_i, .rst_ni, .en_i(cull_active), .clk_o(cull_clk));

  rs_cull u_cull (
    .clk_i(cull_clk), .rst_ni,
    .valid_i(cull_valid_i), .ready_o(cull_ready_o), .beat_i(cull_tri_i),
    .valid_o(cull_valid_o), .ready_i(cull_ready_i), .beat_o(cull_tri_o),
    .drop_zero_o(cull_drop_zero_o), .drop_back_o(cull_drop_back_o), .busy_o(cull_busy_o),
    .active_o(cull_active)
  );

  rs_setup u_setup (
    .clk_i(setup_clk), .rst_ni, .cfg_i(setup_cfg_i), .attr_en_i('1),
    .valid_i(setup_valid_i), .ready_o(setup_ready_o), .tri_i(setup_tri_i),
    .valid_o(setup_valid_o), .ready_i(setup_ready_i), .tri_o(setup_tri_o),
    .drop_o (setup_drop_o), .busy_o(setup_busy_o), .active_o(setup_active)
  );

  rs_span u_span (
    .clk_i, .rst_ni,
    .valid_i(span_valid_i), .ready_o(span_ready_o), .beat_i(span_tri_i),
    .valid_o(span_valid_o), .ready_i(span_ready_i), .beat_o(span_span_o),
    .row_o  (span_row_o), .busy_o(span_busy_o)
  );

  rs_color_write u_color_write (
    .clk_i, .rst_ni, .stall_i(cw_stall_i),
    .valid_i(cw_valid_i), .ready_o(cw_ready_o), .beat_i(cw_frag_i),
    .wr_en_o(cw_wr_en_o), .wr_addr_o(cw_wr_addr_o), .wr_data_o(cw_wr_data_o), .wr_mask_o(cw_wr_mask_o),
    .wr_flags_o(cw_wr_flags_o)
  );

  rs_clear u_clear (
    .clk_i, .rst_ni, .cfg_i(clr_cfg_i),
    .valid_i(clr_valid_i), .ready_o(clr_ready_o),
    .wr_en_o(clr_wr_en_o), .wr_addr_o(clr_wr_addr_o), .color_o(clr_color_o), .depth_o(clr_depth_o),
    .busy_o (clr_busy_o)
  );

  rs_interp u_interp (
    .clk_i, .rst_ni,
    .valid_i(interp_valid_i), .ready_o(interp_ready_o), .beat_i(interp_span_i),
    .valid_o(interp_valid_o), .ready_i(interp_ready_i), .beat_o(interp_frag_o),
    .busy_o (interp_busy_o), .fault_flip_i(1'b0)
  );

  // rs_depth around its memory, its flag memory and a clear, wired as in rs_core.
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
    .busy_o (depth_busy_o)
  );

  rs_clear u_depth_clear (
    .clk_i, .rst_ni, .cfg_i(depth_cfg_i),
    .valid_i(depth_clear_valid_i), .ready_o(depth_clear_ready_o),
    .wr_en_o(z_clr_wr_en), .wr_addr_o(z_clr_addr), .color_o(z_clr_color), .depth_o(z_clr_depth),
    .busy_o (z_clr_busy)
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

  rs_fifo #(
    .data_t(logic [31:0]),
    .DEPTH (4)
  ) u_fifo (
    .clk_i, .rst_ni,
    .valid_i(fifo_valid_i), .ready_o(fifo_ready_o), .data_i(fifo_data_i),
    .valid_o(fifo_valid_o), .ready_i(fifo_ready_i), .data_o(fifo_data_o),
    .empty_o(fifo_empty_o)
  );

  rs_stream_reg #(
    .data_t(logic [31:0])
  ) u_sreg (
    .clk_i, .rst_ni,
    .valid_i(sreg_valid_i), .ready_o(sreg_ready_o), .data_i(sreg_data_i),
    .valid_o(sreg_valid_o), .ready_i(sreg_ready_i), .data_o(sreg_data_o)
  );

  // ---------------------------------------------------------------------------
  // Every stream of every unit keeps the valid/ready rule: the inputs as the
  // benches drive them, the outputs as the units drive them. (The dividers'
  // operands and results are checked as one beat each; rs_clear's request
  // is a handshake without data.)
  // ---------------------------------------------------------------------------

  rs_stream_check #(
    .data_t(logic [$bits(div_edge_num_i) + $bits(div_edge_den_i) - 1:0])
  ) u_check_div_edge_in (
    .clk_i, .rst_ni, .valid_i(div_edge_valid_i), .ready_i(div_edge_ready_o), .data_i({div_edge_num_i, div_edge_den_i}),
    .src_en_i(1'b1)
  );

  rs_stream_check #(
    .data_t(logic [$bits(div_edge_quo_o) + $bits(div_edge_rem_o) + $bits(div_edge_ovf_o) - 1:0])
  ) u_check_div_edge_out (
    .clk_i, .rst_ni, .valid_i(div_edge_valid_o), .ready_i(div_edge_ready_i), .data_i({div_edge_quo_o, div_edge_rem_o, div_edge_ovf_o}),
    .src_en_i(1'b1)
  );

  rs_stream_check #(
    .data_t(logic [$bits(div_attr_num_i) + $bits(div_attr_den_i) - 1:0])
  ) u_check_div_attr_in (
    .clk_i, .rst_ni, .valid_i(div_attr_valid_i), .ready_i(div_attr_ready_o), .data_i({div_attr_num_i, div_attr_den_i}),
    .src_en_i(1'b1)
  );

  rs_stream_check #(
    .data_t(logic [$bits(div_attr_quo_o) + $bits(div_attr_rem_o) + $bits(div_attr_ovf_o) - 1:0])
  ) u_check_div_attr_out (
    .clk_i, .rst_ni, .valid_i(div_attr_valid_o), .ready_i(div_attr_ready_i), .data_i({div_attr_quo_o, div_attr_rem_o, div_attr_ovf_o}),
    .src_en_i(1'b1)
  );

  rs_stream_check #(
    .data_t(logic [$bits(div_vp_num_i) + $bits(div_vp_den_i) - 1:0])
  ) u_check_div_vp_in (
    .clk_i, .rst_ni, .valid_i(div_vp_valid_i), .ready_i(div_vp_ready_o), .data_i({div_vp_num_i, div_vp_den_i}),
    .src_en_i(1'b1)
  );

  rs_stream_check #(
    .data_t(logic [$bits(div_vp_quo_o) + $bits(div_vp_rem_o) + $bits(div_vp_ovf_o) - 1:0])
  ) u_check_div_vp_out (
    .clk_i, .rst_ni, .valid_i(div_vp_valid_o), .ready_i(div_vp_ready_i), .data_i({div_vp_quo_o, div_vp_rem_o, div_vp_ovf_o}),
    .src_en_i(1'b1)
  );

  rs_stream_check #(
    .data_t(clip_beat_t)
  ) u_check_clip_in (
    .clk_i, .rst_ni, .valid_i(clip_valid_i), .ready_i(clip_ready_o), .data_i(clip_tri_i),
    .src_en_i(1'b1)
  );

  rs_stream_check #(
    .data_t(clip_beat_t)
  ) u_check_clip_out (
    .clk_i, .rst_ni, .valid_i(clip_valid_o), .ready_i(clip_ready_i), .data_i(clip_tri_o),
    .src_en_i(clip_active)
  );

  rs_stream_check #(
    .data_t(clip_tri_t)
  ) u_check_vp_in (
    .clk_i, .rst_ni, .valid_i(vp_valid_i), .ready_i(vp_ready_o), .data_i(vp_tri_i),
    .src_en_i(1'b1)
  );

  rs_stream_check #(
    .data_t(screen_tri_t)
  ) u_check_vp_out (
    .clk_i, .rst_ni, .valid_i(vp_valid_o), .ready_i(vp_ready_i), .data_i(vp_tri_o),
    .src_en_i(vp_active)
  );

  rs_stream_check #(
    .data_t(screen_beat_t)
  ) u_check_cull_in (
    .clk_i, .rst_ni, .valid_i(cull_valid_i), .ready_i(cull_ready_o), .data_i(cull_tri_i),
    .src_en_i(1'b1)
  );

  rs_stream_check #(
    .data_t(cull_beat_t)
  ) u_check_cull_out (
    .clk_i, .rst_ni, .valid_i(cull_valid_o), .ready_i(cull_ready_i), .data_i(cull_tri_o),
    .src_en_i(cull_active)
  );

  rs_stream_check #(
    .data_t(cull_tri_t)
  ) u_check_setup_in (
    .clk_i, .rst_ni, .valid_i(setup_valid_i), .ready_i(setup_ready_o), .data_i(setup_tri_i),
    .src_en_i(1'b1)
  );

  rs_stream_check #(
    .data_t(setup_tri_t)
  ) u_check_setup_out (
    .clk_i, .rst_ni, .valid_i(setup_valid_o), .ready_i(setup_ready_i), .data_i(setup_tri_o),
    .src_en_i(setup_active)
  );

  rs_stream_check #(
    .data_t(setup_beat_t)
  ) u_check_span_in (
    .clk_i, .rst_ni, .valid_i(span_valid_i), .ready_i(span_ready_o), .data_i(span_tri_i),
    .src_en_i(1'b1)
  );

  rs_stream_check #(
    .data_t(span_beat_t)
  ) u_check_span_out (
    .clk_i, .rst_ni, .valid_i(span_valid_o), .ready_i(span_ready_i), .data_i(span_span_o),
    .src_en_i(1'b1)
  );

  rs_stream_check #(
    .data_t(span_beat_t)
  ) u_check_interp_in (
    .clk_i, .rst_ni, .valid_i(interp_valid_i), .ready_i(interp_ready_o), .data_i(interp_span_i),
    .src_en_i(1'b1)
  );

  rs_stream_check #(
    .data_t(interp_beat_t)
  ) u_check_interp_out (
    .clk_i, .rst_ni, .valid_i(interp_valid_o), .ready_i(interp_ready_i), .data_i(interp_frag_o),
    .src_en_i(1'b1)
  );

  rs_stream_check #(
    .data_t(frag_beat_t)
  ) u_check_depth_in (
    .clk_i, .rst_ni, .valid_i(depth_valid_i), .ready_i(depth_ready_o), .data_i(depth_frag_i),
    .src_en_i(1'b1)
  );

  rs_stream_check #(
    .data_t(frag_beat_t)
  ) u_check_depth_out (
    .clk_i, .rst_ni, .valid_i(depth_valid_o), .ready_i(depth_ready_i), .data_i(depth_frag_o),
    .src_en_i(1'b1)
  );

  rs_stream_check #(
    .data_t(frag_beat_t)
  ) u_check_cw_in (
    .clk_i, .rst_ni, .valid_i(cw_valid_i), .ready_i(cw_ready_o), .data_i(cw_frag_i),
    .src_en_i(1'b1)
  );

  rs_stream_check #(
    .data_t(logic)
  ) u_check_clr_in (
    .clk_i, .rst_ni, .valid_i(clr_valid_i), .ready_i(clr_ready_o), .data_i(1'b0),
    .src_en_i(1'b1)
  );

  rs_stream_check #(
    .data_t(logic [31:0])
  ) u_check_fifo_in (
    .clk_i, .rst_ni, .valid_i(fifo_valid_i), .ready_i(fifo_ready_o), .data_i(fifo_data_i),
    .src_en_i(1'b1)
  );

  rs_stream_check #(
    .data_t(logic [31:0])
  ) u_check_fifo_out (
    .clk_i, .rst_ni, .valid_i(fifo_valid_o), .ready_i(fifo_ready_i), .data_i(fifo_data_o),
    .src_en_i(1'b1)
  );

  rs_stream_check #(
    .data_t(logic [31:0])
  ) u_check_sreg_in (
    .clk_i, .rst_ni, .valid_i(sreg_valid_i), .ready_i(sreg_ready_o), .data_i(sreg_data_i),
    .src_en_i(1'b1)
  );

  rs_stream_check #(
    .data_t(logic [31:0])
  ) u_check_sreg_out (
    .clk_i, .rst_ni, .valid_i(sreg_valid_o), .ready_i(sreg_ready_i), .data_i(sreg_data_o),
    .src_en_i(1'b1)
  );

  // ---------------------------------------------------------------------------
  // The pipelined reciprocal and divider, and the checks of their streams
  // ---------------------------------------------------------------------------

  rs_recip #(
    .DEN_W     ($bits(rcp48_den_i)),
    .RECIP_BITS($bits(rcp48_recip_o)),
    .user_t    (logic [15:0])
  ) u_rcp48 (
    .clk_i(rcp48_clk),
    .rst_ni,
    .valid_i(rcp48_valid_i),
    .ready_o(rcp48_ready_o),
    .den_i  (rcp48_den_i),
    .user_i (rcp48_tag_i),
    .valid_o(rcp48_valid_o),
    .ready_i(rcp48_ready_i),
    .recip_o(rcp48_recip_o),
    .shift_o(rcp48_shift_o),
    .user_o (rcp48_tag_o),
    .busy_o (rcp48_busy_o),
    .active_o(rcp48_active_o)
  );

  // The user bits of rs_qdiv are exercised by rs_viewport and rs_setup, which carry their
  // beats' other fields in them; here they are left at 0.
  logic unused_qd74_user, unused_qd66_user;

  rs_qdiv #(
    .NUM_W($bits(qd74_num_i)),
    .DEN_W($bits(qd74_den_i)),
    .QUO_W($bits(qd74_quo_o) - 1)
  ) u_qd74 (
    .clk_i(qd74_clk),
    .rst_ni,
    .valid_i(qd74_valid_i),
    .ready_o(qd74_ready_o),
    .num_i  (qd74_num_i),
    .den_i  (qd74_den_i),
    .user_i (1'b0),
    .valid_o(qd74_valid_o),
    .ready_i(qd74_ready_i),
    .quo_o  (qd74_quo_o),
    .rem_o  (qd74_rem_o),
    .ovf_o  (qd74_ovf_o),
    .user_o (unused_qd74_user),
    .busy_o (qd74_busy_o),
    .active_o(qd74_active_o)
  );

  rs_qdiv #(
    .NUM_W($bits(qd66_num_i)),
    .DEN_W($bits(qd66_den_i)),
    .QUO_W($bits(qd66_quo_o) - 1)
  ) u_qd66 (
    .clk_i(qd66_clk),
    .rst_ni,
    .valid_i(qd66_valid_i),
    .ready_o(qd66_ready_o),
    .num_i  (qd66_num_i),
    .den_i  (qd66_den_i),
    .user_i (1'b0),
    .valid_o(qd66_valid_o),
    .ready_i(qd66_ready_i),
    .quo_o  (qd66_quo_o),
    .rem_o  (qd66_rem_o),
    .ovf_o  (qd66_ovf_o),
    .user_o (unused_qd66_user),
    .busy_o (qd66_busy_o),
    .active_o(qd66_active_o)
  );

  rs_stream_check #(
    .data_t(logic [$bits(rcp48_den_i) + $bits(rcp48_tag_i) - 1:0])
  ) u_check_rcp48_in (
    .clk_i, .rst_ni, .valid_i(rcp48_valid_i), .ready_i(rcp48_ready_o),
    .data_i({rcp48_den_i, rcp48_tag_i}),
    .src_en_i(1'b1)
  );

  rs_stream_check #(
    .data_t(logic [$bits(rcp48_recip_o) + $bits(rcp48_shift_o) + $bits(rcp48_tag_o) - 1:0])
  ) u_check_rcp48_out (
    .clk_i, .rst_ni, .valid_i(rcp48_valid_o), .ready_i(rcp48_ready_i),
    .data_i({rcp48_recip_o, rcp48_shift_o, rcp48_tag_o}),
    .src_en_i(rcp48_active_o)
  );

  rs_stream_check #(
    .data_t(logic [$bits(qd74_num_i) + $bits(qd74_den_i) - 1:0])
  ) u_check_qd74_in (
    .clk_i, .rst_ni, .valid_i(qd74_valid_i), .ready_i(qd74_ready_o),
    .data_i({qd74_num_i, qd74_den_i}),
    .src_en_i(1'b1)
  );

  rs_stream_check #(
    .data_t(logic [$bits(qd74_quo_o) + $bits(qd74_rem_o) + $bits(qd74_ovf_o) - 1:0])
  ) u_check_qd74_out (
    .clk_i, .rst_ni, .valid_i(qd74_valid_o), .ready_i(qd74_ready_i),
    .data_i({qd74_quo_o, qd74_rem_o, qd74_ovf_o}),
    .src_en_i(1'b1)
  );

  rs_stream_check #(
    .data_t(logic [$bits(qd66_num_i) + $bits(qd66_den_i) - 1:0])
  ) u_check_qd66_in (
    .clk_i, .rst_ni, .valid_i(qd66_valid_i), .ready_i(qd66_ready_o),
    .data_i({qd66_num_i, qd66_den_i}),
    .src_en_i(1'b1)
  );

  rs_stream_check #(
    .data_t(logic [$bits(qd66_quo_o) + $bits(qd66_rem_o) + $bits(qd66_ovf_o) - 1:0])
  ) u_check_qd66_out (
    .clk_i, .rst_ni, .valid_i(qd66_valid_o), .ready_i(qd66_ready_i),
    .data_i({qd66_quo_o, qd66_rem_o, qd66_ovf_o}),
    .src_en_i(1'b1)
  );

  // ---------------------------------------------------------------------------
  // The texture coordinate unit and the checks of its streams
  // ---------------------------------------------------------------------------

  rs_tex_coord #(
    .user_t(logic [15:0])
  ) u_tc (
    .clk_i,
    .rst_ni,
    .state_i(tc_state_i),
    .valid_i(tc_valid_i),
    .ready_o(tc_ready_o),
    .frag_i (tc_frag_i),
    .user_i (tc_tag_i),
    .valid_o(tc_valid_o),
    .ready_i(tc_ready_i),
    .tex_o  (tc_tex_o),
    .user_o (tc_tag_o),
    .busy_o (tc_busy_o)
  );

  rs_stream_check #(
    .data_t(logic [$bits(tc_frag_i) + $bits(tc_tag_i) - 1:0])
  ) u_check_tc_in (
    .clk_i, .rst_ni, .valid_i(tc_valid_i), .ready_i(tc_ready_o), .data_i({tc_frag_i, tc_tag_i}),
    .src_en_i(1'b1)
  );

  rs_stream_check #(
    .data_t(logic [$bits(tc_tex_o) + $bits(tc_tag_o) - 1:0])
  ) u_check_tc_out (
    .clk_i, .rst_ni, .valid_i(tc_valid_o), .ready_i(tc_ready_i), .data_i({tc_tex_o, tc_tag_o}),
    .src_en_i(1'b1)
  );

  // ---------------------------------------------------------------------------
  // The texture sampler and the checks of its streams
  // ---------------------------------------------------------------------------

  rs_tex_sample #(
    .user_t        (logic [15:0]),
    .BANK_ADDR_BITS(TEX_BENCH_BANK_ADDR_BITS)
  ) u_tex_sample (
    .clk_i,
    .rst_ni,
    .desc_wr_en_i (tex_desc_wr_en_i),
    .desc_wr_idx_i(tex_desc_wr_idx_i),
    .desc_wr_i    (tex_desc_wr_i),
    .mem_wr_en_i  (tex_mem_wr_en_i),
    .mem_wr_addr_i(tex_mem_wr_addr_i),
    .mem_wr_data_i(tex_mem_wr_data_i),
    .valid_i      (tex_valid_i),
    .ready_o      (tex_ready_o),
    .req_i        (tex_req_i),
    .user_i       (tex_tag_i),
    .valid_o      (tex_valid_o),
    .ready_i      (tex_ready_i),
    .texel_o      (tex_texel_o),
    .user_o       (tex_tag_o),
    .busy_o       (tex_busy_o),
    .texels_o     (tex_texels_o),
    .stalls_o     (tex_stalls_o)
  );

  rs_stream_check #(
    .data_t(logic [$bits(tex_req_i) + $bits(tex_tag_i) - 1:0])
  ) u_check_tex_in (
    .clk_i, .rst_ni, .valid_i(tex_valid_i), .ready_i(tex_ready_o), .data_i({tex_req_i, tex_tag_i}),
    .src_en_i(1'b1)
  );

  rs_stream_check #(
    .data_t(logic [$bits(tex_texel_o) + $bits(tex_tag_o) - 1:0])
  ) u_check_tex_out (
    .clk_i, .rst_ni, .valid_i(tex_valid_o), .ready_i(tex_ready_i), .data_i({tex_texel_o, tex_tag_o}),
    .src_en_i(1'b1)
  );

  // ---------------------------------------------------------------------------
  // The blending ALU and the checks of its streams
  // ---------------------------------------------------------------------------

  rs_blend #(
    .user_t(logic [31:0])
  ) u_blend (
    .clk_i,
    .rst_ni,
    .state_i(blend_state_i),
    .valid_i(blend_valid_i),
    .ready_o(blend_ready_o),
    .src_i  (blend_src_i),
    .dst_i  (blend_dst_i),
    .user_i (blend_tag_i),
    .valid_o(blend_valid_o),
    .ready_i(blend_ready_i),
    .color_o(blend_color_o),
    .user_o (blend_tag_o),
    .busy_o (blend_busy_o)
  );

  rs_stream_check #(
    .data_t(logic [$bits(blend_src_i) + $bits(blend_dst_i) + $bits(blend_tag_i) - 1:0])
  ) u_check_blend_in (
    .clk_i, .rst_ni, .valid_i(blend_valid_i), .ready_i(blend_ready_o), .data_i({blend_src_i, blend_dst_i, blend_tag_i}),
    .src_en_i(1'b1)
  );

  rs_stream_check #(
    .data_t(logic [$bits(blend_color_o) + $bits(blend_tag_o) - 1:0])
  ) u_check_blend_out (
    .clk_i, .rst_ni, .valid_i(blend_valid_o), .ready_i(blend_ready_i), .data_i({blend_color_o, blend_tag_o}),
    .src_en_i(1'b1)
  );

  // ---------------------------------------------------------------------------
  // The fragment shading unit and the checks of its streams
  // ---------------------------------------------------------------------------

  rs_shade #(
    .user_t(logic [31:0])
  ) u_shade (
    .clk_i,
    .rst_ni,
    .state_i(shade_state_i),
    .valid_i(shade_valid_i),
    .ready_o(shade_ready_o),
    .n_i    (shade_n_i),
    .l_i    (shade_l_i),
    .v_i    (shade_v_i),
    .base_i (shade_base_i),
    .user_i (shade_tag_i),
    .valid_o(shade_valid_o),
    .ready_i(shade_ready_i),
    .color_o(shade_color_o),
    .user_o (shade_tag_o),
    .busy_o (shade_busy_o)
  );

  rs_stream_check #(
    .data_t(logic [3 * $bits(shade_vec_t) + $bits(shade_base_i) + $bits(shade_tag_i) - 1:0])
  ) u_check_shade_in (
    .clk_i, .rst_ni, .valid_i(shade_valid_i), .ready_i(shade_ready_o),
    .data_i({shade_n_i, shade_l_i, shade_v_i, shade_base_i, shade_tag_i}),
    .src_en_i(1'b1)
  );

  rs_stream_check #(
    .data_t(logic [$bits(shade_color_o) + $bits(shade_tag_o) - 1:0])
  ) u_check_shade_out (
    .clk_i, .rst_ni, .valid_i(shade_valid_o), .ready_i(shade_ready_i), .data_i({shade_color_o, shade_tag_o}),
    .src_en_i(1'b1)
  );

endmodule
