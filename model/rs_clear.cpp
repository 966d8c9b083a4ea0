// Model of rtl/rs_clear.sv: the fast clear, the "written since the clear" flag
// words of every tile the viewport touches zeroed and the clear values kept.
#include "rs_clear.hpp"

namespace rs {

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
