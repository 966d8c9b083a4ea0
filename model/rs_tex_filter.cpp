// rs_tex_filter: the model of rtl/rs_tex_filter.sv, rs_tex_sample's filter.
// The same integer steps as the RTL: the exact bilinear sum of each level's
// four texels and one rounding of the blend of the levels.
#include "rs_tex_filter.hpp"

namespace rs {

uint32_t rs_tex_bilinear_sum(const std::array<uint32_t, 4>& t, uint32_t a, uint32_t b) {
  const uint32_t one = fmt::TEX_WEIGHT_ONE;
  const std::array<uint32_t, 2> wx = {one - a, a}, wy = {one - b, b};
  uint32_t s = 0;
  for (size_t q = 0; q < 4; ++q) s += t[q] * wx[q & 1] * wy[q >> 1];
  return s;
}

uint32_t rs_tex_blend(uint32_t s0, uint32_t s1, uint32_t f, bool two) {
  const uint64_t t = two ? uint64_t(fmt::TEX_MIP_ONE - f) * s0 + uint64_t(f) * s1 : uint64_t(fmt::TEX_MIP_ONE) * s0;
  return uint32_t((t + (uint64_t(1) << (fmt::TEX_SHIFT - 1))) >> fmt::TEX_SHIFT);
}

uint32_t rs_tex_filter(const std::array<std::array<uint32_t, 4>, 2>& texels, const TexAddr& ad) {
  uint32_t rgba = 0;
  for (size_t c = 0; c < 4; ++c) {
    std::array<uint32_t, 2> sum{};  // per level
    for (size_t p = 0; p < size_t(ad.levels); ++p) {
      std::array<uint32_t, 4> t{};
      for (size_t q = 0; q < 4; ++q) t[q] = (texels[p][q] >> (c * fmt::COLOR_BITS)) & ((1u << fmt::COLOR_BITS) - 1);
      sum[p] = rs_tex_bilinear_sum(t, ad.fp[p].a, ad.fp[p].b);
    }
    rgba |= rs_tex_blend(sum[0], sum[1], ad.f, ad.levels == 2) << (c * fmt::COLOR_BITS);
  }
  return rgba;
}

}  // namespace rs
