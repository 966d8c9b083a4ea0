// The model of rtl/rs_span.sv: span generation by exact integer edge walkers.
#pragma once

#include <cstdint>
#include <vector>

#include "rs_common.hpp"

namespace rs {

// rs_span: the spans of a set-up triangle, top row first; appends to out.
// Returns the number of rows walked (the clocks the RTL spends). The rows
// the draw st disables get start and gradient 0 and are not stepped.
uint64_t rs_span(const fmt::setup_tri_t& tri, std::vector<fmt::span_t>& out,
                 const fmt::draw_state_t& st = draw_state_reset());

}  // namespace rs
