// rs_shade: the fragment shading unit (rtl/rs_shade.sv, whose header states the
// arithmetic and its accuracy; the formats and constants: rtl/rs_formats.def,
// "Shading"). Its steps, as the RTL's stages compute them, one function each.
#pragma once

#include <array>
#include <cstdint>

#include "rs_common.hpp"

namespace rs {

// 1 / sqrt(sq) of an integer sq >= 1: k = floor(floor(log2 sq) / 2), m = sq / 4^k in
// [1, 4) as Q2.SHADE_SQ_FRAC_BITS, y0 the SHADE_RSQ chord at m, y1 one Newton-Raphson
// step from it: 1 / sqrt(sq) = y1 2^-(SHADE_RSQ_FRAC_BITS + k) (1 + e), |e| < 2^-25.
struct ShadeRsqrt {
  uint64_t m = 0;
  int k = 0;
  uint64_t y0 = 0, y1 = 0;
};
ShadeRsqrt rs_shade_rsqrt(uint64_t sq);
// A vector normalized: components x, y, z in Q1.SHADE_VEC_FRAC_BITS, signed.
using ShadeVec = std::array<int64_t, 3>;
// a = 2 u - D per component, then a / |a| by rs_shade_rsqrt(|a|^2), rounded to nearest by magnitude.
ShadeVec rs_shade_normalize(const fmt::shade_vec_t& v);
// The exact dot products of the normalized vectors (SHADE_DOT_FRAC_BITS fraction bits):
// N.L, N.V, N.(L + V) = N.L + N.V and |L + V|^2.
struct ShadeDots {
  int64_t nl = 0, nv = 0, nh = 0;
  uint64_t hh = 0;
  bool operator==(const ShadeDots&) const = default;
};
ShadeDots rs_shade_dots(const ShadeVec& n, const ShadeVec& l, const ShadeVec& v);
// max(N.L, 0) rounded to nearest in Q1.SHADE_NL_FRAC_BITS, at most 1.0; |N.V| likewise.
uint32_t rs_shade_nl(int64_t nl);
uint32_t rs_shade_abs_nv(int64_t nv);
// log2 x of an integer x > 0 (below 2^SHADE_LOG_IN_BITS) in 2^-SHADE_LOG_FRAC_BITS units:
// floor(log2 x) plus the SHADE_LOG2 chord over its mantissa.
int64_t rs_shade_log2(uint64_t x);
// t = -log2 x of x = N.H = nh / sqrt(hh) (dot units), in 2^-(SHADE_LOG_FRAC_BITS + 1)
// units, clamped to [0, 2^SHADE_POW_T_BITS): log2 hh + 2 SHADE_VEC_FRAC_BITS - 2 log2 nh.
uint64_t rs_shade_pow_t(int64_t nh, uint64_t hh);
// 2^-u, u in 2^-(SHADE_LOG_FRAC_BITS + 1) units, in Q1.SHADE_POW_FRAC_BITS: the SHADE_EXP2
// chord at u's fraction shifted right by floor(u) and rounded; 0 from floor(u) > 17 on.
uint32_t rs_shade_exp2(uint64_t u);
// max(N.H, 0)^shine in Q1.SHADE_POW_FRAC_BITS: 0 where nh <= 0 or hh < SHADE_HH_MIN,
// else rs_shade_exp2(shine rs_shade_pow_t(nh, hh)).
uint32_t rs_shade_pow(int64_t nh, uint64_t hh, uint32_t shine);
// A Phong channel: round(ka La + (kd nl + ks p) Le / 255) clamped to 255, every colour a
// UNORM8, nl and p in Q1.SHADE_NL_FRAC_BITS (X = 255 2^16 times that, X / 255 by its series).
uint32_t rs_shade_phong_channel(uint32_t ambient, uint32_t kd, uint32_t ks, uint32_t le, uint32_t nl, uint32_t p);
// What rs_shade computed on the way (Phong and toon; p is 0 in toon).
struct ShadeTrace {
  ShadeVec n{}, l{}, v{};
  ShadeDots dots;
  uint32_t nl = 0, nv = 0, p = 0;
};
// The shaded RGBA8 of a fragment (R in bits 7:0; alpha: the base's). ShadeGouraud (and the
// code not yet defined): base unchanged, nothing evaluated. ShadePhong: every channel by
// rs_shade_phong_channel() with kd the base's channel (kd_from_base) or the state's.
// ShadeToon: 0 where |N.V| < SHADE_TOON_EDGE, else kd where N.L > SHADE_TOON_LIT, else
// (kd + 1) >> 1.
uint32_t rs_shade(const fmt::shade_state_t& st, const fmt::shade_vec_t& n, const fmt::shade_vec_t& l,
                  const fmt::shade_vec_t& v, uint32_t base, ShadeTrace* trace = nullptr);
// A shading state from its fields (colours as RGB8 words, R in the LSBs, as rgba8_t without A).
inline fmt::shade_state_t shade_state(fmt::shade_mode_e mode, bool kd_from_base, uint32_t shine, uint32_t ambient,
                                      uint32_t kd, uint32_t ks, uint32_t le) {
  auto rgb = [](uint32_t c) {
    constexpr int cb = int(fmt::COLOR_BITS);
    constexpr uint32_t m = (1u << cb) - 1;
    fmt::shade_rgb_t t;
    t.r = c & m;
    t.g = (c >> cb) & m;
    t.b = (c >> (2 * cb)) & m;
    return t;
  };
  fmt::shade_state_t st;
  st.mode = mode;
  st.kd_from_base = kd_from_base;
  st.shine = shine;
  st.ambient = rgb(ambient);
  st.kd = rgb(kd);
  st.ks = rgb(ks);
  st.le = rgb(le);
  return st;
}

}  // namespace rs
