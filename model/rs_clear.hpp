// The model of rtl/rs_clear.sv: the fast clear of the frame buffer's flag
// memories.
#pragma once

#include <cstdint>

#include "frame_buffer.hpp"
#include "rs_common.hpp"

namespace rs {

// rs_clear: the fast clear. Zeroes both flag words of every tile the viewport
// touches and keeps cfg's clear values; the memories are not written.
// Returns the words written: the clocks the RTL spends, ceil(W / DIM) x ceil(H / DIM).
uint64_t rs_clear(const fmt::cfg_t& cfg, FrameBuffer& fb);

}  // namespace rs
