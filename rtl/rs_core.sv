// rs_core: the raster core, from clip-space triangles to the frame buffer.
//
//   tri_i (input) -> input register -> rs_clipper -> rs_viewport -> rs_cull -> rs_setup
//         -> rs_span -> span FIFO -> rs_interp -> rs_texture -> rs_shading -> rs_depth
//         -> rs_rop -> rs_color_write
//
// Every arrow is a valid/ready stream of a tagged union from rs_pkg: a
// primitive, or the state token that opens a draw, in order. rs_viewport and
// rs_setup, units with plain primitive ports, sit behind an rs_draw_gate each
// (a token waits there until the unit is empty). The
// depth and colour buffers are synchronous memories addressed y * 4096 + x,
// each with a flag memory beside it: a "written since the clear" bit per
// pixel, a word per tile (rs_tile_pkg), with bit-write enables. rs_clear
// zeroes the flag words of the viewport's tiles (the buffers themselves are
// not written by a clear); the depth and colour writes set their pixel's
// flag; the depth test and the read-back port (while the pipeline is idle)
// see a pixel whose flag is 0 as holding the clear value (rs_clear keeps
// the values of the last clear). The streams between two units are named
// after the tap lines of rs_formats.def (NAME_valid, NAME_ready, NAME_beat):
// rs_core_taps, generated from them and bound into this module, hands every
// beat to the harness that checks each stage against the model, and counts
// each stream's and each unit's clocks; no port of the core serves it.
// The colour buffer keeps a "written" flag per channel (its flag word holds
// COLOR_CHANNELS tile words), so a draw that writes only some channels
// leaves the others as they were, the clear colour's included.
// Seven units are clocked through clock gates (rs_clock_gate), each only in the
// clocks it has work: the input register with rs_clipper, rs_viewport and
// rs_setup (each with its rs_draw_gate) and rs_cull while a beat enters, moves
// or leaves them (their active_o), and
// the texture pipeline, rs_shade and rs_blend (inside rs_texture, rs_shading,
// rs_rop) while they hold or are offered a fragment of a draw that uses them.
// rs_texture holds the texel memory and its descriptor table, which the host
// writes through the tex_* ports while the core is idle. rs_rop reads the
// colour buffer (and its flags) through the read-back's port, which the
// read-back uses only while the core is idle.
module rs_core
  import rs_pkg::*;
  import rs_tile_pkg::*;
(
  input  logic                    clk_i,
  input  logic                    rst_ni,
  input  cfg_t                    cfg_i,           // static while triangles flow

  input  logic                    tri_valid_i,
  output logic                    tri_ready_o,
  input  clip_beat_t              tri_i,           // a triangle or a draw's state token

  input  logic                    wr_stall_i,      // holds off colour writes (back-pressure)
  // Fault injection, for the tests of the harness's checks (tied 0 in any other use): a bit
  // high in a clock flips one flop at that edge (fault_t: rs_interp's red row, rs_depth's beat).
  input  fault_t                  fault_i,
  // Stalls inside the pipeline, for the harness's tests (tied 0 in any other use): bit k high
  // in a clock holds tap k's beat back in the next (rs_core_stalls; k: the tap lines' order).
  input  logic [NUM_TAPS-1:0]     tap_stall_i,

  input  logic                    clear_valid_i,   // hold high until clear_ready_o
  output logic                    clear_ready_o,   // the clear is done this clock

  input  logic                    rb_en_i,         // read-back, while idle
  input  logic [FB_ADDR_BITS-1:0] rb_addr_i,
  output logic [31:0]             rb_color_o,      // one clock after rb_en_i
  output logic [DEPTH_BITS-1:0]   rb_depth_o,

  // The texture descriptor table and texel memory, written while idle.
  input  logic                         tex_desc_wr_en_i,
  input  logic [TEX_DESC_IDX_BITS-1:0] tex_desc_wr_idx_i,
  input  tex_desc_t                    tex_desc_wr_i,
  input  logic                         tex_mem_wr_en_i,
  input  logic [TEX_MEM_ADDR_BITS-1:0] tex_mem_wr_addr_i,
  input  rgba8_t                       tex_mem_wr_data_i,
  output logic [TEX_COUNT_BITS-1:0]    tex_texels_o,      // texels read since reset
  // Clocks the sampler's result waited since reset.
  output logic [TEX_COUNT_BITS-1:0]    tex_stalls_o,
  // Clocks a blended fragment waited on its pixel since reset.
  output logic [ROP_COUNT_BITS-1:0]    rop_interlocks_o,

  output logic                    idle_o,          // no triangle or fragment in flight

  // Events, one clock each
  output logic                    ev_clip_accept_o, // trivially accepted
  output logic                    ev_clip_reject_o, // trivially rejected
  output logic                    ev_clip_clip_o,   // sent to the clipping engine
  output logic                    ev_clip_busy_o,   // the clipping engine works (every clock)
  output logic                    ev_vp_drop_o,     // outside the accepted range
  output logic                    ev_cull_zero_o,   // zero area
  output logic                    ev_cull_back_o,   // a face dropped by the cull mode
  output logic                    ev_setup_drop_o,  // no pixel centre in the viewport
  output logic                    ev_span_row_o,    // a row walked by the span generator
  output logic                    ev_depth_fail_o   // fragment failed the depth test
);

  localparam int unsigned SpanFifoDepth = 4;

  // The frame state, registered here for the units on the core clock: they see
  // a register, not a port. The gated geometry units that read it (the
  // clipper's no_trivial, setup's box) register their own copy with the beat
  // they take, in their own clock.
  cfg_t cfg_q;
  always_ff @(posedge clk_i) cfg_q <= cfg_i;

  // The streams, named as their tap lines in rs_formats.def (rs_core_taps binds to these names).
  logic         input_valid, input_ready;
  clip_beat_t   input_beat;
  logic         clip_valid, clip_ready;
  clip_beat_t   clip_beat;
  logic         screen_valid, screen_ready;
  screen_beat_t screen_beat;
  logic         cull_valid, cull_ready;
  cull_beat_t   cull_beat;
  logic         setup_valid, setup_ready;
  setup_beat_t  setup_beat;
  // The harness opens a --wave-span window on this stream's beat before its clock edge
  // (readable by name).
  logic         span_valid /*verilator public_flat_rd*/, span_ready /*verilator public_flat_rd*/;
  span_beat_t   span_beat /*verilator public_flat_rd*/;
  // The harness's fault injection reads the interpolator's streams before a clock edge
  // (readable by name): a fragment that leaves with fifo_ready_c (rs_interp's ready, below)
  // low has another after it.
  logic         fifo_valid, fifo_ready, fifo_empty;
  span_beat_t   fifo_beat;
  logic         interp_valid /*verilator public_flat_rd*/,
                interp_ready /*verilator public_flat_rd*/;
  interp_beat_t interp_beat /*verilator public_flat_rd*/;
  logic         tex_valid, tex_ready;
  frag_beat_t   tex_beat;
  logic         frag_valid, frag_ready;
  frag_beat_t   frag_beat;
  logic         pass_valid /*verilator public_flat_rd*/, pass_ready /*verilator public_flat_rd*/;
  frag_beat_t   pass_beat;
  logic         color_valid, color_ready;
  frag_beat_t   color_beat;
  // Each stream's consumer side (rs_core_stalls, generated from the tap lines,
  // between producer and consumer: the harness's stalls inside the pipeline;
  // with tap_stall_i low, the same wires as the producer's).
  logic input_valid_c, input_ready_c, clip_valid_c, clip_ready_c, screen_valid_c, screen_ready_c;
  logic cull_valid_c, cull_ready_c, setup_valid_c, setup_ready_c, span_valid_c, span_ready_c;
  logic fifo_valid_c, fifo_ready_c /*verilator public_flat_rd*/, interp_valid_c, interp_ready_c;
  logic tex_valid_c, tex_ready_c, frag_valid_c, frag_ready_c, pass_valid_c, pass_ready_c;
  logic color_valid_c, color_ready_c;

  logic clip_busy, vp_busy, cull_busy, setup_busy, span_busy, interp_busy, tex_busy, shade_busy,
        depth_busy, rop_busy;
  logic clear_busy;
  logic vp_gate_busy, setup_gate_busy;
  // A beat enters, moves on or leaves the unit at the next edge.
  logic clip_active, vp_active, setup_active;
  // The units' busy signals of the tap_unit lines (for rs_core_taps' counts).
  logic vp_unit_busy, setup_unit_busy, fifo_busy, cw_busy;

  // The primitive ports of rs_viewport and rs_setup, inside their gates (links
  // of rs_formats.def: rs_core_taps checks them).
  logic        vp_in_valid, vp_in_ready, vp_out_valid, vp_out_ready;
  clip_tri_t   vp_in_beat;
  screen_tri_t vp_out_beat;
  logic        setup_in_valid, setup_in_ready, setup_out_valid, setup_out_ready;
  cull_tri_t   setup_in_beat;
  setup_tri_t  setup_out_beat;
  // The draw state of each (rs_viewport: tex.proj; rs_setup: attr_en).
  draw_state_t vp_state, setup_state;

  // ---------------------------------------------------------------------------
  // Geometry: clipping, division, culling, setup
  // ---------------------------------------------------------------------------
  // The input register: the host's triangle or token, and its back-pressure
  // input, are registered before any unit sees them (one clock of latency, a
  // beat a clock). A simulator evaluates the logic after a top-level input in
  // every evaluation, twice a clock; the logic after a register once.
  logic       clip_in_valid, clip_in_ready;
  clip_beat_t clip_in_beat;

  // The geometry units' clocks (rs_clock_gate): each runs only in the clocks
  // in which a beat enters, moves on or leaves its units (active_o; the input
  // register's: it takes a beat or its beat is taken), so a front end with
  // nothing to do is still, and so is one whose every triangle waits behind
  // the span generator. The input register and the clipper share one: the
  // clipper's classification reads the register's beat.
  // Their enables (clip_en, vp_en, setup_en, and rs_cull's cull_en below)
  // also tell the stream checks of the beats made of those units' registers
  // when to compare (rs_stream_check's src_en_i).
  logic clip_clk, vp_clk, setup_clk;
  logic clip_en, vp_en, setup_en;
  assign clip_en = input_ready_c && (input_valid_c || clip_in_valid) || clip_active;
  rs_clock_gate u_clip_cg (
    .clk_i,
    .rst_ni,
    .en_i (clip_en),
    .clk_o(clip_clk)
  );
  // rs_viewport and rs_setup share theirs with their draw gates (rs_draw_gate's
  // active_o: a token enters or leaves it).
  logic vp_gate_active, setup_gate_active;
  assign vp_en    = vp_active || vp_gate_active;
  assign setup_en = setup_active || setup_gate_active;
  rs_clock_gate u_vp_cg (
    .clk_i,
    .rst_ni,
    .en_i (vp_en),
    .clk_o(vp_clk)
  );
  rs_clock_gate u_setup_cg (
    .clk_i,
    .rst_ni,
    .en_i (setup_en),
    .clk_o(setup_clk)
  );

  rs_stream_reg #(
    .data_t(clip_beat_t)
  ) u_in_reg (
    .clk_i  (clip_clk),
    .rst_ni,
    .valid_i(input_valid_c),
    .ready_o(input_ready_c),
    .data_i (input_beat),
    .valid_o(clip_in_valid),
    .ready_i(clip_in_ready),
    .data_o (clip_in_beat)
  );

  // The frame state the clipper reads (no_trivial), registered in its clock
  // with the beat the input register takes: its classification then reads
  // registers of that clock alone, and a simulator evaluates it only in the
  // clocks the clipper runs.
  logic clip_trivial_q;
  always_ff @(posedge clip_clk) begin
    if (input_valid_c && input_ready_c) clip_trivial_q <= !cfg_i.no_trivial;
  end

  logic wr_stall_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) wr_stall_q <= 1'b0;
    else         wr_stall_q <= wr_stall_i;
  end

  rs_clipper u_clipper (
    .clk_i      (clip_clk),
    .rst_ni,
    .valid_i    (clip_in_valid),
    .ready_o    (clip_in_ready),
    .beat_i     (clip_in_beat),
    .trivial_i  (clip_trivial_q),
    .valid_o    (clip_valid),
    .ready_i    (clip_ready),
    .beat_o     (clip_beat),
    .accept_o   (ev_clip_accept_o),
    .reject_o   (ev_clip_reject_o),
    .clip_o     (ev_clip_clip_o),
    .clip_busy_o(ev_clip_busy_o),
    .busy_o     (clip_busy),
    .active_o   (clip_active)
  );

  rs_draw_gate #(
    .in_beat_t (clip_beat_t),
    .in_prim_t (clip_tri_t),
    .out_beat_t(screen_beat_t),
    .out_prim_t(screen_tri_t)
  ) u_vp_gate (
    .clk_i       (vp_clk),
    .rst_ni,
    .valid_i     (clip_valid_c),
    .ready_o     (clip_ready_c),
    .beat_i      (clip_beat),
    .unit_valid_o(vp_in_valid),
    .unit_ready_i(vp_in_ready),
    .unit_prim_o (vp_in_beat),
    .unit_valid_i(vp_out_valid),
    .unit_ready_o(vp_out_ready),
    .unit_prim_i (vp_out_beat),
    .unit_busy_i (vp_busy),
    .valid_o     (screen_valid),
    .ready_i     (screen_ready),
    .beat_o      (screen_beat),
    .state_o     (vp_state),
    .busy_o      (vp_gate_busy),
    .active_o    (vp_gate_active)
  );

  rs_viewport u_viewport (
    .clk_i   (vp_clk),
    .rst_ni,
    .cfg_i   (cfg_q),
    .affine_i(vp_state.tex.proj == TexAffine),
    .valid_i (vp_in_valid),
    .ready_o (vp_in_ready),
    .tri_i   (vp_in_beat),
    .valid_o (vp_out_valid),
    .ready_i (vp_out_ready),
    .tri_o   (vp_out_beat),
    .drop_o  (ev_vp_drop_o),
    .busy_o  (vp_busy),
    .active_o(vp_active)
  );

  // rs_cull's clock runs in the clocks a beat is taken into or out of it (its active_o).
  logic cull_clk, cull_en;
  rs_clock_gate u_cull_cg (
    .clk_i,
    .rst_ni,
    .en_i (cull_en),
    .clk_o(cull_clk)
  );

  rs_cull u_cull (
    .clk_i      (cull_clk),
    .rst_ni,
    .valid_i    (screen_valid_c),
    .ready_o    (screen_ready_c),
    .beat_i     (screen_beat),
    .valid_o    (cull_valid),
    .ready_i    (cull_ready),
    .beat_o     (cull_beat),
    .drop_zero_o(ev_cull_zero_o),
    .drop_back_o(ev_cull_back_o),
    .busy_o     (cull_busy),
    .active_o   (cull_en)
  );

  rs_draw_gate #(
    .in_beat_t (cull_beat_t),
    .in_prim_t (cull_tri_t),
    .out_beat_t(setup_beat_t),
    .out_prim_t(setup_tri_t)
  ) u_setup_gate (
    .clk_i       (setup_clk),
    .rst_ni,
    .valid_i     (cull_valid_c),
    .ready_o     (cull_ready_c),
    .beat_i      (cull_beat),
    .unit_valid_o(setup_in_valid),
    .unit_ready_i(setup_in_ready),
    .unit_prim_o (setup_in_beat),
    .unit_valid_i(setup_out_valid),
    .unit_ready_o(setup_out_ready),
    .unit_prim_i (setup_out_beat),
    .unit_busy_i (setup_busy),
    .valid_o     (setup_valid),
    .ready_i     (setup_ready),
    .beat_o      (setup_beat),
    .state_o     (setup_state),
    .busy_o      (setup_gate_busy),
    .active_o    (setup_gate_active)
  );

  rs_setup u_setup (
    .clk_i    (setup_clk),
    .rst_ni,
    .cfg_i    (cfg_q),
    .attr_en_i(setup_state.attr_en),
    .valid_i  (setup_in_valid),
    .ready_o  (setup_in_ready),
    .tri_i    (setup_in_beat),
    .valid_o  (setup_out_valid),
    .ready_i  (setup_out_ready),
    .tri_o    (setup_out_beat),
    .drop_o   (ev_setup_drop_o),
    .busy_o   (setup_busy),
    .active_o (setup_active)
  );

  // ---------------------------------------------------------------------------
  // Rasterization: spans, interpolation
  // ---------------------------------------------------------------------------
  rs_span u_span (
    .clk_i,
    .rst_ni,
    .valid_i(setup_valid_c),
    .ready_o(setup_ready_c),
    .beat_i (setup_beat),
    .valid_o(span_valid),
    .ready_i(span_ready),
    .beat_o (span_beat),
    .row_o  (ev_span_row_o),
    .busy_o (span_busy)
  );

  rs_fifo #(
    .data_t(span_beat_t),
    .DEPTH (SpanFifoDepth)
  ) u_span_fifo (
    .clk_i,
    .rst_ni,
    .valid_i(span_valid_c),
    .ready_o(span_ready_c),
    .data_i (span_beat),
    .valid_o(fifo_valid),
    .ready_i(fifo_ready),
    .data_o (fifo_beat),
    .empty_o(fifo_empty)
  );

  rs_interp u_interp (
    .clk_i,
    .rst_ni,
    .valid_i(fifo_valid_c),
    .ready_o(fifo_ready_c),
    .beat_i (fifo_beat),
    .valid_o(interp_valid),
    .ready_i(interp_ready),
    .beat_o (interp_beat),
    .busy_o (interp_busy),
    .fault_flip_i(fault_i.interp_red)
  );

  rs_texture u_texture (
    .clk_i,
    .rst_ni,
    .desc_wr_en_i (tex_desc_wr_en_i),
    .desc_wr_idx_i(tex_desc_wr_idx_i),
    .desc_wr_i    (tex_desc_wr_i),
    .mem_wr_en_i  (tex_mem_wr_en_i),
    .mem_wr_addr_i(tex_mem_wr_addr_i),
    .mem_wr_data_i(tex_mem_wr_data_i),
    .valid_i      (interp_valid_c),
    .ready_o      (interp_ready_c),
    .beat_i       (interp_beat),
    .valid_o      (tex_valid),
    .ready_i      (tex_ready),
    .beat_o       (tex_beat),
    .busy_o       (tex_busy),
    .texels_o     (tex_texels_o),
    .stalls_o     (tex_stalls_o)
  );

  rs_shading u_shading (
    .clk_i,
    .rst_ni,
    .valid_i(tex_valid_c),
    .ready_o(tex_ready_c),
    .beat_i (tex_beat),
    .valid_o(frag_valid),
    .ready_i(frag_ready),
    .beat_o (frag_beat),
    .busy_o (shade_busy)
  );

  // ---------------------------------------------------------------------------
  // Fragment operations and the frame buffer
  // ---------------------------------------------------------------------------
  logic                       z_rd_en, z_wr_en, c_wr_en, clr_wr_en, clr_done;
  logic [FB_ADDR_BITS-1:0]    z_rd_addr, z_wr_addr, c_wr_addr, fb_rd_addr;
  logic [CLEAR_ADDR_BITS-1:0] clr_addr;
  logic [DEPTH_BITS-1:0]      z_rd_data, z_wr_data, clr_depth;
  logic [31:0]                c_wr_data, c_wr_mask, clr_color, c_rd_data;
  logic                       rop_rd_en;
  logic [FB_ADDR_BITS-1:0]    rop_rd_addr, c_rd_addr;
  logic [CLEAR_WORD_BITS-1:0] z_rd_flags, z_wr_flags;
  logic [COLOR_CHANNELS*CLEAR_WORD_BITS-1:0] c_rd_flags, c_wr_flags;  // a tile word per channel
  logic [CLEAR_PIX_BITS-1:0]  rb_bit_q;  // the read-back pixel's bit in its flag words
  logic                       depth_pass;

  rs_depth u_depth (
    .clk_i,
    .rst_ni,
    .valid_i      (frag_valid_c),
    .ready_o      (frag_ready_c),
    .beat_i       (frag_beat),
    .valid_o      (pass_valid),
    .ready_i      (pass_ready),
    .beat_o       (pass_beat),
    .rd_en_o      (z_rd_en),
    .rd_addr_o    (z_rd_addr),
    .rd_data_i    (z_rd_data),
    .wr_en_o      (z_wr_en),
    .wr_addr_o    (z_wr_addr),
    .wr_data_o    (z_wr_data),
    .rd_flags_i   (z_rd_flags),
    .wr_flags_o   (z_wr_flags),
    .clear_depth_i(clr_depth),
    .flush_i      (clear_busy),
    .pass_o       (depth_pass),
    .fail_o       (ev_depth_fail_o),
    .busy_o       (depth_busy),
    .fault_flip_i (fault_i.pass_beat)
  );

  rs_rop u_rop (
    .clk_i,
    .rst_ni,
    .valid_i      (pass_valid_c),
    .ready_o      (pass_ready_c),
    .beat_i       (pass_beat),
    .valid_o      (color_valid),
    .ready_i      (color_ready),
    .beat_o       (color_beat),
    .rd_en_o      (rop_rd_en),
    .rd_addr_o    (rop_rd_addr),
    .rd_data_i    (c_rd_data),
    .rd_flags_i   (c_rd_flags),
    .clear_color_i(clr_color),
    .interlocks_o (rop_interlocks_o),
    .busy_o       (rop_busy)
  );

  rs_color_write u_color_write (
    .clk_i,
    .rst_ni,
    .stall_i   (wr_stall_q),
    .valid_i   (color_valid_c),
    .ready_o   (color_ready_c),
    .beat_i    (color_beat),
    .wr_en_o   (c_wr_en),
    .wr_addr_o (c_wr_addr),
    .wr_data_o (c_wr_data),
    .wr_mask_o (c_wr_mask),
    .wr_flags_o(c_wr_flags)
  );

  rs_clear u_clear (
    .clk_i,
    .rst_ni,
    .cfg_i    (cfg_q),
    .valid_i  (clear_valid_i),
    .ready_o  (clr_done),
    .wr_en_o  (clr_wr_en),
    .wr_addr_o(clr_addr),
    .color_o  (clr_color),
    .depth_o  (clr_depth),
    .busy_o   (clear_busy)
  );
  assign clear_ready_o = clr_done;

  // The depth buffer and its flags: read together, by the depth unit or the read-back.
  assign fb_rd_addr = rb_en_i ? rb_addr_i : z_rd_addr;

  rs_ram #(
    .WIDTH    (DEPTH_BITS),
    .ADDR_BITS(FB_ADDR_BITS)
  ) u_depth_ram (
    .clk_i,
    .rd_en_i  (z_rd_en || rb_en_i),
    .rd_addr_i(fb_rd_addr),
    .rd_data_o(z_rd_data),
    .wr_en_i  (z_wr_en),
    .wr_addr_i(z_wr_addr),
    .wr_data_i(z_wr_data)
  );

  rs_ram_bw #(
    .WIDTH    (CLEAR_WORD_BITS),
    .ADDR_BITS(CLEAR_ADDR_BITS)
  ) u_depth_flags (
    .clk_i,
    .rd_en_i  (z_rd_en || rb_en_i),
    .rd_addr_i(tile_word(fb_rd_addr)),
    .rd_data_o(z_rd_flags),
    .wr_en_i  (z_wr_en || clr_wr_en),
    .wr_addr_i(clr_wr_en ? clr_addr : tile_word(z_wr_addr)),
    .wr_data_i(clr_wr_en ? '0 : '1),
    .wr_mask_i(clr_wr_en ? '1 : z_wr_flags)
  );

  // The colour buffer (a byte-write enable per channel) and its flags (a
  // tile word per channel): written by the colour write, read by rs_rop (the
  // destination of a blend) or the read-back.
  assign c_rd_addr = rb_en_i ? rb_addr_i : rop_rd_addr;

  rs_ram_bw #(
    .WIDTH    (32),
    .ADDR_BITS(FB_ADDR_BITS)
  ) u_color_ram (
    .clk_i,
    .rd_en_i  (rop_rd_en || rb_en_i),
    .rd_addr_i(c_rd_addr),
    .rd_data_o(c_rd_data),
    .wr_en_i  (c_wr_en),
    .wr_addr_i(c_wr_addr),
    .wr_data_i(c_wr_data),
    .wr_mask_i(c_wr_mask)
  );

  rs_ram_bw #(
    .WIDTH    (COLOR_CHANNELS*CLEAR_WORD_BITS),
    .ADDR_BITS(CLEAR_ADDR_BITS)
  ) u_color_flags (
    .clk_i,
    .rd_en_i  (rop_rd_en || rb_en_i),
    .rd_addr_i(tile_word(c_rd_addr)),
    .rd_data_o(c_rd_flags),
    .wr_en_i  (c_wr_en || clr_wr_en),
    .wr_addr_i(clr_wr_en ? clr_addr : tile_word(c_wr_addr)),
    .wr_data_i(clr_wr_en ? '0 : '1),
    .wr_mask_i(clr_wr_en ? '1 : c_wr_flags)
  );

  // Read-back: a pixel not written since the clear reads as the clear values.
  always_ff @(posedge clk_i) begin
    if (rb_en_i) rb_bit_q <= tile_bit(rb_addr_i);
  end
  always_comb begin
    for (int c = 0; c < COLOR_CHANNELS; c++) begin
      rb_color_o[c*COLOR_BITS +: COLOR_BITS] = c_rd_flags[c*CLEAR_WORD_BITS + int'(rb_bit_q)]
                                               ? c_rd_data[c*COLOR_BITS +: COLOR_BITS]
                                               : clr_color[c*COLOR_BITS +: COLOR_BITS];
    end
  end
  assign rb_depth_o = z_rd_flags[rb_bit_q] ? z_rd_data : clr_depth;

  // Idle: no beat offered on any stream or link of rs_formats.def and no
  // tap_unit busy (rs_core_busy, generated from those lines), and no clear.
  logic pipeline_busy;
  rs_core_busy u_busy (.*);

  // The stall injectors of every stream (tap_stall_i: the harness's, else 0).
  rs_core_stalls u_stalls (.*);
  assign idle_o = !(pipeline_busy || clear_busy);

  // ---------------------------------------------------------------------------
  // What rs_core_taps watches besides the streams: the core's input under its
  // tap name, and the busy signals of the tap_unit lines
  // ---------------------------------------------------------------------------
  assign input_valid     = tri_valid_i;
  assign input_beat      = tri_i;
  assign tri_ready_o     = input_ready;
  assign vp_unit_busy    = vp_busy || vp_gate_busy;
  assign setup_unit_busy = setup_busy || setup_gate_busy;
  assign fifo_busy       = !fifo_empty;
  assign cw_busy         = color_valid;

  // A lint sink, not traced: with neither reader nor trace the simulator drops it.
  /* verilator tracing_off */
  logic unused_core;
  // What the gates' draw states hold that their units do not read (rs_viewport
  // reads tex.proj, rs_setup attr_en), and the depth test's verdict.
  assign unused_core = ^{depth_pass, vp_state, setup_state};
  /* verilator tracing_on */

  // ---------------------------------------------------------------------------
  // Assertions
  // ---------------------------------------------------------------------------
  // Every stream of the tap list and every link keeps the valid/ready rule (a
  // beat offered stays offered, unchanged, until it is taken): rs_core_taps
  // checks each one (u_taps.u_check_NAME). The clear request, a handshake
  // without data, here:
  rs_stream_check #(
    .data_t(logic)
  ) u_check_clear (
    .clk_i,
    .rst_ni,
    .valid_i (clear_valid_i),
    .ready_i (clear_ready_o),
    .data_i  (1'b0),
    .src_en_i(1'b1)
  );

  // The read-back reads only while the core is idle, never with a blend's destination read.
  always_ff @(posedge clk_i) begin
    assert (!(rb_en_i && rop_rd_en))
      else $error("rs_core: read-back overlaps a blend's destination read");
  end

  // A clear and drawing never overlap: the harness clears only while idle.
  // (The flag memories' write ports are the clear's or the fragments'; a
  // depth read during a clear would see half-cleared tiles.)
  always_ff @(posedge clk_i) begin
    assert (!(clr_wr_en && (z_wr_en || c_wr_en || z_rd_en || rop_rd_en)))
      else $error("rs_core: clear overlaps a fragment read or write");
  end

endmodule
