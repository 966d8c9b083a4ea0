// Model of rtl/rs_setup_box.sv, a submodule of rs_setup: the box of a
// triangle's pixel centres, clamped to the viewport.
#include "rs_setup_box.hpp"

#include <algorithm>

namespace rs {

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

}  // namespace rs
