// The model of rtl/rs_setup.sv: triangle setup, the box, the edge walkers and
// the attribute planes of a triangle (its submodules: rs_setup_box.hpp,
// rs_setup_edges.hpp, rs_setup_planes.hpp).
#pragma once

#include <cstdint>
#include <optional>

#include "rs_common.hpp"

namespace rs {

// rs_setup: nullopt when no pixel centre of the box lies in the viewport.
// Rows whose bit in attr_en is 0 (the draw's attr_en) get no plane work and leave as 0.
std::optional<fmt::setup_tri_t> rs_setup(const fmt::cfg_t& cfg, const fmt::cull_tri_t& tri,
                                         uint64_t attr_en = ~uint64_t(0));

}  // namespace rs
