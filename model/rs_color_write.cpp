// Model of rtl/rs_color_write.sv: the colour write of a passing fragment, its
// RGBA8 into the colour buffer, the channels the draw enables.
#include "rs_color_write.hpp"

namespace rs {

// As rs_color_write.sv refuses at elaboration.
static_assert(4 * fmt::COLOR_BITS == 32, "RGBA8 in a 32-bit word");

uint32_t pack_rgba8(const fmt::frag_t& f) {
  using namespace fmt;
  return uint32_t(f.attr[ATTR_R] | (f.attr[ATTR_G] << COLOR_BITS) | (f.attr[ATTR_B] << (2 * COLOR_BITS)) |
                  (f.attr[ATTR_A] << (3 * COLOR_BITS)));
}

void rs_color_write(const fmt::frag_t& f, FrameBuffer& fb, const fmt::draw_state_t& st) {
  if (st.color_write) fb.write_color(FrameBuffer::addr(f.x, f.y), pack_rgba8(f), st.color_write);
}

}  // namespace rs
