// The model of rtl/rs_cull.sv: face and zero-area culling.
#pragma once

#include <optional>

#include "rs_common.hpp"

namespace rs {

// rs_cull: nullopt when culled (zero area, or a face the draw's cull_mode
// drops: BackFace counts back faces under CullBack and front faces under CullFront).
enum class CullResult { Kept, ZeroArea, BackFace };
std::optional<fmt::cull_tri_t> rs_cull(const fmt::draw_state_t& st, const fmt::screen_tri_t& tri,
                                       CullResult* why = nullptr);

}  // namespace rs
