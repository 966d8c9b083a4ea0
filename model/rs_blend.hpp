// rs_blend: the blending ALU (rtl/rs_blend.sv, whose header states the
// arithmetic): c = s f_src + d f_dst per channel, R, G, B with st.src_rgb /
// dst_rgb, A with src_a / dst_a, each factor a UNORM8 f standing for f / 255.
#pragma once

#include <cstdint>

#include "rs_common.hpp"

namespace rs {

// rs_blend_factor: f of a factor (a_s, a_d: the source's and destination's alpha).
uint32_t rs_blend_factor(fmt::blend_factor_e f, uint32_t a_s, uint32_t a_d);
// x / 255 correctly rounded to nearest (no ties: 255 is odd), clamped to 255,
// for x in [0, 2 * 255^2]: y = x + 128, (y + (y >> 8) + (y >> 16)) >> 8.
uint32_t rs_blend_round(uint32_t x);
// One channel: rs_blend_round(s fs + d fd) of UNORM8 s, d and factors fs, fd.
uint32_t rs_blend_channel(uint32_t s, uint32_t fs, uint32_t d, uint32_t fd);
// The blend of two RGBA8 colours (R in bits 7:0); st.en = 0: the source unchanged.
uint32_t rs_blend(const fmt::blend_state_t& st, uint32_t src_rgba, uint32_t dst_rgba);
// A blend state from its factors' codes (blend_factor_e values; codes beyond them act as BlendZero).
inline fmt::blend_state_t blend_state(bool en, int src_rgb, int dst_rgb, int src_a, int dst_a) {
  fmt::blend_state_t st;
  st.en = en;
  st.src_rgb = fmt::blend_factor_e(src_rgb);
  st.dst_rgb = fmt::blend_factor_e(dst_rgb);
  st.src_a = fmt::blend_factor_e(src_a);
  st.dst_a = fmt::blend_factor_e(dst_a);
  return st;
}

}  // namespace rs
