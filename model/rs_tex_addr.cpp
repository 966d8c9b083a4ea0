// rs_tex_addr: the model of rtl/rs_tex_addr.sv, rs_tex_sample's address stage.
// The same integer steps as the RTL: the level from the clamped 8.8 lambda,
// the texel-space coordinate with 8 sub-texel bits, the wrap of each index,
// the banks by parity.
#include "rs_tex_addr.hpp"

#include <algorithm>

#include "tex_memory.hpp"

namespace rs {

int64_t rs_tex_wrap(fmt::tex_wrap_e mode, int64_t i, int log2_side) {
  const int64_t side = int64_t(1) << log2_side;
  switch (mode) {
    case fmt::tex_wrap_e::WrapClampToEdge:
      return std::clamp<int64_t>(i, 0, side - 1);
    case fmt::tex_wrap_e::WrapMirroredRepeat: {
      // (side - 1) - mirror((i mod 2 side) - side), mirror(a) = a >= 0 ? a : -(1 + a)
      const int64_t t = i & (2 * side - 1);  // i mod 2 side, in [0, 2 side)
      return t < side ? t : 2 * side - 1 - t;
    }
    case fmt::tex_wrap_e::WrapRepeat:
    default:
      return i & (side - 1);
  }
}

TexAddr rs_tex_addr(const fmt::tex_desc_t& d, const fmt::tex_req_t& req) {
  const int64_t one = fmt::TEX_MIP_ONE;
  const int64_t top = d.levels == 0 ? 0 : int64_t(d.levels) - 1;
  const int64_t lam = std::clamp<int64_t>(req.coord.lod, 0, top * one);
  TexAddr r;
  int k0 = 0;
  bool linear = true;
  switch (req.sampler.filter) {
    case fmt::tex_filter_e::TexBilinear:
      break;
    case fmt::tex_filter_e::TexNearestMipNearest:
      k0 = int((lam + one / 2) / one);
      linear = false;
      break;
    case fmt::tex_filter_e::TexBilinearMipNearest:
      k0 = int((lam + one / 2) / one);
      break;
    case fmt::tex_filter_e::TexTrilinear:
      k0 = int(lam / one);
      r.f = uint32_t(lam % one);
      r.levels = r.f != 0 ? 2 : 1;
      break;
    case fmt::tex_filter_e::TexNearest:
    default:
      linear = false;
      break;
  }
  for (int p = 0; p < r.levels; ++p) {
    TexFootprint& fp = r.fp[size_t(p)];
    fp.level = k0 + p;
    const int lw = TexMemory::level_log2(d.log2_w, fp.level), lh = TexMemory::level_log2(d.log2_h, fp.level);
    // s = floor(u 2^(lw + 8)) (- 1/2 when linear): u has TEX_LOG2_MAX + 8 fraction bits.
    int64_t sx = req.coord.u >> (fmt::TEX_LOG2_MAX - lw);
    int64_t sy = req.coord.v >> (fmt::TEX_LOG2_MAX - lh);
    if (linear) {
      sx -= fmt::TEX_WEIGHT_ONE / 2;
      sy -= fmt::TEX_WEIGHT_ONE / 2;
    }
    const int64_t ix = sx >> fmt::TEX_SUBTEXEL_BITS, iy = sy >> fmt::TEX_SUBTEXEL_BITS;
    const int64_t step = linear ? 1 : 0;
    fp.x = {rs_tex_wrap(req.sampler.wrap_u, ix, lw), rs_tex_wrap(req.sampler.wrap_u, ix + step, lw)};
    fp.y = {rs_tex_wrap(req.sampler.wrap_v, iy, lh), rs_tex_wrap(req.sampler.wrap_v, iy + step, lh)};
    fp.a = linear ? uint32_t(sx & (fmt::TEX_WEIGHT_ONE - 1)) : 0;
    fp.b = linear ? uint32_t(sy & (fmt::TEX_WEIGHT_ONE - 1)) : 0;
  }
  return r;
}

unsigned rs_tex_banks_read(const TexFootprint& fp) {
  unsigned en = 0;
  for (size_t q = 0; q < 4; ++q) en |= 1u << TexMemory::bank_of(uint64_t(fp.x[q & 1]), uint64_t(fp.y[q >> 1]));
  return en;
}

}  // namespace rs
