// rs_units_top: every RTL unit side by side, for the unit benches.
//
// One verilated model serves all unit benches (tests/rtl/*_test.cpp): each unit has its own
// ports, named with a prefix per unit (its role), and only clk_i and rst_ni are shared. A bench
// drives one unit and leaves the others idle. Every width is a constant of rs_formats.def, the
// one the real unit takes (its parameter defaults), or a width the bench chooses (user bits).
//
//   div_edge_*  rs_divider at SETUP_NUM_BITS / AREA_BITS / SETUP_EDGE_QUO_BITS, 4 bits a clock
//   div_attr_*  rs_divider at SETUP_NUM_BITS / AREA_BITS / SETUP_ATTR_QUO_BITS, 6 bits a clock
//   div_vp_*    rs_divider at VP_NUM_BITS / VP_DEN_BITS / VP_QUO_BITS, 4 bits a clock
//               (the widths rs_setup's and rs_viewport's sequential versions gave it, its
//               widest cases; rs_formats.def keeps them for this bench: the clipper, its one
//               user now, divides at narrower ones, through rtl_clipper_test)
//   clip_*      rs_clipper
//   vp_*        rs_viewport
//   cull_*      rs_cull
//   setup_*     rs_setup
//   span_*      rs_span
//   interp_*    rs_interp
//   depth_*     rs_depth with its depth memory (rs_ram at FB_ADDR_BITS), its flag memory
//               (rs_ram_bw, a word per tile) and an rs_clear of them, wired as in rs_core,
//               plus a back door: a write port (a depth word and its flag, as a depth write
//               sets them) and a read-back port (as rs_core's: the clear depth where the
//               flag is 0)
//   cw_*        rs_color_write, its write port brought out (no memory)
//   clr_*       rs_clear, its flag-word write port brought out (no memories)
//   fifo_*      rs_fifo (32-bit beats, DEPTH 4 as rs_core's span FIFO)
//   sreg_*      rs_stream_reg (32-bit beats)
//   rcp_area_*  rs_recip as rs_setup_planes has it, 1 / area2: DEN_W AREA_BITS, RECIP_BITS
//               AREA_RECIP_BITS; a 16-bit tag as its user bits
//   qd_edge_*   rs_qdiv as rs_setup_edges has it (one of its two dividends): NUM_W
//               SETUP_EDGE_NUM_BITS, DEN_W SETUP_EDGE_DEN_BITS, QUO_W SETUP_EDGE_QUO_BITS
//   qd_vp_*     rs_qdiv as rs_viewport has it (one of its four dividends): VP_NUM_BITS,
//               VP_DEN_BITS, VP_QUO_BITS
//   qd_wide_*   rs_qdiv at div_edge_'s widths (SETUP_NUM_BITS / AREA_BITS /
//               SETUP_EDGE_QUO_BITS, 74 / 48 / 47 as its parameter defaults), on purpose
//               wider than any user: the only instance whose quotients overflow (the edge
//               walkers' never do) and reach -2^QUO_W, with its products (NUM_W + RECIP_BITS
//               = 123 bits) near the model's 128
//   tc_*        rs_tex_coord, a 16-bit tag as its user bits
//   tex_*       rs_tex_sample with its texel memory and descriptor table (the host's write
//               ports brought out), a 16-bit tag as its user bits, banks of
//               2^TEX_BENCH_BANK_ADDR_BITS words (the full 2^TEX_BANK_ADDR_BITS would add
//               32 MiB to reset to every bench's model)
//   blend_*     rs_blend, a 32-bit tag as its user bits
//   shade_*     rs_shade, a 32-bit tag as its user bits
//
// The units that take draws' state tokens (rs_clipper, rs_cull, rs_span, rs_interp, rs_depth,
// rs_color_write) have their union streams here (clip_beat_t .. frag_beat_t): a bench sends a
// token to set a unit's draw state and takes it back out.
//
// rs_stream_check watches both streams of every unit (u_check_<prefix>_in, _out): a bench that
// breaks the valid/ready rule on an input, or a unit that breaks it on an output, fails an
// assertion. rs_clipper, rs_viewport, rs_cull, rs_setup, rs_recip and rs_qdiv are clocked as
// rs_core clocks its geometry units, through a clock gate enabled by their active_o, so that
// every bench, with its stalls, also shows that nothing would have changed in a clock their
// active_o leaves out; their outputs (registers behind the gate) are compared after the clocks
// their gate ran in (src_en_i, as in rs_core).
//
// A new unit: its ports under a prefix of its own (`RS_SINK / `RS_SOURCE for the handshakes,
// its beats, its other ports), its instance, `RS_CHECK_IN / `RS_CHECK_OUT on its streams; its
// valid_i and ready_i held low in Units() (bench_common.cpp). One more rs_divider or rs_qdiv
// is a line of ports (`RS_DIV_PORTS / `RS_QDIV_PORTS with its widths) and a line here
// (`RS_DIV / `RS_QDIV: the instance takes its widths from the ports, and its checks).

// The handshake of a stream into the unit of prefix P, and of one out of it.
`define RS_SINK(P)   input  logic P``_valid_i, output logic P``_ready_o
`define RS_SOURCE(P) output logic P``_valid_o, input  logic P``_ready_i

// rs_stream_check on a stream into P (its data DATA) and on one out of it (EN: its src_en_i).
`define RS_CHECK(NAME, VALID, READY, DATA, EN) \
  rs_stream_check #(.data_t(logic [$bits(DATA)-1:0])) u_check_``NAME ( \
    .clk_i, .rst_ni, .valid_i(VALID), .ready_i(READY), .data_i(DATA), .src_en_i(EN))
`define RS_CHECK_IN(P, DATA)      `RS_CHECK(P``_in, P``_valid_i, P``_ready_o, DATA, 1'b1)
`define RS_CHECK_OUT(P, DATA, EN) `RS_CHECK(P``_out, P``_valid_o, P``_ready_i, DATA, EN)

// A divider's ports: a NW-bit signed dividend and a DW-bit divisor in; a signed quotient of
// QW magnitude bits, the remainder and the overflow flag out (rs_qdiv: busy and active too).
`define RS_DIV_PORTS(P, NW, DW, QW) \
  `RS_SINK(P), input logic signed [NW-1:0] P``_num_i, input logic [DW-1:0] P``_den_i, \
  `RS_SOURCE(P), output logic signed [QW:0] P``_quo_o, output logic [DW-1:0] P``_rem_o, \
  output logic P``_ovf_o
`define RS_QDIV_PORTS(P, NW, DW, QW) \
  `RS_DIV_PORTS(P, NW, DW, QW), output logic P``_busy_o, output logic P``_active_o

// rs_divider (ST quotient bits a clock) and rs_qdiv (behind its clock gate) at the widths of
// their ports, with the checks of their streams (operands and results each checked as a beat).
`define RS_DIV_PARAMS(P) \
  .NUM_W($bits(P``_num_i)), .DEN_W($bits(P``_den_i)), .QUO_W($bits(P``_quo_o) - 1)
`define RS_DIV_IO(P) \
  .valid_i(P``_valid_i), .ready_o(P``_ready_o), .num_i(P``_num_i), .den_i(P``_den_i), \
  .valid_o(P``_valid_o), .ready_i(P``_ready_i), \
  .quo_o(P``_quo_o), .rem_o(P``_rem_o), .ovf_o(P``_ovf_o)
`define RS_DIV_CHECKS(P, EN) \
  `RS_CHECK_IN(P, ({P``_num_i, P``_den_i})); \
  `RS_CHECK_OUT(P, ({P``_quo_o, P``_rem_o, P``_ovf_o}), EN)
`define RS_DIV(P, ST) \
  rs_divider #(`RS_DIV_PARAMS(P), .STEPS(ST)) u_``P (.clk_i, .rst_ni, `RS_DIV_IO(P)); \
  `RS_DIV_CHECKS(P, 1'b1)
// The user bits of rs_qdiv are exercised by rs_viewport and rs_setup, which carry their
// beats' other fields in them; here they are left at 0.
`define RS_QDIV(P) \
  logic P``_clk, unused_``P``_user; \
  rs_clock_gate u_``P``_cg (.clk_i, .rst_ni, .en_i(P``_active_o), .clk_o(P``_clk)); \
  rs_qdiv #(`RS_DIV_PARAMS(P)) u_``P ( \
    .clk_i(P``_clk), .rst_ni, `RS_DIV_IO(P), .user_i(1'b0), .user_o(unused_``P``_user), \
    .busy_o(P``_busy_o), .active_o(P``_active_o)); \
  `RS_DIV_CHECKS(P, 1'b1)

module rs_units_top
  import rs_pkg::*;
  import rs_tile_pkg::*;
(
  input  logic clk_i,
  input  logic rst_ni,

  // The dividers
  `RS_DIV_PORTS(div_edge, SETUP_NUM_BITS, AREA_BITS, SETUP_EDGE_QUO_BITS),
  `RS_DIV_PORTS(div_attr, SETUP_NUM_BITS, AREA_BITS, SETUP_ATTR_QUO_BITS),
  `RS_DIV_PORTS(div_vp, VP_NUM_BITS, VP_DEN_BITS, VP_QUO_BITS),
  `RS_QDIV_PORTS(qd_edge, SETUP_EDGE_NUM_BITS, SETUP_EDGE_DEN_BITS, SETUP_EDGE_QUO_BITS),
  `RS_QDIV_PORTS(qd_vp, VP_NUM_BITS, VP_DEN_BITS, VP_QUO_BITS),
  `RS_QDIV_PORTS(qd_wide, SETUP_NUM_BITS, AREA_BITS, SETUP_EDGE_QUO_BITS),

  // rs_recip, 1 / area2
  `RS_SINK(rcp_area),
  input  logic [AREA_BITS-1:0]       rcp_area_den_i,
  input  logic [15:0]                rcp_area_tag_i,  // user bits
  `RS_SOURCE(rcp_area),
  output logic [AREA_RECIP_BITS-1:0] rcp_area_recip_o,
  output logic [rs_recip_pkg::recip_shift_bits(AREA_BITS, AREA_RECIP_BITS)-1:0] rcp_area_shift_o,
  output logic [15:0]                rcp_area_tag_o,
  output logic                       rcp_area_busy_o, rcp_area_active_o,

  // rs_clipper
  `RS_SINK(clip),   input  clip_beat_t clip_tri_i,
  `RS_SOURCE(clip), output clip_beat_t clip_tri_o,
  output logic clip_accept_o, clip_reject_o, clip_clip_o, clip_clip_busy_o, clip_busy_o,

  // rs_viewport
  input  cfg_t vp_cfg_i,
  `RS_SINK(vp),   input  clip_tri_t   vp_tri_i,
  `RS_SOURCE(vp), output screen_tri_t vp_tri_o,
  output logic vp_drop_o, vp_busy_o,

  // rs_cull
  `RS_SINK(cull),   input  screen_beat_t cull_tri_i,
  `RS_SOURCE(cull), output cull_beat_t   cull_tri_o,
  output logic cull_drop_zero_o, cull_drop_back_o, cull_busy_o,

  // rs_setup
  input  cfg_t setup_cfg_i,
  `RS_SINK(setup),   input  cull_tri_t  setup_tri_i,
  `RS_SOURCE(setup), output setup_tri_t setup_tri_o,
  output logic setup_drop_o, setup_busy_o,

  // rs_span
  `RS_SINK(span),   input  setup_beat_t span_tri_i,
  `RS_SOURCE(span), output span_beat_t  span_span_o,
  output logic span_row_o, span_busy_o,

  // rs_interp
  `RS_SINK(interp),   input  span_beat_t   interp_span_i,
  `RS_SOURCE(interp), output interp_beat_t interp_frag_o,
  output logic interp_busy_o,

  // rs_depth and its memory
  input  cfg_t depth_cfg_i,
  `RS_SINK(depth),   input  frag_beat_t depth_frag_i,
  `RS_SOURCE(depth), output frag_beat_t depth_frag_o,
  input  logic depth_flush_i,
  output logic depth_pass_o, depth_fail_o, depth_busy_o,
  input  logic depth_clear_valid_i,  // a clear by rs_clear (depth_cfg_i's viewport and values)
  output logic depth_clear_ready_o,
  input  logic depth_mem_wr_en_i,    // back door write (word and flag); raise flush_i with it
  input  logic [FB_ADDR_BITS-1:0] depth_mem_wr_addr_i,
  input  logic [DEPTH_BITS-1:0]   depth_mem_wr_data_i,
  input  logic                    depth_rb_en_i,    // read-back, while the unit is idle
  input  logic [FB_ADDR_BITS-1:0] depth_rb_addr_i,
  output logic [DEPTH_BITS-1:0]   depth_rb_data_o,  // one clock after depth_rb_en_i

  // rs_fifo and rs_stream_reg
  `RS_SINK(fifo),   input  logic [31:0] fifo_data_i,
  `RS_SOURCE(fifo), output logic [31:0] fifo_data_o,
  output logic fifo_empty_o,
  `RS_SINK(sreg),   input  logic [31:0] sreg_data_i,
  `RS_SOURCE(sreg), output logic [31:0] sreg_data_o,

  // rs_color_write (its write port, without a memory)
  input  logic cw_stall_i,
  `RS_SINK(cw), input frag_beat_t cw_frag_i,
  output logic                    cw_wr_en_o,
  output logic [FB_ADDR_BITS-1:0] cw_wr_addr_o,
  output logic [31:0]             cw_wr_data_o, cw_wr_mask_o,
  output logic [COLOR_CHANNELS*CLEAR_WORD_BITS-1:0] cw_wr_flags_o,

  // rs_clear (its write port, without memories)
  input  cfg_t clr_cfg_i,
  `RS_SINK(clr),
  output logic                       clr_wr_en_o,
  output logic [CLEAR_ADDR_BITS-1:0] clr_wr_addr_o,
  output logic [31:0]                clr_color_o,
  output logic [DEPTH_BITS-1:0]      clr_depth_o,
  output logic                       clr_busy_o,

  // rs_tex_coord
  input  tex_state_t tc_state_i,
  `RS_SINK(tc),   input  tex_frag_t  tc_frag_i, input  logic [15:0] tc_tag_i,  // user bits
  `RS_SOURCE(tc), output tex_coord_t tc_tex_o,  output logic [15:0] tc_tag_o,
  output logic tc_busy_o,

  // rs_tex_sample
  input  logic                         tex_desc_wr_en_i,
  input  logic [TEX_DESC_IDX_BITS-1:0] tex_desc_wr_idx_i,
  input  tex_desc_t                    tex_desc_wr_i,
  input  logic                         tex_mem_wr_en_i,
  input  logic [TEX_MEM_ADDR_BITS-1:0] tex_mem_wr_addr_i,
  input  rgba8_t                       tex_mem_wr_data_i,
  `RS_SINK(tex),   input  tex_req_t tex_req_i,   input  logic [15:0] tex_tag_i,  // user bits
  `RS_SOURCE(tex), output rgba8_t   tex_texel_o, output logic [15:0] tex_tag_o,
  output logic                         tex_busy_o,
  output logic [TEX_COUNT_BITS-1:0]    tex_texels_o, tex_stalls_o,

  // rs_blend
  input  blend_state_t blend_state_i,
  `RS_SINK(blend),   input  rgba8_t blend_src_i, blend_dst_i,
  input  logic [31:0] blend_tag_i,  // user bits
  `RS_SOURCE(blend), output rgba8_t blend_color_o, output logic [31:0] blend_tag_o,
  output logic blend_busy_o,

  // rs_shade
  input  shade_state_t shade_state_i,
  `RS_SINK(shade),   input  shade_vec_t shade_n_i, shade_l_i, shade_v_i,
  input  rgba8_t shade_base_i, input logic [31:0] shade_tag_i,  // user bits
  `RS_SOURCE(shade), output rgba8_t shade_color_o, output logic [31:0] shade_tag_o,
  output logic shade_busy_o
);

  // ---------------------------------------------------------------------------
  // The dividers
  // ---------------------------------------------------------------------------
  `RS_DIV(div_edge, SETUP_EDGE_DIV_STEPS);
  `RS_DIV(div_attr, SETUP_ATTR_DIV_STEPS);
  `RS_DIV(div_vp, VP_DIV_STEPS);
  `RS_QDIV(qd_edge);
  `RS_QDIV(qd_vp);
  `RS_QDIV(qd_wide);

  // ---------------------------------------------------------------------------
  // The reciprocal, as rs_setup_planes has it (its table size the default)
  // ---------------------------------------------------------------------------
  logic rcp_area_clk;
  rs_clock_gate u_rcp_area_cg (.clk_i, .rst_ni, .en_i(rcp_area_active_o), .clk_o(rcp_area_clk));

  rs_recip #(
    .DEN_W     (AREA_BITS),
    .RECIP_BITS(AREA_RECIP_BITS),
    .user_t    (logic [15:0])
  ) u_rcp_area (
    .clk_i(rcp_area_clk), .rst_ni,
    .valid_i(rcp_area_valid_i), .ready_o(rcp_area_ready_o),
    .den_i  (rcp_area_den_i), .user_i(rcp_area_tag_i),
    .valid_o(rcp_area_valid_o), .ready_i(rcp_area_ready_i),
    .recip_o(rcp_area_recip_o), .shift_o(rcp_area_shift_o), .user_o(rcp_area_tag_o),
    .busy_o (rcp_area_busy_o), .active_o(rcp_area_active_o)
  );
  `RS_CHECK_IN(rcp_area, ({rcp_area_den_i, rcp_area_tag_i}));
  `RS_CHECK_OUT(rcp_area, ({rcp_area_recip_o, rcp_area_shift_o, rcp_area_tag_o}),
                rcp_area_active_o);

  // ---------------------------------------------------------------------------
  // The geometry units, each behind its clock gate
  // ---------------------------------------------------------------------------
  logic clip_clk, clip_active, vp_clk, vp_active, cull_clk, cull_active, setup_clk, setup_active;
  rs_clock_gate u_clip_cg (.clk_i, .rst_ni, .en_i(clip_active), .clk_o(clip_clk));
  rs_clock_gate u_vp_cg (.clk_i, .rst_ni, .en_i(vp_active), .clk_o(vp_clk));
  rs_clock_gate u_cull_cg (.clk_i, .rst_ni, .en_i(cull_active), .clk_o(cull_clk));
  rs_clock_gate u_setup_cg (.clk_i, .rst_ni, .en_i(setup_active), .clk_o(setup_clk));

  rs_clipper u_clipper (
    .clk_i(clip_clk), .rst_ni,
    .valid_i(clip_valid_i), .ready_o(clip_ready_o), .beat_i(clip_tri_i), .trivial_i(1'b1),
    .valid_o(clip_valid_o), .ready_i(clip_ready_i), .beat_o(clip_tri_o),
    .accept_o(clip_accept_o), .reject_o(clip_reject_o), .clip_o(clip_clip_o),
    .clip_busy_o(clip_clip_busy_o), .busy_o(clip_busy_o), .active_o(clip_active)
  );
  `RS_CHECK_IN(clip, clip_tri_i);
  `RS_CHECK_OUT(clip, clip_tri_o, clip_active);

  rs_viewport u_viewport (
    .clk_i(vp_clk), .rst_ni, .cfg_i(vp_cfg_i), .affine_i(1'b0),  // the affine path: the frame tests
    .valid_i(vp_valid_i), .ready_o(vp_ready_o), .tri_i(vp_tri_i),
    .valid_o(vp_valid_o), .ready_i(vp_ready_i), .tri_o(vp_tri_o),
    .drop_o (vp_drop_o), .busy_o(vp_busy_o), .active_o(vp_active)
  );
  `RS_CHECK_IN(vp, vp_tri_i);
  `RS_CHECK_OUT(vp, vp_tri_o, vp_active);

  rs_cull u_cull (
    .clk_i(cull_clk), .rst_ni,
    .valid_i(cull_valid_i), .ready_o(cull_ready_o), .beat_i(cull_tri_i),
    .valid_o(cull_valid_o), .ready_i(cull_ready_i), .beat_o(cull_tri_o),
    .drop_zero_o(cull_drop_zero_o), .drop_back_o(cull_drop_back_o), .busy_o(cull_busy_o),
    .active_o(cull_active)
  );
  `RS_CHECK_IN(cull, cull_tri_i);
  `RS_CHECK_OUT(cull, cull_tri_o, cull_active);

  rs_setup u_setup (
    .clk_i(setup_clk), .rst_ni, .cfg_i(setup_cfg_i), .attr_en_i('1),
    .valid_i(setup_valid_i), .ready_o(setup_ready_o), .tri_i(setup_tri_i),
    .valid_o(setup_valid_o), .ready_i(setup_ready_i), .tri_o(setup_tri_o),
    .drop_o (setup_drop_o), .busy_o(setup_busy_o), .active_o(setup_active)
  );
  `RS_CHECK_IN(setup, setup_tri_i);
  `RS_CHECK_OUT(setup, setup_tri_o, setup_active);

  // ---------------------------------------------------------------------------
  // The span generator, the interpolator, the colour write and the clear
  // ---------------------------------------------------------------------------
  rs_span u_span (
    .clk_i, .rst_ni,
    .valid_i(span_valid_i), .ready_o(span_ready_o), .beat_i(span_tri_i),
    .valid_o(span_valid_o), .ready_i(span_ready_i), .beat_o(span_span_o),
    .row_o  (span_row_o), .busy_o(span_busy_o)
  );
  `RS_CHECK_IN(span, span_tri_i);
  `RS_CHECK_OUT(span, span_span_o, 1'b1);

  rs_interp u_interp (
    .clk_i, .rst_ni,
    .valid_i(interp_valid_i), .ready_o(interp_ready_o), .beat_i(interp_span_i),
    .valid_o(interp_valid_o), .ready_i(interp_ready_i), .beat_o(interp_frag_o),
    .busy_o (interp_busy_o), .fault_flip_i(1'b0)
  );
  `RS_CHECK_IN(interp, interp_span_i);
  `RS_CHECK_OUT(interp, interp_frag_o, 1'b1);

  rs_color_write u_color_write (
    .clk_i, .rst_ni, .stall_i(cw_stall_i),
    .valid_i(cw_valid_i), .ready_o(cw_ready_o), .beat_i(cw_frag_i),
    .wr_en_o(cw_wr_en_o), .wr_addr_o(cw_wr_addr_o), .wr_data_o(cw_wr_data_o),
    .wr_mask_o(cw_wr_mask_o), .wr_flags_o(cw_wr_flags_o)
  );
  `RS_CHECK_IN(cw, cw_frag_i);

  rs_clear u_clear (
    .clk_i, .rst_ni, .cfg_i(clr_cfg_i),
    .valid_i(clr_valid_i), .ready_o(clr_ready_o),
    .wr_en_o(clr_wr_en_o), .wr_addr_o(clr_wr_addr_o), .color_o(clr_color_o),
    .depth_o(clr_depth_o), .busy_o (clr_busy_o)
  );
  `RS_CHECK_IN(clr, 1'b0);  // a request without data

  // ---------------------------------------------------------------------------
  // rs_depth around its memory, its flag memory and a clear, wired as in rs_core
  // ---------------------------------------------------------------------------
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

  // ---------------------------------------------------------------------------
  // The FIFO and the stream register
  // ---------------------------------------------------------------------------
  rs_fifo #(
    .data_t(logic [31:0]),
    .DEPTH (4)
  ) u_fifo (
    .clk_i, .rst_ni,
    .valid_i(fifo_valid_i), .ready_o(fifo_ready_o), .data_i(fifo_data_i),
    .valid_o(fifo_valid_o), .ready_i(fifo_ready_i), .data_o(fifo_data_o),
    .empty_o(fifo_empty_o)
  );
  `RS_CHECK_IN(fifo, fifo_data_i);
  `RS_CHECK_OUT(fifo, fifo_data_o, 1'b1);

  rs_stream_reg #(
    .data_t(logic [31:0])
  ) u_sreg (
    .clk_i, .rst_ni,
    .valid_i(sreg_valid_i), .ready_o(sreg_ready_o), .data_i(sreg_data_i),
    .valid_o(sreg_valid_o), .ready_i(sreg_ready_i), .data_o(sreg_data_o)
  );
  `RS_CHECK_IN(sreg, sreg_data_i);
  `RS_CHECK_OUT(sreg, sreg_data_o, 1'b1);

  // ---------------------------------------------------------------------------
  // The texture coordinate unit and the texture sampler
  // ---------------------------------------------------------------------------
  rs_tex_coord #(
    .user_t(logic [15:0])
  ) u_tc (
    .clk_i, .rst_ni, .state_i(tc_state_i),
    .valid_i(tc_valid_i), .ready_o(tc_ready_o), .frag_i(tc_frag_i), .user_i(tc_tag_i),
    .valid_o(tc_valid_o), .ready_i(tc_ready_i), .tex_o(tc_tex_o), .user_o(tc_tag_o),
    .busy_o (tc_busy_o)
  );
  `RS_CHECK_IN(tc, ({tc_frag_i, tc_tag_i}));
  `RS_CHECK_OUT(tc, ({tc_tex_o, tc_tag_o}), 1'b1);

  rs_tex_sample #(
    .user_t        (logic [15:0]),
    .BANK_ADDR_BITS(TEX_BENCH_BANK_ADDR_BITS)
  ) u_tex_sample (
    .clk_i, .rst_ni,
    .desc_wr_en_i (tex_desc_wr_en_i),
    .desc_wr_idx_i(tex_desc_wr_idx_i),
    .desc_wr_i    (tex_desc_wr_i),
    .mem_wr_en_i  (tex_mem_wr_en_i),
    .mem_wr_addr_i(tex_mem_wr_addr_i),
    .mem_wr_data_i(tex_mem_wr_data_i),
    .valid_i(tex_valid_i), .ready_o(tex_ready_o), .req_i(tex_req_i), .user_i(tex_tag_i),
    .valid_o(tex_valid_o), .ready_i(tex_ready_i), .texel_o(tex_texel_o), .user_o(tex_tag_o),
    .busy_o (tex_busy_o), .texels_o(tex_texels_o), .stalls_o(tex_stalls_o)
  );
  `RS_CHECK_IN(tex, ({tex_req_i, tex_tag_i}));
  `RS_CHECK_OUT(tex, ({tex_texel_o, tex_tag_o}), 1'b1);

  // ---------------------------------------------------------------------------
  // The blending ALU and the fragment shading unit
  // ---------------------------------------------------------------------------
  rs_blend #(
    .user_t(logic [31:0])
  ) u_blend (
    .clk_i, .rst_ni, .state_i(blend_state_i),
    .valid_i(blend_valid_i), .ready_o(blend_ready_o),
    .src_i  (blend_src_i), .dst_i(blend_dst_i), .user_i(blend_tag_i),
    .valid_o(blend_valid_o), .ready_i(blend_ready_i),
    .color_o(blend_color_o), .user_o(blend_tag_o), .busy_o(blend_busy_o)
  );
  `RS_CHECK_IN(blend, ({blend_src_i, blend_dst_i, blend_tag_i}));
  `RS_CHECK_OUT(blend, ({blend_color_o, blend_tag_o}), 1'b1);

  rs_shade #(
    .user_t(logic [31:0])
  ) u_shade (
    .clk_i, .rst_ni, .state_i(shade_state_i),
    .valid_i(shade_valid_i), .ready_o(shade_ready_o),
    .n_i    (shade_n_i), .l_i(shade_l_i), .v_i(shade_v_i), .base_i(shade_base_i),
    .user_i (shade_tag_i),
    .valid_o(shade_valid_o), .ready_i(shade_ready_i),
    .color_o(shade_color_o), .user_o(shade_tag_o), .busy_o(shade_busy_o)
  );
  `RS_CHECK_IN(shade, ({shade_n_i, shade_l_i, shade_v_i, shade_base_i, shade_tag_i}));
  `RS_CHECK_OUT(shade, ({shade_color_o, shade_tag_o}), 1'b1);

endmodule

`undef RS_SINK
`undef RS_SOURCE
`undef RS_CHECK
`undef RS_CHECK_IN
`undef RS_CHECK_OUT
`undef RS_DIV_PORTS
`undef RS_QDIV_PORTS
`undef RS_DIV_PARAMS
`undef RS_DIV_IO
`undef RS_DIV_CHECKS
`undef RS_DIV
`undef RS_QDIV
