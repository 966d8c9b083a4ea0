// rs_blend: the blending ALU's model (rtl/rs_blend.sv, whose header states
// the arithmetic). The same integer steps as the RTL: the factors as UNORM8
// values, x = s f_s + d f_d exact, round(x / 255) by y = x + 128,
// (y + (y >> 8) + (y >> 16)) >> 8, and the clamp to 255.
#include "rs_blend.hpp"

namespace rs {

uint32_t rs_blend_factor(fmt::blend_factor_e f, uint32_t a_s, uint32_t a_d) {
  using fmt::blend_factor_e;
  const uint32_t one = fmt::BLEND_ONE;
  switch (f) {
    case blend_factor_e::BlendOne: return one;
    case blend_factor_e::BlendSrcAlpha: return a_s;
    case blend_factor_e::BlendOneMinusSrcAlpha: return one - a_s;
    case blend_factor_e::BlendDstAlpha: return a_d;
    case blend_factor_e::BlendOneMinusDstAlpha: return one - a_d;
    case blend_factor_e::BlendZero:
    default: return 0;  // the codes not yet defined, as the RTL's default
  }
}

uint32_t rs_blend_round(uint32_t x) {
  const uint32_t y = x + fmt::BLEND_ROUND;
  const uint32_t q = (y + (y >> fmt::COLOR_BITS) + (y >> (2 * fmt::COLOR_BITS))) >> fmt::COLOR_BITS;
  return q > uint32_t(fmt::BLEND_ONE) ? uint32_t(fmt::BLEND_ONE) : q;
}

uint32_t rs_blend_channel(uint32_t s, uint32_t fs, uint32_t d, uint32_t fd) { return rs_blend_round(s * fs + d * fd); }

uint32_t rs_blend(const fmt::blend_state_t& st, uint32_t src_rgba, uint32_t dst_rgba) {
  if (!st.en) return src_rgba;
  constexpr uint32_t mask = (1u << fmt::COLOR_BITS) - 1;
  const uint32_t a_s = (src_rgba >> (3 * fmt::COLOR_BITS)) & mask;
  const uint32_t a_d = (dst_rgba >> (3 * fmt::COLOR_BITS)) & mask;
  const uint32_t fs_rgb = rs_blend_factor(st.src_rgb, a_s, a_d), fd_rgb = rs_blend_factor(st.dst_rgb, a_s, a_d);
  const uint32_t fs_a = rs_blend_factor(st.src_a, a_s, a_d), fd_a = rs_blend_factor(st.dst_a, a_s, a_d);
  uint32_t out = 0;
  for (int c = 0; c < 4; ++c) {
    const int sh = c * fmt::COLOR_BITS;
    const uint32_t s = (src_rgba >> sh) & mask, d = (dst_rgba >> sh) & mask;
    out |= rs_blend_channel(s, c == 3 ? fs_a : fs_rgb, d, c == 3 ? fd_a : fd_rgb) << sh;
  }
  return out;
}

}  // namespace rs
