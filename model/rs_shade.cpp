// rs_shade: the fragment shading unit's model (rtl/rs_shade.sv, whose header
// states the arithmetic and its bounds). The same integer steps as the RTL's
// stages, at the same widths: a = 2 u - D and |a|^2 (A), the normalization of
// |a|^2 (B), the table of 1 / sqrt (C), its chord (D), the Newton-Raphson step
// (E, F, G), the normalized components (H), the dot products (I), N.L and |N.V|
// in Q1.16 and the log2 inputs normalized (J), the log2 table (K) and chords
// (L), u = s t (M), the exp2 table (N) and chord with the shift by floor(u) (O),
// then per channel W (P), X (Q) and the rounding, clamp and mode (R).
#include <algorithm>
#include <cstdlib>

#include "rs_shade.hpp"

namespace rs {

namespace {

using u128 = unsigned __int128;

constexpr int kNb = int(fmt::NORMAL_BITS);
constexpr int kSqFrac = int(fmt::SHADE_SQ_FRAC_BITS);
constexpr int kRsqSeg = int(fmt::SHADE_RSQ_SEG_BITS);
constexpr int kRsqIb = int(fmt::SHADE_RSQ_INTERP_BITS);
constexpr int kRf = int(fmt::SHADE_RSQ_FRAC_BITS);
constexpr int kVf = int(fmt::SHADE_VEC_FRAC_BITS);
constexpr int kDf = int(fmt::SHADE_DOT_FRAC_BITS);
constexpr int kLogIn = int(fmt::SHADE_LOG_IN_BITS);
constexpr int kLogSeg = int(fmt::SHADE_LOG_SEG_BITS);
constexpr int kLogIb = int(fmt::SHADE_LOG_INTERP_BITS);
constexpr int kLf = int(fmt::SHADE_LOG_FRAC_BITS);
constexpr int kExpSeg = int(fmt::SHADE_EXP_SEG_BITS);
constexpr int kExpIb = int(fmt::SHADE_EXP_INTERP_BITS);
constexpr int kEf = int(fmt::SHADE_EXP_FRAC_BITS);
constexpr int kPf = int(fmt::SHADE_POW_FRAC_BITS);
constexpr int kNlf = int(fmt::SHADE_NL_FRAC_BITS);
constexpr int kCb = int(fmt::COLOR_BITS);
constexpr uint32_t kColorMax = (1u << kCb) - 1;  // UNORM8 1.0

static_assert(kNb >= 10 && kNb <= 16, "rs_shade: NORMAL_BITS must be 10 to 16");
static_assert(kSqFrac >= kRsqSeg + kRsqIb, "the chord's weight lies inside m");
static_assert(kLogIn - 1 >= kLogSeg + kLogIb, "the log2 chord's weight lies inside X");
static_assert(kLf + 1 >= kExpSeg + kExpIb, "the exp2 chord's weight lies inside f");
static_assert(kRf > kVf && kEf >= kPf, "the shifts are right shifts");
static_assert(fmt::SHADE_POW_FRAC_BITS == fmt::SHADE_NL_FRAC_BITS, "W takes nl and p in one format");

int bit_length(uint64_t x) { return x ? 64 - __builtin_clzll(x) : 0; }
uint64_t mask(int bits) { return bits >= 64 ? ~uint64_t(0) : (uint64_t(1) << bits) - 1; }

}  // namespace

ShadeRsqrt rs_shade_rsqrt(uint64_t sq) {
  ShadeRsqrt r;
  // B: k = floor(floor(log2 sq) / 2) (sq >= 1), m = sq / 4^k in [1, 4) as Q2.SHADE_SQ_FRAC_BITS.
  r.k = (std::max(bit_length(sq), 1) - 1) / 2;
  r.m = sq << (kSqFrac - 2 * r.k);
  // C: the segment j of m - 1, the chord's weight w and its two ends.
  const int j = int(r.m >> (kSqFrac - kRsqSeg)) - (1 << kRsqSeg);
  const uint64_t w = (r.m >> (kSqFrac - kRsqSeg - kRsqIb)) & mask(kRsqIb);
  const uint64_t lo = uint64_t(fmt::SHADE_RSQ_VAL[size_t(j)]);
  const uint64_t dy = lo - uint64_t(fmt::SHADE_RSQ_VAL[size_t(j) + 1]);
  // D: the chord (decreasing): y0 = lo - dy w.
  r.y0 = lo - ((dy * w) >> kRsqIb);
  // E, F, G: y1 = y0 (3 - m y0^2) / 2, each product truncated to SHADE_RSQ_FRAC_BITS.
  const uint64_t q = (r.y0 * r.y0) >> kRf;
  const uint64_t mq = uint64_t((u128(r.m) * q) >> kSqFrac);
  const uint64_t e = (uint64_t(3) << kRf) - mq;
  r.y1 = uint64_t((u128(r.y0) * e) >> (kRf + 1));
  return r;
}

ShadeVec rs_shade_normalize(const fmt::shade_vec_t& v) {
  const int64_t d = fmt::SHADE_NORMAL_ONE;
  const std::array<int64_t, 3> a = {2 * int64_t(v.x) - d, 2 * int64_t(v.y) - d, 2 * int64_t(v.z) - d};
  uint64_t sq = 0;
  for (int64_t c : a) sq += uint64_t(c * c);
  const ShadeRsqrt r = rs_shade_rsqrt(sq);
  // H: c = round(|a| y1 2^(SHADE_VEC_FRAC_BITS - SHADE_RSQ_FRAC_BITS - k)) with a's sign.
  const int sh = kRf + r.k - kVf;
  ShadeVec out;
  for (size_t i = 0; i < 3; ++i) {
    const uint64_t mag = uint64_t(std::llabs(a[i])) * r.y1;
    const int64_t c = int64_t((mag + (uint64_t(1) << (sh - 1))) >> sh);
    out[i] = a[i] < 0 ? -c : c;
  }
  return out;
}

ShadeDots rs_shade_dots(const ShadeVec& n, const ShadeVec& l, const ShadeVec& v) {
  ShadeDots d;
  for (size_t i = 0; i < 3; ++i) {
    const int64_t h = l[i] + v[i];
    d.nl += n[i] * l[i];
    d.nv += n[i] * v[i];
    d.hh += uint64_t(h * h);
  }
  d.nh = d.nl + d.nv;
  return d;
}

uint32_t rs_shade_nl(int64_t nl) {
  if (nl <= 0) return 0;
  const int sh = kDf - kNlf;
  const uint64_t r = (uint64_t(nl) + (uint64_t(1) << (sh - 1))) >> sh;
  return uint32_t(std::min<uint64_t>(r, uint64_t(1) << kNlf));
}

uint32_t rs_shade_abs_nv(int64_t nv) {
  const int sh = kDf - kNlf;
  return uint32_t((uint64_t(std::llabs(nv)) + (uint64_t(1) << (sh - 1))) >> sh);
}

int64_t rs_shade_log2(uint64_t x) {
  // J: e = floor(log2 x), x's leading one moved to bit SHADE_LOG_IN_BITS - 1.
  const int e = bit_length(x) - 1;
  const uint64_t mx = x << (kLogIn - 1 - e);
  // K: the segment i below the leading one, the chord's weight w.
  const size_t i = size_t((mx >> (kLogIn - 1 - kLogSeg)) & mask(kLogSeg));
  const uint64_t w = (mx >> (kLogIn - 1 - kLogSeg - kLogIb)) & mask(kLogIb);
  const int64_t lo = fmt::SHADE_LOG2_VAL[i];
  const int64_t dl = fmt::SHADE_LOG2_VAL[i + 1] - lo;
  // L: e + the chord.
  return (int64_t(e) << kLf) + lo + ((dl * int64_t(w)) >> kLogIb);
}

uint64_t rs_shade_pow_t(int64_t nh, uint64_t hh) {
  // 2 t 2^LF = log2 hh + 2 SHADE_VEC_FRAC_BITS - 2 log2 nh, in 2^-(LF + 1) units of t.
  const int64_t t = rs_shade_log2(hh) + (int64_t(2 * kVf) << kLf) - 2 * rs_shade_log2(uint64_t(nh));
  return uint64_t(std::clamp<int64_t>(t, 0, int64_t(mask(int(fmt::SHADE_POW_T_BITS)))));
}

uint32_t rs_shade_exp2(uint64_t u) {
  // N: I = floor(u), f = u - I with SHADE_LOG_FRAC_BITS + 1 bits, its segment j and weight w.
  const uint64_t big_i = u >> (kLf + 1);
  if (big_i > uint64_t(kPf + 1)) return 0;
  const uint64_t f = u & mask(kLf + 1);
  const size_t j = size_t(f >> (kLf + 1 - kExpSeg));
  const uint64_t w = (f >> (kLf + 1 - kExpSeg - kExpIb)) & mask(kExpIb);
  const uint64_t lo = uint64_t(fmt::SHADE_EXP2_VAL[j]);
  const uint64_t de = lo - uint64_t(fmt::SHADE_EXP2_VAL[j + 1]);
  // O: the chord (decreasing), shifted right by I and rounded to Q1.SHADE_POW_FRAC_BITS.
  const uint64_t ev = lo - ((de * w) >> kExpIb);
  const int sh = kEf - kPf + int(big_i);
  return uint32_t((ev + (uint64_t(1) << (sh - 1))) >> sh);
}

uint32_t rs_shade_pow(int64_t nh, uint64_t hh, uint32_t shine) {
  if (nh <= 0 || hh < uint64_t(fmt::SHADE_HH_MIN)) return 0;
  // M: u = s t.
  return rs_shade_exp2(rs_shade_pow_t(nh, hh) * shine);
}

uint32_t rs_shade_phong_channel(uint32_t ambient, uint32_t kd, uint32_t ks, uint32_t le, uint32_t nl, uint32_t p) {
  // P, Q: W = kd nl + ks p, X = W Le + 255 2^16 ka La.
  const uint64_t w = uint64_t(kd) * nl + uint64_t(ks) * p;
  const uint64_t x = w * le + uint64_t(ambient) * (uint64_t(kColorMax) << kNlf);
  // R: X / 255 by its series in 2^-8, rounded at 2^-SHADE_OUT_SHIFT, clamped.
  const uint64_t y = x + (x >> kCb) + (x >> (2 * kCb)) + (x >> (3 * kCb));
  const uint64_t c = (y + (uint64_t(1) << (fmt::SHADE_OUT_SHIFT - 1))) >> fmt::SHADE_OUT_SHIFT;
  return uint32_t(std::min<uint64_t>(c, kColorMax));
}

uint32_t rs_shade(const fmt::shade_state_t& st, const fmt::shade_vec_t& n, const fmt::shade_vec_t& l,
                  const fmt::shade_vec_t& v, uint32_t base, ShadeTrace* trace) {
  using fmt::shade_mode_e;
  const bool phong = st.mode == shade_mode_e::ShadePhong, toon = st.mode == shade_mode_e::ShadeToon;
  if (!phong && !toon) return base;  // Gouraud and the code not yet defined: nothing evaluated
  const ShadeVec nn = rs_shade_normalize(n), ln = rs_shade_normalize(l), vn = rs_shade_normalize(v);
  const ShadeDots d = rs_shade_dots(nn, ln, vn);
  const uint32_t nl = rs_shade_nl(d.nl), nv = rs_shade_abs_nv(d.nv);
  const uint32_t p = phong ? rs_shade_pow(d.nh, d.hh, uint32_t(st.shine)) : 0;
  if (trace) *trace = {nn, ln, vn, d, nl, nv, p};
  const std::array<uint32_t, 3> kd_state = {uint32_t(st.kd.r), uint32_t(st.kd.g), uint32_t(st.kd.b)};
  const std::array<uint32_t, 3> ks = {uint32_t(st.ks.r), uint32_t(st.ks.g), uint32_t(st.ks.b)};
  const std::array<uint32_t, 3> le = {uint32_t(st.le.r), uint32_t(st.le.g), uint32_t(st.le.b)};
  const std::array<uint32_t, 3> amb = {uint32_t(st.ambient.r), uint32_t(st.ambient.g), uint32_t(st.ambient.b)};
  const bool lit = nl > uint32_t(fmt::SHADE_TOON_LIT), outline = nv < uint32_t(fmt::SHADE_TOON_EDGE);
  uint32_t out = base & (kColorMax << (3 * kCb));  // alpha: the base's
  for (size_t c = 0; c < 3; ++c) {
    const uint32_t kd = st.kd_from_base ? (base >> (kCb * int(c))) & kColorMax : kd_state[c];
    uint32_t y;
    if (phong)
      y = rs_shade_phong_channel(amb[c], kd, ks[c], le[c], nl, p);
    else
      y = outline ? 0 : lit ? kd : (kd + 1) >> 1;  // y kd, 1/2 kd rounded half up
    out |= y << (kCb * int(c));
  }
  return out;
}

}  // namespace rs
