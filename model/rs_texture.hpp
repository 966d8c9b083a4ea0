// The model of rtl/rs_texture.sv: rs_tex_coord, rs_tex_sample and the combine
// of the texel with the fragment's colour.
#pragma once

#include <cstdint>

#include "rs_common.hpp"
#include "rs_tex_sample.hpp"
#include "tex_memory.hpp"

namespace rs {

// rs_texture (rtl/rs_texture.sv): a draw that textures (tex_combine != TexOff)
// gets u, v and lambda from rs_tex_coord with its tex state, the texel from
// rs_tex_sample with its sampler, and its colour rows from the combine
// (TexReplace: the texel; TexModulate: rs_tex_modulate() per channel); the
// other rows pass unchanged. A draw that does not: the fragment as it came
// (sample untouched).
fmt::frag_t rs_texture(const fmt::draw_state_t& st, const fmt::interp_frag_t& in, const TexMemory& mem,
                       TexSample* sample = nullptr);
// round(t c / 255) of two UNORM8 channels, exactly: x = t c + 128, (x + (x >> 8)) >> 8.
uint32_t rs_tex_modulate(uint32_t t, uint32_t c);

}  // namespace rs
