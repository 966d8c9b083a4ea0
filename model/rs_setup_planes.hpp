// The model of rtl/rs_setup_planes.sv, a submodule of rs_setup: the attribute
// planes of a triangle from one reciprocal of its area.
#pragma once

#include <array>
#include <cstdint>

#include "rs_common.hpp"

namespace rs {

// rs_setup_planes: every row's plane, gradients from one reciprocal of area2 (> 0),
// c at the centre of pixel (x0, y0).
std::array<fmt::plane_t, fmt::NUM_ATTRS> rs_setup_planes(const std::array<fmt::screen_vtx_t, 3>& v, int64_t area2,
                                                        int64_t x0, int64_t y0, uint64_t attr_en = ~uint64_t(0));

}  // namespace rs
