// Model of rtl/rs_interp.sv: the span interpolator (an X counter and one
// adder per attribute) and its rounding to UNORM.
#include "rs_interp.hpp"
#include "rs_tex_coord.hpp"

#include <algorithm>

namespace rs {

namespace {
// Round to nearest (half up) in output LSBs, before the clamp.
i128 round_to_lsb(int64_t v) { return (i128(v) + (i128(1) << (fmt::ATTR_FRAC_BITS - 1))) >> fmt::ATTR_FRAC_BITS; }
i128 unorm_max(int bits) { return (i128(1) << bits) - 1; }
}  // namespace

uint32_t rs_interp_to_unorm(int64_t v, int bits) {
  return uint32_t(std::clamp<i128>(round_to_lsb(v), 0, unorm_max(bits)));
}

bool rs_interp_saturates(int64_t v, int bits) {
  const i128 r = round_to_lsb(v);
  return r < 0 || r > unorm_max(bits);
}

void rs_interp(const fmt::span_t& span, std::vector<fmt::interp_frag_t>& out, const fmt::draw_state_t& st) {
  using namespace fmt;
  std::array<int64_t, NUM_ATTRS> val = span.start;
  // The rows the draw uses: the others are 0 and never evaluated.
  std::array<size_t, NUM_ATTRS> rows{};
  size_t n = 0;
  for (size_t k = 0; k < size_t(NUM_ATTRS); ++k)
    if (attr_enabled(st, k)) rows[n++] = k;
  const bool tex = st.tex_combine != tex_combine_e::TexOff;
  for (uint64_t x = span.x0;; ++x) {
    interp_frag_t o;
    frag_t& f = o.frag;
    f.tri_id = span.tri_id;
    f.x = x;
    f.y = span.y;
    f.attr = {};
    for (size_t i = 0; i < n; ++i) f.attr[rows[i]] = rs_interp_to_unorm(val[rows[i]], int(ATTR_OUT_BITS[rows[i]]));
    if (tex) {  // rs_texture's planes (otherwise 0, and 0 for a row the draw disables)
      tex_frag_t& t = o.tex;
      if (attr_enabled(st, TEX_ROW_U)) {
        t.u = rs_tex_frag_value(val[TEX_ROW_U]);
        t.u_dx = span.grad[TEX_ROW_U];
        t.u_dy = span.tex_b[0];
      }
      if (attr_enabled(st, TEX_ROW_V)) {
        t.v = rs_tex_frag_value(val[TEX_ROW_V]);
        t.v_dx = span.grad[TEX_ROW_V];
        t.v_dy = span.tex_b[1];
      }
      if (attr_enabled(st, TEX_ROW_Q)) {
        t.q = rs_tex_frag_value(val[TEX_ROW_Q]);
        t.q_dx = span.grad[TEX_ROW_Q];
        t.q_dy = span.tex_b[2];
      }
    }
    out.push_back(o);
    if (x == span.x1) break;
    for (size_t i = 0; i < n; ++i)
      val[rows[i]] = sign_extend(uint64_t(val[rows[i]]) + uint64_t(span.grad[rows[i]]), ATTR_BITS);
  }
}

void rs_interp(const fmt::span_t& span, std::vector<fmt::frag_t>& out, const fmt::draw_state_t& st) {
  std::vector<fmt::interp_frag_t> f;
  rs_interp(span, f, st);
  for (const auto& o : f) out.push_back(o.frag);
}

}  // namespace rs
