// rs_texture: the texture unit of rs_core, between rs_interp and rs_shading.
//
//   interp beat -> rs_tex_coord (1/Q, u, v, level of detail) -> rs_tex_sample
//               (addressing, banked texel memory, filter) -> combine -> frag beat
//
// A draw that textures (draw_state_t.tex_combine != TexOff) sends each
// fragment through the pipeline: rs_tex_coord turns its planes (interp_frag_t
// .tex) into u, v and lambda with the draw's tex state, rs_tex_sample filters
// the draw's texture with its sampler state, and the combine writes the
// colour rows ATTR_R .. ATTR_A of the fragment, which rode beside it through
// both as user bits:
//   TexReplace:  c = t                        (the texel's channel)
//   TexModulate: c = round(t c_in / 255)      exact: x = t c_in + 128,
//                c = (x + (x >> 8)) >> 8      (no ties: 255 is odd)
// The other rows leave as they came. Latency: rs_tex_coord's 9 clocks plus
// rs_tex_sample's 3; one fragment a clock (a trilinear sample with a non-zero
// mip weight takes two: docs/texture.md, "Texture sampler").
//
// Everything else passes by the pipeline, combinationally: a fragment of a
// draw that does not texture (no texel read, no clock of latency, the
// pipeline's registers not loaded) and every state token, each only while
// the pipeline is empty, so beats leave in the order they came. A token is
// latched as it passes: the state of the fragments behind it, held still
// while the pipeline works (as rs_tex_coord's state_i must be).
//
// The host writes the descriptor table and the texel memory through the
// ports of rs_tex_sample while the core is idle.
module rs_texture
  import rs_pkg::*;
#(
  parameter int unsigned BANK_ADDR_BITS = TEX_BANK_ADDR_BITS  // words per bank of texel memory
) (
  input  logic                         clk_i,
  input  logic                         rst_ni,

  input  logic                         desc_wr_en_i,
  input  logic [TEX_DESC_IDX_BITS-1:0] desc_wr_idx_i,
  input  tex_desc_t                    desc_wr_i,
  input  logic                         mem_wr_en_i,
  input  logic [TEX_MEM_ADDR_BITS-1:0] mem_wr_addr_i,
  input  rgba8_t                       mem_wr_data_i,

  input  logic                         valid_i,
  output logic                         ready_o,
  input  interp_beat_t                 beat_i,
  output logic                         valid_o,
  input  logic                         ready_i,
  output frag_beat_t                   beat_o,

  output logic                         busy_o,    // a fragment in the pipeline
  output logic [TEX_COUNT_BITS-1:0]    texels_o,  // texels read since reset
  output logic [TEX_COUNT_BITS-1:0]    stalls_o   // clocks the sampler's result waited since reset
);

  if (TEX_ROW_U < 0 || TEX_ROW_V < 0 || TEX_ROW_Q < 0) begin : g_no_rows
    $fatal(1, "rs_texture: the attribute table has no rows U, V and RHW (TEX_ROW_U, _V, _Q)");
  end else if (ATTR_GROUP[TEX_ROW_U] != AttrTexcoord || ATTR_COMP[TEX_ROW_U] != 0
               || ATTR_GROUP[TEX_ROW_V] != AttrTexcoord || ATTR_COMP[TEX_ROW_V] != 1
               || ATTR_GROUP[TEX_ROW_Q] != AttrRhw) begin : g_bad_rows
    $fatal(1, "rs_texture: TEX_ROW_U, TEX_ROW_V must be the texture coordinate rows u, v ",
           "and TEX_ROW_Q the rhw row");
  end
  if (ATTR_OUT_BITS[ATTR_R] != COLOR_BITS || ATTR_OUT_BITS[ATTR_G] != COLOR_BITS
      || ATTR_OUT_BITS[ATTR_B] != COLOR_BITS || ATTR_OUT_BITS[ATTR_A] != COLOR_BITS)
  begin : g_bad_color
    $fatal(1, "rs_texture: the colour rows must have COLOR_BITS output bits");
  end

  localparam int unsigned ColorRow [4] = '{ATTR_R, ATTR_G, ATTR_B, ATTR_A};

  draw_state_t state_q;
  logic        in_prim, tex_on, pipe_busy, to_pipe, bypass;
  assign in_prim = beat_i.kind == BeatPrim;
  assign tex_on  = state_q.tex_combine != TexOff;
  assign to_pipe = in_prim && tex_on;
  assign bypass  = valid_i && !to_pipe && !pipe_busy;

  // ---------------------------------------------------------------------------
  // The pipeline: coordinates, then the sample; the fragment as user bits
  // ---------------------------------------------------------------------------
  logic       tc_valid, tc_ready, tc_out_valid, tc_out_ready, tc_busy;
  tex_coord_t tc_coord;
  frag_t      tc_frag;
  logic       ts_valid, ts_ready, ts_busy;
  rgba8_t     ts_texel;
  frag_t      ts_frag;
  tex_req_t   ts_req;
  interp_frag_t in_frag;
  assign in_frag  = interp_frag_t'(beat_i.body[$bits(interp_frag_t)-1:0]);
  assign tc_valid = valid_i && to_pipe;

  // The pipeline's clock runs only while it holds a fragment, is offered one,
  // or the host writes its tables (rs_clock_gate): a draw that does not
  // texture leaves it still.
  logic pipe_clk;
  rs_clock_gate u_pipe_cg (
    .clk_i,
    .rst_ni,
    .en_i (tc_valid || pipe_busy || desc_wr_en_i || mem_wr_en_i),
    .clk_o(pipe_clk)
  );

  rs_tex_coord #(
    .user_t(frag_t)
  ) u_coord (
    .clk_i  (pipe_clk),
    .rst_ni,
    .state_i(state_q.tex),
    .valid_i(tc_valid),
    .ready_o(tc_ready),
    .frag_i (in_frag.tex),
    .user_i (in_frag.frag),
    .valid_o(tc_out_valid),
    .ready_i(tc_out_ready),
    .tex_o  (tc_coord),
    .user_o (tc_frag),
    .busy_o (tc_busy)
  );

  assign ts_req.sampler = state_q.sampler;
  assign ts_req.coord   = tc_coord;

  rs_tex_sample #(
    .user_t        (frag_t),
    .BANK_ADDR_BITS(BANK_ADDR_BITS)
  ) u_sample (
    .clk_i  (pipe_clk),
    .rst_ni,
    .desc_wr_en_i,
    .desc_wr_idx_i,
    .desc_wr_i,
    .mem_wr_en_i,
    .mem_wr_addr_i,
    .mem_wr_data_i,
    .valid_i(tc_out_valid),
    .ready_o(tc_out_ready),
    .req_i  (ts_req),
    .user_i (tc_frag),
    .valid_o(ts_valid),
    .ready_i(ts_ready),
    .texel_o(ts_texel),
    .user_o (ts_frag),
    .busy_o (ts_busy),
    .texels_o,
    .stalls_o
  );

  assign pipe_busy = tc_busy || ts_busy;
  assign ts_ready  = ready_i;
  assign ready_o   = to_pipe ? tc_ready : (!pipe_busy && ready_i);

  // ---------------------------------------------------------------------------
  // The combine, and the output: the pipeline's fragment, or the bypass
  // ---------------------------------------------------------------------------
  function automatic logic [COLOR_BITS-1:0] modulate(logic [COLOR_BITS-1:0] t,
                                                     logic [COLOR_BITS-1:0] c);
    logic [2*COLOR_BITS:0] x;
    x = (2*COLOR_BITS+1)'(t) * (2*COLOR_BITS+1)'(c) + (2*COLOR_BITS+1)'(1 << (COLOR_BITS - 1));
    return COLOR_BITS'((x + (x >> COLOR_BITS)) >> COLOR_BITS);
  endfunction

  frag_t                       comb_f;
  logic [3:0][COLOR_BITS-1:0]  comb_t;
  assign comb_t = {ts_texel.a, ts_texel.b, ts_texel.g, ts_texel.r};
  always_comb begin
    beat_o = '0;
    comb_f = ts_frag;
    if (ts_valid) begin
      for (int c = 0; c < 4; c++) begin
        if (state_q.tex_combine == TexModulate) begin
          comb_f.attr[ColorRow[c]] =
              FRAG_ATTR_BITS'(modulate(comb_t[c], COLOR_BITS'(ts_frag.attr[ColorRow[c]])));
        end else begin
          comb_f.attr[ColorRow[c]] = FRAG_ATTR_BITS'(comb_t[c]);
        end
      end
      beat_o.kind = BeatPrim;
      beat_o.body = $bits(beat_o.body)'(comb_f);
    end else if (!in_prim) begin
      beat_o.kind = BeatState;
      beat_o.body = $bits(beat_o.body)'(draw_state_t'(beat_i.body[$bits(draw_state_t)-1:0]));
    end else begin
      beat_o.kind = BeatPrim;
      beat_o.body = $bits(beat_o.body)'(in_frag.frag);
    end
  end
  assign valid_o = ts_valid || bypass;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) state_q <= DRAW_STATE_RESET;
    else if (bypass && ready_i && !in_prim) begin
      state_q <= draw_state_t'(beat_i.body[$bits(draw_state_t)-1:0]);
    end
  end

  assign busy_o = pipe_busy;

  // A lint sink: the state's fields for other units.
  logic unused_state;
  assign unused_state = ^{state_q.cull_mode, state_q.depth_test, state_q.depth_func,
                          state_q.depth_write, state_q.color_write, state_q.blend, state_q.shade};

  // A draw that textures enables the rows the unit reads (rs_interp delivers them only then).
  always_ff @(posedge clk_i) begin
    assert (!(valid_i && to_pipe)
            || (state_q.attr_en[TEX_ROW_U] && state_q.attr_en[TEX_ROW_V]
                && state_q.attr_en[TEX_ROW_Q]))
      else $error("rs_texture: draw %0d textures without the rows TEX_ROW_U, _V, _Q enabled",
                  state_q.draw_id);
  end

  // Cover points: the sampler's result waiting (the texture stall), each combine.
  c_result_waits: cover property (@(posedge clk_i) disable iff (!rst_ni) ts_valid && !ts_ready);
  c_replace:  cover property (@(posedge clk_i) disable iff (!rst_ni)
      tc_valid && tc_ready && state_q.tex_combine == TexReplace);
  c_modulate: cover property (@(posedge clk_i) disable iff (!rst_ni)
      tc_valid && tc_ready && state_q.tex_combine == TexModulate);

endmodule
