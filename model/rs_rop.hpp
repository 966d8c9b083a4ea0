// The model of rtl/rs_rop.sv: the read-modify-write of a blending draw's
// fragment with its pixel's colour, through rs_blend.
#pragma once

#include "frame_buffer.hpp"
#include "rs_common.hpp"

namespace rs {

// rs_rop (rtl/rs_rop.sv): a fragment of a draw that blends, its colour rows
// blended with its pixel's colour in fb (the clear colour's channels where not
// written since the clear); any other fragment unchanged.
fmt::frag_t rs_rop(const fmt::draw_state_t& st, const fmt::frag_t& f, const FrameBuffer& fb);

}  // namespace rs
