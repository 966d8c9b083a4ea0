// rs_draw_pkg: the draw state a unit holds after reset, from rs_pkg's DRAW_RESET_* constants.
package rs_draw_pkg;
  import rs_pkg::*;

  function automatic draw_state_t draw_state_reset();
    draw_state_t s;
    s.draw_id     = '0;
    s.cull_mode   = cull_mode_e'(DRAW_RESET_CULL_MODE);
    s.depth_test  = 1'(DRAW_RESET_DEPTH_TEST);
    s.depth_func  = depth_func_e'(DRAW_RESET_DEPTH_FUNC);
    s.depth_write = 1'(DRAW_RESET_DEPTH_WRITE);
    s.color_write = COLOR_CHANNELS'(DRAW_RESET_COLOR_WRITE);
    s.attr_en     = NUM_ATTRS'(DRAW_RESET_ATTR_EN);
    s.tex_combine = tex_combine_e'(DRAW_RESET_TEX_COMBINE);
    s.tex         = '0;
    s.sampler     = '0;
    s.blend       = '0;
    s.blend.en    = 1'(DRAW_RESET_BLEND_EN);
    s.shade       = '0;
    s.shade.mode  = shade_mode_e'(DRAW_RESET_SHADE_MODE);
    return s;
  endfunction

  // verilator lint_off UNUSEDPARAM
  // Not every top has a unit that reads it.
  localparam draw_state_t DRAW_STATE_RESET = draw_state_reset();
  // verilator lint_on UNUSEDPARAM
endpackage
