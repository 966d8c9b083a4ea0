// Model of rtl/rs_setup_edges.sv, a submodule of rs_setup: the three edge
// walkers of a triangle at its box's top row, exactly.
#include "rs_setup_edges.hpp"

#include "rs_divider.hpp"

namespace rs {

namespace {

constexpr int EDGE_QUO_W = fmt::SETUP_EDGE_QUO_BITS;

}  // namespace

// Edge walkers: E(x, y) = A x + B y + C at pixel centres, positive inside. The
// floor quotients are rs_qdiv's in the RTL, which equal rs_divider's (rtl_recip_test).
std::array<fmt::edge_t, 3> rs_setup_edges(const std::array<fmt::screen_vtx_t, 3>& v, int64_t y0) {
  using namespace fmt;
  std::array<edge_t, 3> out{};
  for (int e = 0; e < 3; ++e) {
    const int i = e, j = (e + 1) % 3;
    const i128 xi = v[i].x, yi = v[i].y;
    const i128 ex = i128(v[j].x) - xi, ey = i128(v[j].y) - yi;
    const i128 a = -(ey << SUBPIX_BITS);
    const i128 b = ex << SUBPIX_BITS;
    const i128 c = ex * (SUBPIX_HALF - yi) - ey * (SUBPIX_HALF - xi);
    const bool top_left = a > 0 || (a == 0 && b > 0);
    const i128 u0 = b * y0 + c - (top_left ? 0 : 1);
    edge_t& ed = out[size_t(e)];
    if (a == 0) {
      ed.kind = edge_kind_e::EdgeRow;
      ed.div = 0;
      ed.q = int64_t(u0);
      ed.r = 0;
      ed.dq = int64_t(b);
      ed.dr = 0;
    } else {
      const uint64_t div = uint64_t(a < 0 ? -a : a);
      ed.kind = a > 0 ? edge_kind_e::EdgeLo : edge_kind_e::EdgeHi;
      ed.div = div;
      DivResult q0 = rs_divider(u0, div, EDGE_QUO_W);
      DivResult dq = rs_divider(b, div, EDGE_QUO_W);
      ed.q = int64_t(q0.quo);
      ed.r = q0.rem;
      ed.dq = int64_t(dq.quo);
      ed.dr = dq.rem;
    }
  }
  return out;
}

}  // namespace rs
