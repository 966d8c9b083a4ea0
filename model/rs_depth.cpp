// Models of rtl/rs_depth.sv, rtl/rs_color_write.sv and rtl/rs_clear.sv.
#include "rs_model.hpp"

namespace rs {

bool rs_depth(const fmt::cfg_t& cfg, const fmt::frag_t& f, FrameBuffer& fb) {
  uint32_t& stored = fb.depth[FrameBuffer::addr(f.x, f.y)];
  const bool pass = !cfg.depth_test || f.z < stored;
  if (pass && cfg.depth_write) stored = uint32_t(f.z);
  return pass;
}

uint32_t pack_rgba8(const fmt::frag_t& f) {
  return uint32_t(f.rgba[0] | (f.rgba[1] << 8) | (f.rgba[2] << 16) | (f.rgba[3] << 24));
}

void rs_color_write(const fmt::frag_t& f, FrameBuffer& fb) { fb.color[FrameBuffer::addr(f.x, f.y)] = pack_rgba8(f); }

void rs_clear(const fmt::cfg_t& cfg, FrameBuffer& fb) {
  for (uint64_t y = 0; y < cfg.fb_h; ++y)
    for (uint64_t x = 0; x < cfg.fb_w; ++x) {
      fb.color[FrameBuffer::addr(x, y)] = uint32_t(cfg.clear_color);
      fb.depth[FrameBuffer::addr(x, y)] = uint32_t(cfg.clear_depth);
    }
}

}  // namespace rs
