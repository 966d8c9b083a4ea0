// The helpers every unit of the model shares, and no RTL unit of its own:
// the wide integer type, the attribute table's lookups (rtl/rs_formats.def,
// rows from rtl/attrs/*.def) and the draw state after reset with the
// questions the units ask of a draw state. Each unit's
// header includes this one, so that no unit header needs another unit's for
// them.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "rs_formats.hpp"

namespace rs {

using i128 = __int128;

// The attribute table (rtl/rs_formats.def, rows from rtl/attrs/*.def), as the
// host and the tests look rows up. The units loop over the rows; only the
// consumers name theirs (rs_depth ATTR_Z, rs_color_write ATTR_R .. ATTR_A).
//
// The row of group g and component comp, or -1 if the table has none.
constexpr int attr_row(fmt::attr_group_e g, int64_t comp) {
  for (size_t k = 0; k < size_t(fmt::NUM_ATTRS); ++k)
    if (fmt::ATTR_GROUP[k] == g && fmt::ATTR_COMP[k] == comp) return int(k);
  return -1;
}
// Whether row k comes with the clip-space vertex (SrcVertex) or from rs_viewport.
constexpr bool attr_from_vertex(size_t k) { return fmt::ATTR_SOURCE[k] == fmt::attr_source_e::SrcVertex; }
// The largest vertex value of row k that is in range: 1.0 = (2^out_bits - 1) 2^vtx_frac.
constexpr uint64_t attr_vtx_one(size_t k) {
  return ((uint64_t(1) << fmt::ATTR_OUT_BITS[k]) - 1) << fmt::ATTR_VTX_FRAC[k];
}
// The colour rows R, G, B, A: rs_color_write's.
inline constexpr std::array<size_t, 4> COLOR_ROWS = {size_t(fmt::ATTR_R), size_t(fmt::ATTR_G), size_t(fmt::ATTR_B),
                                                     size_t(fmt::ATTR_A)};

// The draw state every unit holds after reset, until the first token: the
// fields' reset= values in rtl/rs_formats.def (generated, as rs_pkg's
// draw_state_reset() and DRAW_STATE_RESET).
using fmt::draw_state_reset;
// Whether the draw shades per pixel (rs_shading's pipeline: Phong or toon).
inline bool shades_per_pixel(const fmt::draw_state_t& s) {
  return s.shade.mode == fmt::shade_mode_e::ShadePhong || s.shade.mode == fmt::shade_mode_e::ShadeToon;
}
// Whether the draw uses row k of the attribute table.
inline bool attr_enabled(const fmt::draw_state_t& s, size_t k) { return (s.attr_en >> k) & 1; }

}  // namespace rs
