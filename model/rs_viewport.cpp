// Model of rtl/rs_viewport.sv: homogeneous division, viewport, snapping.
#include "rs_model.hpp"

namespace rs {

namespace {
constexpr int DIV_QUO_W = 25;
}

std::optional<fmt::screen_tri_t> rs_viewport(const fmt::cfg_t& cfg, const fmt::clip_tri_t& tri) {
  using namespace fmt;
  const int64_t xy_limit = int64_t(GUARD_BAND_PIXELS) << SUBPIX_BITS;
  const int64_t depth_max = (int64_t(1) << DEPTH_BITS) - 1;
  screen_tri_t out;
  out.tri_id = tri.tri_id;
  // Defensive, as in the RTL: rs_clipper's output always has w >= CLIP_W_MIN,
  // so this (and the range checks below) drops nothing that came through it.
  for (int i = 0; i < 3; ++i)
    if (tri.v[i].w <= 0) return std::nullopt;
  for (int i = 0; i < 3; ++i) {
    const clip_vtx_t& v = tri.v[i];
    const i128 x = v.x, y = v.y, z = v.z, w = v.w;
    const uint64_t den = uint64_t(v.w) << 1;
    // round(n / d) = floor((2 n + d) / (2 d)); the factor 2 is folded into the scales.
    DivResult dx = rs_divider((x + w) * i128(cfg.fb_w << 8) + w, den, DIV_QUO_W);
    DivResult dy = rs_divider((w - y) * i128(cfg.fb_h << 8) + w, den, DIV_QUO_W);
    DivResult dz = rs_divider((z + w) * i128(depth_max) + w, den, DIV_QUO_W);
    if (dx.ovf || dy.ovf || dz.ovf) return std::nullopt;
    if (dx.quo < -xy_limit || dx.quo >= xy_limit) return std::nullopt;
    if (dy.quo < -xy_limit || dy.quo >= xy_limit) return std::nullopt;
    if (dz.quo < 0 || dz.quo > depth_max) return std::nullopt;
    out.v[i].x = int64_t(dx.quo);
    out.v[i].y = int64_t(dy.quo);
    out.v[i].attr[ATTR_Z] = uint64_t(dz.quo);
    for (int c = 0; c < 4; ++c) out.v[i].attr[ATTR_R + c] = v.rgba[c];
  }
  return out;
}

}  // namespace rs
