// rs_tex_sample: the texture sampler's model (rtl/rs_tex_sample.sv). A request
// through its submodules as the RTL chains them: rs_tex_addr (the level, the
// footprint, the banks), the texel memory's banks (rs_tex_mem: TexMemory) and
// rs_tex_filter (the bilinear sums and the blend).
#include "rs_tex_sample.hpp"

#include "rs_tex_addr.hpp"
#include "rs_tex_filter.hpp"

namespace rs {

TexSample rs_tex_sample(const TexMemory& mem, const fmt::tex_req_t& req) {
  const fmt::tex_desc_t& d = mem.desc[size_t(req.sampler.tex)];
  const TexAddr ad = rs_tex_addr(d, req);
  TexSample out;
  out.clocks = uint32_t(ad.levels);
  std::array<std::array<uint32_t, 4>, 2> texels{};  // [level][position]
  for (size_t p = 0; p < size_t(ad.levels); ++p) {
    const TexFootprint& fp = ad.fp[p];
    out.texels += uint32_t(__builtin_popcount(rs_tex_banks_read(fp)));
    for (size_t q = 0; q < 4; ++q)
      texels[p][q] = mem.texel(d, fp.level, uint64_t(fp.x[q & 1]), uint64_t(fp.y[q >> 1]));
  }
  out.rgba = rs_tex_filter(texels, ad);
  return out;
}

}  // namespace rs
