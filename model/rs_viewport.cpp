// Model of rtl/rs_viewport.sv: homogeneous division, viewport, snapping, 1/w,
// and the attribute array filled row by row from the attribute table.
#include "rs_viewport.hpp"
#include "rs_divider.hpp"

#include <algorithm>

namespace rs {

static_assert(fmt::VP_PERSP_BITS <= 64, "a rhw + 2^(RHW_FRAC_BITS-1) is a uint64_t here");

uint64_t rs_viewport_persp(uint64_t a, uint64_t rhw) {
  return (a * rhw + (uint64_t(1) << (fmt::RHW_FRAC_BITS - 1))) >> fmt::RHW_FRAC_BITS;
}

std::optional<fmt::screen_tri_t> rs_viewport(const fmt::cfg_t& cfg, const fmt::clip_tri_t& tri, bool affine) {
  using namespace fmt;
  const int64_t xy_limit = int64_t(GUARD_BAND_PIXELS) << SUBPIX_BITS;
  const int64_t depth_max = (int64_t(1) << DEPTH_BITS) - 1;
  screen_tri_t out;
  out.tri_id = tri.tri_id;
  // Defensive, as in the RTL: rs_clipper's output always has w >= CLIP_W_MIN,
  // so this (and the range checks below) drops nothing that came through it.
  for (int i = 0; i < 3; ++i)
    if (tri.v[i].w <= 0) return std::nullopt;
  // w_min, the scale of rhw: the nearest vertex gets exactly 2^RHW_FRAC_BITS.
  const i128 w_min = std::min({tri.v[0].w, tri.v[1].w, tri.v[2].w});
  for (int i = 0; i < 3; ++i) {
    const clip_vtx_t& v = tri.v[i];
    const i128 x = v.x, y = v.y, z = v.z, w = v.w;
    const uint64_t den = uint64_t(v.w) << 1;
    // round(n / d) = floor((2 n + d) / (2 d)); the factor 2 is folded into the scales.
    DivResult dx = rs_divider((x + w) * i128(cfg.fb_w << SUBPIX_BITS) + w, den, VP_QUO_BITS);
    DivResult dy = rs_divider((w - y) * i128(cfg.fb_h << SUBPIX_BITS) + w, den, VP_QUO_BITS);
    DivResult dz = rs_divider((z + w) * i128(depth_max) + w, den, VP_QUO_BITS);
    DivResult dr = rs_divider((w_min << (RHW_FRAC_BITS + 1)) + w, den, VP_QUO_BITS);
    if (dx.ovf || dy.ovf || dz.ovf || dr.ovf) return std::nullopt;
    if (dx.quo < -xy_limit || dx.quo >= xy_limit) return std::nullopt;
    if (dy.quo < -xy_limit || dy.quo >= xy_limit) return std::nullopt;
    if (dz.quo < 0 || dz.quo > depth_max) return std::nullopt;
    out.v[i].x = int64_t(dx.quo);
    out.v[i].y = int64_t(dy.quo);
    const uint64_t rhw = uint64_t(dr.quo);  // <= 2^RHW_FRAC_BITS: w_min <= w
    for (size_t k = 0; k < size_t(NUM_ATTRS); ++k) {
      if (ATTR_GROUP[k] == attr_group_e::AttrDepth) {
        out.v[i].attr[k] = uint64_t(dz.quo);
      } else if (ATTR_GROUP[k] == attr_group_e::AttrRhw) {
        out.v[i].attr[k] = rhw;
      } else if (ATTR_INTERP[k] == attr_interp_e::InterpPersp && !affine) {
        out.v[i].attr[k] = rs_viewport_persp(v.attr[k], rhw);
      } else {
        out.v[i].attr[k] = v.attr[k];
      }
    }
  }
  return out;
}

}  // namespace rs
