// Model of rtl/rs_qdiv.sv: the same integer operations at the same widths,
// stage by stage (see rs_qdiv.hpp), on rs_recip's reciprocal.
#include "rs_qdiv.hpp"

#include <cassert>

namespace rs {

namespace {

using u128 = unsigned __int128;

constexpr u128 mask(int bits) { return bits >= 128 ? ~u128(0) : (u128(1) << bits) - 1; }

// Two's complement value of the low `bits` bits of v.
i128 sext(u128 v, int bits) {
  v &= mask(bits);
  if (bits < 128 && ((v >> (bits - 1)) & 1)) return i128(v) - (i128(1) << (bits - 1)) - (i128(1) << (bits - 1));
  return i128(v);
}

}  // namespace

const char* rs_qdiv_refusal(int num_w, int den_w, int quo_w, int rb, int k) {
  if (quo_w < 1) return "QUO_W must be at least 1";
  if (den_w > num_w) return "DEN_W is wider than NUM_W";
  if (quo_w > num_w) return "QUO_W is wider than NUM_W";
  if (rb < quo_w + 2) return "RECIP_BITS is below QUO_W + 2";
  if (num_w + rb > 128) return "NUM_W + RECIP_BITS exceeds 128";
  return rs_recip_refusal(den_w, rb, k);
}

DivResult rs_qdiv(i128 num, uint64_t den, int num_w, int den_w, int quo_w, int recip_bits, int table_bits) {
  assert(rs_qdiv_refusal(num_w, den_w, quo_w, recip_bits, table_bits) == nullptr);
  const int D = den_w, QW = quo_w + 1;  // QW: bits of the signed quotient
  num = sext(u128(num), num_w);
  den = uint64_t(u128(den) & mask(D));
  const RecipResult rr = rs_recip(den, recip_plan(den_w, recip_bits, table_bits));

  // Stage q0: q0 = floor(num r / 2^shift), its low QUO_W + 1 bits; the overflow test as
  // rs_divider's: (|num| >> QUO_W) >= den.
  const i128 prod = num * i128(rr.r);  // |prod| < 2^(NUM_W - 1 + RECIP_BITS) <= 2^127
  const i128 q0 = sext(u128(prod >> rr.shift), QW);
  const u128 mag = (num < 0 ? u128(0) - u128(num) : u128(num)) & mask(num_w);
  DivResult r;
  r.ovf = (mag >> quo_w) >= u128(den);

  // Stage rem0: num - q0 den, modulo 2^(DEN_W + 2) (it lies in [-den, 2 den)).
  const int RW = D + 2;
  const u128 qd = (u128(q0) * u128(den)) & mask(RW);
  const i128 rem0 = sext(u128(num) - qd, RW);

  // Stage out: one correction step either way.
  i128 quo = q0;
  i128 rem = rem0;
  if (rem0 < 0) {
    quo = q0 - 1;
    rem = rem0 + i128(den);
  } else if (rem0 >= i128(den)) {
    quo = q0 + 1;
    rem = rem0 - i128(den);
  }
  r.quo = sext(u128(quo), QW);
  r.rem = uint64_t(u128(rem) & mask(D));
  return r;
}

}  // namespace rs
