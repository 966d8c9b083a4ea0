// rs_shading: the model of rtl/rs_shading.sv, the per-pixel shading stage
// between rs_texture and rs_depth: a fragment of a draw that shades per pixel
// (Phong, toon) gets its colour rows R, G, B from rs_shade of its direction
// rows (normal, light, view) and its colour; any other fragment passes
// unchanged.
#include "rs_shading.hpp"

#include <stdexcept>

#include "rs_color_write.hpp"
#include "rs_shade.hpp"

namespace rs {

// As rs_shading.sv refuses at elaboration, for the tables that have the rows.
static_assert(fmt::SHADE_ROW_NX < 0 || fmt::ATTR_OUT_BITS[size_t(fmt::SHADE_ROW_NX)] == fmt::NORMAL_BITS,
              "the direction rows have NORMAL_BITS output bits");

ShadeVectors shade_vectors(const fmt::frag_t& f) {
  using namespace fmt;
  if (SHADE_ROW_NX < 0 || SHADE_ROW_NY < 0 || SHADE_ROW_NZ < 0 || SHADE_ROW_LX < 0 || SHADE_ROW_LY < 0 ||
      SHADE_ROW_LZ < 0 || SHADE_ROW_VX < 0 || SHADE_ROW_VY < 0 || SHADE_ROW_VZ < 0)
    throw std::logic_error("rs_shading: the attribute table has no rows NX .. VZ");
  auto vec = [&f](int64_t x, int64_t y, int64_t z) {
    shade_vec_t v;
    v.x = f.attr[size_t(x)];
    v.y = f.attr[size_t(y)];
    v.z = f.attr[size_t(z)];
    return v;
  };
  return {vec(SHADE_ROW_NX, SHADE_ROW_NY, SHADE_ROW_NZ), vec(SHADE_ROW_LX, SHADE_ROW_LY, SHADE_ROW_LZ),
          vec(SHADE_ROW_VX, SHADE_ROW_VY, SHADE_ROW_VZ)};
}

fmt::frag_t rs_shading(const fmt::draw_state_t& st, const fmt::frag_t& f) {
  using namespace fmt;
  if (st.shade.mode != shade_mode_e::ShadePhong && st.shade.mode != shade_mode_e::ShadeToon) return f;
  const ShadeVectors d = shade_vectors(f);
  const uint32_t c = rs_shade(st.shade, d.n, d.l, d.v, pack_rgba8(f));
  fmt::frag_t out = f;
  for (size_t k = 0; k < COLOR_ROWS.size(); ++k) out.attr[COLOR_ROWS[k]] = (c >> (k * COLOR_BITS)) & ((1u << COLOR_BITS) - 1);
  return out;
}

}  // namespace rs
