// rs_shading: the fragment shading stage of rs_core, between rs_texture and
// rs_depth.
//
//   textured beat -> rs_shade (renormalize N, L, V; Blinn-Phong or toon) -> frag beat
//
// A draw that shades per pixel (draw_state_t.shade.mode Phong or toon) sends
// each fragment through rs_shade: its normal, light and view rows (the
// attribute table's SHADE_ROW_* rows, groups AttrNormal, AttrLight, AttrView)
// are the vectors, its colour rows (Gouraud-interpolated, or the texture
// unit's) the base colour, kd when the draw takes kd from the base; the
// shaded colour replaces the colour rows R, G, B (alpha stays); the other
// rows ride beside it unchanged as user bits.
//
// Everything else passes by, combinationally: a fragment of a Gouraud draw
// (no arithmetic, no clock of latency, no register loaded) and every state
// token, each only while the pipeline is empty, so beats leave in the order
// they came. A token is latched as it passes: the state of the fragments
// behind it, still while rs_shade works (as its state_i must be).
module rs_shading
  import rs_pkg::*;
(
  input  logic       clk_i,
  input  logic       rst_ni,
  input  logic       valid_i,
  output logic       ready_o,
  input  frag_beat_t beat_i,
  output logic       valid_o,
  input  logic       ready_i,
  output frag_beat_t beat_o,
  output logic       busy_o
);

  if (SHADE_ROW_NX < 0 || SHADE_ROW_NY < 0 || SHADE_ROW_NZ < 0 || SHADE_ROW_LX < 0
      || SHADE_ROW_LY < 0 || SHADE_ROW_LZ < 0 || SHADE_ROW_VX < 0 || SHADE_ROW_VY < 0
      || SHADE_ROW_VZ < 0) begin : g_no_rows
    $fatal(1, "rs_shading: the attribute table needs the rows NX, NY, NZ, LX, LY, LZ, VX, VY, VZ");
  end
  localparam int unsigned VecRow [9] = '{SHADE_ROW_NX, SHADE_ROW_NY, SHADE_ROW_NZ,
                                         SHADE_ROW_LX, SHADE_ROW_LY, SHADE_ROW_LZ,
                                         SHADE_ROW_VX, SHADE_ROW_VY, SHADE_ROW_VZ};
  for (genvar i = 0; i < 9; i++) begin : g_rows
    if (ATTR_OUT_BITS[VecRow[i]] != NORMAL_BITS) begin : g_bad
      $fatal(1, "rs_shading: the direction rows must have NORMAL_BITS (%0d) output bits",
             NORMAL_BITS);
    end
  end
  if (ATTR_OUT_BITS[ATTR_R] != COLOR_BITS || ATTR_OUT_BITS[ATTR_G] != COLOR_BITS
      || ATTR_OUT_BITS[ATTR_B] != COLOR_BITS || ATTR_OUT_BITS[ATTR_A] != COLOR_BITS)
  begin : g_bad_color
    $fatal(1, "rs_shading: the colour rows must have COLOR_BITS output bits");
  end

  typedef logic [NORMAL_BITS-1:0] comp_t;

  draw_state_t state_q;
  frag_t       in_frag;
  draw_state_t in_state;
  logic        in_prim, to_pipe, pipe_busy, bypass;
  assign in_frag  = frag_t'(beat_i.body[$bits(frag_t)-1:0]);
  assign in_state = draw_state_t'(beat_i.body[$bits(draw_state_t)-1:0]);
  assign in_prim  = beat_i.kind == BeatPrim;
  assign to_pipe  = in_prim
                    && (state_q.shade.mode == ShadePhong || state_q.shade.mode == ShadeToon);
  assign bypass   = valid_i && !to_pipe && !pipe_busy;

  shade_vec_t n, l, v;
  rgba8_t     base;
  assign n = '{x: comp_t'(in_frag.attr[SHADE_ROW_NX]), y: comp_t'(in_frag.attr[SHADE_ROW_NY]),
               z: comp_t'(in_frag.attr[SHADE_ROW_NZ])};
  assign l = '{x: comp_t'(in_frag.attr[SHADE_ROW_LX]), y: comp_t'(in_frag.attr[SHADE_ROW_LY]),
               z: comp_t'(in_frag.attr[SHADE_ROW_LZ])};
  assign v = '{x: comp_t'(in_frag.attr[SHADE_ROW_VX]), y: comp_t'(in_frag.attr[SHADE_ROW_VY]),
               z: comp_t'(in_frag.attr[SHADE_ROW_VZ])};
  assign base = '{a: COLOR_BITS'(in_frag.attr[ATTR_A]), b: COLOR_BITS'(in_frag.attr[ATTR_B]),
                  g: COLOR_BITS'(in_frag.attr[ATTR_G]), r: COLOR_BITS'(in_frag.attr[ATTR_R])};

  logic   sh_ready, sh_valid;
  rgba8_t sh_color;
  frag_t  sh_frag;

  // rs_shade's clock runs only while it holds a fragment or is offered one
  // (rs_clock_gate): Gouraud draws leave it still.
  logic sh_clk;
  rs_clock_gate u_shade_cg (
    .clk_i,
    .rst_ni,
    .en_i (valid_i && to_pipe || pipe_busy),
    .clk_o(sh_clk)
  );

  rs_shade #(
    .user_t(frag_t)
  ) u_shade (
    .clk_i  (sh_clk),
    .rst_ni,
    .state_i(state_q.shade),
    .valid_i(valid_i && to_pipe),
    .ready_o(sh_ready),
    .n_i    (n),
    .l_i    (l),
    .v_i    (v),
    .base_i (base),
    .user_i (in_frag),
    .valid_o(sh_valid),
    .ready_i(ready_i),
    .color_o(sh_color),
    .user_o (sh_frag),
    .busy_o (pipe_busy)
  );

  assign ready_o = to_pipe ? sh_ready : (!pipe_busy && ready_i);
  assign valid_o = sh_valid || bypass;

  always_comb begin
    automatic frag_t f = sh_frag;
    f.attr[ATTR_R] = FRAG_ATTR_BITS'(sh_color.r);
    f.attr[ATTR_G] = FRAG_ATTR_BITS'(sh_color.g);
    f.attr[ATTR_B] = FRAG_ATTR_BITS'(sh_color.b);
    f.attr[ATTR_A] = FRAG_ATTR_BITS'(sh_color.a);
    beat_o = '0;
    if (sh_valid) begin
      beat_o.kind = BeatPrim;
      beat_o.body = $bits(beat_o.body)'(f);
    end else begin
      beat_o = beat_i;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni)                            state_q <= DRAW_STATE_RESET;
    else if (bypass && ready_i && !in_prim) state_q <= in_state;
  end

  assign busy_o = pipe_busy;

  // A lint sink: the state's fields for other units.
  /* verilator tracing_off */
  logic unused_state;
  assign unused_state = ^state_q;
  /* verilator tracing_on */

  // A draw that shades per pixel enables the rows the unit reads (rs_interp delivers them
  // only then).
  always_ff @(posedge clk_i) begin
    assert (!(valid_i && to_pipe)
            || (state_q.attr_en[SHADE_ROW_NX] && state_q.attr_en[SHADE_ROW_NY]
                && state_q.attr_en[SHADE_ROW_NZ] && state_q.attr_en[SHADE_ROW_LX]
                && state_q.attr_en[SHADE_ROW_LY] && state_q.attr_en[SHADE_ROW_LZ]
                && state_q.attr_en[SHADE_ROW_VX] && state_q.attr_en[SHADE_ROW_VY]
                && state_q.attr_en[SHADE_ROW_VZ]))
      else $error("rs_shading: draw %0d shades per pixel without the rows NX .. VZ enabled",
                  state_q.draw_id);
  end

  // Cover points: a fragment of each shading mode.
  c_gouraud: cover property (@(posedge clk_i) disable iff (!rst_ni)
      valid_i && ready_o && in_prim && state_q.shade.mode == ShadeGouraud);
  c_phong: cover property (@(posedge clk_i) disable iff (!rst_ni)
      valid_i && ready_o && in_prim && state_q.shade.mode == ShadePhong);
  c_toon: cover property (@(posedge clk_i) disable iff (!rst_ni)
      valid_i && ready_o && in_prim && state_q.shade.mode == ShadeToon);

endmodule
