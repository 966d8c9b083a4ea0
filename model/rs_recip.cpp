// Model of rtl/rs_recip.sv: the same integer operations at the same widths,
// stage by stage (see rs_recip.hpp).
#include "rs_recip.hpp"

#include <cassert>
#include <vector>

namespace rs {

namespace {

using u128 = unsigned __int128;

constexpr u128 mask(int bits) { return bits >= 128 ? ~u128(0) : (u128(1) << bits) - 1; }

// The tables, built once from recip_table_entry() (as rs_recip elaborates its ROM).
const std::vector<uint32_t>& recip_table(int k) {
  static const auto tables = [] {
    std::array<std::vector<uint32_t>, kRecipMaxTableBits + 1> t;
    for (int kk = kRecipMinTableBits; kk <= kRecipMaxTableBits; ++kk) {
      t[kk].resize(size_t(1) << kk);
      for (int i = 0; i < (1 << kk); ++i) t[kk][i] = uint32_t(recip_table_entry(kk, i));
    }
    return t;
  }();
  return tables[k];
}

}  // namespace

const char* rs_recip_refusal(int den_w, int rb, int k) {
  if (den_w < 1 || den_w > 64) return "DEN_W must be 1 to 64";
  if (rb < 2 || rb > 64) return "RECIP_BITS must be 2 to 64";
  if (k < kRecipMinTableBits || k > kRecipMaxTableBits) return "TABLE_BITS must be 2 to 12";
  return nullptr;
}

RecipResult rs_recip(uint64_t d, const RecipPlan& p, RecipTrace* trace) {
  assert(rs_recip_refusal(p.den_w, p.recip_bits, p.table_bits) == nullptr);
  const int D = p.den_w, RB = p.recip_bits, K = p.table_bits, MW = p.carry_m_bits;
  const uint64_t dm = uint64_t(u128(d) & mask(D));

  // Stage 0, normalize: lz leading zeros (D - 1 for d = 0, as for d = 1), m = d << lz,
  // kept to its top MW bits; shift = RECIP_BITS + DEN_W - 1 - lz.
  int lz = D - 1;
  for (int i = 0; i < D; ++i)
    if ((dm >> i) & 1) lz = D - 1 - i;
  const u128 m = (u128(dm) << lz) & mask(D);
  const u128 m_top = m >> (D - MW);
  RecipResult res;
  res.shift = RB + D - 1 - lz;

  // Stage 1, the table: index = the K bits below m's leading one.
  const uint32_t idx = uint32_t(((m_top << K) >> (MW - 1)) & mask(K));
  u128 x = recip_table(K)[idx];  // x0 = x / 2^E
  if (trace) {
    trace->m = uint64_t(m);
    trace->x[0] = uint64_t(x);
  }

  // Iterations: stage a, y = ~(m_j x) (2 - p - 2^-G); stage b, x' = x y, truncated.
  for (int j = 1; j <= p.iters; ++j) {
    const int J = p.m_bits[j], G = p.p_bits[j], F = p.x_bits[j], FIn = p.x_bits[j - 1];
    const bool round_up = J < D;
    const int JM = J + (round_up ? 1 : 0);
    const u128 mj = ((m_top >> (MW - J)) + (round_up ? 1 : 0)) & mask(JM);
    const u128 prod = mj * x;
    const int s = J - 1 + FIn - G;
    const u128 pw = s >= 0 ? prod >> s : prod << -s;
    const u128 pt = pw & mask(G + 1);
    const u128 y = ~pt & mask(G + 1);
    const u128 prod2 = x * y;
    x = (prod2 >> (FIn + G - F)) & mask(F);
    if (trace) trace->x[j] = uint64_t(x);
  }
  // The result's top bit is set: r = 2^(RB-1) where the last truncation fell below.
  if (!((x >> (RB - 1)) & 1)) x = u128(1) << (RB - 1);
  res.r = uint64_t(x);
  return res;
}

}  // namespace rs
