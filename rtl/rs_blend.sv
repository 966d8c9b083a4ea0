// rs_blend: the blending ALU. A source colour (the fragment's) and a
// destination colour (the frame buffer's) in, their blend out:
//   c = s f_src + d f_dst   per channel, R, G, B with state_i.src_rgb /
//                           dst_rgb, A with src_a / dst_a.
//
// Formats. src_i, dst_i, color_o: rgba8_t (UNORM8 channels, R in bits 7:0).
//   A factor is a UNORM8 value f in 0 .. BLEND_ONE (255) standing for f / 255:
//   BlendZero 0, BlendOne 255, BlendSrcAlpha a_s, BlendOneMinusSrcAlpha
//   255 - a_s, BlendDstAlpha a_d, BlendOneMinusDstAlpha 255 - a_d (a_s, a_d:
//   the alpha of src_i, dst_i). Additive blending is BlendOne, BlendOne.
// Arithmetic, exact. x = s f_s + d f_d (BLEND_SUM_BITS = 17 bits, at most
//   2 * 255^2); the channel is x / 255 correctly rounded to nearest, clamped
//   to 255 (additive blending goes up to 510). No ties: x / 255 = k + 1/2
//   would need 2x = 255 (2k + 1), odd. The rounding by integer ops:
//     y = x + 128,  q = (y + (y >> 8) + (y >> 16)) >> 8  = round(x / 255)
//   for every x in [0, 2 * 255^2] (tests/precision/blend_test.cpp checks
//   each), q exact before the clamp. The shorter (y + (y >> 8)) >> 8, exact
//   for one product t c <= 255^2 as rs_texture's modulate has it, is one low
//   for 253 sums from x = 65663 up, all with q >= 258, where the clamp would
//   hide it; the unit does not lean on that: y >> 16 is a single bit (a carry
//   in of the adder).
// state_i.en = 0: the source passes unchanged (f_s = ONE, f_d = ZERO: q = s
//   exactly) and dst_i is not read.
// state_i is static while busy_o is high (the draw's state, latched by whoever
// integrates the unit). user_i travels beside each beat unchanged.
//
// Pipeline: two stages, each taking a beat when empty or when its own moves
// on (a stall at the output propagates back stage by stage; ready_o depends
// combinationally on ready_i):
//   A, products: the factors and x of every channel, computed as the beat is
//     taken (in the enable branch of the registers they load).
//   B, rounding and output: q of every channel and its clamp, computed as A
//     hands its beat on; color_o is B's register.
// One blend a clock sustained. Latency 2 clocks.
// Cost: 8 multipliers of COLOR_BITS x COLOR_BITS (one per channel and factor),
//   4 adders of x, 4 roundings (y = x + 128, then y + (y >> 8) with y >> 16
//   as the carry in) and clamps; flops: 4 x BLEND_SUM_BITS (68) in A, 32 in
//   B, 2 valid bits and 2 x user_t.
module rs_blend
  import rs_pkg::*;
#(
  parameter type user_t = logic  // carried beside each beat, unchanged
) (
  input  logic         clk_i,
  input  logic         rst_ni,

  input  blend_state_t state_i,  // static while busy_o

  input  logic         valid_i,  // holds with src_i, dst_i, user_i until taken
  output logic         ready_o,  // taken when valid_i && ready_o
  input  rgba8_t       src_i,    // the source colour (the fragment's)
  input  rgba8_t       dst_i,    // the destination colour (read only when state_i.en)
  input  user_t        user_i,

  output logic         valid_o,  // the blended colour offered; holds until taken
  input  logic         ready_i,
  output rgba8_t       color_o,
  output user_t        user_o,

  output logic         busy_o    // a beat in the pipeline
);

  if (BLEND_ONE != (1 << COLOR_BITS) - 1 || BLEND_PROD_BITS != 2 * COLOR_BITS
      || BLEND_SUM_BITS != BLEND_PROD_BITS + 1 || BLEND_OUT_BITS != COLOR_BITS + 1)
  begin : g_bad_widths
    $fatal(1, "rs_blend: BLEND_ONE %0d, BLEND_PROD_BITS %0d, BLEND_SUM_BITS %0d ",
           BLEND_ONE, BLEND_PROD_BITS, BLEND_SUM_BITS,
           "or BLEND_OUT_BITS %0d do not fit COLOR_BITS %0d", BLEND_OUT_BITS, COLOR_BITS);
  end

  typedef logic [COLOR_BITS-1:0]     chan_t;
  typedef logic [BLEND_SUM_BITS-1:0] sum_t;   // x = s f_s + d f_d < 2^BLEND_SUM_BITS
  typedef logic [BLEND_SUM_BITS:0]   wide_t;  // y = x + BLEND_ROUND and the rounding's sum t
  typedef logic [BLEND_OUT_BITS-1:0] out_t;   // q <= 2 BLEND_ONE

  // The factor f of a channel: a UNORM in 0 .. BLEND_ONE.
  function automatic chan_t factor(blend_factor_e f, chan_t a_s, chan_t a_d);
    case (f)
      BlendOne:              return chan_t'(BLEND_ONE);
      BlendSrcAlpha:         return a_s;
      BlendOneMinusSrcAlpha: return chan_t'(BLEND_ONE) - a_s;
      BlendDstAlpha:         return a_d;
      BlendOneMinusDstAlpha: return chan_t'(BLEND_ONE) - a_d;
      default:               return '0;  // BlendZero and the codes not yet defined
    endcase
  endfunction

  // ---------------------------------------------------------------------------
  // Handshake: A loads when empty or when B takes its beat, B when empty or
  // when its beat is taken.
  logic  a_valid_q, b_valid_q, adv_a, adv_b, take;
  sum_t  a_x_q [4];  // x = s f_s + d f_d of channel c (0 = R .. 3 = A)
  user_t a_user_q, b_user_q;
  chan_t b_c_q [4];

  assign adv_b   = !b_valid_q || ready_i;
  assign adv_a   = !a_valid_q || adv_b;
  assign ready_o = adv_a;
  assign take    = valid_i && adv_a;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      a_valid_q <= 1'b0;
      b_valid_q <= 1'b0;
    end else begin
      if (adv_a) a_valid_q <= valid_i;
      if (adv_b) b_valid_q <= a_valid_q;
    end
  end

  // ---------------------------------------------------------------------------
  // A: the factors and products.
  always_ff @(posedge clk_i) begin
    if (take) begin
      automatic chan_t s [4] = '{src_i.r, src_i.g, src_i.b, src_i.a};
      automatic chan_t d [4] = '{dst_i.r, dst_i.g, dst_i.b, dst_i.a};
      for (int unsigned c = 0; c < 4; c++) begin
        automatic chan_t fs = chan_t'(BLEND_ONE), fd = '0;
        if (state_i.en) begin
          fs = factor(c == 3 ? state_i.src_a : state_i.src_rgb, src_i.a, dst_i.a);
          fd = factor(c == 3 ? state_i.dst_a : state_i.dst_rgb, src_i.a, dst_i.a);
        end
        // Each product < 2^BLEND_PROD_BITS, their sum < 2^BLEND_SUM_BITS.
        a_x_q[c] <= sum_t'(s[c]) * sum_t'(fs) + sum_t'(d[c]) * sum_t'(fd);
      end
      a_user_q <= user_i;
    end
  end

  // ---------------------------------------------------------------------------
  // B: the rounding and the clamp.
  always_ff @(posedge clk_i) begin
    if (a_valid_q && adv_b) begin
      for (int unsigned c = 0; c < 4; c++) begin
        // y + (y >> 8) + (y >> 16) < 2^BLEND_SUM_BITS + 2^(BLEND_SUM_BITS-8) + 2: one bit more.
        automatic wide_t y = wide_t'(a_x_q[c]) + wide_t'(BLEND_ROUND);
        automatic wide_t t = y + (y >> COLOR_BITS) + (y >> (2 * COLOR_BITS));
        automatic out_t q = out_t'(t >> COLOR_BITS);
        b_c_q[c] <= q > out_t'(BLEND_ONE) ? chan_t'(BLEND_ONE) : chan_t'(q);
      end
      b_user_q <= a_user_q;
    end
  end

  assign valid_o = b_valid_q;
  assign color_o = '{a: b_c_q[3], b: b_c_q[2], g: b_c_q[1], r: b_c_q[0]};
  assign user_o  = b_user_q;
  assign busy_o  = a_valid_q || b_valid_q;

  // Cover points: each factor in each of the four places, on a beat that blends.
  c_src_rgb_zero: cover property (@(posedge clk_i) disable iff (!rst_ni)
      take && state_i.en && state_i.src_rgb == BlendZero);
  c_src_rgb_one: cover property (@(posedge clk_i) disable iff (!rst_ni)
      take && state_i.en && state_i.src_rgb == BlendOne);
  c_src_rgb_src_alpha: cover property (@(posedge clk_i) disable iff (!rst_ni)
      take && state_i.en && state_i.src_rgb == BlendSrcAlpha);
  c_src_rgb_one_minus_src_alpha: cover property (@(posedge clk_i) disable iff (!rst_ni)
      take && state_i.en && state_i.src_rgb == BlendOneMinusSrcAlpha);
  c_src_rgb_dst_alpha: cover property (@(posedge clk_i) disable iff (!rst_ni)
      take && state_i.en && state_i.src_rgb == BlendDstAlpha);
  c_src_rgb_one_minus_dst_alpha: cover property (@(posedge clk_i) disable iff (!rst_ni)
      take && state_i.en && state_i.src_rgb == BlendOneMinusDstAlpha);
  c_dst_rgb_zero: cover property (@(posedge clk_i) disable iff (!rst_ni)
      take && state_i.en && state_i.dst_rgb == BlendZero);
  c_dst_rgb_one: cover property (@(posedge clk_i) disable iff (!rst_ni)
      take && state_i.en && state_i.dst_rgb == BlendOne);
  c_dst_rgb_src_alpha: cover property (@(posedge clk_i) disable iff (!rst_ni)
      take && state_i.en && state_i.dst_rgb == BlendSrcAlpha);
  c_dst_rgb_one_minus_src_alpha: cover property (@(posedge clk_i) disable iff (!rst_ni)
      take && state_i.en && state_i.dst_rgb == BlendOneMinusSrcAlpha);
  c_dst_rgb_dst_alpha: cover property (@(posedge clk_i) disable iff (!rst_ni)
      take && state_i.en && state_i.dst_rgb == BlendDstAlpha);
  c_dst_rgb_one_minus_dst_alpha: cover property (@(posedge clk_i) disable iff (!rst_ni)
      take && state_i.en && state_i.dst_rgb == BlendOneMinusDstAlpha);
  c_src_a_zero: cover property (@(posedge clk_i) disable iff (!rst_ni)
      take && state_i.en && state_i.src_a == BlendZero);
  c_src_a_one: cover property (@(posedge clk_i) disable iff (!rst_ni)
      take && state_i.en && state_i.src_a == BlendOne);
  c_src_a_src_alpha: cover property (@(posedge clk_i) disable iff (!rst_ni)
      take && state_i.en && state_i.src_a == BlendSrcAlpha);
  c_src_a_one_minus_src_alpha: cover property (@(posedge clk_i) disable iff (!rst_ni)
      take && state_i.en && state_i.src_a == BlendOneMinusSrcAlpha);
  c_src_a_dst_alpha: cover property (@(posedge clk_i) disable iff (!rst_ni)
      take && state_i.en && state_i.src_a == BlendDstAlpha);
  c_src_a_one_minus_dst_alpha: cover property (@(posedge clk_i) disable iff (!rst_ni)
      take && state_i.en && state_i.src_a == BlendOneMinusDstAlpha);
  c_dst_a_zero: cover property (@(posedge clk_i) disable iff (!rst_ni)
      take && state_i.en && state_i.dst_a == BlendZero);
  c_dst_a_one: cover property (@(posedge clk_i) disable iff (!rst_ni)
      take && state_i.en && state_i.dst_a == BlendOne);
  c_dst_a_src_alpha: cover property (@(posedge clk_i) disable iff (!rst_ni)
      take && state_i.en && state_i.dst_a == BlendSrcAlpha);
  c_dst_a_one_minus_src_alpha: cover property (@(posedge clk_i) disable iff (!rst_ni)
      take && state_i.en && state_i.dst_a == BlendOneMinusSrcAlpha);
  c_dst_a_dst_alpha: cover property (@(posedge clk_i) disable iff (!rst_ni)
      take && state_i.en && state_i.dst_a == BlendDstAlpha);
  c_dst_a_one_minus_dst_alpha: cover property (@(posedge clk_i) disable iff (!rst_ni)
      take && state_i.en && state_i.dst_a == BlendOneMinusDstAlpha);

endmodule
