// Model of rtl/rs_setup.sv and its submodules: rs_setup_box, rs_setup_edges,
// rs_setup_planes (one function each, as in the RTL).
#include "rs_setup.hpp"
#include "rs_divider.hpp"
#include "rs_recip.hpp"
#include "rs_setup_box.hpp"
#include "rs_setup_edges.hpp"
#include "rs_setup_planes.hpp"

#include <algorithm>

namespace rs {

namespace {

constexpr int EDGE_QUO_W = fmt::SETUP_EDGE_QUO_BITS;

// The low ATTR_BITS of v, as a signed number: plane values are modulo 2^ATTR_BITS.
int64_t wrap_attr(i128 v) { return fmt::sign_extend(uint64_t(v), fmt::ATTR_BITS); }

// Arithmetic shift right: floor(v / 2^s), as the RTL's >>>.
i128 asr(i128 v, int s) { return v >> s; }

int attr_shift(int k) {
  return int(fmt::ATTR_FRAC_BITS - fmt::ATTR_VTX_FRAC[size_t(k)]);
}

}  // namespace

SetupBox rs_setup_box(const fmt::cfg_t& cfg, const std::array<fmt::screen_vtx_t, 3>& v) {
  using namespace fmt;
  const int64_t xmin = std::min({v[0].x, v[1].x, v[2].x}), xmax = std::max({v[0].x, v[1].x, v[2].x});
  const int64_t ymin = std::min({v[0].y, v[1].y, v[2].y}), ymax = std::max({v[0].y, v[1].y, v[2].y});
  SetupBox b;
  b.x0 = std::max<int64_t>((xmin + SUBPIX_CEIL_BIAS) >> SUBPIX_BITS, 0);
  b.y0 = std::max<int64_t>((ymin + SUBPIX_CEIL_BIAS) >> SUBPIX_BITS, 0);
  b.x1 = std::min<int64_t>((xmax - SUBPIX_HALF) >> SUBPIX_BITS, int64_t(cfg.fb_w) - 1);
  b.y1 = std::min<int64_t>((ymax - SUBPIX_HALF) >> SUBPIX_BITS, int64_t(cfg.fb_h) - 1);
  b.empty = b.x0 > b.x1 || b.y0 > b.y1;
  return b;
}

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

// The one reciprocal of area2 (rs_recip in rs_setup_planes).
static RecipResult rs_setup_area_recip(uint64_t area2) {
  static constexpr RecipPlan plan =
      recip_plan(fmt::AREA_BITS, fmt::AREA_RECIP_BITS, recip_default_table_bits(fmt::AREA_RECIP_BITS));
  return rs_recip(area2, plan);
}

// round(num r 2^SUBPIX_BITS / 2^shift), half up: a gradient per pixel in plane units.
static i128 rs_setup_gradient(i128 num, const RecipResult& rcp) {
  const int sh = rcp.shift - int(fmt::SUBPIX_BITS);
  return (num * i128(rcp.r) + (i128(1) << (sh - 1))) >> sh;
}

// Attribute planes: a, b = numerator x the one reciprocal of area2; c at the
// centre of pixel (x0, y0); each kept modulo 2^ATTR_BITS (exact arithmetic on
// the rounded gradients, however steep the plane).
std::array<fmt::plane_t, fmt::NUM_ATTRS> rs_setup_planes(const std::array<fmt::screen_vtx_t, 3>& v, int64_t area2,
                                                        int64_t x0, int64_t y0, uint64_t attr_en) {
  using namespace fmt;
  static_assert(SETUP_GRAD_PROD_BITS <= 127, "numA r is an __int128 here");
  const RecipResult rcp = rs_setup_area_recip(uint64_t(area2));
  const i128 dx1 = i128(v[1].x) - v[0].x, dy1 = i128(v[1].y) - v[0].y;
  const i128 dx2 = i128(v[2].x) - v[0].x, dy2 = i128(v[2].y) - v[0].y;
  const i128 cx = (i128(x0) << SUBPIX_BITS) + SUBPIX_HALF - v[0].x;
  const i128 cy = (i128(y0) << SUBPIX_BITS) + SUBPIX_HALF - v[0].y;
  std::array<plane_t, NUM_ATTRS> out{};
  for (int k = 0; k < NUM_ATTRS; ++k) {
    if (!((attr_en >> k) & 1)) continue;  // a row the draw does not use: 0, not computed
    const int s = attr_shift(k);
    const i128 a0 = i128(v[0].attr[k]) << s;
    const i128 da1 = (i128(v[1].attr[k]) << s) - a0;
    const i128 da2 = (i128(v[2].attr[k]) << s) - a0;
    const i128 ga = rs_setup_gradient(da1 * dy2 - da2 * dy1, rcp);
    const i128 gb = rs_setup_gradient(dx1 * da2 - dx2 * da1, rcp);
    out[size_t(k)].a = wrap_attr(ga);
    out[size_t(k)].b = wrap_attr(gb);
    out[size_t(k)].c = wrap_attr(a0 + asr(ga * cx + gb * cy + SUBPIX_HALF, SUBPIX_BITS));
  }
  return out;
}

std::optional<fmt::setup_tri_t> rs_setup(const fmt::cfg_t& cfg, const fmt::cull_tri_t& tri, uint64_t attr_en) {
  using namespace fmt;
  const SetupBox box = rs_setup_box(cfg, tri.v);
  if (box.empty) return std::nullopt;
  setup_tri_t out;
  out.tri_id = tri.tri_id;
  out.x0 = uint64_t(box.x0);
  out.x1 = uint64_t(box.x1);
  out.y0 = uint64_t(box.y0);
  out.y1 = uint64_t(box.y1);
  const auto edges = rs_setup_edges(tri.v, box.y0);
  for (size_t e = 0; e < 3; ++e) out.edges[e] = edges[e];
  const auto planes = rs_setup_planes(tri.v, tri.area2, box.x0, box.y0, attr_en);
  for (size_t k = 0; k < size_t(NUM_ATTRS); ++k) out.plane[k] = planes[k];
  return out;
}

}  // namespace rs
