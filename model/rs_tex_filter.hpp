// The model of rtl/rs_tex_filter.sv, a submodule of rs_tex_sample: the
// bilinear sums, the blend of two levels and the rounding.
#pragma once

#include <array>
#include <cstdint>

#include "rs_common.hpp"
#include "rs_tex_addr.hpp"

namespace rs {

// rs_tex_filter: a channel's exact bilinear sum S = sum of t_ij wx_i wy_j
// (t[i + 2 j]: t[0] = (x0, y0), t[1] = (x1, y0), t[2] = (x0, y1), t[3] = (x1, y1)).
uint32_t rs_tex_bilinear_sum(const std::array<uint32_t, 4>& t, uint32_t a, uint32_t b);
// The channel out of one level's sum (s1 unused) or two: (T + 2^23) >> 24 with
// T = 256 s0, or (256 - f) s0 + f s1.
uint32_t rs_tex_blend(uint32_t s0, uint32_t s1, uint32_t f, bool two);
// rs_tex_filter: the RGBA8 of the footprints' texels (texels[level][q], q as
// above) with the weights of ad, every channel through the two above.
uint32_t rs_tex_filter(const std::array<std::array<uint32_t, 4>, 2>& texels, const TexAddr& ad);

}  // namespace rs
