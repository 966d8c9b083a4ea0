// Test: rs_tex_coord, the texture coordinate unit's model, against
// double-precision (long double) references of the exact perspective mapping.
//
// * The log2 table TEX_LOG2 is the rounded log2 it says it is, and the unit's
//   log2 (floor plus the chord over the mantissa) lies within [-15, +1/2]
//   units of 2^-16 of log2 x, over every x below 2^20 and random x to 2^84.
// * The LOD's log2 error alone: affine fragments with Q = 1.0 (so du/dx =
//   2^-35 Ux exactly): |lambda - log2 rho| <= 0.62 LSB of 2^-8, rho the unit's
//   formula (max + min / 2 per axis) in real arithmetic.
// * Perspective-projected textured quads (clip-space vertices through the
//   model's rs_viewport, rs_cull, rs_setup, rs_span; the unit's input is what
//   rs_interp must deliver, rs_tex_frag_value of the planes at the pixel):
//   - u, v at every covered pixel centre within the derived bound of the exact
//     perspective-correct value A = sum l_i u_i / w_i / sum l_i / w_i (l_i the
//     barycentric coordinates in the snapped triangle), in LSB of s5.19:
//       |u - A| <= (w / w_min) (15/8 + 3/128 + 3/16 + 3/32) + 1/16 + 1/2,
//     w / w_min = 2^23 / R', R' the interpolated rhw (persp_test.cpp's terms,
//     plus 1/32 LSB of input rounding on U' and on Q (times A / 2^23 < 2), the
//     reciprocal's 1/16 and the final rounding's 1/2);
//   - affine mode (U', V' the planes of u, v without the rhw factor) is far
//     worse on the tilted floor; and the same unit fed rs_interp's rounded
//     outputs (no TEX_IN_FRAC_BITS) is worse than with them;
//   - lambda within Vulkan's bounds max(|du/dx|, |dv/dx|) <= rho_x <=
//     sqrt(2) (|du/dx| + |dv/dx|) (likewise y; texel units), with 1 LSB of
//     2^-8 for the log2 (0.62) and the inputs' rounding, the derivatives
//     exact (the quotient rule on the exact rational mapping); and within the
//     same of log2 of the unit's own formula on the exact derivatives. On a
//     floor (dv/dy large, du/dx not) and a wall (du/dx large, dv/dy not), both
//     axes must count: the scenes have many pixels where one axis alone would
//     pick a level more than one too fine; likewise quads facing the eye with
//     the texture stretched along one axis only. Isotropic quads facing the
//     eye, straight and rotated; constant coordinates (rho = 0) give lod_min.
#include "prec_util.hpp"

#include "host/to_hardware.hpp"

#include <sstream>

namespace rs::prec {
namespace {

using fmt::tex_coord_t;
using fmt::tex_frag_t;
using fmt::tex_state_t;
using ld = long double;
using u128 = unsigned __int128;

constexpr ld kLsb = 1.0L / (1 << 19);  // one LSB of s5.19, in u
constexpr int kLod = 1 << fmt::LOD_FRAC_BITS;

tex_state_t make_state(fmt::tex_proj_e proj, int log2_w, int log2_h) {
  tex_state_t s;
  s.proj = proj;
  s.log2_w = uint64_t(log2_w);
  s.log2_h = uint64_t(log2_h);
  s.lod_bias = 0;
  s.lod_min = -(int64_t(1) << (fmt::LOD_BITS - 1));
  s.lod_max = (int64_t(1) << (fmt::LOD_BITS - 1)) - 1;
  return s;
}

TEST(PrecTexCoord, Log2TableIsRoundedLog2) {
  for (size_t i = 0; i < size_t(fmt::TEX_LOG2_ENTRIES); ++i) {
    const ld exact = std::ldexp(std::log2(1.0L + ld(i) / ld(1 << fmt::TEX_LOG2_SEG_BITS)), fmt::TEX_LOG2_FRAC_BITS);
    EXPECT_EQ(fmt::TEX_LOG2_VAL[i], int64_t(std::floor(exact + 0.5L))) << "entry " << i;
  }
  EXPECT_EQ(fmt::TEX_LOG2_ENTRIES, (1 << fmt::TEX_LOG2_SEG_BITS) + 1);
}

TEST(PrecTexCoord, Log2WithinItsBound) {
  ld lo = 0, hi = 0;
  auto check = [&](u128 x) {
    const ld ref = std::ldexp(std::log2(ld(uint64_t(x >> 64)) * 18446744073709551616.0L + ld(uint64_t(x))),
                              fmt::TEX_LOG2_FRAC_BITS);
    const ld d = ld(rs_tex_log2(x)) - ref;
    lo = std::min(lo, d);
    hi = std::max(hi, d);
    ASSERT_GE(d, -15.0L) << "x = " << to_string(i128(x));
    ASSERT_LE(d, 0.5L) << "x = " << to_string(i128(x));
  };
  for (uint64_t x = 1; x < (uint64_t(1) << 20); ++x) check(x);
  std::mt19937_64 rng(test_seed(0x7e1092));
  for (int i = 0; i < 2000000; ++i) {
    const int bits = 1 + int(rng() % uint64_t(fmt::TEX_RHO_BITS));
    u128 x = (u128(rng()) << 64) | rng();
    x &= (u128(1) << bits) - 1;
    check(x | (u128(1) << (bits - 1)));
    if (::testing::Test::HasFatalFailure()) return;
  }
  std::printf("[tex log2] rs_tex_log2 - 2^16 log2 x in [%.3Lf, %.3Lf] units of 2^-16 (bound [-15, 0.5])\n", lo, hi);
  EXPECT_LT(lo, -8.0L) << "the chord's error should show";
}

// rho of one axis by the unit's formula, in reals.
ld axis_rho(ld a, ld b) { return std::max(a, b) + std::min(a, b) / 2; }

TEST(PrecTexCoord, LodLog2ErrorAlone) {
  std::mt19937_64 rng(test_seed(0x7e1093));
  ld lo = 0, hi = 0;
  int zero = 0;
  for (int n = 0; n < 400000; ++n) {
    const int lw = int(rng() % uint64_t(fmt::TEX_LOG2_MAX + 1)), lh = int(rng() % uint64_t(fmt::TEX_LOG2_MAX + 1));
    const tex_state_t st = make_state(fmt::tex_proj_e::TexAffine, lw, lh);
    tex_frag_t f{};
    f.u = rng() % (uint64_t(1) << fmt::TEX_IN_BITS);
    f.v = rng() % (uint64_t(1) << fmt::TEX_IN_BITS);
    f.q = rng() % (uint64_t(1) << fmt::TEX_IN_BITS);  // ignored in affine mode
    int64_t g[4];
    for (int64_t& x : g) {
      const int bits = int(rng() % 40);
      x = int64_t(rng() % (uint64_t(1) << bits)) * (rng() % 2 ? 1 : -1);
    }
    f.u_dx = g[0];
    f.u_dy = g[1];
    f.v_dx = g[2];
    f.v_dy = g[3];
    f.q_dx = int64_t(rng() >> 20);  // ignored in affine mode
    f.q_dy = -int64_t(rng() >> 20);
    const tex_coord_t t = rs_tex_coord(st, f);
    // du/dx = 2^-35 Ux (U' in 2^-19 u, the gradient 2^-16 of that per pixel), in texels 2^lw.
    auto tx = [&](int64_t gr, int l) { return std::ldexp(std::fabs(ld(gr)), l - 35); };
    const ld rho = std::max(axis_rho(tx(g[0], lw), tx(g[2], lh)), axis_rho(tx(g[1], lw), tx(g[3], lh)));
    if (rho == 0) {
      EXPECT_EQ(t.lod, st.lod_min) << "rho = 0 gives lod_min";
      ++zero;
      continue;
    }
    const ld d = ld(t.lod) - std::log2(rho) * kLod;
    lo = std::min(lo, d);
    hi = std::max(hi, d);
    ASSERT_LE(std::fabs(d), 0.62L) << "lambda " << t.lod << " against log2 rho " << std::log2(rho) << ", "
                                   << f.describe();
  }
  std::printf("[tex lod] lambda - 2^8 log2 rho in [%.3Lf, %.3Lf] LSB (bound 0.62), %d with rho = 0\n", lo, hi, zero);
  EXPECT_GT(zero, 0);
}

// ---------------------------------------------------------------------------
// Quads through the model's front end.

struct QuadVertex {
  ld x, y, z;  // eye space, looking down -z
  ld u, v;     // texture coordinates
};

// Eye space to the clip-space fixed point (a perspective with focal length 1.2, square
// viewport), the texture rows from u, v as the host feeds them.
fmt::clip_vtx_t to_clip(const QuadVertex& q) {
  const ld one = std::ldexp(1.0L, int(fmt::CLIP_FRAC_BITS));
  const ld w = -q.z;
  fmt::clip_vtx_t c{};
  c.x = std::llround(1.2L * q.x * one);
  c.y = std::llround(1.2L * q.y * one);
  c.w = std::llround(w * one);
  c.z = std::llround(0.5L * w * one);
  for (size_t k = 0; k < size_t(fmt::NUM_ATTRS); ++k) {
    c.attr[k] = 0;
    if (fmt::ATTR_GROUP[k] == fmt::attr_group_e::AttrTexcoord)
      c.attr[k] = texcoord_to_vertex(double(fmt::ATTR_COMP[k] == 0 ? q.u : q.v));
  }
  return c;
}

// The vertex's texture coordinate as the row holds it (the quantized u + 16, back to u).
ld vertex_coord(const fmt::clip_vtx_t& c, int comp) {
  const int k = attr_row(fmt::attr_group_e::AttrTexcoord, comp);
  return (ld(c.attr[size_t(k)]) - ld(fmt::TEX_COORD_BIAS)) * kLsb;
}

struct QuadStats {
  uint64_t pixels = 0;
  ld worst_persp = 0;       // |u - A| in LSB, perspective, F = TEX_IN_FRAC_BITS
  ld worst_rel = 0;         // of the derived bound
  ld worst_ratio = 0;       // w / w_min at the worst pixel
  ld worst_f0 = 0;          // the same unit fed rs_interp's rounded outputs
  ld worst_affine = 0;      // affine mode, on the linear planes
  ld worst_lod_formula = 0; // |lambda - log2 rho(exact derivatives)| in LSB
  ld lod_below = 0, lod_above = 0;  // the worst excursions beyond the Vulkan bounds' log2 (<= 0: inside)
  uint64_t aniso_x = 0, aniso_y = 0;  // pixels where the other axis alone picks a level > 1 too fine
  uint64_t lod_checked = 0;
};

constexpr ld kUvTerms = 15.0L / 8 + 3.0L / 128 + 3.0L / 16 + 3.0L / 32;
constexpr ld kLodTol = 1.0L;  // LSB of 2^-8: the log2's 0.62 and the inputs' rounding

// Draws the two triangles (0, 1, 2), (0, 2, 3) of quad q into a 256 x 256 viewport and checks
// every covered pixel; lw, lh the texture's log2 sides.
void check_quad(const std::array<QuadVertex, 4>& q, int lw, int lh, QuadStats& st, bool affine_too) {
  const cfg_t cfg = make_test_cfg(256, 256);
  const size_t ku = size_t(attr_row(fmt::attr_group_e::AttrTexcoord, 0));
  const size_t kv = size_t(attr_row(fmt::attr_group_e::AttrTexcoord, 1));
  const size_t kq = size_t(fmt::ATTR_RHW);
  const tex_state_t persp = make_state(fmt::tex_proj_e::TexPersp, lw, lh);
  const tex_state_t affine = make_state(fmt::tex_proj_e::TexAffine, lw, lh);
  for (const auto& idx : {std::array<int, 3>{0, 1, 2}, std::array<int, 3>{0, 2, 3}}) {
    fmt::clip_tri_t t{};
    t.tri_id = 0;
    for (int i = 0; i < 3; ++i) t.v[i] = to_clip(q[size_t(idx[size_t(i)])]);
    const auto s = rs_viewport(cfg, t);
    ASSERT_TRUE(s.has_value());
    // The screen-linear version for affine mode: the rows' vertex values without rhw.
    fmt::screen_tri_t lin = *s;
    for (int i = 0; i < 3; ++i) {
      lin.v[i].attr[ku] = t.v[i].attr[ku];
      lin.v[i].attr[kv] = t.v[i].attr[kv];
    }
    const Raster r = raster_setup(cfg, *s);
    const Raster rl = raster_setup(cfg, lin);
    if (!r.setup) continue;
    ASSERT_TRUE(rl.setup.has_value());
    ASSERT_EQ(r.spans.size(), rl.spans.size());
    const auto& v = s->v;
    const i128 area2 =
        (i128(v[1].x) - v[0].x) * (i128(v[2].y) - v[0].y) - (i128(v[2].x) - v[0].x) * (i128(v[1].y) - v[0].y);
    const ld sgn = area2 < 0 ? -1 : 1;
    ld W[3], U[3], V[3], Ex[3], Ey[3];
    for (int i = 0; i < 3; ++i) {
      W[i] = ld(t.v[(i + 1) % 3].w) * ld(t.v[(i + 2) % 3].w);
      U[i] = vertex_coord(t.v[i], 0);
      V[i] = vertex_coord(t.v[i], 1);
      const auto& p = v[(i + 1) % 3];
      const auto& o = v[(i + 2) % 3];
      Ex[i] = sgn * ld(1 << fmt::SUBPIX_BITS) * ld(p.y - o.y);  // dE_i / dx per pixel
      Ey[i] = sgn * ld(1 << fmt::SUBPIX_BITS) * ld(o.x - p.x);
    }
    auto frag_of = [&](const span_t& sp, size_t m, const fmt::setup_tri_t& set, bool rounded) {
      auto at = [&](size_t k) {
        const int64_t P = fmt::sign_extend(uint64_t(sp.start[k] + int64_t(m) * sp.grad[k]), fmt::ATTR_BITS);
        if (!rounded) return rs_tex_frag_value(P);
        return uint64_t(rs_interp_to_unorm(P, int(fmt::ATTR_OUT_BITS[k]))) << fmt::TEX_IN_FRAC_BITS;
      };
      tex_frag_t f;
      f.u = at(ku);
      f.v = at(kv);
      f.q = at(kq);
      f.u_dx = set.plane[ku].a;
      f.u_dy = set.plane[ku].b;
      f.v_dx = set.plane[kv].a;
      f.v_dy = set.plane[kv].b;
      f.q_dx = set.plane[kq].a;
      f.q_dy = set.plane[kq].b;
      return f;
    };
    std::vector<frag_t> frags;
    for (size_t n = 0; n < r.spans.size(); ++n) {
      const span_t& sp = r.spans[n];
      frags.clear();
      rs_interp(sp, frags);
      const ld Py = ld(centre(int64_t(sp.y)));
      for (size_t m = 0; m < frags.size(); ++m) {
        const ld Px = ld(centre(int64_t(frags[m].x)));
        ld E[3];
        for (int i = 0; i < 3; ++i) {
          const auto& p = v[(i + 1) % 3];
          const auto& o = v[(i + 2) % 3];
          E[i] = sgn * ((ld(p.x) - Px) * (ld(o.y) - Py) - (ld(p.y) - Py) * (ld(o.x) - Px));
        }
        ld D = 0, Nu = 0, Nv = 0, Dx = 0, Dy = 0, Nux = 0, Nuy = 0, Nvx = 0, Nvy = 0;
        for (int i = 0; i < 3; ++i) {
          D += E[i] * W[i];
          Nu += E[i] * W[i] * U[i];
          Nv += E[i] * W[i] * V[i];
          Dx += Ex[i] * W[i];
          Dy += Ey[i] * W[i];
          Nux += Ex[i] * W[i] * U[i];
          Nuy += Ey[i] * W[i] * U[i];
          Nvx += Ex[i] * W[i] * V[i];
          Nvy += Ey[i] * W[i] * V[i];
        }
        const ld Au = Nu / D, Av = Nv / D;
        // Perspective-correct, the unit's input as rs_interp must deliver it.
        const tex_frag_t f = frag_of(sp, m, *r.setup, false);
        TexCoordTrace tr;
        const tex_coord_t tc = rs_tex_coord(persp, f, &tr);
        const ld Rp = ld(fmt::sign_extend(uint64_t(sp.start[kq] + int64_t(m) * sp.grad[kq]), fmt::ATTR_BITS)) /
                      ld(1 << fmt::ATTR_FRAC_BITS);
        const ld ratio = ld(1 << fmt::RHW_FRAC_BITS) / Rp;
        const ld bound = ratio * kUvTerms + 1.0L / 16 + 0.5L;
        const ld eu = std::fabs(ld(tc.u) - Au / kLsb), ev = std::fabs(ld(tc.v) - Av / kLsb);
        const ld e = std::max(eu, ev);
        if (e > st.worst_persp) {
          st.worst_persp = e;
          st.worst_ratio = ratio;
        }
        st.worst_rel = std::max(st.worst_rel, e / bound);
        ASSERT_LE(e, bound) << "u " << tc.u << " v " << tc.v << " against " << Au / kLsb << ", " << Av / kLsb
                            << " LSB at pixel (" << frags[m].x << ", " << sp.y << "), w / w_min " << ratio;
        // rs_interp's rounded outputs instead.
        const tex_coord_t t0 = rs_tex_coord(persp, frag_of(sp, m, *r.setup, true));
        st.worst_f0 = std::max({st.worst_f0, std::fabs(ld(t0.u) - Au / kLsb), std::fabs(ld(t0.v) - Av / kLsb)});
        if (affine_too) {
          const tex_coord_t ta = rs_tex_coord(affine, frag_of(rl.spans[n], m, *rl.setup, false));
          st.worst_affine =
              std::max({st.worst_affine, std::fabs(ld(ta.u) - Au / kLsb), std::fabs(ld(ta.v) - Av / kLsb)});
        }
        // LOD: the exact derivatives by the quotient rule, in texels per pixel.
        const ld ux = std::ldexp(std::fabs((Nux * D - Nu * Dx) / (D * D)), lw);
        const ld uy = std::ldexp(std::fabs((Nuy * D - Nu * Dy) / (D * D)), lw);
        const ld vx = std::ldexp(std::fabs((Nvx * D - Nv * Dx) / (D * D)), lh);
        const ld vy = std::ldexp(std::fabs((Nvy * D - Nv * Dy) / (D * D)), lh);
        const ld lo = std::max(std::max(ux, vx), std::max(uy, vy));
        const ld hi = std::sqrt(2.0L) * std::max(ux + vx, uy + vy);
        const ld lam = ld(tc.lod);
        const ld lo_l = std::log2(lo) * kLod, hi_l = std::log2(hi) * kLod;
        st.lod_below = std::max(st.lod_below, lo_l - lam);
        st.lod_above = std::max(st.lod_above, lam - hi_l);
        ASSERT_GE(lam, lo_l - kLodTol) << "lambda below the Vulkan bound at (" << frags[m].x << ", " << sp.y << ")";
        ASSERT_LE(lam, hi_l + kLodTol) << "lambda above the Vulkan bound at (" << frags[m].x << ", " << sp.y << ")";
        const ld formula = std::log2(std::max(axis_rho(ux, vx), axis_rho(uy, vy))) * kLod;
        st.worst_lod_formula = std::max(st.worst_lod_formula, std::fabs(lam - formula));
        ASSERT_LE(std::fabs(lam - formula), kLodTol) << "lambda " << lam << " against " << formula << " at ("
                                                     << frags[m].x << ", " << sp.y << ")";
        // One axis alone would pick a level more than one too fine.
        const ld only_x = std::log2(std::sqrt(2.0L) * (ux + vx)), only_y = std::log2(std::sqrt(2.0L) * (uy + vy));
        st.aniso_x += lam / kLod > only_x + 1;
        st.aniso_y += lam / kLod > only_y + 1;
        ++st.lod_checked;
        ++st.pixels;
      }
    }
  }
}

void print(const char* name, const QuadStats& s) {
  std::printf("[tex %s] %llu pixels: |u - A| <= %.3Lf LSB of s5.19 (at w / w_min = %.1Lf), %.3Lf of the bound; "
              "rs_interp's rounded outputs %.3Lf LSB; affine %.1Lf LSB\n"
              "  lambda beyond the Vulkan bounds by at most %.3Lf below / %.3Lf above (LSB of 2^-8, <= 0: inside), "
              "against the formula on exact derivatives %.3Lf; pixels where x alone / y alone picks > 1 level too "
              "fine: %llu / %llu\n",
              name, (unsigned long long)s.pixels, s.worst_persp, s.worst_ratio, s.worst_rel, s.worst_f0,
              s.worst_affine, s.lod_below, s.lod_above, s.worst_lod_formula, (unsigned long long)s.aniso_x,
              (unsigned long long)s.aniso_y);
}

// A floor y = -1 receding from z = -1.5 to -60: u across (x), v along the depth. dv/dy is
// large in the distance, du/dx is not.
TEST(PrecTexCoord, FloorPerspectiveAndAnisotropicLod) {
  QuadStats s;
  const std::array<QuadVertex, 4> q = {QuadVertex{-1, -1, -1.5L, 0, -8}, QuadVertex{1, -1, -1.5L, 1, -8},
                                       QuadVertex{1, -1, -60, 1, 15}, QuadVertex{-1, -1, -60, 0, 15}};
  check_quad(q, 8, 8, s, true);
  if (HasFatalFailure()) return;
  print("floor", s);
  EXPECT_GT(s.pixels, 5000u);
  EXPECT_GT(s.worst_ratio, 1.0L);
  EXPECT_GT(s.worst_affine, 50 * s.worst_persp) << "affine must be measurably worse on a tilted plane";
  EXPECT_GT(s.worst_affine, 10000.0L);
  EXPECT_GT(s.worst_f0, s.worst_persp) << "the more fraction bits, the better";
  EXPECT_GT(s.aniso_x, s.pixels / 10) << "the floor needs the y axis: dv/dy is large";
}

// A wall x = 1 receding to the right: u along the depth, v up. du/dx large, dv/dy not.
TEST(PrecTexCoord, WallPerspectiveAndAnisotropicLod) {
  QuadStats s;
  const std::array<QuadVertex, 4> q = {QuadVertex{1, -1, -1.5L, -4, 0}, QuadVertex{1, -1, -60, 12, 0},
                                       QuadVertex{1, 1, -60, 12, 2}, QuadVertex{1, 1, -1.5L, -4, 2}};
  check_quad(q, 10, 6, s, true);
  if (HasFatalFailure()) return;
  print("wall", s);
  EXPECT_GT(s.pixels, 5000u);
  EXPECT_GT(s.worst_affine, 50 * s.worst_persp);
  EXPECT_GT(s.aniso_y, s.pixels / 10) << "the wall needs the x axis: du/dx is large";
}

// Quads facing the eye (constant w): the LOD is isotropic, u, v linear. Straight, rotated
// by 45 degrees in the texture, and at several scales and depths.
TEST(PrecTexCoord, IsotropicQuadsFacingTheEye) {
  QuadStats s;
  for (ld depth : {1.5L, 3.0L, 7.0L}) {
    for (ld scale : {0.25L, 1.0L, 6.0L}) {
      const std::array<QuadVertex, 4> straight = {
          QuadVertex{-1, -1, -depth, 0, 0}, QuadVertex{1, -1, -depth, scale, 0},
          QuadVertex{1, 1, -depth, scale, scale}, QuadVertex{-1, 1, -depth, 0, scale}};
      check_quad(straight, 9, 9, s, false);
      const ld h = scale / 2;
      const std::array<QuadVertex, 4> rotated = {
          QuadVertex{-1, -1, -depth, 0, h}, QuadVertex{1, -1, -depth, h, 0},
          QuadVertex{1, 1, -depth, 2 * h, h}, QuadVertex{-1, 1, -depth, h, 2 * h}};
      check_quad(rotated, 7, 7, s, false);
      if (HasFatalFailure()) return;
    }
  }
  print("isotropic", s);
  EXPECT_GT(s.pixels, 10000u);
}

// A quad facing the eye with its texture stretched along one axis only: v runs 16 times
// as fast as u, so dv/dy sets the level and du/dx (the x axis alone) would pick one four
// levels too fine; and the same with the stretch along u (du/dx sets it).
TEST(PrecTexCoord, StretchedQuadsFacingTheEye) {
  QuadStats sv, su;
  const std::array<QuadVertex, 4> along_v = {QuadVertex{-1, -1, -2, 0, 0}, QuadVertex{1, -1, -2, 0.25L, 0},
                                             QuadVertex{1, 1, -2, 0.25L, 4}, QuadVertex{-1, 1, -2, 0, 4}};
  check_quad(along_v, 9, 9, sv, false);
  if (HasFatalFailure()) return;
  const std::array<QuadVertex, 4> along_u = {QuadVertex{-1, -1, -2, 0, 0}, QuadVertex{1, -1, -2, 4, 0},
                                             QuadVertex{1, 1, -2, 4, 0.25L}, QuadVertex{-1, 1, -2, 0, 0.25L}};
  check_quad(along_u, 9, 9, su, false);
  if (HasFatalFailure()) return;
  print("stretched v", sv);
  print("stretched u", su);
  EXPECT_EQ(sv.aniso_x, sv.pixels) << "x alone is too fine everywhere when v is stretched along y";
  EXPECT_EQ(su.aniso_y, su.pixels) << "y alone is too fine everywhere when u is stretched along x";
}

// Constant texture coordinates on a triangle facing the eye: every plane gradient is 0
// (the numerators vanish), rho = 0 and lambda = lod_min, whatever the bias.
TEST(PrecTexCoord, ConstantCoordinatesGiveLodMin) {
  const cfg_t cfg = make_test_cfg(64, 64);
  const std::array<QuadVertex, 3> tri = {QuadVertex{-1, -1, -4, 0.5L, 0.25L}, QuadVertex{1, -1, -4, 0.5L, 0.25L},
                                         QuadVertex{0, 1, -4, 0.5L, 0.25L}};
  fmt::clip_tri_t t{};
  for (int i = 0; i < 3; ++i) t.v[i] = to_clip(tri[size_t(i)]);
  const auto s = rs_viewport(cfg, t);
  ASSERT_TRUE(s.has_value());
  tex_state_t st = make_state(fmt::tex_proj_e::TexPersp, 11, 11);
  st.lod_min = 3 * kLod;
  st.lod_max = 9 * kLod;
  st.lod_bias = 100 * kLod;
  const size_t ku = size_t(attr_row(fmt::attr_group_e::AttrTexcoord, 0));
  const size_t kv = size_t(attr_row(fmt::attr_group_e::AttrTexcoord, 1));
  const size_t kq = size_t(fmt::ATTR_RHW);
  uint64_t n = 0;
  const Raster r = raster_setup(cfg, *s);
  ASSERT_TRUE(r.setup.has_value());
  std::vector<frag_t> frags;
  for (const span_t& sp : r.spans) {
    frags.clear();
    rs_interp(sp, frags);
    for (size_t m = 0; m < frags.size(); ++m) {
      auto at = [&](size_t k) {
        return rs_tex_frag_value(fmt::sign_extend(uint64_t(sp.start[k] + int64_t(m) * sp.grad[k]), fmt::ATTR_BITS));
      };
      tex_frag_t f;
      f.u = at(ku);
      f.v = at(kv);
      f.q = at(kq);
      f.u_dx = r.setup->plane[ku].a;
      f.u_dy = r.setup->plane[ku].b;
      f.v_dx = r.setup->plane[kv].a;
      f.v_dy = r.setup->plane[kv].b;
      f.q_dx = r.setup->plane[kq].a;
      f.q_dy = r.setup->plane[kq].b;
      const tex_coord_t tc = rs_tex_coord(st, f);
      ASSERT_EQ(tc.lod, st.lod_min) << "rho = 0 must give lod_min, whatever the bias: " << f.describe();
      ASSERT_NEAR(ld(tc.u) * kLsb, 0.5L, kLsb);
      ASSERT_NEAR(ld(tc.v) * kLsb, 0.25L, kLsb);
      ++n;
    }
  }
  EXPECT_GT(n, 100u);
}

}  // namespace
}  // namespace rs::prec
