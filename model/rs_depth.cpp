// Models of rtl/rs_depth.sv, rtl/rs_color_write.sv and rtl/rs_clear.sv.
#include "rs_model.hpp"

namespace rs {

bool rs_depth(const fmt::cfg_t& cfg, const fmt::frag_t& f, FrameBuffer& fb) {
  const size_t a = FrameBuffer::addr(f.x, f.y);
  const bool pass = !cfg.depth_test || f.z < fb.depth_at(a);
  if (pass && cfg.depth_write) fb.write_depth(a, uint32_t(f.z));
  return pass;
}

uint32_t pack_rgba8(const fmt::frag_t& f) {
  return uint32_t(f.rgba[0] | (f.rgba[1] << 8) | (f.rgba[2] << 16) | (f.rgba[3] << 24));
}

void rs_color_write(const fmt::frag_t& f, FrameBuffer& fb) { fb.write_color(FrameBuffer::addr(f.x, f.y), pack_rgba8(f)); }

uint64_t rs_clear(const fmt::cfg_t& cfg, FrameBuffer& fb) {
  uint64_t words = 0;
  for (uint64_t ty = 0; ty < FrameBuffer::tile_rows(cfg.fb_h); ++ty)
    for (uint64_t tx = 0; tx < FrameBuffer::tile_rows(cfg.fb_w); ++tx) {
      const size_t w = size_t((ty << fmt::CLEAR_TILE_DIM_BITS) | tx);
      fb.color_flags[w] = 0;
      fb.depth_flags[w] = 0;
      ++words;
    }
  fb.clear_color = uint32_t(cfg.clear_color);
  fb.clear_depth = uint32_t(cfg.clear_depth);
  return words;
}

}  // namespace rs
