// Model of rtl/rs_texture.sv: rs_tex_coord, rs_tex_sample and the combine.
#include "rs_texture.hpp"
#include "rs_tex_coord.hpp"
#include "rs_tex_sample.hpp"

namespace rs {

uint32_t rs_tex_modulate(uint32_t t, uint32_t c) {
  const uint32_t x = t * c + (1u << (fmt::COLOR_BITS - 1));
  return (x + (x >> fmt::COLOR_BITS)) >> fmt::COLOR_BITS;
}

fmt::frag_t rs_texture(const fmt::draw_state_t& st, const fmt::interp_frag_t& in, const TexMemory& mem,
                       TexSample* sample) {
  using namespace fmt;
  if (st.tex_combine == tex_combine_e::TexOff) return in.frag;
  tex_req_t req;
  req.sampler = st.sampler;
  req.coord = rs_tex_coord(st.tex, in.tex);
  const TexSample s = rs_tex_sample(mem, req);
  if (sample) *sample = s;
  frag_t f = in.frag;
  for (size_t c = 0; c < COLOR_ROWS.size(); ++c) {
    const uint32_t t = (s.rgba >> (c * COLOR_BITS)) & ((1u << COLOR_BITS) - 1);
    f.attr[COLOR_ROWS[c]] =
        st.tex_combine == tex_combine_e::TexModulate ? rs_tex_modulate(t, uint32_t(in.frag.attr[COLOR_ROWS[c]])) : t;
  }
  return f;
}

}  // namespace rs
