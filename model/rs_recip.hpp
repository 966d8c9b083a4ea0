// Model of rtl/rs_recip.sv: the pipelined reciprocal, bit for bit, at widths
// given at run time (any the RTL accepts); the exact floor divider built on
// it, rtl/rs_qdiv.sv, has its model in rs_qdiv.hpp.
//
// The plan (table size, number of Newton-Raphson iterations, the widths of
// each) is computed by the same formulas as rtl/rs_recip_pkg.sv; the table by
// the same formula as its recip_table_entry(). The derivation of the widths
// and the proof of the error bound are in the header of rtl/rs_recip.sv.
#pragma once

#include <array>
#include <cstdint>

#include "rs_common.hpp"

namespace rs {

// ---------------------------------------------------------------------------
// The plan: rs_recip_pkg's functions, one for one.

inline constexpr int kRecipMaxIters = 8;        // more than any accepted parameters need
inline constexpr int kRecipMinTableBits = 2;    // TABLE_BITS limits (rs_recip's $fatal)
inline constexpr int kRecipMaxTableBits = 12;
inline constexpr int kRecipDefaultMaxTableBits = 10;  // the default table is never larger

// Fraction bits of a table entry, x0 = T[i] / 2^E (its top bit, always set, is not stored).
constexpr int recip_entry_bits(int k) { return k + 3; }

// Newton-Raphson iterations for RECIP_BITS rb from a table of 2^k entries.
constexpr int recip_iters(int rb, int k) {
  int n = rb + 1, it = 1;
  while (n > 2 * k + 1) {
    n = (n + 1) / 2 + 1;
    ++it;
  }
  return it;
}

// need(j): iteration j (1-based) needs eps_{j-1}^2 < 2^-need(j).
constexpr int recip_need(int rb, int k, int j) {
  int n = rb + 1;
  for (int i = recip_iters(rb, k); i > j; --i) n = (n + 1) / 2 + 1;
  return n;
}

// Precision target of iteration j < iters: eps_j < 2^-b.
constexpr int recip_target(int rb, int k, int j) { return recip_need(rb, k, j) - 1; }

// Bits of m (the normalized divisor, from its top) iteration j multiplies by.
constexpr int recip_m_bits(int den_w, int rb, int k, int j) {
  const int want = j < recip_iters(rb, k) ? recip_target(rb, k, j) + 5 : rb + 4;
  return want < den_w ? want : den_w;
}
// Fraction bits of p = m x (and of y = 2 - p) in iteration j.
constexpr int recip_p_bits(int rb, int k, int j) {
  return j < recip_iters(rb, k) ? recip_target(rb, k, j) + 4 : rb + 3;
}
// Fraction bits of x_j (j = 0: the table's x0).
constexpr int recip_x_bits(int rb, int k, int j) {
  return j == 0 ? recip_entry_bits(k) : j < recip_iters(rb, k) ? recip_target(rb, k, j) + 4 : rb;
}
// Bits of m the pipeline carries after normalizing: what any iteration and the table index need.
constexpr int recip_carry_m_bits(int den_w, int rb, int k) {
  int w = k + 1;
  for (int j = 1; j <= recip_iters(rb, k); ++j)
    if (recip_m_bits(den_w, rb, k, j) > w) w = recip_m_bits(den_w, rb, k, j);
  return w < den_w ? w : den_w;
}
constexpr int recip_clog2(int v) {
  int b = 0;
  while ((1 << b) < v) ++b;
  return b;
}
// Bits of shift_o: shift <= RECIP_BITS + DEN_W - 1.
constexpr int recip_shift_bits(int den_w, int rb) { return recip_clog2(rb + den_w); }
// Clocks from taking d to offering its result: normalize, table, two per iteration.
constexpr int recip_latency(int rb, int k) { return 2 * recip_iters(rb, k) + 2; }
// The default TABLE_BITS: the smallest table that needs no more iterations
// than the largest default one (2^kRecipDefaultMaxTableBits entries).
constexpr int recip_default_table_bits(int rb) {
  const int best = recip_iters(rb, kRecipDefaultMaxTableBits);
  int k = kRecipMinTableBits;
  while (recip_iters(rb, k) > best) ++k;
  return k;
}

// Entry i of the table of 2^k entries: 2^E / c rounded half up, c the centre
// of [1 + i 2^-k, 1 + (i + 1) 2^-k), as an integer formula.
constexpr uint64_t recip_table_entry(int k, int i) {
  const uint64_t den = (uint64_t(1) << (k + 1)) + 2 * uint64_t(i) + 1;
  return ((uint64_t(1) << (2 * k + 5)) + den) / (2 * den);
}

struct RecipPlan {
  int den_w = 0, recip_bits = 0, table_bits = 0;
  int iters = 0, latency = 0, entry_bits = 0, carry_m_bits = 0, shift_bits = 0;
  std::array<int, kRecipMaxIters + 1> m_bits{}, p_bits{}, x_bits{};  // index j = 1..iters (x_bits from 0)
};
constexpr RecipPlan recip_plan(int den_w, int rb, int k) {
  RecipPlan p;
  p.den_w = den_w;
  p.recip_bits = rb;
  p.table_bits = k;
  p.iters = recip_iters(rb, k);
  p.latency = recip_latency(rb, k);
  p.entry_bits = recip_entry_bits(k);
  p.carry_m_bits = recip_carry_m_bits(den_w, rb, k);
  p.shift_bits = recip_shift_bits(den_w, rb);
  p.x_bits[0] = recip_x_bits(rb, k, 0);
  for (int j = 1; j <= p.iters && j <= kRecipMaxIters; ++j) {
    p.m_bits[j] = recip_m_bits(den_w, rb, k, j);
    p.p_bits[j] = recip_p_bits(rb, k, j);
    p.x_bits[j] = recip_x_bits(rb, k, j);
  }
  return p;
}

// The parameter limits rs_recip checks at elaboration; nullptr when accepted,
// else the reason (the RTL's message names the values).
const char* rs_recip_refusal(int den_w, int rb, int k);

// ---------------------------------------------------------------------------
// rs_recip: r (RECIP_BITS bits, top bit set) and shift with
// 0 < 2^shift / d - r < 2 for every d in [1, 2^DEN_W), i.e.
// 1/d = r 2^-shift (1 + e), -2^-(RECIP_BITS-2) < e < 0.
// d = 0 gives what the RTL gives (shift = RECIP_BITS, r meaningless).
struct RecipResult {
  uint64_t r = 0;
  int shift = 0;
  bool operator==(const RecipResult&) const = default;
};
// What the stages hold, for the precision tests: m (normalized d, all DEN_W bits) and
// x_j for j = 0..iters (x_bits[j] fraction bits; x_iters before r's clamp).
struct RecipTrace {
  uint64_t m = 0;
  std::array<uint64_t, kRecipMaxIters + 1> x{};
};
RecipResult rs_recip(uint64_t d, const RecipPlan& plan, RecipTrace* trace = nullptr);
inline RecipResult rs_recip(uint64_t d, int den_w, int recip_bits, int table_bits) {
  return rs_recip(d, recip_plan(den_w, recip_bits, table_bits));
}

}  // namespace rs
