// Test: 1/w past the viewport and perspective-correct interpolation, against
// exact integer and rational references.
//
// * rhw: rs_viewport's rhw_i = round(2^RHW_FRAC_BITS w_min / w_i), w_min the
//   least w of the triangle, is the round-half-up of the exact rational: within
//   1/2 LSB, and exactly 1.0 at the nearest vertex.
// * The InterpPersp product round(a rhw / 2^RHW_FRAC_BITS) is correctly rounded
//   (half up), at ties too; through rs_viewport for every InterpPersp row of
//   the build's attribute set.
// * The perspective-correct quotient at every pixel centre a triangle covers:
//   Q = 2^RHW_FRAC_BITS P / R, P and R the interpolator's registers of a
//   perspective row (a rhw, interpolated) and of the RHW row (rhw), against
//   the exact perspective-correct value of the projected triangle,
//     A = sum_i l_i a_i / w_i / sum_i l_i / w_i,
//   l_i the barycentric coordinates of the pixel centre in the snapped
//   triangle, a_i and w_i the vertex's input value and exact w. The bound,
//   in the row's vertex LSBs (f = its vtx_frac; R' = R / 2^16, rhw units):
//     |Q - A| <= 2^23 (15/8 + 3/128 + (3/16) 2^f) / R'
//   With s_i = 2^23 w_min / w_i exact, rhw_i = s_i + e_i (|e_i| <= 1/2) and
//   p_i = a_i rhw_i / 2^23 + d_i (|d_i| <= 1/2), the registers are
//   P' = sum l_i p_i + n_p and R' = sum l_i rhw_i + n_r, with the
//   interpolator's |n_p| <= 3/16 output LSB + 2^-31 2^(24-f) (interp_test.cpp's
//   bound: the reciprocal of area2 adds 2^-AREA_RECIP_ERR_BITS times the plane's
//   rise, below 2^(24-f) output LSB) = (3/16) 2^f + 1/128 vertex LSB and
//   |n_r| <= 3/16 + 1/128; A = sum l_i a_i s_i / sum l_i s_i,
//   and 2^23 P' / R' - A = 2^23 (sum l_i (a_i - A) e_i / 2^23 + sum l_i d_i +
//   n_p - A n_r / 2^23) / R', whose terms are below 1 (|a_i - A| < 2^24, l_i
//   >= 0 summing to 1), 1/2, (3/16) 2^f + 1/128 and 3/8 + 1/64 (exactly rounded
//   gradients, before the reciprocal: 15/8 in all). 2^23 / R' is w / w_min at
//   the pixel: the error in output LSBs is about (3/16 + (15/8) 2^-f) w / w_min,
//   one LSB of rhw's 1.23 relative to the far vertex's value 2^-23 w_far / w_min.
// The quotient is checked on every InterpPersp row of the build's set straight
// from rs_viewport (U, V in default; U, V, NX, NY, NZ in wide) and on the red
// row made perspective as rs_viewport would (rs_viewport_persp on the screen
// triangle), a row with vtx_frac 16.
#include "big_int.hpp"
#include "prec_util.hpp"

#include <sstream>

namespace rs::prec {
namespace {

constexpr int kRhwBits = int(fmt::RHW_FRAC_BITS);
constexpr int64_t kRhwOne = int64_t(1) << kRhwBits;
constexpr int kPlaneFrac = int(fmt::ATTR_FRAC_BITS);

// round(a rhw / 2^23), half up, written without the model's formula.
uint64_t ref_persp(uint64_t a, uint64_t rhw) {
  const unsigned __int128 p = (unsigned __int128)a * rhw;
  const uint64_t q = uint64_t(p >> kRhwBits);
  const uint64_t r = uint64_t(p & ((unsigned __int128)(kRhwOne) - 1));
  return q + (2 * r >= uint64_t(kRhwOne) ? 1 : 0);
}

struct Gen {
  std::mt19937_64 rng;
  explicit Gen(uint64_t seed) : rng(seed) {}
  double unif(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  int64_t uni(int64_t lo, int64_t hi) { return std::uniform_int_distribution<int64_t>(lo, hi)(rng); }
  // A clip-space vertex at NDC (nx, ny, nz) with w = 2^lw, its vertex rows random in range.
  fmt::clip_vtx_t vertex(double nx, double ny, double nz, double lw) {
    fmt::clip_vtx_t v;
    const double one = std::ldexp(1.0, int(fmt::CLIP_FRAC_BITS));
    v.w = std::max<int64_t>(fmt::CLIP_W_MIN, std::llround(std::exp2(lw) * one));
    v.x = std::llround(nx * double(v.w));
    v.y = std::llround(ny * double(v.w));
    v.z = std::clamp<int64_t>(std::llround(nz * double(v.w)), -v.w, v.w);
    for (size_t k = 0; k < size_t(fmt::NUM_ATTRS); ++k) {
      const int64_t one_k = int64_t(attr_vtx_one(k));
      v.attr[k] = attr_from_vertex(k) ? uint64_t(uni(0, 7) == 0 ? uni(0, 1) * one_k : uni(0, one_k)) : 0;
    }
    return v;
  }
  // A triangle around the view volume, the vertices' log2 w spread over `spread`.
  fmt::clip_tri_t triangle(double reach, double spread, uint64_t id) {
    fmt::clip_tri_t t;
    t.tri_id = id;
    const double base = unif(-8, 12);
    for (auto& v : t.v) v = vertex(unif(-reach, reach), unif(-reach, reach), unif(-1, 1), base + unif(0, spread));
    return t;
  }
};

TEST(PrecPersp, RhwIsTheRoundedExactRatio) {
  Gen g(test_seed(0x9e7a0001));
  const int sizes[][2] = {{640, 480}, {4096, 4096}, {1, 1}};
  uint64_t checked = 0, zero = 0;
  long double worst = 0;  // |rhw - exact| in LSB
  for (const auto& sz : sizes) {
    const cfg_t cfg = make_test_cfg(sz[0], sz[1]);
    for (int n = 0; n < 20000; ++n) {
      // w spread over 2^30 at most: far vertices whose rhw rounds to 0 included.
      const fmt::clip_tri_t t = g.triangle(1.0, n % 4 == 0 ? 30.0 : 6.0, uint64_t(n));
      const auto s = rs_viewport(cfg, t);
      ASSERT_TRUE(s.has_value()) << t.describe();
      const i128 w_min = std::min({t.v[0].w, t.v[1].w, t.v[2].w});
      for (int i = 0; i < 3; ++i) {
        const i128 w = t.v[i].w;
        // round half up of 2^23 w_min / w: floor((2^24 w_min + w) / (2 w)).
        const i128 want = ((w_min << (kRhwBits + 1)) + w) / (2 * w);
        for (size_t k = 0; k < size_t(fmt::NUM_ATTRS); ++k) {
          if (fmt::ATTR_GROUP[k] != fmt::attr_group_e::AttrRhw) continue;
          const i128 rhw = i128(s->v[i].attr[k]);
          ASSERT_EQ(to_string(rhw), to_string(want)) << "vertex " << i << " of " << t.describe();
          // Within half an LSB: |rhw w - 2^23 w_min| <= w / 2.
          const i128 d = rhw * w - (w_min << kRhwBits);
          ASSERT_LE(2 * (d < 0 ? -d : d), w);
          if (w == w_min) {
            ASSERT_EQ(rhw, kRhwOne) << "the nearest vertex has rhw = 1.0 exactly";
          }
          ASSERT_LE(rhw, kRhwOne);
          worst = std::max(worst, std::fabs((long double)d / (long double)w));
          zero += rhw == 0;
          ++checked;
        }
      }
    }
  }
  std::printf("[persp rhw] %llu vertices, rhw = round(2^23 w_min / w) exactly; max |rhw - exact| %.6Lf LSB; "
              "%llu far vertices (w > 2^24 w_min) with rhw 0\n",
              (unsigned long long)checked, worst, (unsigned long long)zero);
  EXPECT_GT(checked, 100000u);
  EXPECT_GT(zero, 0u) << "the test never met the 2^24 limit of the ratio";
}

TEST(PrecPersp, ProductIsCorrectlyRounded) {
  Gen g(test_seed(0x9e7a0002));
  const uint64_t a_max = (uint64_t(1) << fmt::VTX_ATTR_BITS) - 1;
  // The product, at random and at ties (a rhw = (k + 1/2) 2^23 rounds up; one below, down).
  for (int n = 0; n < 200000; ++n) {
    const uint64_t a = uint64_t(g.uni(0, int64_t(a_max))), rhw = uint64_t(g.uni(0, kRhwOne));
    ASSERT_EQ(rs_viewport_persp(a, rhw), ref_persp(a, rhw)) << a << " " << rhw;
  }
  EXPECT_EQ(rs_viewport_persp(1, uint64_t(kRhwOne) / 2), 1u) << "1/2 rounds up";
  EXPECT_EQ(rs_viewport_persp(1, uint64_t(kRhwOne) / 2 - 1), 0u);
  EXPECT_EQ(rs_viewport_persp(3, uint64_t(kRhwOne) / 2), 2u) << "3/2 rounds up";
  EXPECT_EQ(rs_viewport_persp(a_max, uint64_t(kRhwOne)), a_max) << "rhw = 1.0 keeps a";
  EXPECT_EQ(rs_viewport_persp(a_max, 0), 0u);
  // Through rs_viewport: every InterpPersp row gets it from its input value and
  // the vertex's rhw; every other SrcVertex row passes unchanged.
  const cfg_t cfg = make_test_cfg(640, 480);
  uint64_t persp = 0;
  for (int n = 0; n < 20000; ++n) {
    const fmt::clip_tri_t t = g.triangle(1.0, 8.0, uint64_t(n));
    const auto s = rs_viewport(cfg, t);
    ASSERT_TRUE(s.has_value());
    for (int i = 0; i < 3; ++i)
      for (size_t k = 0; k < size_t(fmt::NUM_ATTRS); ++k) {
        if (!attr_from_vertex(k)) continue;
        if (fmt::ATTR_INTERP[k] == fmt::attr_interp_e::InterpPersp) {
          ASSERT_EQ(s->v[i].attr[k], ref_persp(t.v[i].attr[k], s->v[i].attr[fmt::ATTR_RHW])) << fmt::ATTR_NAME[k];
          ++persp;
        } else {
          ASSERT_EQ(s->v[i].attr[k], t.v[i].attr[k]) << fmt::ATTR_NAME[k];
        }
      }
  }
  int rows = 0;
  for (size_t k = 0; k < size_t(fmt::NUM_ATTRS); ++k) rows += fmt::ATTR_INTERP[k] == fmt::attr_interp_e::InterpPersp;
  std::printf("[persp product] %llu InterpPersp vertex values out of rs_viewport checked (%d InterpPersp rows in "
              "the attribute set)\n",
              (unsigned long long)persp, rows);
}

// One row checked for the quotient: its vertex values before the product.
struct PerspRow {
  size_t k;
  std::array<uint64_t, 3> a;
};

TEST(PrecPersp, PerspectiveCorrectQuotientAtPixelCentres) {
  Gen g(test_seed(0x9e7a0003));
  const cfg_t cfg = make_test_cfg(96, 64);
  const size_t rhw_row = size_t(fmt::ATTR_RHW);
  const size_t emulated = size_t(fmt::ATTR_R);
  ASSERT_EQ(fmt::ATTR_INTERP[emulated], fmt::attr_interp_e::InterpLinear);
  uint64_t checks = 0, real_checks = 0, tris = 0;
  long double worst_out = 0, worst_rel = 0;  // output LSB; and in units of the bound
  long double worst_ratio = 0;               // w / w_min at the worst pixel
  std::string worst_where;
  for (int n = 0; n < 3000; ++n) {
    const fmt::clip_tri_t t = g.triangle(1.3, n % 3 == 0 ? 8.0 : 3.0, uint64_t(n));
    auto s = rs_viewport(cfg, t);
    ASSERT_TRUE(s.has_value());
    std::vector<PerspRow> rows;
    for (size_t k = 0; k < size_t(fmt::NUM_ATTRS); ++k)
      if (fmt::ATTR_INTERP[k] == fmt::attr_interp_e::InterpPersp)
        rows.push_back({k, {t.v[0].attr[k], t.v[1].attr[k], t.v[2].attr[k]}});
    // The red row made perspective, as rs_viewport does an InterpPersp row.
    rows.push_back({emulated, {t.v[0].attr[emulated], t.v[1].attr[emulated], t.v[2].attr[emulated]}});
    for (int i = 0; i < 3; ++i) s->v[i].attr[emulated] = rs_viewport_persp(t.v[i].attr[emulated], s->v[i].attr[rhw_row]);
    // Edge functions of the snapped triangle, positive inside; W_i = prod_{j != i} w_j.
    const auto& v = s->v;
    const i128 area2 =
        (i128(v[1].x) - v[0].x) * (i128(v[2].y) - v[0].y) - (i128(v[2].x) - v[0].x) * (i128(v[1].y) - v[0].y);
    if (area2 == 0) continue;
    const i128 sgn = area2 < 0 ? -1 : 1;
    BigInt W[3];
    for (int i = 0; i < 3; ++i) W[i] = BigInt(t.v[(i + 1) % 3].w) * BigInt(t.v[(i + 2) % 3].w);
    bool any = false;
    raster_each(cfg, *s, [&](const span_t& sp, const std::vector<frag_t>& frags) {
      const i128 Py = centre(int64_t(sp.y));
      for (size_t m = 0; m < frags.size(); ++m) {
        const i128 Px = centre(int64_t(frags[m].x));
        BigInt E[3];
        for (int i = 0; i < 3; ++i) {
          const auto& p = v[(i + 1) % 3];
          const auto& q = v[(i + 2) % 3];
          E[i] = BigInt(((p.x - Px) * (q.y - Py) - (p.y - Py) * (q.x - Px)) * sgn);
        }
        const BigInt den = E[0] * W[0] + E[1] * W[1] + E[2] * W[2];  // > 0: l_i >= 0 inside
        // The interpolator's registers (exact: start + n grad, in 2^-16 output LSB).
        const i128 R = fmt::sign_extend(uint64_t(sp.start[rhw_row] + int64_t(m) * sp.grad[rhw_row]), fmt::ATTR_BITS);
        for (const PerspRow& row : rows) {
          const int f = int(fmt::ATTR_VTX_FRAC[row.k]);
          const i128 P = fmt::sign_extend(uint64_t(sp.start[row.k] + int64_t(m) * sp.grad[row.k]), fmt::ATTR_BITS);
          const BigInt num = E[0] * W[0] * BigInt(row.a[0]) + E[1] * W[1] * BigInt(row.a[1]) +
                             E[2] * W[2] * BigInt(row.a[2]);
          // |2^(23+f) P den - num R| <= 2^32 (243 + 24 2^f) den, the bound times R den.
          static_assert(fmt::RHW_FRAC_BITS + fmt::ATTR_FRAC_BITS == 39, "the bound's 2^32 is 2^39 / 128");
          const BigInt lhs = (BigInt(P) * BigInt(i128(1) << (kRhwBits + f)) * den - num * BigInt(R)).abs();
          const BigInt rhs = BigInt(i128(1) << 32) * BigInt(243 + 24 * (i128(1) << f)) * den;
          const long double err = lhs.to_ld() / (den.to_ld() * (long double)R);  // |Q - A| in vertex LSB
          const long double out = err / std::ldexp(1.0L, f);
          if (out > worst_out) {
            worst_out = out;
            worst_ratio = std::ldexp((long double)1, kRhwBits + kPlaneFrac) / (long double)R;
            std::ostringstream w;
            w << fmt::ATTR_NAME[row.k] << " at (" << frags[m].x << ", " << sp.y << ") of " << t.describe();
            worst_where = w.str();
          }
          worst_rel = std::max(worst_rel, lhs.to_ld() / rhs.to_ld());
          ASSERT_TRUE(lhs <= rhs) << "|Q - A| = " << double(err) << " vertex LSB beyond the bound "
                                  << double(rhs.to_ld() / (den.to_ld() * (long double)R)) << ", row "
                                  << fmt::ATTR_NAME[row.k] << " pixel (" << frags[m].x << ", " << sp.y << ") of "
                                  << t.describe();
          ++checks;
          real_checks += row.k != emulated;
          any = true;
        }
      }
    });
    if (::testing::Test::HasFatalFailure()) return;
    tris += any;
  }
  std::printf("[persp quotient] %llu triangles, %llu pixel values checked (%llu from InterpPersp rows of the "
              "attribute set, the rest from the red row made perspective)\n"
              "  max |Q - A| %.4Lf output LSB (at w / w_min = %.2Lf), %.3Lf of the derived bound\n  worst: %s\n",
              (unsigned long long)tris, (unsigned long long)checks, (unsigned long long)real_checks, worst_out,
              worst_ratio, worst_rel, worst_where.c_str());
  EXPECT_GT(checks, 100000u);
}

}  // namespace
}  // namespace rs::prec
