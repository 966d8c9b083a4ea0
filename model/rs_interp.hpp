// The model of rtl/rs_interp.sv: the span interpolator and its rounding to UNORM.
#pragma once

#include <cstdint>
#include <vector>

#include "rs_common.hpp"

namespace rs {

// rs_interp: the fragments of a span, left to right; appends to out. The
// rows the draw st disables are 0 and are not evaluated. A draw that
// textures gives each fragment rs_texture's planes (interp_frag_t.tex:
// rs_tex_frag_value() of rows TEX_ROW_U, _V, _Q, the span's grad and tex_b
// of them); otherwise tex is 0.
void rs_interp(const fmt::span_t& span, std::vector<fmt::interp_frag_t>& out,
               const fmt::draw_state_t& st = draw_state_reset());
// The fragments alone (interp_frag_t.frag).
void rs_interp(const fmt::span_t& span, std::vector<fmt::frag_t>& out,
               const fmt::draw_state_t& st = draw_state_reset());
// The interpolator's output rounding: round to nearest, clamp to [0, 2^bits - 1].
uint32_t rs_interp_to_unorm(int64_t v, int bits);
// Whether rs_interp_to_unorm(v, bits) clamps: the rounded value lies outside [0, 2^bits - 1].
bool rs_interp_saturates(int64_t v, int bits);

}  // namespace rs
