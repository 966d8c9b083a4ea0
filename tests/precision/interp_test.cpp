// Test 2: precision of the span interpolator (rs_setup -> rs_span -> rs_interp).
//
// Reference, exact rational (__int128): the plane through the snapped
// vertices at the pixel centre P = (256 x + 128, 256 y + 128) subpixels,
//   A(P) = sum_i A_i E_i(P) / area2,   E_i(P) = cross(v_{i+1} - P, v_{i+2} - P),
// with A_i in the interpolator's internal unit (2^-16 output LSB). The
// interpolator's internal value at a fragment is reconstructed exactly from
// its span: V = start + n * grad (n = x - x0); the fragment's output is
// checked to be the correctly rounded V, so V is what rs_interp really held.
//
// Checked at every generated fragment, for every row of the attribute table:
//   * |V - A(P)| <= 3/16 LSB + 2^-AREA_RECIP_ERR_BITS |A(P) - A_0| (the bound of docs/formats.md, Precision,
//     before rounding). rs_setup_planes forms a = round(a_exact (1 - e)) and b likewise
//     from one reciprocal of area2 with 0 < e < 2^-AREA_RECIP_ERR_BITS (error <= 1/2
//     unit of 2^-16 LSB per pixel each, beside the shared factor), so V is
//     A_0 + (1 - e) (A(P) - A_0) plus the roundings: |X - x0|, |Y - y0| <= 12287.5 px
//     (vertex 0 anywhere in the guard band [-8192, 8192), the pixel in [0, 4096))
//     times 1/2 unit each, plus 1/2 unit from rounding the plane value at the box
//     corner: (12287.5 + 12287.5 + 1) / 2 units = 12288 / 65536 LSB = 3/16; and the
//     shared e times the plane's rise from vertex 0, below the row's range
//     2^(VTX_ATTR_BITS - vtx_frac) LSB: at most 2^-SETUP_RECIP_ERR_FRAC_BITS = 1/128 LSB.
//     With exactly rounded gradients (two dividers per attribute, before the
//     reciprocal) the bound was 3/16;
//   * |output - A(P)| <= 1 LSB (so at most 3/16 + 1/128 + 1/2 in fact).
// Errors are exact rationals; the printed maxima are those rationals in long double.
//
// Triangles with a gradient of 2^31 LSB per pixel or more, whose plane values
// only fit ATTR_BITS modulo 2^ATTR_BITS, are counted apart and checked by their
// own tests (SteepGradients, SteepDepthGradientDirected).
#include "prec_util.hpp"

#include "host/scenes.hpp"
#include "host/to_hardware.hpp"

#include <cmath>
#include <sstream>

namespace rs::prec {
namespace {

constexpr i128 kOneLsb = i128(1) << fmt::ATTR_FRAC_BITS;
// A gradient of 2^31 LSB per pixel or more (2^47 in the planes' 2^-16 units):
// steeper than any value range, so such a triangle has at most one pixel per
// row (x) or per column (y). Its plane values need more than ATTR_BITS before
// the wrap-around; these are the triangles a saturating setup used to get wrong.
constexpr i128 kSteepUnits = i128(1) << 47;

// Correct round-half-up with clamp, written without the model's formula:
// the integer part is floor(v / 2^16), rounded up when the fraction is at least one half.
uint32_t ref_round_unorm(i128 v, int bits) {
  i128 q = v / kOneLsb, r = v % kOneLsb;
  if (r < 0) {
    r += kOneLsb;
    --q;
  }
  if (2 * r >= kOneLsb) ++q;
  const i128 mx = (i128(1) << bits) - 1;
  return uint32_t(q < 0 ? 0 : q > mx ? mx : q);
}

// floor(n / d), d > 0. Rounding floor(N / den) (on the 2^-16 grid) gives the
// correctly rounded N / den: the half test only looks at whole 2^-16 units.
i128 floor_div_round(i128 n, i128 d) {
  i128 q = n / d;
  if (n % d != 0 && n < 0) --q;
  return q;
}

int attr_shift(int k) { return int(fmt::ATTR_FRAC_BITS - fmt::ATTR_VTX_FRAC[size_t(k)]); }

int attr_shift(int k);

// Which of the exact gradients of attribute k are steep: bit 0 x, bit 1 y.
int steep_axes(const fmt::screen_tri_t& t, int k) {
  const auto& v = t.v;
  const int s = attr_shift(k);
  const i128 dx1 = i128(v[1].x) - v[0].x, dy1 = i128(v[1].y) - v[0].y;
  const i128 dx2 = i128(v[2].x) - v[0].x, dy2 = i128(v[2].y) - v[0].y;
  const i128 a0 = i128(v[0].attr[k]) << s;
  const i128 da1 = (i128(v[1].attr[k]) << s) - a0, da2 = (i128(v[2].attr[k]) << s) - a0;
  i128 area2 = dx1 * dy2 - dx2 * dy1;
  if (area2 < 0) area2 = -area2;
  i128 na = da1 * dy2 - da2 * dy1, nb = dx1 * da2 - dx2 * da1;
  if (na < 0) na = -na;
  if (nb < 0) nb = -nb;
  return (na * 256 >= kSteepUnits * area2 ? 1 : 0) | (nb * 256 >= kSteepUnits * area2 ? 2 : 0);
}

bool steep(const fmt::screen_tri_t& t) {
  for (int k = 0; k < fmt::NUM_ATTRS; ++k)
    if (steep_axes(t, k)) return true;
  return false;
}

struct Worst {
  long double err = 0;  // LSB
  std::string where;
};

struct Stats {
  Worst pre[2], out[2];  // [0] Z, [1] every other attribute (colour, 1/w, ...)
  long double attr_out[fmt::NUM_ATTRS] = {};  // max |output - exact| per attribute
  uint64_t frags_over_1lsb = 0;               // fragments with some |output - exact| > 1 LSB
  uint64_t frags = 0, tris = 0, saturated_tris = 0, long_spans = 0, longest_span = 0;
  uint64_t out_not_nearest = 0;  // output differs from round(A(P)) (allowed: V is not A(P))
  void print(const char* name) const {
    std::printf("[interp %s] %llu triangles (+%llu with steep gradients, counted apart), %llu fragments, "
                "longest span %llu px (%llu spans >= 2048 px)\n"
                "  max |V - exact| before rounding: Z %.6Lf LSB, others %.6Lf LSB (bound 3/16 + 1/128 = 0.1953)\n"
                "  max |output - exact|:            Z %.6Lf LSB, others %.6Lf LSB (bound 1)\n"
                "  outputs that differ from the correctly rounded exact value: %llu\n"
                "  worst Z case:      %s\n  worst other case:  %s\n",
                name, (unsigned long long)tris, (unsigned long long)saturated_tris, (unsigned long long)frags,
                (unsigned long long)longest_span, (unsigned long long)long_spans, pre[0].err, pre[1].err, out[0].err,
                out[1].err, (unsigned long long)out_not_nearest, pre[0].where.c_str(), pre[1].where.c_str());
  }
};

std::string describe_case(const cfg_t& cfg, const screen_tri_t& t, int64_t x, int64_t y, int k) {
  std::ostringstream m;
  m << cfg.fb_w << "x" << cfg.fb_h << " attr " << k << " pixel (" << x << ", " << y << ") tri " << t.describe();
  return m.str();
}

// Checks every fragment of t (rows with keep_row(y) only, when given).
// With check_bounds false nothing is asserted about precision (only recorded).
void check_triangle(const cfg_t& cfg, const screen_tri_t& t, Stats& st, bool check_bounds = true,
                    const std::function<bool(uint64_t)>& keep_row = nullptr) {
  Raster r = raster_setup(cfg, t);
  if (!r.setup) return;
  if (steep(t)) {
    ++st.saturated_tris;  // counted apart, held to the same bounds
  } else {
    ++st.tris;
  }
  const auto& v = t.v;
  const i128 area2 = (i128(v[1].x) - v[0].x) * (i128(v[2].y) - v[0].y) - (i128(v[2].x) - v[0].x) * (i128(v[1].y) - v[0].y);
  const i128 sgn = area2 < 0 ? -1 : 1;
  const i128 den = area2 * sgn;  // > 0
  std::vector<frag_t> frags;
  for (const span_t& s : r.spans) {
    if (keep_row && !keep_row(s.y)) continue;
    frags.clear();
    rs_interp(s, frags);
    ASSERT_EQ(frags.size(), s.x1 - s.x0 + 1);
    st.longest_span = std::max<uint64_t>(st.longest_span, frags.size());
    if (frags.size() >= 2048) ++st.long_spans;
    const i128 Py = centre(int64_t(s.y));
    for (size_t n = 0; n < frags.size(); ++n) {
      const frag_t& f = frags[n];
      ASSERT_EQ(f.x, s.x0 + n);
      ASSERT_EQ(f.y, s.y);
      ASSERT_EQ(f.tri_id, t.tri_id);
      const i128 Px = centre(int64_t(f.x));
      i128 E[3];
      for (int i = 0; i < 3; ++i) {
        const auto& a = v[(i + 1) % 3];
        const auto& b = v[(i + 2) % 3];
        E[i] = ((a.x - Px) * (b.y - Py) - (a.y - Py) * (b.x - Px)) * sgn;
      }
      ++st.frags;
      bool bad_frag = false;
      for (int k = 0; k < fmt::NUM_ATTRS; ++k) {
        const i128 V = i128(s.start[k]) + i128(n) * s.grad[k];  // the interpolator's register
        const int bits = int(fmt::ATTR_OUT_BITS[size_t(k)]);
        const uint32_t out = uint32_t(f.attr[size_t(k)]);
        ASSERT_EQ(out, ref_round_unorm(V, bits)) << "output is not the correctly rounded register value, "
                                                 << describe_case(cfg, t, int64_t(f.x), int64_t(f.y), k);
        const int s_k = attr_shift(k);
        const i128 N = (i128(v[0].attr[k]) << s_k) * E[0] + (i128(v[1].attr[k]) << s_k) * E[1] +
                       (i128(v[2].attr[k]) << s_k) * E[2];  // exact value = N / den (2^-16 LSB)
        const i128 d_pre = V * den - N;                     // error * den, in 2^-16 LSB
        const i128 d_out = i128(out) * kOneLsb * den - N;
        const i128 a_pre = d_pre < 0 ? -d_pre : d_pre, a_out = d_out < 0 ? -d_out : d_out;
        const int c = k == fmt::ATTR_Z ? 0 : 1;
        const long double e_pre = (long double)a_pre / ((long double)den * kOneLsb);
        const long double e_out = (long double)a_out / ((long double)den * kOneLsb);
        if (e_pre > st.pre[c].err) st.pre[c] = {e_pre, describe_case(cfg, t, int64_t(f.x), int64_t(f.y), k)};
        if (e_out > st.out[c].err) st.out[c] = {e_out, describe_case(cfg, t, int64_t(f.x), int64_t(f.y), k)};
        st.attr_out[k] = std::max(st.attr_out[k], e_out);
        bad_frag |= a_out > kOneLsb * den;
        if (out != ref_round_unorm(floor_div_round(N, den), bits)) ++st.out_not_nearest;
        if (check_bounds) {
          // The derived bound: |a - a_exact (1 - e)|, |b - b_exact (1 - e)| <= 1/2 unit, at
          // most 12287.5 px from vertex 0 in x and in y, 1/2 unit from rounding c: 12288
          // units = 3/16 LSB; and e |A(P) - A_0| from the one reciprocal, e < 2^-AREA_RECIP_ERR_BITS.
          // In units of den / (16 2^AREA_RECIP_ERR_BITS): 16 2^E a_pre <= 3 2^E 2^16 den + 16 |N - A_0 den|.
          const i128 rise = N - (i128(v[0].attr[k]) << s_k) * den;  // (A(P) - A_0) den, 2^-16 LSB
          const i128 e_bits = i128(1) << fmt::AREA_RECIP_ERR_BITS;
          ASSERT_LE(16 * e_bits * a_pre, 3 * e_bits * kOneLsb * den + 16 * (rise < 0 ? -rise : rise))
              << "|V - exact| = " << double(e_pre) << " LSB > 3/16 + 2^-" << fmt::AREA_RECIP_ERR_BITS
              << " |A(P) - A_0| (derived bound), " << describe_case(cfg, t, int64_t(f.x), int64_t(f.y), k);
          // The bound for every row: 3/16 + 2^-SETUP_RECIP_ERR_FRAC_BITS (rs_formats.def).
          ASSERT_LE(16 * (i128(1) << fmt::SETUP_RECIP_ERR_FRAC_BITS) * a_pre,
                    (3 * (i128(1) << fmt::SETUP_RECIP_ERR_FRAC_BITS) + 16) * kOneLsb * den)
              << "|V - exact| = " << double(e_pre) << " LSB > 3/16 + 2^-" << fmt::SETUP_RECIP_ERR_FRAC_BITS
              << ", " << describe_case(cfg, t, int64_t(f.x), int64_t(f.y), k);
          ASSERT_LE(a_out, kOneLsb * den) << "|output - exact| = " << double(e_out) << " LSB > 1, "
                                          << describe_case(cfg, t, int64_t(f.x), int64_t(f.y), k);
        }
      }
      st.frags_over_1lsb += bad_frag;
    }
  }
}


struct TriGen {
  std::mt19937_64 rng;
  explicit TriGen(uint64_t seed) : rng(seed) {}
  int64_t uni(int64_t lo, int64_t hi) { return std::uniform_int_distribution<int64_t>(lo, hi)(rng); }
  double unif(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  int64_t clampg(int64_t v) { return std::clamp<int64_t>(v, -kGuard, kGuard - 1); }

  void attrs(screen_tri_t& t) {
    const int mode = int(uni(0, 5));
    for (auto& vx : t.v) {
      for (int k = 0; k < fmt::NUM_ATTRS; ++k) {
        const int64_t mx = ((int64_t(1) << fmt::ATTR_OUT_BITS[size_t(k)]) - 1) << fmt::ATTR_VTX_FRAC[size_t(k)];
        int64_t a;
        if (mode == 0) a = uni(0, 1) ? mx : 0;                   // extremes
        else if (mode == 1) a = k == fmt::ATTR_Z ? uni(0, mx) : t.v[0].attr[k];  // flat (first vertex set already)
        else a = uni(0, mx);
        vx.attr[k] = uint64_t(a);
      }
    }
  }
  screen_tri_t with_attrs(screen_tri_t t) {
    attrs(t);
    return t;
  }
  // Vertices within the viewport plus a margin, size log-uniform.
  screen_tri_t random(int W, int H) {
    screen_tri_t t;
    const double size = std::ldexp(1.0, int(uni(0, 20)));  // subpixels
    const int64_t cx = uni(0, int64_t(W) * kSub), cy = uni(0, int64_t(H) * kSub);
    for (auto& vx : t.v) {
      vx.x = clampg(cx + int64_t(unif(-size, size)));
      vx.y = clampg(cy + int64_t(unif(-size, size)));
    }
    return with_attrs(t);
  }
  // Vertices anywhere in the guard band.
  screen_tri_t guard() {
    screen_tri_t t;
    for (auto& vx : t.v) {
      vx.x = uni(-kGuard, kGuard - 1);
      vx.y = uni(-kGuard, kGuard - 1);
    }
    return with_attrs(t);
  }
  // A triangle whose rows cross the whole width: two vertices beyond the left and right edges.
  screen_tri_t long_span(int W, int H) {
    screen_tri_t t;
    t.v[0].x = uni(-kGuard, -kSub);
    t.v[1].x = uni(int64_t(W) * kSub + kSub, kGuard - 1);
    t.v[2].x = uni(-kGuard, kGuard - 1);
    const int64_t h = int64_t(H) * kSub;
    t.v[0].y = uni(-h, 2 * h);
    t.v[1].y = uni(-h, 2 * h);
    t.v[2].y = uni(0, 1) ? uni(-kGuard, -h) : uni(2 * h, kGuard - 1);
    return with_attrs(t);
  }
  // A sliver: the third vertex a few subpixels off the line of the first two.
  screen_tri_t sliver(int W, int H) {
    screen_tri_t t;
    t.v[0].x = uni(-kSub * 64, int64_t(W) * kSub + kSub * 64);
    t.v[0].y = uni(-kSub * 64, int64_t(H) * kSub + kSub * 64);
    const double ang = unif(0, 2 * M_PI), len = std::ldexp(1.0, int(uni(8, 21)));
    t.v[1].x = clampg(t.v[0].x + int64_t(len * std::cos(ang)));
    t.v[1].y = clampg(t.v[0].y + int64_t(len * std::sin(ang)));
    const double s = unif(0, 1);
    t.v[2].x = clampg(int64_t(t.v[0].x + s * (t.v[1].x - t.v[0].x)) + uni(-3, 3));
    t.v[2].y = clampg(int64_t(t.v[0].y + s * (t.v[1].y - t.v[0].y)) + uni(-3, 3));
    return with_attrs(t);
  }
};

TEST(PrecSpanInterp, RandomTrianglesInAndAroundTheViewport) {
  TriGen g(test_seed(0x1a7e0001));
  Stats st;
  const int sizes[][2] = {{640, 480}, {333, 217}, {1, 1}, {64, 4096}, {4096, 64}, {17, 3}};
  for (const auto& sz : sizes) {
    const cfg_t cfg = make_test_cfg(sz[0], sz[1]);
    for (int n = 0; n < 700; ++n) {
      screen_tri_t t = g.random(sz[0], sz[1]);
      t.tri_id = uint64_t(n);
      check_triangle(cfg, t, st);
      if (::testing::Test::HasFatalFailure()) return;
    }
  }
  st.print("random");
  EXPECT_GT(st.frags, 1000000u);
}

// The plane gradients a = dA/dx and b = dA/dy that setup hands on are the
// exact gradients times (1 - e), one e in (0, 2^-AREA_RECIP_ERR_BITS) for the
// whole triangle (the one reciprocal of area2), rounded (units of 2^-16 LSB per
// pixel), whatever the vertex order: |a - a_exact| <= 1/2 + e |a_exact|, b
// likewise. With exactly rounded gradients (before the reciprocal) the test
// asked |a - a_exact| <= 1/2; it counts how many gradients the reciprocal moved
// off the correctly rounded value. (Steep ones are the same modulo 2^48: checked
// through their fragments above.)
TEST(PrecSpanInterp, GradientsAreNumeratorTimesOneReciprocal) {
  TriGen g(test_seed(0x1a7e0009));
  const cfg_t cfg = make_test_cfg(640, 480);
  uint64_t checked = 0, exact = 0, off_nearest = 0;
  const i128 e_bits = i128(1) << fmt::AREA_RECIP_ERR_BITS;
  for (int n = 0; n < 20000; ++n) {
    screen_tri_t t = n % 3 == 0 ? g.guard() : n % 3 == 1 ? g.random(640, 480) : g.sliver(640, 480);
    t.tri_id = uint64_t(n);
    if (steep(t)) continue;
    const Raster r = raster_setup(cfg, t);
    if (!r.setup) continue;
    const auto& v = t.v;
    const i128 dx1 = i128(v[1].x) - v[0].x, dy1 = i128(v[1].y) - v[0].y;
    const i128 dx2 = i128(v[2].x) - v[0].x, dy2 = i128(v[2].y) - v[0].y;
    const i128 area2 = dx1 * dy2 - dx2 * dy1;  // signed, subpixels^2
    ASSERT_NE(area2, 0);
    const i128 den = area2 < 0 ? -area2 : area2, sgn = area2 < 0 ? -1 : 1;
    for (int k = 0; k < fmt::NUM_ATTRS; ++k) {
      const int s = attr_shift(k);
      const i128 a0 = i128(v[0].attr[k]) << s;
      const i128 da1 = (i128(v[1].attr[k]) << s) - a0, da2 = (i128(v[2].attr[k]) << s) - a0;
      // Exact gradients per pixel (256 subpixels): na / area2 and nb / area2.
      const i128 na = (da1 * dy2 - da2 * dy1) * kSub * sgn, nb = (dx1 * da2 - dx2 * da1) * kSub * sgn;
      const i128 ea = 2 * (i128(r.setup->plane[k].a) * den - na);  // 2 (a - a_exact) den
      const i128 eb = 2 * (i128(r.setup->plane[k].b) * den - nb);
      const i128 ma = na < 0 ? -na : na, mb = nb < 0 ? -nb : nb;  // |a_exact| den, |b_exact| den
      // 2^E |2 (a - a_exact) den| <= 2^E den + 2 |a_exact| den
      ASSERT_LE(e_bits * (ea < 0 ? -ea : ea), e_bits * den + 2 * ma)
          << "a of attribute " << k << " is not round(a_exact (1 - e)): " << t.describe();
      ASSERT_LE(e_bits * (eb < 0 ? -eb : eb), e_bits * den + 2 * mb)
          << "b of attribute " << k << " is not round(b_exact (1 - e)): " << t.describe();
      off_nearest += (ea < 0 ? -ea : ea) > den || (eb < 0 ? -eb : eb) > den;
      exact += ea == 0 && eb == 0;
      ++checked;
    }
  }
  std::printf("[interp gradients] %llu gradient pairs within 1/2 + e |exact| of the exact ones, %llu of them "
              "exact, %llu pairs off the correctly rounded value (by the reciprocal's e)\n",
              (unsigned long long)checked, (unsigned long long)exact, (unsigned long long)off_nearest);
  EXPECT_GT(checked, 50000u);
  EXPECT_LT(exact, checked) << "every gradient exact: the test would not see a rounding error";
}

TEST(PrecSpanInterp, LongSpansOn4096WideViewport) {
  TriGen g(test_seed(0x1a7e0002));
  Stats st;
  const cfg_t cfg = make_test_cfg(4096, 48);
  for (int n = 0; n < 60; ++n) {
    screen_tri_t t = g.long_span(4096, 48);
    t.tri_id = uint64_t(n);
    check_triangle(cfg, t, st);
    if (::testing::Test::HasFatalFailure()) return;
  }
  st.print("long spans");
  EXPECT_EQ(st.longest_span, 4096u);
  EXPECT_GT(st.long_spans, 200u);
}

TEST(PrecSpanInterp, VerticesAnywhereInTheGuardBand) {
  TriGen g(test_seed(0x1a7e0003));
  Stats st;
  // Wide and tall strips keep the fragment count moderate while the
  // vertices range over the whole guard band.
  const int sizes[][2] = {{4096, 8}, {8, 4096}, {640, 480}};
  for (const auto& sz : sizes) {
    const cfg_t cfg = make_test_cfg(sz[0], sz[1]);
    for (int n = 0; n < (sz[0] == 640 ? 40 : 300); ++n) {
      screen_tri_t t = g.guard();
      t.tri_id = uint64_t(n);
      check_triangle(cfg, t, st);
      if (::testing::Test::HasFatalFailure()) return;
    }
  }
  st.print("guard band");
  EXPECT_GT(st.frags, 1000000u);
}

TEST(PrecSpanInterp, Slivers) {
  TriGen g(test_seed(0x1a7e0004));
  Stats st;
  const cfg_t cfg = make_test_cfg(1024, 768);
  for (int n = 0; n < 20000; ++n) {
    screen_tri_t t = g.sliver(1024, 768);
    t.tri_id = uint64_t(n);
    check_triangle(cfg, t, st);
    if (::testing::Test::HasFatalFailure()) return;
  }
  st.print("slivers");
  EXPECT_GT(st.frags, 5000u);
}

// The error budget is largest where the plane origin (vertex 0) is farthest
// from the fragment: vertex 0 at a corner of the guard band, the fragment at
// the opposite corner of a 4096 x 4096 viewport (12287.5 px in x and y), and
// both gradients rounded by nearly 1/2 unit in the same direction. Search
// such triangles, keep those with the largest predicted error, check the
// rows near the far corner.
TEST(PrecSpanInterp, WorstCaseFarFromPlaneOrigin) {
  std::mt19937_64 rng(test_seed(0x1a7e0005));
  auto uni = [&](int64_t lo, int64_t hi) { return std::uniform_int_distribution<int64_t>(lo, hi)(rng); };
  const cfg_t cfg = make_test_cfg(4096, 4096);
  struct Cand {
    long double pred;
    screen_tri_t t;
    int k;
  };
  std::vector<Cand> cands;
  for (int n = 0; n < 30000; ++n) {
    // Corner (sx, sy) of the guard band for vertex 0; the others across the band.
    const int sx = int(uni(0, 1)) * 2 - 1, sy = int(uni(0, 1)) * 2 - 1;
    screen_tri_t t;
    t.tri_id = uint64_t(n);
    auto at = [&](int s, int64_t jitter) { return s < 0 ? -kGuard + jitter : kGuard - 1 - jitter; };
    t.v[0].x = at(sx, uni(0, 255));
    t.v[0].y = at(sy, uni(0, 255));
    t.v[1].x = at(-sx, uni(0, 255));
    t.v[1].y = at(sy, uni(0, 2000));
    t.v[2].x = at(-sx, uni(0, 2000));
    t.v[2].y = at(-sy, uni(0, 255));
    for (auto& vx : t.v)
      for (int k = 0; k < fmt::NUM_ATTRS; ++k) vx.attr[k] = uint64_t(uni(0, int64_t(attr_vtx_one(size_t(k)))));
    auto c = rs_cull(draw_state_reset(), t);
    if (!c) continue;
    auto s = rs_setup(cfg, *c);
    if (!s) continue;
    // Predicted error at the far corner pixel: rounding error of a and b times the distances.
    const auto& v = c->v;
    const i128 dx1 = v[1].x - v[0].x, dy1 = v[1].y - v[0].y, dx2 = v[2].x - v[0].x, dy2 = v[2].y - v[0].y;
    const i128 area2 = c->area2;
    for (int k = 0; k < fmt::NUM_ATTRS; ++k) {
      const int sh = attr_shift(k);
      const i128 da1 = (i128(v[1].attr[k]) - v[0].attr[k]) << sh, da2 = (i128(v[2].attr[k]) - v[0].attr[k]) << sh;
      // exact a = (da1 dy2 - da2 dy1) 256 / area2, exact b = (dx1 da2 - dx2 da1) 256 / area2
      const long double ea = (long double)(i128(s->plane[k].a) * area2 - (da1 * dy2 - da2 * dy1) * 256) / area2;
      const long double eb = (long double)(i128(s->plane[k].b) * area2 - (dx1 * da2 - dx2 * da1) * 256) / area2;
      const long double fx = (sx < 0 ? 4095.5L : -0.5L) - v[0].x / 256.0L, fy = (sy < 0 ? 4095.5L : -0.5L) - v[0].y / 256.0L;
      const long double pred = std::fabs(ea * fx + eb * fy) / 65536;
      cands.push_back({pred, t, k});
    }
  }
  std::sort(cands.begin(), cands.end(), [](const Cand& a, const Cand& b) { return a.pred > b.pred; });
  ASSERT_GT(cands.size(), 100u);
  std::printf("[interp worst case] best predicted far-corner error %.6Lf LSB (attr %d)\n", cands[0].pred, cands[0].k);
  Stats st;
  for (size_t i = 0; i < 12 && i < cands.size(); ++i) {
    const screen_tri_t& t = cands[i].t;
    const bool top = t.v[0].y > 0;  // vertex 0 at the bottom: the far rows are at the top
    check_triangle(cfg, t, st, true, [&](uint64_t y) { return top ? y < 3 : y > 4092; });
    if (::testing::Test::HasFatalFailure()) return;
  }
  st.print("worst case search");
  // check_triangle asserted the derived bound (3/16 LSB and the reciprocal's part); the search must come close to 3/16.
  EXPECT_GT(std::max(st.pre[0].err, st.pre[1].err), 0.18L);
}

// Gradients of 2^31 LSB per pixel or more (slivers seen edge-on): the plane
// values are kept modulo 2^48, exact wherever the value fits (docs/formats.md). Such
// a triangle covers at most one pixel per row, and every fragment is held to
// the general bounds: within 3/16 LSB (and the reciprocal's part) of the exact
// plane before rounding, 1 LSB after (check_triangle asserts both). The shared
// reciprocal scales a and b alike, so however steep they are the error it adds
// at a fragment is e times the plane's rise from vertex 0, which is small there.
TEST(PrecSpanInterp, SteepGradients) {
  TriGen g(test_seed(0x1a7e0006));
  const cfg_t cfg = make_test_cfg(1024, 768);
  Stats st;
  uint64_t multi_pixel_rows = 0, sat_with_frags = 0, bad_frags = 0, frags = 0;
  // Max |output - exact| of an attribute by which of its gradients saturated: none (another
  // attribute's did), a only (x), b only (y), both.
  long double by_class[4] = {0, 0, 0, 0};
  uint64_t n_class[4] = {0, 0, 0, 0};
  std::string multi_case;
  for (int n = 0; n < 200000 && sat_with_frags < 400; ++n) {
    screen_tri_t t = g.sliver(1024, 768);
    t.tri_id = uint64_t(n);
    Raster r = raster_setup(cfg, t);
    if (!r.setup || !steep(t) || r.spans.empty()) continue;
    ++sat_with_frags;
    bool row_sat = false;
    for (int k = 0; k < fmt::NUM_ATTRS; ++k) row_sat |= (steep_axes(t, k) & 1) != 0;
    for (const span_t& s : r.spans)
      if (s.x1 > s.x0 && row_sat) {
        if (!multi_pixel_rows++) multi_case = t.describe();
      }
    Stats one;
    check_triangle(cfg, t, one, true);
    if (::testing::Test::HasFatalFailure()) return;
    bad_frags += one.frags_over_1lsb;
    frags += one.frags;
    for (int k = 0; k < fmt::NUM_ATTRS; ++k) {
      const int axes = steep_axes(t, k);
      const bool sa = (axes & 1) != 0, sb = (axes & 2) != 0;
      const int cls = (sa ? 1 : 0) + (sb ? 2 : 0);
      by_class[cls] = std::max(by_class[cls], one.attr_out[k]);
      ++n_class[cls];
    }
    for (int c = 0; c < 2; ++c)
      if (one.out[c].err > st.out[c].err) st.out[c] = one.out[c];
  }
  std::printf("[interp steep gradients] %llu sliver triangles with a saturated gradient and fragments, %llu "
              "fragments, %llu of them with an attribute off by more than 1 LSB\n"
              "  max |output - exact| of an attribute whose own gradients did not saturate %.4Lf LSB (%llu), "
              "a saturated %.4Lf (%llu), b saturated %.4Lf (%llu), both %.4Lf (%llu)\n"
              "  spans of > 1 pixel with a saturated x gradient: %llu %s\n  worst Z case: %s\n",
              (unsigned long long)sat_with_frags, (unsigned long long)frags, (unsigned long long)bad_frags,
              by_class[0], (unsigned long long)n_class[0], by_class[1], (unsigned long long)n_class[1], by_class[2],
              (unsigned long long)n_class[2], by_class[3], (unsigned long long)n_class[3],
              (unsigned long long)multi_pixel_rows, multi_case.c_str(), st.out[0].where.c_str());
  EXPECT_GT(sat_with_frags, 0u);
  EXPECT_EQ(multi_pixel_rows, 0u) << "a triangle with a saturated x gradient covers more than one pixel in a row";
  EXPECT_LE(st.out[0].err, 1.0L) << "Z of a saturated-gradient triangle is off by " << double(st.out[0].err)
                                 << " LSB: " << st.out[0].where;
  EXPECT_LE(st.out[1].err, 1.0L) << "colour of a saturated-gradient triangle is off by " << double(st.out[1].err)
                                 << " LSB: " << st.out[1].where;
}

// How often do the scenes' triangles have a gradient of 2^31 LSB per pixel or more?
TEST(PrecSpanInterp, ScenesHaveNoSteepGradients) {
  for (const char* scene : {"sphere", "mesh", "fill", "fan"})
    for (const auto& sz : {std::array<int, 2>{640, 480}, {4096, 4096}, {97, 61}}) {
      const ClipStream cs = build_scene(scene, sz[0], sz[1]);
      const cfg_t cfg = make_cfg(cs);
      uint64_t sat = 0, drawn = 0;
      draw_state_t st = draw_state_reset();
      for (const auto& b : to_hardware(cs, cfg)) {
        if (b.kind == beat_kind_e::BeatState) {
          st = b.state;
          continue;
        }
        auto s = rs_viewport(cfg, b.prim);
        if (!s) continue;
        auto c = rs_cull(st, *s);
        if (!c) continue;
        auto u = rs_setup(cfg, *c);
        if (!u) continue;
        ++drawn;
        sat += steep(*s);
      }
      EXPECT_EQ(sat, 0u) << scene << " " << sz[0] << "x" << sz[1] << ": " << sat << " of " << drawn
                         << " triangles have a gradient of 2^31 LSB per pixel or more";
    }
}

// A directed saturated case: a long sliver 1 subpixel thick at its end, Z going
// from 0 to full scale across that subpixel, the plane origin 10 rows away.
TEST(PrecSpanInterp, SteepDepthGradientDirected) {
  const cfg_t cfg = make_test_cfg(1024, 64);
  // v0 at a pixel centre; v1, v2 1000 px right and 10 px down, 1 subpixel apart
  // vertically. The edge v0 -> v1 is a left edge through the pixel centres
  // (2 + 100 j, 2 + j), which are therefore covered, one per row.
  screen_tri_t t = stri(svtx(centre(2), centre(2), 0), svtx(centre(1002), centre(12), kDepthMax),
                        svtx(centre(1002), centre(12) - 1, 0));
  ASSERT_TRUE(steep(t));
  Stats st;
  check_triangle(cfg, t, st, true);  // 3/16 LSB + the reciprocal's part before rounding, 1 after
  st.print("steep directed");
  EXPECT_EQ(st.saturated_tris, 1u);
  // Every covered pixel centre is a fragment, one per row (the exact
  // reference says which), and there are some: not a vacuous check.
  const Raster r = raster_setup(cfg, t);
  EXPECT_EQ(st.frags, ref_coverage(cfg, t).size());
  EXPECT_GE(st.frags, 5u);
  EXPECT_EQ(r.spans.size(), st.frags);
}

}  // namespace
}  // namespace rs::prec
