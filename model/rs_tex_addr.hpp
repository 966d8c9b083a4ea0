// The model of rtl/rs_tex_addr.sv, a submodule of rs_tex_sample: the level,
// the texel-space coordinate, the wraps and the banks of a request.
#pragma once

#include <array>
#include <cstdint>

#include "rs_common.hpp"

namespace rs {

// rs_tex_wrap: texel index i wrapped to [0, 2^log2_side) (Vulkan's repeat,
// clamp to edge, mirrored repeat).
int64_t rs_tex_wrap(fmt::tex_wrap_e mode, int64_t i, int log2_side);
// One level's footprint: texels (x[i], y[j]), weights a (of x[1]) and b (of y[1]).
struct TexFootprint {
  int level = 0;
  std::array<int64_t, 2> x{}, y{};
  uint32_t a = 0, b = 0;
};
// rs_tex_addr: the level(s) and footprint(s) of a request. levels = 2 for a
// trilinear sample with a non-zero mip weight f (level fp[1] weighted f, fp[0]
// 256 - f); otherwise fp[0] alone.
struct TexAddr {
  std::array<TexFootprint, 2> fp{};
  int levels = 1;
  uint32_t f = 0;
};
TexAddr rs_tex_addr(const fmt::tex_desc_t& d, const fmt::tex_req_t& req);
// The banks a footprint reads (bit b: bank b): each bank once, whatever the footprint.
unsigned rs_tex_banks_read(const TexFootprint& fp);

}  // namespace rs
