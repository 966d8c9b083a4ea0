// Model of rtl/rs_span.sv: span generation by exact integer edge walkers.
#include "rs_span.hpp"

#include <algorithm>

namespace rs {

uint64_t rs_span(const fmt::setup_tri_t& in, std::vector<fmt::span_t>& out, const fmt::draw_state_t& st) {
  using namespace fmt;
  setup_tri_t t = in;  // walkers and planes advance row by row, as the RTL's registers
  uint64_t rows = 0;
  for (uint64_t y = t.y0;; ++y) {
    ++rows;
    int64_t lo = int64_t(t.x0), hi = int64_t(t.x1);
    bool row_ok = true;
    for (const edge_t& e : t.edges) {
      if (e.kind == edge_kind_e::EdgeLo) lo = std::max(lo, -e.q);
      else if (e.kind == edge_kind_e::EdgeHi) hi = std::min(hi, e.q);
      else if (e.q < 0) row_ok = false;
    }
    if (row_ok && lo <= hi) {
      span_t s;
      s.tri_id = t.tri_id;
      s.y = y;
      s.x0 = uint64_t(lo);
      s.x1 = uint64_t(hi);
      for (size_t k = 0; k < size_t(NUM_ATTRS); ++k) {
        s.start[k] = 0;  // a disabled row: 0
        s.grad[k] = 0;
        if (!attr_enabled(st, k)) continue;
        // Modulo 2^ATTR_BITS, as the RTL's registers: exact, the value at a pixel of the span fits.
        s.start[k] = sign_extend(uint64_t(t.plane[k].c) + uint64_t(t.plane[k].a) * uint64_t(lo - int64_t(t.x0)),
                                 ATTR_BITS);
        s.grad[k] = t.plane[k].a;
      }
      const std::array<size_t, TEX_PLANES> tex_rows = {size_t(TEX_ROW_U), size_t(TEX_ROW_V), size_t(TEX_ROW_Q)};
      for (size_t i = 0; i < size_t(TEX_PLANES); ++i)
        s.tex_b[i] = attr_enabled(st, tex_rows[i]) ? t.plane[tex_rows[i]].b : 0;
      out.push_back(s);
    }
    if (y == t.y1) break;
    for (edge_t& e : t.edges) {
      uint64_t r = e.r + e.dr;
      bool carry = e.kind != edge_kind_e::EdgeRow && r >= e.div;
      e.q = int64_t(uint64_t(e.q) + uint64_t(e.dq) + (carry ? 1 : 0));
      // EDGE_BITS wrap never happens inside the guard band; keep the value as the RTL would.
      e.q = sign_extend(uint64_t(e.q), EDGE_BITS);
      e.r = carry ? r - e.div : r;
    }
    for (size_t k = 0; k < size_t(NUM_ATTRS); ++k)
      if (attr_enabled(st, k)) t.plane[k].c = sign_extend(uint64_t(t.plane[k].c) + uint64_t(t.plane[k].b), ATTR_BITS);
  }
  return rows;
}

}  // namespace rs
