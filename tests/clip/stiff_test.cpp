// The clipper's stiff cases: behind the eye, the W plane (w at and next to 0,
// a vertex at the origin, below CLIP_W_MIN, near the origin), three planes at
// once, slivers, large coordinates, degenerate triangles, the longest fans.
#include <gtest/gtest.h>

#include "clip_common.hpp"

namespace rs {
namespace {

using namespace clip_test;
using enum fmt::clip_plane_e;

// Triangles reaching from in front of the eye to behind it (h < 0), in a
// perspective setup: what comes out is inside every plane, and after near
// clipping w is positive, about the near distance at least.
TEST(Clip, BehindTheEyeClippedInsideWithPositiveW) {
  const double fp = 0.1, bp = 100;
  const Persp cam(1.5, 4.0 / 3.0, fp, bp);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(-1, 1);
  size_t clipped = 0, rejected = 0, behind = 0;
  int64_t min_w = INT64_MAX;
  for (int it = 0; it < 20000; ++it) {
    Vtx v[3];
    int neg = 0;
    for (int i = 0; i < 3; ++i) {
      const double z = i == 0 ? 0.5 + 4 * (U(rng) + 1) : -2 - 10 * (U(rng) + 1);  // vertex 0 behind the eye
      v[i] = cam.clip(8 * U(rng), 8 * U(rng), z);
      neg += v[i].w < 0;
    }
    ASSERT_GE(neg, 1);
    behind += neg;
    const ClipOutcome o = clip_checked(tri(v[0], v[1], v[2]));
    ASSERT_NE(o.kind, ClipKind::Accepted) << "a vertex behind the eye is outside near";
    rejected += o.kind == ClipKind::Rejected;
    if (o.kind != ClipKind::Clipped) continue;
    ++clipped;
    for (const Tri& t : o.tris)
      for (const Vtx& c : t.v) {
        ASSERT_GE(c.w, kWMin);
        EXPECT_GE(d(PlaneNear, c), 0);
        EXPECT_GE(d(PlaneFar, c), 0);
        min_w = std::min(min_w, c.w);
      }
  }
  EXPECT_GT(clipped, 10000u);
  EXPECT_GT(rejected, 100u);
  // Near clipping leaves w >= fp (up to the rounding of the crossing).
  EXPECT_GE(min_w, std::llround(fp * ONE) - 2);
  std::cout << "behind the eye: " << clipped << " clipped, " << rejected << " rejected; smallest w out "
            << double(min_w) / ONE << " (fp " << fp << ")\n";

  // One by hand: (0, 0, 1, 1) to (0, 0, -3, 1) crosses near at t = 1/2 exactly.
  const Vtx I = vu(0, 0, 1, 1), O = vu(0.5, 0, -3, 1);
  EXPECT_EQ(rs_clip_intersect(PlaneNear, I, O), vu(0.25, 0, -1, 1));
}

// w at and next to 0: the apex of the clip volume, where every other plane
// meets. Below w = CLIP_W_MIN everything is clipped away by the W plane, so
// nothing the clipper emits has w < CLIP_W_MIN and the viewport never drops
// a triangle for w <= 0.
TEST(Clip, WNearZero) {
  const Vtx a = vu(0.5, 0.5, 0.2, 1), b = vu(-0.5, 0.25, -0.3, 1);
  ModelCore m(core_cfg(64, 64));
  m.clear();
  // w = 1 LSB, on the view axis: inside the six planes of the view volume
  // and the guard band, but below the W plane: clipped there.
  {
    const Tri t = tri(vtx(0, 0, 0, 1), a, b);
    const ClipOutcome o = clip_checked(t);
    EXPECT_EQ(o.kind, ClipKind::Clipped);
    for (const Vtx& v : polygon(o)) EXPECT_FALSE(same_pos(v, t.v[0]));
    m.draw(t);
  }
  // w = 1 LSB at a corner of the guard band (x = y = 2w, z = -w): on three
  // planes, below the W plane: clipped.
  {
    const Tri t = tri(vtx(2, 2, -1, 1), a, b);
    EXPECT_EQ(clip_checked(t).kind, ClipKind::Clipped);
    m.draw(t);
  }
  // w = 1 LSB just outside right as well: (3, 0, 0, 1). The W plane's
  // crossings have w = CLIP_W_MIN exactly; right then has nothing to cut.
  {
    const Tri t = tri(vtx(3, 0, 0, 1), a, b);
    const ClipOutcome o = clip_checked(t);
    EXPECT_EQ(o.kind, ClipKind::Clipped);
    size_t on_w = 0;
    for (const Vtx& v : polygon(o)) {
      EXPECT_GE(d(PlaneRight, v), 0);
      on_w += v.w == kWMin;
    }
    EXPECT_EQ(on_w, 2u);
    m.draw(t);
  }
  // w = 0 at the origin: (0, 0, 0, 0) satisfies every other plane with
  // equality, so without the W plane the clipper passed it and the viewport
  // dropped the triangle. Now it is clipped on the W plane: the two
  // crossings are a and b scaled to w = CLIP_W_MIN (exactly here, a's and
  // b's x and y being multiples of 2^12 LSB), which project where a and b
  // do. The triangle's plane passes through the eye; its visible area is zero.
  {
    const Tri t = tri(vtx(0, 0, 0, 0), a, b);
    const ClipOutcome o = clip_checked(t);
    EXPECT_EQ(o.kind, ClipKind::Clipped);
    const std::vector<Vtx> poly = polygon(o);
    ASSERT_EQ(poly.size(), 4u);
    for (const Vtx& v : poly) {
      if (same_pos(v, a) || same_pos(v, b)) continue;
      EXPECT_EQ(v.w, kWMin);
      const Vtx& end = v.x == a.x * kWMin / ONE ? a : b;
      EXPECT_EQ(v.x * ONE, end.x * kWMin);
      EXPECT_EQ(v.y * ONE, end.y * kWMin);
    }
    const CoreCounts before = m.counts();
    m.draw(t);
    EXPECT_EQ(m.counts().fragments, before.fragments) << "zero visible area";
    EXPECT_EQ(m.counts().culled_zero - before.culled_zero, o.tris.size());
  }
  // w = 0 off the apex is outside some plane and is clipped away.
  for (const Vtx& apexless : {vtx(ONE, 0, 0, 0), vtx(0, -ONE, 0, 0), vtx(0, 0, ONE, 0), vtx(0, 0, -ONE, 0)}) {
    const Tri t = tri(apexless, a, b);
    EXPECT_EQ(clip_checked(t).kind, ClipKind::Clipped);
    m.draw(t);
  }
  // A near crossing can round onto the apex: from (0, 0, 0, 1) towards
  // (0, 0, -1, -3), t = 1/5 and w = 1 - round(4/5) = 0. The clipper never
  // computes it: both ends are below the W plane, which comes first, and
  // every crossing after it lies between two ends with w >= CLIP_W_MIN.
  EXPECT_EQ(rs_clip_intersect(PlaneNear, vtx(0, 0, 0, 1), vtx(0, 0, -1, -3)), vtx(0, 0, 0, 0));
  EXPECT_LT(d(PlaneWMin, vtx(0, 0, 0, 1)), 0);
  EXPECT_LT(d(PlaneWMin, vtx(0, 0, -1, -3)), 0);
  for (const Tri& t : {tri(vtx(0, 0, 0, 1), vtx(0, 0, -1, -3), a), tri(a, vtx(0, 0, -1, -3), vtx(0, 0, 0, 1)),
                       tri(vtx(0, 0, 0, 1), vtx(0, 0, -ONE, -3 * ONE), a)}) {
    EXPECT_EQ(clip_checked(t).kind, ClipKind::Clipped);
    m.draw(t);
  }
  EXPECT_EQ(m.counts().dropped_range, 0u) << "the viewport saw w <= 0";
  EXPECT_GT(m.counts().clip_emitted, 10u);
  // Tiny triangles around the apex, coordinates in [-4, 4] LSB: every vertex
  // is below the W plane, so every one is rejected in the clock it comes.
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int64_t> D(-4, 4);
  for (int it = 0; it < 50000; ++it) {
    Tri t;
    for (Vtx& v : t.v) v = vtx(D(rng), D(rng), D(rng), D(rng));
    ASSERT_EQ(clip_checked(t).kind, ClipKind::Rejected) << "at iteration " << it;
  }
}

// The W plane itself: a triangle with every vertex on it (w = CLIP_W_MIN)
// and inside the view volume passes unchanged, one LSB below it is rejected,
// and a crossing sets w = CLIP_W_MIN exactly.
TEST(Clip, WPlaneBoundary) {
  const Tri on =
      tri(vtx(0, 0, 0, kWMin), vtx(kWMin / 2, -kWMin, kWMin / 4, kWMin), vtx(-2 * kWMin, kWMin, -kWMin, kWMin));
  EXPECT_EQ(clip_checked(on).kind, ClipKind::Accepted);
  Tri below = on;
  for (Vtx& v : below.v) v.w -= 1;
  EXPECT_EQ(clip_checked(below).kind, ClipKind::Rejected);
  Tri one_below = on;
  one_below.v[1].w -= 1;
  EXPECT_EQ(clip_checked(one_below).kind, ClipKind::Clipped) << "not trivially accepted";
  const Vtx I = vu(0.25, -0.5, 0.5, 1), O = vtx(-3, 7, 1000, -kWMin);
  const Vtx c = rs_clip_intersect(PlaneWMin, I, O);
  EXPECT_EQ(c.w, kWMin);
  const CrossingError e = crossing_error(PlaneWMin, I, O, c);
  EXPECT_EQ(e.err[3], 0.0L);
  for (int k = 0; k < 8; ++k) EXPECT_LE(e.err[k], e.bound[k]) << "component " << k;
}

// The triangle (-0.5, -0.5, 0, 1), (0, 0, 0, 0), (0.5, -0.5, 0, 1): its plane
// passes through the eye, so its true projection is the segment y = -0.5
// (every point is a combination of the two outer vertices alone, scaled) and
// its visible area is zero. Clipped on the W plane, never dropped by the
// viewport: the two crossings project onto the same line (exactly, here),
// and the rasterizer culls what is left as zero-area.
TEST(Clip, OriginVertexZeroVisibleArea) {
  const Vtx l = vu(-0.5, -0.5, 0, 1), r = vu(0.5, -0.5, 0, 1), origin = vtx(0, 0, 0, 0);
  ModelCore m(core_cfg(128, 96));
  m.clear();
  for (int order = 0; order < 6; ++order) {
    Tri t = tri(l, origin, r, uint64_t(order));
    if (order >= 3) std::swap(t.v[0], t.v[1]);
    std::rotate(t.v.begin(), t.v.begin() + order % 3, t.v.end());
    const ClipOutcome o = clip_checked(t);
    ASSERT_EQ(o.kind, ClipKind::Clipped);
    for (const Vtx& v : polygon(o)) {
      EXPECT_GE(v.w, kWMin);
      EXPECT_EQ(v.y * 2, -v.w) << "on y = -0.5 w";
    }
    m.draw(t);
  }
  EXPECT_EQ(m.counts().dropped_range, 0u);
  EXPECT_EQ(m.counts().fragments, 0u);
  EXPECT_EQ(m.counts().culled_zero, m.counts().clip_emitted);
  EXPECT_GT(m.counts().clip_emitted, 0u);
}

// A triangle with real visible area and one vertex below the W plane: two
// vertices at w = 1 in view, the third (64, 64, 64, 64) LSB, the point at
// NDC (1, 1, 1) scaled by 2^-14. It is clipped at w = 2^-12, not dropped,
// and its fragments are exactly the pixels whose centres lie inside the
// double-precision projection of the triangle clipped at w = 2^-12, except
// within two pixels of the cut (where the crossings' 1/2 LSB at w = 256
// LSB, 1/512 in NDC, move the cut) and one pixel of its other edges. What
// the W plane takes is the part of the triangle nearer the eye than 2^-12,
// as a near plane at 2^-12 would: here, on screen, about three quarters of
// the way from the small vertex towards the other two.
TEST(Clip, VertexBelowWMinIsClippedNotDropped) {
  const int W = 256, H = 256;
  const Vtx a = vu(-0.8, -0.6, 0.2, 1), b = vu(0.6, -0.9, -0.3, 1);
  const int64_t k = ONE >> 14;  // 2^-14
  const Vtx c = vtx(k, k, k, k);
  ASSERT_LT(d(PlaneWMin, c), 0);
  for (ClipPlane p : kAllPlanes) {
    if (p != PlaneWMin) {
      ASSERT_GE(d(p, c), 0) << name(p);
    }
  }
  for (int order = 0; order < 6; ++order) {
    SCOPED_TRACE("order " + std::to_string(order));
    Tri t = tri(a, b, c, 0);
    if (order >= 3) std::swap(t.v[0], t.v[1]);
    std::rotate(t.v.begin(), t.v.begin() + order % 3, t.v.end());
    const ClipOutcome o = clip_checked(t);
    ASSERT_EQ(o.kind, ClipKind::Clipped);
    ModelCore m(core_cfg(W, H));
    m.clear();
    m.draw(t);
    EXPECT_EQ(m.counts().dropped_range, 0u);
    EXPECT_EQ(m.counts().culled_zero, 0u);
    const Frame f = m.frame();
    // The exact clip, projected to pixels (row 0 at the top).
    const std::vector<LVtx> ref = ref_clip(t);
    ASSERT_EQ(ref.size(), 4u);
    std::vector<std::array<double, 2>> px;
    for (const LVtx& v : ref)
      px.push_back({double((v.c[0] / v.c[3] + 1) * W / 2), double((1 - v.c[1] / v.c[3]) * H / 2)});
    double area2 = 0;
    for (size_t i = 0; i < px.size(); ++i) {
      const auto &p = px[i], &q = px[(i + 1) % px.size()];
      area2 += p[0] * q[1] - q[0] * p[1];
    }
    // Signed distance in pixels of (x, y) to each edge, positive inside.
    auto dist = [&](size_t i, double x, double y) {
      const auto &p = px[i], &q = px[(i + 1) % px.size()];
      const double ex = q[0] - p[0], ey = q[1] - p[1];
      return (area2 > 0 ? 1 : -1) * (ex * (y - p[1]) - ey * (x - p[0])) / std::hypot(ex, ey);
    };
    size_t inside = 0, outside = 0, near_edge = 0, wrong = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        bool in = true, out = false;
        for (size_t i = 0; i < px.size(); ++i) {
          const bool cut = std::fabs(ref[i].c[3] - kWMin) < 1e-9L &&
                           std::fabs(ref[(i + 1) % ref.size()].c[3] - kWMin) < 1e-9L;  // the W plane's edge
          const double margin = cut ? 2.0 : 1.0, e = dist(i, x + 0.5, y + 0.5);
          in = in && e > margin;
          out = out || e < -margin;
        }
        const uint32_t od = f.overdraw[f.index(x, y)];
        if (in) {
          ++inside;
          wrong += od != 1;
        } else if (out) {
          ++outside;
          wrong += od != 0;
        } else {
          ++near_edge;
        }
      }
    EXPECT_EQ(wrong, 0u);
    EXPECT_GT(inside, 5000u);
    if (order == 0)
      std::cout << "vertex below the W plane: " << inside << " pixels inside covered once, " << outside
                << " outside empty, " << near_edge << " within a pixel of an edge (two of the cut)\n";
  }
}

// Random triangles with one vertex near the clip-space origin (every
// coordinate within 300 LSB, so w is on either side of CLIP_W_MIN = 256) and
// two in view: never dropped by the viewport, w >= CLIP_W_MIN on every
// vertex out, every other plane held (clip_checked).
TEST(Clip, VertexNearTheOrigin) {
  std::mt19937_64 rng(6);
  std::uniform_int_distribution<int64_t> D(-300, 300);
  std::uniform_real_distribution<double> U(-1, 1);
  ModelCore m(core_cfg(96, 64));
  m.clear();
  std::array<size_t, 3> kinds{};
  int64_t min_w = INT64_MAX;
  for (int it = 0; it < 10000; ++it) {
    auto in_view = [&] {
      const double w = 0.25 + 2 * (U(rng) + 1);
      return vu(w * U(rng), w * U(rng), w * U(rng), w);
    };
    Tri t = tri(vtx(D(rng), D(rng), D(rng), D(rng)), in_view(), in_view(), uint64_t(it));
    std::rotate(t.v.begin(), t.v.begin() + it % 3, t.v.end());
    const ClipOutcome o = clip_checked(t);
    ++kinds[size_t(o.kind)];
    for (const Tri& out : o.tris)
      for (const Vtx& v : out.v) min_w = std::min(min_w, v.w);
    m.draw(t);
    if (::testing::Test::HasFailure()) FAIL() << "at iteration " << it;
  }
  EXPECT_EQ(m.counts().dropped_range, 0u);
  EXPECT_GT(kinds[size_t(ClipKind::Clipped)], 5000u);
  EXPECT_GT(kinds[size_t(ClipKind::Accepted)], 100u);
  EXPECT_EQ(min_w, kWMin);
  std::cout << "vertex near the origin: accepted " << kinds[0] << ", rejected " << kinds[1] << ", clipped "
            << kinds[2] << "; " << m.counts().clip_emitted << " emitted, " << m.counts().fragments
            << " fragments, none dropped by the viewport\n";
}

// One vertex outside three planes at once (left, bottom and near: a corner
// of the clip volume), the other two inside.
TEST(Clip, VertexOutsideThreePlanes) {
  for (double w : {1.0, 0.01, 1000.0}) {
    const Vtx c = vu(-3 * w, -2.5 * w, -1.5 * w, w);
    const Vtx a = vu(0.5, 0.25, 0, 1), b = vu(0.25, 0.75, 0.5, 1.5);
    ASSERT_LT(d(PlaneNear, c), 0);
    ASSERT_LT(d(PlaneLeft, c), 0);
    ASSERT_LT(d(PlaneBottom, c), 0);
    for (int rot = 0; rot < 3; ++rot) {
      Tri t = tri(c, a, b);
      std::rotate(t.v.begin(), t.v.begin() + rot, t.v.end());
      const ClipOutcome o = clip_checked(t);
      ASSERT_EQ(o.kind, ClipKind::Clipped);
      const std::vector<Vtx> poly = polygon(o);
      // Three planes crossed twice each, minus what the corner hides: the
      // reference clip says how many vertices; each within 2 LSB of it.
      const auto ref = ref_clip(t);
      ASSERT_EQ(poly.size(), ref.size());
      EXPECT_GE(poly.size(), 5u);
      EXPECT_LE(*deviation(o, ref), 2.0L) << "w " << w;
      for (const Vtx& v : poly) EXPECT_FALSE(same_pos(v, c));
      // Each new vertex lies exactly on one of the three planes.
      for (const Vtx& v : poly) {
        if (same_pos(v, a) || same_pos(v, b)) continue;
        EXPECT_TRUE(d(PlaneNear, v) == 0 || d(PlaneLeft, v) == 0 || d(PlaneBottom, v) == 0);
      }
    }
  }
}

// A sliver crossing the right plane at a grazing angle: the edge's distance
// changes by a few LSB over its whole length.
TEST(Clip, GrazingSliver) {
  // d = +1 LSB at one end, -1 LSB at the other: t = 1/2 exactly.
  {
    const Vtx I = vtx(2 * ONE - 1, 0, 0, ONE), O = vtx(2 * ONE + 1, ONE, ONE / 2, ONE);
    EXPECT_EQ(rs_clip_intersect(PlaneRight, I, O), vtx(2 * ONE, ONE / 2, ONE / 4, ONE));
  }
  // d = 0 at the inside end: t = 0, the crossing is the inside vertex itself.
  {
    const Vtx I = vtx(2 * ONE, 5, 7, ONE), O = vtx(2 * ONE + 1, ONE, ONE, ONE);
    EXPECT_EQ(rs_clip_intersect(PlaneRight, I, O), I);
  }
  // Random slivers along every plane: long edges (up to 2^37 LSB) whose
  // ends are within 16 LSB of the plane; the third vertex is as close. Along
  // the W plane the edges are short, inside the view volume at w within 16
  // LSB of CLIP_W_MIN, and the wedges' third vertex is far from it.
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int64_t> small(-16, 16);
  long double worst_ratio = 0, worst_err = 0;
  for (int it = 0; it < 30000; ++it) {
    const ClipPlane p = kAllPlanes[size_t(it % kPlanes)];
    const int64_t span = int64_t(1) << (10 + it % 28);
    auto on_plane = [&](int64_t w, int64_t a, int64_t b, int64_t off) {
      // A point with d_p = off: put the plane's coordinate on the plane, then shift.
      switch (p) {
        case PlaneWMin: return vtx(a % kWMin, b % kWMin, (a - b) % kWMin, kWMin + off);
        case PlaneNear: return vtx(a, b, -w + off, w);
        case PlaneFar: return vtx(a, b, w - off, w);
        case PlaneLeft: return vtx(-G * w + off, a, b, w);
        case PlaneRight: return vtx(G * w - off, a, b, w);
        case PlaneBottom: return vtx(a, -G * w + off, b, w);
        case PlaneTop: return vtx(a, G * w - off, b, w);
      }
      return Vtx{};
    };
    std::uniform_int_distribution<int64_t> W(span / 2, span), A(-span / 2, span / 2);
    Tri t;
    for (Vtx& v : t.v) {
      const int64_t w = W(rng);
      // Keep the other coordinates in the view volume (x, y within w, z within w / 2).
      v = on_plane(w, A(rng) / 2, A(rng) / 2, small(rng));
    }
    // Every other one is a wedge: the third vertex in the view volume (a
    // sliver along a guard-band plane lies outside the view and is rejected).
    if (it % 2) t.v[2] = vtx(A(rng) / 4, A(rng) / 4, A(rng) / 4, W(rng));
    clip_checked(t);
    // Check each crossing of plane p computed from the input's edges.
    for (int i = 0; i < 3; ++i) {
      const Vtx &a = t.v[size_t(i)], &b = t.v[size_t((i + 1) % 3)];
      if ((d(p, a) >= 0) == (d(p, b) >= 0)) continue;
      const Vtx& I = d(p, a) >= 0 ? a : b;
      const Vtx& O = d(p, a) >= 0 ? b : a;
      const Vtx c = rs_clip_intersect(p, I, O);
      EXPECT_EQ(d(p, c), 0);
      const CrossingError e = crossing_error(p, I, O, c);
      for (int k = 0; k < 4; ++k) {
        ASSERT_LE(e.err[k], e.bound[k]) << name(p) << " component " << k;
        worst_err = std::max(worst_err, e.err[k]);
        if (e.bound[k] > 0) worst_ratio = std::max(worst_ratio, e.err[k] / e.bound[k]);
      }
    }
  }
  std::cout << "grazing slivers: worst crossing error " << double(worst_err) << " LSB, " << double(worst_ratio)
            << " of the bound\n";
}

// The Khronos conformance range: coordinates up to +-100000 (and, for the
// arithmetic's headroom, up to the host's limit 2^38 - 1 LSB).
TEST(Clip, LargeCoordinates) {
  std::mt19937_64 rng(100000);
  std::uniform_real_distribution<double> U(-1, 1);
  std::array<size_t, 3> kinds{};
  EndToEnd e;
  for (int it = 0; it < 20000; ++it) {
    Tri t;
    for (Vtx& v : t.v) {
      const double w = 100000 * U(rng);
      v = vu(std::clamp(2.5 * w * U(rng) + 1000 * U(rng), -100000.0, 100000.0),
             std::clamp(2.5 * w * U(rng) + 1000 * U(rng), -100000.0, 100000.0),
             std::clamp(1.5 * w * U(rng), -100000.0, 100000.0), w);
    }
    const ClipOutcome o = clip_checked(t);
    ++kinds[size_t(o.kind)];
    e.add(t, o);
  }
  EXPECT_GT(kinds[0], 100u);
  EXPECT_GT(kinds[1], 100u);
  EXPECT_GT(kinds[2], 5000u);
  std::cout << "+-100000: accepted " << kinds[0] << ", rejected " << kinds[1] << ", clipped " << kinds[2] << "\n";
  EXPECT_EQ(e.clipped, kinds[2]);
  EXPECT_LE(e.count_mismatch, e.clipped / 1000);
  e.print("end to end, +-100000");

  // The extremes of the host's range, every sign combination: no 40-bit overflow
  // in x + 2w or in x = 2w (expect_valid_output packs every vertex).
  const int64_t M = kMaxInput;
  size_t n = 0;
  for (int mask = 0; mask < (1 << 12); mask += 7) {
    Tri t;
    for (int i = 0; i < 3; ++i) {
      auto c = [&](int k) { return (mask >> (4 * i + k)) & 1 ? M : -M; };
      t.v[size_t(i)] = vtx(c(0) / (1 + i), c(1) / (2 - (i & 1)), c(2), c(3) / (1 + (i == 2)));
    }
    clip_checked(t);
    ++n;
  }
  EXPECT_GT(n, 500u);
}

// All three vertices on one plane (d = 0): near and far, and the view-volume
// x, y planes, pass unchanged; on a guard-band plane the triangle is outside
// the view volume and is rejected.
TEST(Clip, TriangleOnAPlane) {
  const double ws[3] = {1, 2.5, 0.75};
  const double a[3] = {0.3, -0.6, 0.1}, b[3] = {-0.2, 0.4, 0.7};
  auto make = [&](auto f) {
    Tri t;
    for (int i = 0; i < 3; ++i) t.v[size_t(i)] = f(ws[i], a[i] * ws[i], b[i] * ws[i]);
    return t;
  };
  const Tri on_near = make([](double w, double p, double q) { return vu(p, q, -w, w); });
  const Tri on_far = make([](double w, double p, double q) { return vu(p, q, w, w); });
  const Tri on_view_right = make([](double w, double p, double q) { return vu(w, p, q / 2, w); });
  const Tri on_view_bottom = make([](double w, double p, double q) { return vu(p, -w, q / 2, w); });
  for (const Tri* t : {&on_near, &on_far, &on_view_right, &on_view_bottom}) {
    const ClipOutcome o = clip_checked(*t);
    EXPECT_EQ(o.kind, ClipKind::Accepted);
    ASSERT_EQ(o.tris.size(), 1u);
    EXPECT_EQ(o.tris[0], *t);
  }
  EXPECT_EQ(d(PlaneNear, on_near.v[0]), 0);
  const Tri on_guard_left = make([](double w, double p, double q) { return vu(-2 * w, p, q / 2, w); });
  const Tri on_guard_top = make([](double w, double p, double q) { return vu(p, 2 * w, q / 2, w); });
  for (const Tri* t : {&on_guard_left, &on_guard_top}) EXPECT_EQ(clip_checked(*t).kind, ClipKind::Rejected);
}

// Degenerate triangles: two or three equal vertices, collinear vertices,
// across planes and behind the eye. No crash, the same outcome whichever
// vertex comes first, a valid polygon, and nothing drawn.
TEST(Clip, DegenerateTriangles) {
  const Vtx in1 = vu(0.3, 0.2, 0.1, 1), in2 = vu(-0.4, 0.1, -0.5, 1.5);
  const Vtx behind = vu(0.5, -0.2, -3, -1), wide = vu(-5, 1, 0.2, 1), deep = vu(0.2, 0.3, 5, 2);
  std::vector<Tri> cases;
  for (const Vtx& out : {behind, wide, deep}) {
    cases.push_back(tri(out, out, in1));  // two equal, outside
    cases.push_back(tri(in1, in1, out));  // two equal, inside
    cases.push_back(tri(out, out, out));  // three equal
    cases.push_back(tri(in1, in1, in1));
    // Collinear: the midpoint of in1 and out (exact when the sum is even).
    const Vtx mid = vtx((in1.x + out.x) / 2, (in1.y + out.y) / 2, (in1.z + out.z) / 2, (in1.w + out.w) / 2);
    cases.push_back(tri(in1, mid, out));
    cases.push_back(tri(mid, out, in1));
    cases.push_back(tri(in2, in1, in2));
  }
  fmt::cfg_t cfg;
  cfg.fb_w = 200;
  cfg.fb_h = 150;
  ModelCore m(cfg);  // one frame buffer for all (each is 2 x 64 MiB)
  m.clear();
  for (size_t k = 0; k < cases.size(); ++k) {
    SCOPED_TRACE("case " + std::to_string(k));
    const ClipOutcome a = clip_checked(cases[k]);
    for (int rot = 1; rot < 3; ++rot) {
      Tri r = cases[k];
      std::rotate(r.v.begin(), r.v.begin() + rot, r.v.end());
      EXPECT_EQ(clip_checked(r).kind, a.kind) << "rotated by " << rot;
    }
    const uint64_t before = m.counts().fragments;
    m.draw(cases[k]);
    // Zero area, and still zero after clipping and snapping: culled.
    EXPECT_EQ(m.counts().fragments - before, 0u);
  }
  EXPECT_EQ(m.counts().triangles_drawn, 0u) << "a degenerate triangle reached the rasterizer";
}

// The largest polygon of the six planes of w > 0: a triangle in the plane
// x/2 + y/2 + z = 0 (w = 1) is cut by the clip box [-2, 2]^2 x [-1, 1] in a
// hexagon; a triangle rotated against it, each vertex beyond two planes,
// loses its three corners to six planes and each edge is cut twice: 3 + 6 =
// 9 vertices, 7 fan triangles. The RTL's arrays hold CLIP_MAX_VERTS = 10,
// one more for the W plane (each plane adds at most one vertex to a convex
// polygon; see TenVerticesEightTriangles).
TEST(Clip, NineVerticesSevenTriangles) {
  static_assert(fmt::CLIP_MAX_VERTS == fmt::CLIP_PLANES + 3);
  const double T[3][3] = {{1, -1, 0}, {0, 1, -1}, {-1, 0, 1}};  // towards alternate hexagon corners
  for (double w : {1.0, 3.5, 1000.0, 0.001}) {
    for (double s : {1.75, 1.85, 1.95}) {
      Tri t;
      for (int i = 0; i < 3; ++i) t.v[size_t(i)] = vu(2 * s * T[i][0] * w, 2 * s * T[i][1] * w, s * T[i][2] * w, w);
      for (const Vtx& v : t.v) {
        int out = 0;
        for (ClipPlane p : kAllPlanes) out += d(p, v) < 0;
        ASSERT_EQ(out, 2);
      }
      const ClipOutcome o = clip_checked(t);
      ASSERT_EQ(o.kind, ClipKind::Clipped);
      EXPECT_EQ(o.tris.size(), 7u) << "w " << w << " s " << s;
      EXPECT_EQ(o.crossings, 12);
      const std::vector<Vtx> poly = polygon(o);
      ASSERT_EQ(poly.size(), 9u);
      std::set<std::tuple<int64_t, int64_t, int64_t, int64_t>> distinct;
      std::array<int, kPlanes> on{};
      for (const Vtx& v : poly) {
        distinct.insert({v.x, v.y, v.z, v.w});
        for (ClipPlane p : kAllPlanes) on[size_t(p)] += d(p, v) == 0;
      }
      EXPECT_EQ(distinct.size(), poly.size());
      EXPECT_EQ(on[size_t(PlaneWMin)], 0);
      for (ClipPlane p : kAllPlanes) {
        if (p != PlaneWMin) {
          EXPECT_GE(on[size_t(p)], 1) << name(p);
        }
      }
      const auto ref = ref_clip(t);
      ASSERT_EQ(ref.size(), poly.size());
      EXPECT_LE(*deviation(o, ref), 2.0L);
    }
  }
}

// The largest polygon with the W plane: NineVerticesSevenTriangles'
// triangle with each vertex at its own w, one of them (152 LSB) below
// CLIP_W_MIN (the first hit of a random search around it). Every one of the
// seven planes cuts: 3 + 7 = 10 vertices, 8 fan triangles, the
// CLIP_MAX_VERTS the RTL's arrays hold (tests/rtl/clipper_test.cpp has it too).
TEST(Clip, TenVerticesEightTriangles) {
  static_assert(fmt::CLIP_MAX_VERTS == 10);
  const Tri base = tri(vtx(17731, -17731, 0, 5103), vtx(0, 21433, -10716, 6168), vtx(-530, 0, 265, 152));
  for (int order = 0; order < 6; ++order) {
    SCOPED_TRACE("order " + std::to_string(order));
    Tri t = base;
    if (order >= 3) std::swap(t.v[0], t.v[1]);
    std::rotate(t.v.begin(), t.v.begin() + order % 3, t.v.end());
    const ClipOutcome o = clip_checked(t);
    ASSERT_EQ(o.kind, ClipKind::Clipped);
    EXPECT_EQ(o.tris.size(), size_t(fmt::CLIP_MAX_VERTS - 2));
    const std::vector<Vtx> poly = polygon(o);
    ASSERT_EQ(poly.size(), size_t(fmt::CLIP_MAX_VERTS));
    std::set<std::tuple<int64_t, int64_t, int64_t, int64_t>> distinct;
    std::array<int, kPlanes> on{};
    for (const Vtx& v : poly) {
      distinct.insert({v.x, v.y, v.z, v.w});
      for (ClipPlane p : kAllPlanes) on[size_t(p)] += d(p, v) == 0;
    }
    EXPECT_EQ(distinct.size(), poly.size());
    for (ClipPlane p : kAllPlanes) EXPECT_GE(on[size_t(p)], 1) << name(p);
    const auto ref = ref_clip(t);
    ASSERT_EQ(ref.size(), poly.size());
    // Seven planes in 10 LSB compound: a vertex slides along the outline by
    // up to 4 LSB against the exact one (measured 3.93), but stays within
    // 2 LSB of the exact outline (measured 1.09); see PolygonCloseToExactClip.
    long double outline = 0;
    for (const Vtx& v : poly) outline = std::max(outline, boundary_distance(v, ref));
    EXPECT_LE(outline, 2.0L);
    EXPECT_LE(*deviation(o, ref), 4.0L);
  }
}

// However awkward the input (tiny, on planes, at the apex, on corners, behind
// the eye), the polygon never outgrows CLIP_MAX_VERTS.
TEST(Clip, NeverMoreThanClipMaxVerts) {
  std::mt19937_64 rng(9);
  std::uniform_int_distribution<int> pick(-2, 2);
  size_t largest = 0;
  for (int it = 0; it < 200000; ++it) {
    Tri t;
    const int64_t span = int64_t(1) << (2 + it % 36);
    std::uniform_int_distribution<int64_t> D(-span, span);
    for (Vtx& v : t.v) {
      v = vtx(D(rng), D(rng), D(rng), D(rng));
      // Snap some coordinates to planes and corners, give or take an LSB.
      if (it & 1) v.x = pick(rng) * v.w + pick(rng) / 2;
      if (it & 2) v.y = pick(rng) * v.w + pick(rng) / 2;
      if (it & 4) v.z = (pick(rng) / 2) * v.w + pick(rng) / 2;
    }
    const ClipOutcome o = rs_clipper(t);
    ASSERT_LE(o.tris.size(), size_t(fmt::CLIP_MAX_VERTS - 2)) << "iteration " << it;
    largest = std::max(largest, o.tris.size() + 2 * !o.tris.empty());
  }
  std::cout << "awkward input: largest polygon " << largest << " vertices\n";
}

}  // namespace
}  // namespace rs
