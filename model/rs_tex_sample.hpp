// rs_tex_sample: the texture sampler (rtl/rs_tex_sample.sv, whose header states
// the arithmetic). Its steps, as its submodules compute them: rs_tex_addr
// (rtl/rs_tex_addr.sv: level, texel-space coordinate, wraps, banks),
// rs_tex_mem (the banks: TexMemory, model/tex_memory.hpp) and rs_tex_filter
// (rtl/rs_tex_filter.sv: the bilinear sums, the blend, the rounding).
#pragma once

#include <cstdint>

#include "rs_common.hpp"
#include "tex_memory.hpp"

namespace rs {

// The whole sample: the filtered RGBA8 (R in bits 7:0), the texels read out of
// the banks and the clocks the request holds the address stage (1 or 2).
struct TexSample {
  uint32_t rgba = 0;
  uint32_t texels = 0;
  uint32_t clocks = 1;
};
TexSample rs_tex_sample(const TexMemory& mem, const fmt::tex_req_t& req);

}  // namespace rs
