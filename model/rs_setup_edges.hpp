// The model of rtl/rs_setup_edges.sv, a submodule of rs_setup: the three edge
// walkers of a triangle, exactly.
#pragma once

#include <array>
#include <cstdint>

#include "rs_common.hpp"

namespace rs {

// rs_setup_edges: the three scanline walkers at row y0 (exact).
std::array<fmt::edge_t, 3> rs_setup_edges(const std::array<fmt::screen_vtx_t, 3>& v, int64_t y0);

}  // namespace rs
