// The model of rtl/rs_tex_coord.sv: per fragment the perspective-correct
// texture coordinate and the level of detail.
#pragma once

#include <cstdint>

#include "rs_common.hpp"

namespace rs {

// rs_tex_coord: per fragment, the perspective-correct texture coordinate and
// the level of detail (rtl/rs_tex_coord.sv; docs/texture.md, "Texture
// coordinates and level of detail"). u = U' / Q (affine: U') as s5.19, saturated; lambda from
// the planes' gradients by the quotient rule, + bias, clamped to [lod_min,
// lod_max] (lod_max last; rho = 0 gives lod_min).
struct TexCoordTrace {              // what the stages computed, for the tests
  uint64_t ub = 0, vb = 0;          // (u + 16) 2^19, (v + 16) 2^19, saturated
  uint64_t recip_r = 0;             // 1 / Q = recip_r 2^-recip_shift (1 + e)
  int recip_shift = 0;
  unsigned __int128 rho = 0;        // max(rho_x, rho_y) in N units (du/dx = 2^-31 N / Q)
  int64_t lambda16 = 0;             // log2 rho with 16 fraction bits, before rounding (rho > 0)
};
fmt::tex_coord_t rs_tex_coord(const fmt::tex_state_t& st, const fmt::tex_frag_t& f, TexCoordTrace* trace = nullptr);
// Clocks from taking a fragment to offering its result: the reciprocal's, plus three.
int tex_coord_latency();
// What rs_interp must deliver of a plane value P (2^-ATTR_FRAC_BITS vertex LSB) as a
// tex_frag_t's u, v or q: clamp(round(P / 2^(ATTR_FRAC_BITS - TEX_IN_FRAC_BITS)), 0, 2^TEX_IN_BITS - 1).
uint64_t rs_tex_frag_value(int64_t plane_value);
// rs_tex_coord's log2, x > 0: floor(log2 x) 2^16 plus the chord through the table TEX_LOG2
// over the mantissa; between log2(x) - 15 2^-16 and log2(x) + 2^-17 (0 for x = 0).
int64_t rs_tex_log2(unsigned __int128 x);

}  // namespace rs
