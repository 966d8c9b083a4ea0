// Model of rtl/rs_tex_coord.sv: the texture coordinate unit, per fragment the
// perspective division u = U' / Q, v = V' / Q and the level of detail from the
// planes' gradients, the same integer operations at the same widths, stage by
// stage (the formulas and bounds are in the RTL's header and docs/texture.md,
// "Texture coordinates and level of detail").
#include <algorithm>
#include <cassert>

#include "rs_tex_coord.hpp"
#include "rs_recip.hpp"

namespace rs {

namespace {

using u128 = unsigned __int128;
using fmt::TEX_LOG2_FRAC_BITS;
using fmt::TEX_LOG2_INTERP_BITS;
using fmt::TEX_LOG2_SEG_BITS;

static_assert(fmt::TEXCOORD_BITS == fmt::TEX_COORD_INT_BITS + fmt::TEX_COORD_FRAC_BITS,
              "the texture coordinate rows hold u + 16 in TEX_COORD_INT_BITS.TEX_COORD_FRAC_BITS");
static_assert(fmt::TEX_LOG2_ENTRIES == (1 << TEX_LOG2_SEG_BITS) + 1, "a chord per segment: 2^SEG + 1 entries");
static_assert(fmt::TEX_RECIP_BITS > fmt::RHW_FRAC_BITS, "the quotient's shift is at least TEX_RECIP_BITS - 23 > 0");
static_assert(fmt::TEX_RHO_BITS <= 127 && fmt::TEX_IN_BITS + fmt::TEX_RECIP_BITS <= 64, "the model's widths");

constexpr int kMantBits = TEX_LOG2_SEG_BITS + TEX_LOG2_INTERP_BITS;  // mantissa bits below its leading one

int msb(u128 x) {
  int p = 0;
  for (int i = 0; i < 128; ++i)
    if ((x >> i) & 1) p = i;
  return p;
}

u128 magnitude(i128 v) { return v < 0 ? u128(0) - u128(v) : u128(v); }

const RecipPlan& tex_recip_plan() {
  static const RecipPlan p =
      recip_plan(int(fmt::TEX_IN_BITS), int(fmt::TEX_RECIP_BITS), recip_default_table_bits(int(fmt::TEX_RECIP_BITS)));
  return p;
}

}  // namespace

int tex_coord_latency() { return tex_recip_plan().latency + 3; }

uint64_t rs_tex_frag_value(int64_t plane_value) {
  constexpr int drop = int(fmt::ATTR_FRAC_BITS - fmt::TEX_IN_FRAC_BITS);
  const i128 r = (i128(plane_value) + (i128(1) << (drop - 1))) >> drop;
  return uint64_t(std::clamp<i128>(r, 0, (i128(1) << fmt::TEX_IN_BITS) - 1));
}

int64_t rs_tex_log2(u128 x) {
  if (x == 0) return 0;
  const int p = msb(x);
  // The mantissa: x's leading one and the kMantBits bits below it (zeros below x's end).
  const u128 m = p >= kMantBits ? x >> (p - kMantBits) : x << (kMantBits - p);
  const int idx = int((m >> TEX_LOG2_INTERP_BITS) & ((1u << TEX_LOG2_SEG_BITS) - 1));
  const int64_t f = int64_t(m & ((u128(1) << TEX_LOG2_INTERP_BITS) - 1));
  const int64_t lo = fmt::TEX_LOG2_VAL[size_t(idx)], hi = fmt::TEX_LOG2_VAL[size_t(idx) + 1];
  const int64_t chord = lo + (((hi - lo) * f) >> TEX_LOG2_INTERP_BITS);
  return (int64_t(p) << TEX_LOG2_FRAC_BITS) + chord;
}

fmt::tex_coord_t rs_tex_coord(const fmt::tex_state_t& st, const fmt::tex_frag_t& f, TexCoordTrace* trace) {
  using namespace fmt;
  const bool affine = st.proj == tex_proj_e::TexAffine;
  // Input: the divisor Q (1.0 in affine mode; 0 taken as one LSB) and its gradients.
  const uint64_t den = affine ? uint64_t(1) << (RHW_FRAC_BITS + TEX_IN_FRAC_BITS) : std::max<uint64_t>(f.q, 1);
  const int64_t qx = affine ? 0 : f.q_dx, qy = affine ? 0 : f.q_dy;
  // rs_recip: 1 / den = r 2^-shift (1 + e), -2^-(TEX_RECIP_BITS-2) < e < 0.
  const RecipResult rr = rs_recip(den, tex_recip_plan());

  // Stage A, the quotients: ub = round(2^RHW_FRAC_BITS U' / Q) = (u + 16) 2^19, saturated;
  // and log2(1 / Q) = log2(r) - shift, in 2^-16.
  const int sh = rr.shift - int(RHW_FRAC_BITS);
  const uint64_t top = (uint64_t(1) << TEXCOORD_BITS) - 1;
  auto quotient = [&](uint64_t num) {
    const uint64_t p = (num * rr.r + (uint64_t(1) << (sh - 1))) >> sh;
    return std::min(p, top);
  };
  const uint64_t ub = quotient(f.u), vb = quotient(f.v);
  const int64_t lrq = rs_tex_log2(rr.r) - (int64_t(rr.shift) << TEX_LOG2_FRAC_BITS);

  // Stage B, the derivatives' numerators N = 2^23 Ux - ub Qx (du/dx = 2^(F - 16 - 19) N / Q),
  // scaled by the texture's sides; rho_x = max + min / 2 of the u and v terms, likewise rho_y.
  const i128 nux = (i128(f.u_dx) << RHW_FRAC_BITS) - i128(ub) * qx;
  const i128 nvx = (i128(f.v_dx) << RHW_FRAC_BITS) - i128(vb) * qx;
  const i128 nuy = (i128(f.u_dy) << RHW_FRAC_BITS) - i128(ub) * qy;
  const i128 nvy = (i128(f.v_dy) << RHW_FRAC_BITS) - i128(vb) * qy;
  auto axis = [&](i128 nu, i128 nv) {
    const u128 a = magnitude(nu) << st.log2_w, b = magnitude(nv) << st.log2_h;
    return std::max(a, b) + (std::min(a, b) >> 1);
  };
  const u128 rho = std::max(axis(nux, nvx), axis(nuy, nvy));

  // Stage C: lambda = log2 rho + log2(1 / Q) + (F - ATTR_FRAC_BITS - TEX_COORD_FRAC_BITS), rounded
  // half up to LOD_FRAC_BITS; + bias; clamped to [lod_min, lod_max] (lod_max last). rho = 0:
  // lambda is -infinity, the result lod_min.
  constexpr int64_t kScale = TEX_IN_FRAC_BITS - ATTR_FRAC_BITS - TEX_COORD_FRAC_BITS;
  constexpr int kDrop = int(TEX_LOG2_FRAC_BITS - LOD_FRAC_BITS);
  const int64_t l16 = rs_tex_log2(rho) + lrq + (kScale << TEX_LOG2_FRAC_BITS);
  const int64_t lam = (l16 + (int64_t(1) << (kDrop - 1))) >> kDrop;
  int64_t lod = rho == 0 ? st.lod_min : std::max(lam + st.lod_bias, st.lod_min);
  lod = std::min(lod, st.lod_max);

  if (trace) {
    trace->ub = ub;
    trace->vb = vb;
    trace->recip_r = rr.r;
    trace->recip_shift = rr.shift;
    trace->rho = rho;
    trace->lambda16 = l16;
  }
  tex_coord_t out;
  out.u = int64_t(ub) - TEX_COORD_BIAS;
  out.v = int64_t(vb) - TEX_COORD_BIAS;
  out.lod = lod;
  return out;
}

}  // namespace rs
