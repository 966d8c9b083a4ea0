// The model of rtl/rs_divider.sv: the restoring divider, its quotient and
// remainder exactly.
#pragma once

#include <cstdint>

#include "rs_common.hpp"

namespace rs {

// rs_divider: floor quotient and non-negative remainder of num / den (den > 0);
// ovf when |num| / den >= 2^quo_w (quo and rem then mean nothing).
struct DivResult {
  i128 quo = 0;
  uint64_t rem = 0;
  bool ovf = false;
};
DivResult rs_divider(i128 num, uint64_t den, int quo_w);

}  // namespace rs
