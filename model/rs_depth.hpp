// The model of rtl/rs_depth.sv: the depth test and the depth write.
#pragma once

#include <cstdint>

#include "frame_buffer.hpp"
#include "rs_common.hpp"

namespace rs {

// rs_depth: the draw's depth test (none: every fragment passes, no read);
// true when the fragment passes (its depth is then written if the draw writes depth).
bool rs_depth(const fmt::draw_state_t& st, const fmt::frag_t& frag, FrameBuffer& fb);
// The comparison of depth function f: fragment depth z against stored depth s.
bool rs_depth_compare(fmt::depth_func_e f, uint32_t z, uint32_t s);

}  // namespace rs
