// rs_tex_filter: rs_tex_sample's filter and output stage (C). The four words
// read out of the banks routed to the footprint's positions, each channel's
// exact bilinear sum S, the blend of two levels and the one rounding
// (rs_tex_sample's header: T = (256 - f) S_k + f S_k+1, or 256 S; the channel
// (T + 2^23) >> 24). The first level of two goes into the accumulator and
// offers nothing; a single level, or the second of two, loads the output.
// A level is taken when valid_i && ready_o; the arithmetic sits in the enable
// branch of the registers it loads.
module rs_tex_filter
  import rs_pkg::*;
#(
  parameter type user_t = logic  // carried beside each request, unchanged
) (
  input  logic                          clk_i,
  input  logic                          rst_ni,

  input  logic                          valid_i,    // a level's texels offered
  output logic                          ready_o,
  input  logic [TEX_BANKS-1:0][TEX_TEXEL_BITS-1:0] bank_i,  // each bank's word
  input  logic [3:0][TEX_BANK_SEL_BITS-1:0] sel_i,  // the bank of footprint position q
  input  logic [TEX_SUBTEXEL_BITS-1:0]  wx_i,       // weight a of x_1
  input  logic [TEX_SUBTEXEL_BITS-1:0]  wy_i,       // weight b of y_1
  input  logic [LOD_FRAC_BITS-1:0]      f_i,        // the second level's weight f
  input  logic                          first_i,    // the first level of two: into the accumulator
  input  logic                          second_i,   // the second level of two: with the accumulator
  input  user_t                         user_i,

  output logic                          valid_o,    // the filtered texel offered; holds until taken
  input  logic                          ready_i,
  output rgba8_t                        texel_o,
  output user_t                         user_o
);

  localparam int unsigned MipW = LOD_FRAC_BITS;

  if (TEX_SHIFT != 2 * TEX_SUBTEXEL_BITS + LOD_FRAC_BITS
      || TEX_BLEND_BITS < COLOR_BITS + TEX_SHIFT) begin : g_bad_blend
    $fatal(1, "rs_tex_filter: TEX_SHIFT %0d or TEX_BLEND_BITS %0d do not hold the blend", TEX_SHIFT,
           TEX_BLEND_BITS);
  end

  typedef logic [TEX_TEXEL_BITS-1:0] texel_t;
  typedef logic [TEX_BLEND_BITS-1:0] blend_t;  // S, T and every product of the filter

  logic   c_valid_q, take;
  blend_t acc_q [4];  // (256 - f) S of the first level, per channel
  rgba8_t c_texel_q;
  user_t  c_user_q;

  assign ready_o = !c_valid_q || ready_i;
  assign take    = valid_i && ready_o;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni)      c_valid_q <= 1'b0;
    else if (take)    c_valid_q <= !first_i;
    else if (ready_i) c_valid_q <= 1'b0;
  end

  always_ff @(posedge clk_i) begin
    if (take) begin
      automatic texel_t t [4];
      automatic logic [TEX_TEXEL_BITS-1:0] out = '0;
      for (int unsigned q = 0; q < 4; q++) t[q] = bank_i[sel_i[q]];
      for (int unsigned c = 0; c < 4; c++) begin
        // Every term in blend_t, operands zero-extended:
        // S < 2^TEX_BILIN_BITS, T < 2^TEX_BLEND_BITS.
        automatic blend_t wx1 = blend_t'(wx_i);
        automatic blend_t wy1 = blend_t'(wy_i);
        automatic blend_t wx0 = blend_t'(TEX_WEIGHT_ONE) - wx1;
        automatic blend_t wy0 = blend_t'(TEX_WEIGHT_ONE) - wy1;
        automatic blend_t h0  = blend_t'(t[0][c*COLOR_BITS +: COLOR_BITS]) * wx0
                              + blend_t'(t[1][c*COLOR_BITS +: COLOR_BITS]) * wx1;
        automatic blend_t h1  = blend_t'(t[2][c*COLOR_BITS +: COLOR_BITS]) * wx0
                              + blend_t'(t[3][c*COLOR_BITS +: COLOR_BITS]) * wx1;
        automatic blend_t s   = h0 * wy0 + h1 * wy1;
        automatic blend_t fw  = blend_t'(f_i);
        if (first_i) begin
          acc_q[c] <= s * (blend_t'(TEX_MIP_ONE) - fw);
        end else begin
          automatic blend_t tsum = second_i ? acc_q[c] + s * fw : s << MipW;
          tsum = tsum + blend_t'(1 << (TEX_SHIFT - 1));
          out[c*COLOR_BITS +: COLOR_BITS] = tsum[TEX_SHIFT +: COLOR_BITS];
        end
      end
      if (!first_i) begin
        c_texel_q <= rgba8_t'(out);
        c_user_q  <= user_i;
      end
    end
  end

  assign valid_o = c_valid_q;
  assign texel_o = c_texel_q;
  assign user_o  = c_user_q;

endmodule
