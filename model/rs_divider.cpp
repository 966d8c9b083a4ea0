// Model of rtl/rs_divider.sv: the result of the restoring division, exactly.
#include "rs_divider.hpp"

namespace rs {

DivResult rs_divider(i128 num, uint64_t den, int quo_w) {
  DivResult r;
  const unsigned __int128 mag = num < 0 ? (unsigned __int128)(-num) : (unsigned __int128)num;
  if ((mag >> quo_w) >= den) {
    r.ovf = true;
    return r;
  }
  unsigned __int128 q = mag / den;
  uint64_t rem = uint64_t(mag % den);
  if (num < 0) {
    if (rem == 0) {
      r.quo = -i128(q);
    } else {
      r.quo = -i128(q) - 1;
      rem = den - rem;
    }
  } else {
    r.quo = i128(q);
  }
  r.rem = rem;
  return r;
}

}  // namespace rs
