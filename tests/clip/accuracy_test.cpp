// Accuracy: crossings within their bound of the exact intersection, the
// polygon close to the exact clip, colours between the endpoints.
#include <gtest/gtest.h>

#include "clip_common.hpp"

namespace rs {
namespace {

using namespace clip_test;
using enum fmt::clip_plane_e;

// The crossing against the exact intersection (rational arithmetic in 128
// bits) for random segments of every plane and magnitude: each interpolated
// component within |O - I| 2^-32 + 1/2 LSB (t is floored to 32 fraction
// bits: error < 2^-32; the component is rounded: 1/2), the plane's own
// coordinate within G times the bound of w (the W plane's w = CLIP_W_MIN
// exact), and d_p = 0 exactly.
TEST(Clip, CrossingWithinBoundOfExactIntersection) {
  std::mt19937_64 rng(32);
  long double worst[8] = {}, worst_ratio = 0, worst_forced = 0, worst_forced_vs_interp = 0;
  size_t n = 0;
  for (int it = 0; it < 200000; ++it) {
    const ClipPlane p = kAllPlanes[size_t(it % kPlanes)];
    const int64_t span = int64_t(1) << (1 + it % 37);
    std::uniform_int_distribution<int64_t> D(-span, span);
    std::uniform_int_distribution<uint64_t> Cc(0, (uint64_t(1) << fmt::VTX_ATTR_BITS) - 1);
    auto random_vtx = [&] {
      Vtx v = vtx(D(rng), D(rng), D(rng), D(rng), {Cc(rng), Cc(rng), Cc(rng), Cc(rng)});
      v.x = std::clamp(v.x, -kMaxInput, kMaxInput);
      return v;
    };
    Vtx I = random_vtx(), O = random_vtx();
    if (d(p, I) < 0) std::swap(I, O);
    if (d(p, I) < 0 || d(p, O) >= 0) continue;
    const Vtx c = rs_clip_intersect(p, I, O);
    ++n;
    ASSERT_EQ(d(p, c), 0) << name(p);
    const CrossingError e = crossing_error(p, I, O, c);
    for (int k = 0; k < 8; ++k) {
      ASSERT_LE(e.err[k], e.bound[k]) << name(p) << " component " << k << " iteration " << it;
      worst[k] = std::max(worst[k], e.err[k]);
      if (e.bound[k] > 0) worst_ratio = std::max(worst_ratio, e.err[k] / e.bound[k]);
    }
    // The forced coordinate against the interpolation bound of that same
    // component (what docs/formats.md, Precision, states for every component).
    const int forced = forced_component(p);
    const std::array<int64_t, 4> ic = {I.x, I.y, I.z, I.w}, oc = {O.x, O.y, O.z, O.w};
    const long double own = std::fabs((long double)(oc[size_t(forced)] - ic[size_t(forced)])) *
                                std::ldexp(1.0L, -fmt::CLIP_T_BITS) +
                            0.5L;
    worst_forced = std::max(worst_forced, e.err[forced]);
    worst_forced_vs_interp = std::max(worst_forced_vs_interp, e.err[forced] / own);
  }
  EXPECT_GT(n, 50000u);
  std::cout << "crossings: " << n << "; worst error LSB x " << double(worst[0]) << " y " << double(worst[1]) << " z "
            << double(worst[2]) << " w " << double(worst[3]) << " rgba " << double(worst[4]) << "; worst error / bound "
            << double(worst_ratio) << "; forced coordinate worst " << double(worst_forced) << " LSB, "
            << double(worst_forced_vs_interp) << " x the interpolation bound of its own component\n";
}

// End to end: the whole clipped polygon against the long-double clip of the
// same triangle, for a perspective scene's triangles. Vertex by vertex the
// error compounds where a later plane cuts an edge made by an earlier one at
// a grazing angle: the rounding of the edge's ends (1/2 LSB per component)
// moves the crossing along the edge by up to |O - I| / |d_I - d_O| times
// that, unbounded as the angle goes to zero. Along the edge is harmless:
// the polygon's outline stays put. So the bound is on the distance from
// each vertex to the exact outline (each crossing is within 1/2 LSB per
// component, plus the forced coordinate, of the segment between its rounded
// ends, for at most seven planes). Asserted is that distance as the rasterizer
// sees it, after the projection (kScreenBoundTimesW); the 4D outline and the
// vertex-to-vertex figures are measured and printed. A polygon may gain or
// lose a vertex against the exact clip where an edge passes within an LSB
// of a corner of the clip volume (harmless for coverage): allowed in one
// polygon of a thousand, seen in none.
TEST(Clip, PolygonCloseToExactClip) {
  const Persp cam(1.3, 1.25, 0.1, 60);
  std::mt19937_64 rng(44);
  std::uniform_real_distribution<double> U(-1, 1);
  EndToEnd e;
  for (int it = 0; it < 30000; ++it) {
    Tri t;
    for (Vtx& v : t.v) v = cam.clip(6 * U(rng), 6 * U(rng), -35 * (U(rng) + 0.95));
    const ClipOutcome o = clip_checked(t);
    e.add(t, o);
  }
  ASSERT_GT(e.vertex_dev.size(), 10000u);
  EXPECT_LE(e.count_mismatch, e.clipped / 1000);
  EXPECT_LE(EndToEnd::at(e.screen_dev, 1.0), kScreenBoundTimesW);
  e.print("end to end, perspective");
}

// Colours interpolated at t stay within the endpoints' range, per channel;
// over a whole clipped triangle within the range of its three vertices.
TEST(Clip, ColoursStayBetweenEndpoints) {
  std::mt19937_64 rng(55);
  std::uniform_int_distribution<uint64_t> C(0, kColorOne);
  std::uniform_real_distribution<double> U(-1, 1);
  const Persp cam(1.4, 1.0, 0.2, 30);
  size_t n = 0;
  for (int it = 0; it < 20000; ++it) {
    Tri t;
    for (Vtx& v : t.v) {
      v = cam.clip(5 * U(rng), 5 * U(rng), -20 * (U(rng) + 0.9));
      for (size_t c : COLOR_ROWS) v.attr[c] = it % 3 ? C(rng) : (rng() & 1 ? 0 : kColorOne);  // also the extremes
    }
    const ClipOutcome o = clip_checked(t);
    for (const Tri& out : o.tris)
      for (const Vtx& v : out.v)
        for (int c = 0; c < 4; ++c) {
          const uint64_t lo = std::min({t.v[0].attr[COLOR_ROWS[size_t(c)]], t.v[1].attr[COLOR_ROWS[size_t(c)]], t.v[2].attr[COLOR_ROWS[size_t(c)]]});
          const uint64_t hi = std::max({t.v[0].attr[COLOR_ROWS[size_t(c)]], t.v[1].attr[COLOR_ROWS[size_t(c)]], t.v[2].attr[COLOR_ROWS[size_t(c)]]});
          ASSERT_GE(v.attr[COLOR_ROWS[size_t(c)]], lo);
          ASSERT_LE(v.attr[COLOR_ROWS[size_t(c)]], hi);
        }
    // Each input edge's own crossings.
    for (ClipPlane p : kAllPlanes)
      for (int i = 0; i < 3; ++i) {
        const Vtx &a = t.v[size_t(i)], &b = t.v[size_t((i + 1) % 3)];
        if ((d(p, a) >= 0) == (d(p, b) >= 0)) continue;
        const Vtx& I = d(p, a) >= 0 ? a : b;
        const Vtx& O = d(p, a) >= 0 ? b : a;
        const Vtx x = rs_clip_intersect(p, I, O);
        ++n;
        for (int c = 0; c < 4; ++c) {
          ASSERT_GE(x.attr[COLOR_ROWS[size_t(c)]], std::min(I.attr[COLOR_ROWS[size_t(c)]], O.attr[COLOR_ROWS[size_t(c)]]));
          ASSERT_LE(x.attr[COLOR_ROWS[size_t(c)]], std::max(I.attr[COLOR_ROWS[size_t(c)]], O.attr[COLOR_ROWS[size_t(c)]]));
        }
      }
  }
  EXPECT_GT(n, 10000u);
}

}  // namespace
}  // namespace rs
