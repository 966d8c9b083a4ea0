// Models of rtl/rs_depth.sv, rtl/rs_color_write.sv and rtl/rs_clear.sv.
#include "rs_depth.hpp"
#include "rs_clear.hpp"
#include "rs_color_write.hpp"

namespace rs {

// As rs_depth.sv and rs_color_write.sv refuse at elaboration.
static_assert(fmt::ATTR_GROUP[fmt::ATTR_Z] == fmt::attr_group_e::AttrDepth && fmt::ATTR_OUT_BITS[fmt::ATTR_Z] == fmt::DEPTH_BITS,
              "ATTR_Z is the depth row, DEPTH_BITS out");
static_assert(4 * fmt::COLOR_BITS == 32, "RGBA8 in a 32-bit word");

bool rs_depth_compare(fmt::depth_func_e f, uint32_t z, uint32_t s) {
  using enum fmt::depth_func_e;
  switch (f) {
    case DepthNever: return false;
    case DepthLess: return z < s;
    case DepthEqual: return z == s;
    case DepthLequal: return z <= s;
    case DepthGreater: return z > s;
    case DepthNotequal: return z != s;
    case DepthGequal: return z >= s;
    default: return true;  // DepthAlways
  }
}

bool rs_depth(const fmt::draw_state_t& st, const fmt::frag_t& f, FrameBuffer& fb) {
  const size_t a = FrameBuffer::addr(f.x, f.y);
  const uint32_t z = uint32_t(f.attr[fmt::ATTR_Z]);
  const bool pass = !st.depth_test || rs_depth_compare(st.depth_func, z, fb.depth_at(a));
  if (pass && st.depth_write) fb.write_depth(a, z);
  return pass;
}

uint32_t pack_rgba8(const fmt::frag_t& f) {
  using namespace fmt;
  return uint32_t(f.attr[ATTR_R] | (f.attr[ATTR_G] << COLOR_BITS) | (f.attr[ATTR_B] << (2 * COLOR_BITS)) |
                  (f.attr[ATTR_A] << (3 * COLOR_BITS)));
}

void rs_color_write(const fmt::frag_t& f, FrameBuffer& fb, const fmt::draw_state_t& st) {
  if (st.color_write) fb.write_color(FrameBuffer::addr(f.x, f.y), pack_rgba8(f), st.color_write);
}

uint64_t rs_clear(const fmt::cfg_t& cfg, FrameBuffer& fb) {
  uint64_t words = 0;
  for (uint64_t ty = 0; ty < FrameBuffer::tile_rows(cfg.fb_h); ++ty)
    for (uint64_t tx = 0; tx < FrameBuffer::tile_rows(cfg.fb_w); ++tx) {
      const size_t w = size_t((ty << fmt::CLEAR_TILE_DIM_BITS) | tx);
      for (size_t c = 0; c < FrameBuffer::CH; ++c) fb.color_flags[w * FrameBuffer::CH + c] = 0;
      fb.depth_flags[w] = 0;
      ++words;
    }
  fb.clear_color = uint32_t(cfg.clear_color);
  fb.clear_depth = uint32_t(cfg.clear_depth);
  return words;
}

}  // namespace rs
