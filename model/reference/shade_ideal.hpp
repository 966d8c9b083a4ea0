// The shading formula in double precision on the inputs rs_shade takes (the
// vectors decoded from their UNORMs, n = 2 u / D - 1; the state's colours as
// value / 255): the reference against which the shading unit's precision
// tests, the frames tests and the stability report hold its output.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "rs_formats.hpp"

namespace rs::shade_ref {

using fmt::shade_mode_e;
using fmt::shade_state_t;
using fmt::shade_vec_t;

inline constexpr int64_t kD = fmt::SHADE_NORMAL_ONE;

struct D3 {
  double x = 0, y = 0, z = 0;
};
inline D3 operator+(D3 a, D3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline D3 operator*(double s, D3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(D3 a, D3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline double len(D3 a) { return std::sqrt(dot(a, a)); }
inline D3 unit(D3 a) { return (1.0 / len(a)) * a; }

inline double decode(uint64_t u) { return 2.0 * double(u) / double(kD) - 1.0; }
inline D3 decode(const shade_vec_t& v) { return {decode(v.x), decode(v.y), decode(v.z)}; }
inline uint32_t chan(uint32_t rgba, int c) { return (rgba >> (8 * c)) & 255; }
inline std::array<uint32_t, 3> rgb(const fmt::shade_rgb_t& t) { return {uint32_t(t.r), uint32_t(t.g), uint32_t(t.b)}; }

// The formula in double precision: 255 c per channel (clamped to 255), and the
// quantities the bounds name.
struct Ref {
  std::array<double, 3> c{};
  double nl = 0, nv = 0, nh = 0, hl = 0;  // N.L, N.V, N.H, |L + V|
  double spec = 0;                        // max(N.H, 0)^shine
};
inline Ref ref_shade(const shade_state_t& st, const shade_vec_t& n, const shade_vec_t& l, const shade_vec_t& v, uint32_t base) {
  Ref r;
  const D3 N = unit(decode(n)), L = unit(decode(l)), V = unit(decode(v));
  r.nl = dot(N, L);
  r.nv = dot(N, V);
  r.hl = len(L + V);
  r.nh = r.hl > 0 ? dot(N, L + V) / r.hl : 0.0;
  r.spec = std::pow(std::max(r.nh, 0.0), double(st.shine));
  const auto kd_st = rgb(st.kd), ks = rgb(st.ks), le = rgb(st.le), amb = rgb(st.ambient);
  for (int c = 0; c < 3; ++c) {
    const double kd = (st.kd_from_base ? chan(base, c) : kd_st[size_t(c)]) / 255.0;
    if (st.mode == shade_mode_e::ShadePhong) {
      const double cc =
          amb[size_t(c)] / 255.0 + (kd * std::max(r.nl, 0.0) + ks[size_t(c)] / 255.0 * r.spec) * le[size_t(c)] / 255.0;
      r.c[size_t(c)] = 255.0 * std::min(cc, 1.0);
    } else {
      const double y = r.nl > 0.5 ? 1.0 : 0.5;
      r.c[size_t(c)] = std::fabs(r.nv) < 0.2 ? 0.0 : 255.0 * y * kd;
    }
  }
  return r;
}

// Where the stated bound (docs/shading.md, "Accuracy") does not judge a fragment:
// toon within kToonMargin of a threshold (the Q1.16 N.L and |N.V| may decide
// either way), Phong with |L + V| below kHMin (H ill-conditioned near L = -V).
inline constexpr double kToonMargin = 1.0 / double(int64_t(1) << fmt::SHADE_NL_FRAC_BITS);
inline constexpr double kHMin = 0x1p-8;
inline bool judged(const Ref& r, shade_mode_e mode) {
  if (mode == shade_mode_e::ShadeToon)
    return std::fabs(r.nl - 0.5) >= kToonMargin && std::fabs(std::fabs(r.nv) - 0.2) >= kToonMargin;
  return r.hl >= kHMin;
}

}  // namespace rs::shade_ref
