// Model of rtl/rs_setup_planes.sv, a submodule of rs_setup: every attribute
// row's plane from one reciprocal of the triangle's area (rs_recip).
#include "rs_setup_planes.hpp"

#include "rs_recip.hpp"

namespace rs {

namespace {

// The low ATTR_BITS of v, as a signed number: plane values are modulo 2^ATTR_BITS.
int64_t wrap_attr(i128 v) { return fmt::sign_extend(uint64_t(v), fmt::ATTR_BITS); }

// Arithmetic shift right: floor(v / 2^s), as the RTL's >>>.
i128 asr(i128 v, int s) { return v >> s; }

int attr_shift(int k) {
  return int(fmt::ATTR_FRAC_BITS - fmt::ATTR_VTX_FRAC[size_t(k)]);
}

}  // namespace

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

}  // namespace rs
