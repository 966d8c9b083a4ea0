// The model of rtl/rs_color_write.sv: the colour write, the channels a draw
// enables.
#pragma once

#include <cstdint>

#include "frame_buffer.hpp"
#include "rs_common.hpp"

namespace rs {

// rs_color_write: writes the fragment's colour, the channels the draw enables.
void rs_color_write(const fmt::frag_t& frag, FrameBuffer& fb, const fmt::draw_state_t& st = draw_state_reset());
uint32_t pack_rgba8(const fmt::frag_t& frag);

}  // namespace rs
