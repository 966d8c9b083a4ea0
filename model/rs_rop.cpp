// rs_rop: the model of rtl/rs_rop.sv, the read-modify-write of the colour
// buffer between rs_depth and rs_color_write: a fragment of a draw that blends
// has its colour rows blended (rs_blend) with its pixel's colour as the frame
// buffer reads (the clear colour's channels where not written since the
// clear); any other fragment passes by, with no destination read.
#include "rs_rop.hpp"

#include "rs_blend.hpp"
#include "rs_color_write.hpp"

namespace rs {

fmt::frag_t rs_rop(const fmt::draw_state_t& st, const fmt::frag_t& f, const FrameBuffer& fb) {
  if (!st.blend.en) return f;  // passes by: no destination read
  const uint32_t c = rs_blend(st.blend, pack_rgba8(f), fb.color_at(FrameBuffer::addr(f.x, f.y)));
  fmt::frag_t out = f;
  constexpr uint32_t mask = (1u << fmt::COLOR_BITS) - 1;
  const size_t rows[4] = {fmt::ATTR_R, fmt::ATTR_G, fmt::ATTR_B, fmt::ATTR_A};
  for (size_t k = 0; k < 4; ++k) out.attr[rows[k]] = (c >> (k * fmt::COLOR_BITS)) & mask;
  return out;
}

}  // namespace rs
