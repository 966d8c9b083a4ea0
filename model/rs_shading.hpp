// The model of rtl/rs_shading.sv: a per-pixel shading draw's fragment
// through rs_shade, its direction rows in and its colour rows out.
#pragma once

#include "rs_common.hpp"

namespace rs {

// The normal, light and view directions of a fragment: its rows SHADE_ROW_*
// (the table must have them), as rs_shading hands them to rs_shade.
struct ShadeVectors {
  fmt::shade_vec_t n, l, v;
};
ShadeVectors shade_vectors(const fmt::frag_t& f);
// rs_shading (rtl/rs_shading.sv): a fragment of a draw that shades per pixel
// (Phong, toon) with its colour rows R, G, B replaced by rs_shade's colour of
// its direction rows (SHADE_ROW_*) and colour rows; any other fragment unchanged.
fmt::frag_t rs_shading(const fmt::draw_state_t& st, const fmt::frag_t& f);

}  // namespace rs
