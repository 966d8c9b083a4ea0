// The model of rtl/rs_viewport.sv: homogeneous division, viewport transform,
// snapping and 1/w.
#pragma once

#include <cstdint>
#include <optional>

#include "rs_common.hpp"

namespace rs {

// rs_viewport: division, viewport, snapping, rhw = round(2^RHW_FRAC_BITS w_min / w)
// for the AttrRhw rows, and rs_viewport_persp() for the InterpPersp rows. nullopt:
// dropped (w <= 0 or out of range); a defensive check, as nothing from rs_clipper
// is ever dropped. affine (a draw whose tex.proj is TexAffine): the InterpPersp
// rows keep their vertex values, interpolated screen-linearly.
std::optional<fmt::screen_tri_t> rs_viewport(const fmt::cfg_t& cfg, const fmt::clip_tri_t& tri, bool affine = false);
// An InterpPersp row's vertex value out of rs_viewport: round(a rhw / 2^RHW_FRAC_BITS),
// half up, in a's format (a < 2^VTX_ATTR_BITS, rhw <= 2^RHW_FRAC_BITS).
uint64_t rs_viewport_persp(uint64_t a, uint64_t rhw);

}  // namespace rs
