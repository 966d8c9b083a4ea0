// Model of rtl/rs_setup.sv: bounding box, edge walkers, attribute planes.
#include "rs_model.hpp"

#include <algorithm>

namespace rs {

namespace {

constexpr int EDGE_QUO_W = fmt::SETUP_EDGE_QUO_BITS;
constexpr int ATTR_QUO_W = fmt::SETUP_ATTR_QUO_BITS;

// The low ATTR_BITS of v, as a signed number: plane values are modulo 2^ATTR_BITS.
int64_t wrap_attr(i128 v) { return fmt::sign_extend(uint64_t(v), fmt::ATTR_BITS); }

// Arithmetic shift right: floor(v / 2^s), as the RTL's >>>.
i128 asr(i128 v, int s) { return v >> s; }

int attr_shift(int k) {
  return int(fmt::ATTR_FRAC_BITS - fmt::ATTR_VTX_FRAC[size_t(k)]);
}

}  // namespace

std::optional<fmt::setup_tri_t> rs_setup(const fmt::cfg_t& cfg, const fmt::cull_tri_t& tri) {
  using namespace fmt;
  const auto& v = tri.v;

  // Bounding box of pixel centres, clamped to the viewport.
  int64_t xmin = std::min({v[0].x, v[1].x, v[2].x}), xmax = std::max({v[0].x, v[1].x, v[2].x});
  int64_t ymin = std::min({v[0].y, v[1].y, v[2].y}), ymax = std::max({v[0].y, v[1].y, v[2].y});
  int64_t bx0 = std::max<int64_t>((xmin + SUBPIX_CEIL_BIAS) >> SUBPIX_BITS, 0);
  int64_t by0 = std::max<int64_t>((ymin + SUBPIX_CEIL_BIAS) >> SUBPIX_BITS, 0);
  int64_t bx1 = std::min<int64_t>((xmax - SUBPIX_HALF) >> SUBPIX_BITS, int64_t(cfg.fb_w) - 1);
  int64_t by1 = std::min<int64_t>((ymax - SUBPIX_HALF) >> SUBPIX_BITS, int64_t(cfg.fb_h) - 1);
  if (bx0 > bx1 || by0 > by1) return std::nullopt;

  setup_tri_t out;
  out.tri_id = tri.tri_id;
  out.x0 = uint64_t(bx0);
  out.x1 = uint64_t(bx1);
  out.y0 = uint64_t(by0);
  out.y1 = uint64_t(by1);

  // Edge walkers: E(x, y) = A x + B y + C at pixel centres, positive inside.
  for (int e = 0; e < 3; ++e) {
    const int i = e, j = (e + 1) % 3;
    const i128 xi = v[i].x, yi = v[i].y;
    const i128 ex = i128(v[j].x) - xi, ey = i128(v[j].y) - yi;
    const i128 a = -(ey << SUBPIX_BITS);
    const i128 b = ex << SUBPIX_BITS;
    const i128 c = ex * (SUBPIX_HALF - yi) - ey * (SUBPIX_HALF - xi);
    const bool top_left = a > 0 || (a == 0 && b > 0);
    const i128 u0 = b * by0 + c - (top_left ? 0 : 1);
    edge_t& ed = out.edges[e];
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

  // Attribute planes: a, b correctly rounded; c at the centre of pixel (x0, y0);
  // each kept modulo 2^ATTR_BITS (exact inside the triangle, however steep the plane).
  const i128 dx1 = i128(v[1].x) - v[0].x, dy1 = i128(v[1].y) - v[0].y;
  const i128 dx2 = i128(v[2].x) - v[0].x, dy2 = i128(v[2].y) - v[0].y;
  const i128 area2 = tri.area2;
  for (int k = 0; k < NUM_ATTRS; ++k) {
    const int s = attr_shift(k);
    const i128 a0 = i128(v[0].attr[k]) << s;
    const i128 da1 = (i128(v[1].attr[k]) << s) - a0;
    const i128 da2 = (i128(v[2].attr[k]) << s) - a0;
    const i128 na = ((da1 * dy2 - da2 * dy1) << (SUBPIX_BITS + 1)) + area2;
    const i128 nb = ((dx1 * da2 - dx2 * da1) << (SUBPIX_BITS + 1)) + area2;
    const i128 ga = rs_divider(na, uint64_t(area2 << 1), ATTR_QUO_W).quo;
    const i128 gb = rs_divider(nb, uint64_t(area2 << 1), ATTR_QUO_W).quo;
    const i128 cx = asr(ga * ((i128(bx0) << SUBPIX_BITS) + SUBPIX_HALF - v[0].x) +
                            gb * ((i128(by0) << SUBPIX_BITS) + SUBPIX_HALF - v[0].y) + SUBPIX_HALF,
                        SUBPIX_BITS);
    out.plane[k].a = wrap_attr(ga);
    out.plane[k].b = wrap_attr(gb);
    out.plane[k].c = wrap_attr(a0 + cx);
  }
  return out;
}

}  // namespace rs
