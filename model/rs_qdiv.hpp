// Model of rtl/rs_qdiv.sv: the exact floor divider built on rs_recip (one
// reciprocal of the divisor, one product, one correction step), bit for bit,
// at widths given at run time (any the RTL accepts).
#pragma once

#include <cstdint>

#include "rs_common.hpp"
#include "rs_divider.hpp"
#include "rs_recip.hpp"

namespace rs {

// The parameter limits rs_qdiv checks at elaboration (rs_recip's among them);
// nullptr when accepted, else the reason (the RTL's message names the values).
const char* rs_qdiv_refusal(int num_w, int den_w, int quo_w, int rb, int k);

// rs_qdiv: floor(num / den) and num - quo den in [0, den) as rs_divider,
// ovf when |num| / den >= 2^quo_w. With ovf, quo and rem are what the RTL
// gives (meaningless, but bit exact).
constexpr int qdiv_default_recip_bits(int quo_w) { return quo_w + 2; }
constexpr int qdiv_latency(int recip_bits, int table_bits) { return recip_latency(recip_bits, table_bits) + 3; }
DivResult rs_qdiv(i128 num, uint64_t den, int num_w, int den_w, int quo_w, int recip_bits, int table_bits);
inline DivResult rs_qdiv(i128 num, uint64_t den, int num_w, int den_w, int quo_w) {
  const int rb = qdiv_default_recip_bits(quo_w);
  return rs_qdiv(num, den, num_w, den_w, quo_w, rb, recip_default_table_bits(rb));
}

}  // namespace rs
