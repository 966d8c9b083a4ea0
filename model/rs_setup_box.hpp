// The model of rtl/rs_setup_box.sv, a submodule of rs_setup: the bounding box
// of a triangle's pixel centres, clamped to the viewport.
#pragma once

#include <array>
#include <cstdint>

#include "rs_common.hpp"

namespace rs {

// rs_setup_box: the box of pixel centres clamped to the viewport.
struct SetupBox {
  int64_t x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  bool empty = false;  // no pixel centre in the viewport
};
SetupBox rs_setup_box(const fmt::cfg_t& cfg, const std::array<fmt::screen_vtx_t, 3>& v);

}  // namespace rs
