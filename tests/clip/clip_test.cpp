// The clipper at model level (model/rs_clipper.cpp, mirrored by
// rtl/rs_clipper.sv): outcodes, Sutherland-Hodgman, the crossing arithmetic.
//
// Figures worth knowing (printed by the tests that measure them):
// * a crossing's components are within |O - I| 2^-32 + 1/2 LSB of the exact
//   intersection of the segment I O with the plane; the plane's own
//   coordinate (set from the rounded w) within G (|O_w - I_w| 2^-32 + 1/2),
//   G = 1 for near and far, CLIP_GUARD for the x and y planes;
// * a clipped vertex is exactly inside the plane that made it, and never
//   outside near or far, but the rounding of a later plane's crossing can
//   leave it outside an earlier guard-band plane by up to 2 LSB (left, right)
//   or 1 LSB (bottom); see kGuardDrift.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <optional>
#include <random>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "rs_core.hpp"

namespace rs {
namespace {

using Vtx = fmt::clip_vtx_t;
using Tri = fmt::clip_tri_t;

constexpr int64_t ONE = int64_t(1) << fmt::CLIP_FRAC_BITS;  // 1.0 in clip space
constexpr int64_t G = fmt::CLIP_GUARD;
constexpr int kPlanes = fmt::CLIP_PLANES;
constexpr int64_t kMaxInput = (int64_t(1) << (fmt::CLIP_BITS - 2)) - 1;  // largest |coordinate| the host sends
constexpr uint64_t kColorOne = ((uint64_t(1) << fmt::COLOR_BITS) - 1) << fmt::VTX_COLOR_FRAC_BITS;  // 1.0 (8.16)
const char* const kPlaneName[kPlanes] = {"near", "far", "left", "right", "bottom", "top"};

// How far (LSB) a clipped vertex may lie outside each plane. A crossing made
// by plane p is exactly on p. For a plane q clipped before p, the crossing's
// exact position (a convex combination of two vertices inside q) has
// d_q >= m, m the smaller d_q of the two; rounding each component to nearest
// moves d_q by less than 1/2 + 1/2 for near and far (z + w, w - z: and since
// both round the same rational pair, the sum never drops below floor(m)),
// and less than 1/2 + G/2 = 3/2 for x + G w, so d_q >= m - 1. Right's
// crossings set x = G w, which leaves left at 2 G w >= 0 (likewise bottom
// and top), so only bottom and top add to left and right, top to bottom.
constexpr std::array<int64_t, kPlanes> kGuardDrift = {0, 0, 2, 2, 1, 0};

Vtx vtx(int64_t x, int64_t y, int64_t z, int64_t w, std::array<uint64_t, 4> rgba = {0, 0, 0, 0}) {
  Vtx v;
  v.x = x;
  v.y = y;
  v.z = z;
  v.w = w;
  v.rgba = rgba;
  return v;
}
// From clip-space units.
Vtx vu(double x, double y, double z, double w) {
  return vtx(std::llround(x * ONE), std::llround(y * ONE), std::llround(z * ONE), std::llround(w * ONE));
}
Tri tri(const Vtx& a, const Vtx& b, const Vtx& c, uint64_t id = 7) {
  Tri t;
  t.tri_id = id;
  t.v = {a, b, c};
  return t;
}
int64_t d(int p, const Vtx& v) { return rs_clip_distance(p, v); }
bool same_pos(const Vtx& a, const Vtx& b) { return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w; }

// The polygon the fan was cut from: v0, then v1 of the first triangle, then v2 of each.
std::vector<Vtx> polygon(const ClipOutcome& o) {
  std::vector<Vtx> p;
  if (o.tris.empty()) return p;
  p = {o.tris[0].v[0], o.tris[0].v[1]};
  for (const Tri& t : o.tris) p.push_back(t.v[2]);
  return p;
}

// The fan structure, the parent's id, the vertex bound, and every vertex
// inside every plane up to kGuardDrift, with w >= 0.
void expect_valid_output(const Tri& in, const ClipOutcome& o) {
  ASSERT_LE(o.tris.size(), size_t(fmt::CLIP_MAX_VERTS - 2));
  if (o.kind == ClipKind::Rejected) {
    EXPECT_TRUE(o.tris.empty());
    return;
  }
  if (o.kind == ClipKind::Accepted) {
    ASSERT_EQ(o.tris.size(), 1u);
    EXPECT_EQ(o.tris[0], in);
  }
  for (size_t k = 0; k < o.tris.size(); ++k) {
    const Tri& t = o.tris[k];
    EXPECT_EQ(t.tri_id, in.tri_id);
    EXPECT_EQ(t.v[0], o.tris[0].v[0]) << "fan around v0";
    if (k > 0) {
      EXPECT_EQ(t.v[1], o.tris[k - 1].v[2]) << "fan: consecutive triangles share an edge";
    }
    for (const Vtx& v : t.v) {
      EXPECT_GE(v.w, 0);
      for (int p = 0; p < kPlanes; ++p) EXPECT_GE(d(p, v), -kGuardDrift[size_t(p)]) << kPlaneName[p];
      EXPECT_NO_THROW({
        uint32_t words[Vtx::WORDS] = {};
        v.pack(words);
      }) << "outside the 40-bit clip_vtx_t";
    }
  }
}

ClipOutcome clip_checked(const Tri& t) {
  const ClipOutcome o = rs_clipper(t);
  expect_valid_output(t, o);
  return o;
}

// ---------------------------------------------------------------------------
// Reference: Sutherland-Hodgman in long double (64-bit significand: exact to
// far below one LSB for these magnitudes), same planes, same order, exact t.
struct LVtx {
  long double c[8];  // x y z w r g b a
};
LVtx to_l(const Vtx& v) {
  return {{(long double)v.x, (long double)v.y, (long double)v.z, (long double)v.w, (long double)v.rgba[0],
           (long double)v.rgba[1], (long double)v.rgba[2], (long double)v.rgba[3]}};
}
long double ld(int p, const LVtx& v) {
  const long double x = v.c[0], y = v.c[1], z = v.c[2], w = v.c[3];
  switch (p) {
    case 0: return z + w;
    case 1: return w - z;
    case 2: return x + G * w;
    case 3: return G * w - x;
    case 4: return y + G * w;
    default: return G * w - y;
  }
}
std::vector<LVtx> ref_clip(const Tri& t) {
  std::vector<LVtx> poly = {to_l(t.v[0]), to_l(t.v[1]), to_l(t.v[2])}, next;
  for (int p = 0; p < kPlanes; ++p) {
    bool any_out = false;
    for (const LVtx& v : poly) any_out = any_out || ld(p, v) < 0;
    if (!any_out) continue;
    next.clear();
    for (size_t i = 0; i < poly.size(); ++i) {
      const LVtx &a = poly[i], &b = poly[(i + 1) % poly.size()];
      const bool ain = ld(p, a) >= 0, bin = ld(p, b) >= 0;
      if (ain) next.push_back(a);
      if (ain != bin) {
        const LVtx& I = ain ? a : b;
        const LVtx& O = ain ? b : a;
        const long double s = ld(p, I) / (ld(p, I) - ld(p, O));
        LVtx r;
        for (int c = 0; c < 8; ++c) r.c[c] = I.c[c] + (O.c[c] - I.c[c]) * s;
        next.push_back(r);
      }
    }
    poly.swap(next);
    if (poly.size() < 3) return {};
  }
  return poly;
}
// Largest component difference (LSB) between the clipper's polygon and the
// reference, vertex by vertex, when both have the same vertex count.
std::optional<long double> deviation(const ClipOutcome& o, const std::vector<LVtx>& ref) {
  const std::vector<Vtx> poly = polygon(o);
  if (poly.size() != ref.size()) return std::nullopt;
  long double worst = 0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const LVtx a = to_l(poly[i]);
    for (int c = 0; c < 4; ++c) worst = std::max(worst, std::fabs(a.c[c] - ref[i].c[c]));
  }
  return worst;
}

// Distance (LSB, 4D) from a vertex to the outline of the exact polygon.
long double boundary_distance(const Vtx& v, const std::vector<LVtx>& ref) {
  const LVtx p = to_l(v);
  long double best = INFINITY;
  for (size_t i = 0; i < ref.size(); ++i) {
    const LVtx &a = ref[i], &b = ref[(i + 1) % ref.size()];
    long double ab2 = 0, apab = 0;
    for (int c = 0; c < 4; ++c) {
      ab2 += (b.c[c] - a.c[c]) * (b.c[c] - a.c[c]);
      apab += (p.c[c] - a.c[c]) * (b.c[c] - a.c[c]);
    }
    const long double s = ab2 > 0 ? std::clamp(apab / ab2, 0.0L, 1.0L) : 0.0L;
    long double d2 = 0;
    for (int c = 0; c < 4; ++c) {
      const long double e = p.c[c] - (a.c[c] + s * (b.c[c] - a.c[c]));
      d2 += e * e;
    }
    best = std::min(best, std::sqrt(d2));
  }
  return best;
}

// Distance from a vertex's projection (x/w, y/w) to the outline of the
// exact polygon's projection, times the vertex's w: the screen-space error
// in LSB of w (divide by w for NDC units). nullopt where w <= 0 somewhere.
std::optional<long double> screen_distance_times_w(const Vtx& v, const std::vector<LVtx>& ref) {
  if (v.w <= 0) return std::nullopt;
  const long double px = (long double)v.x / v.w, py = (long double)v.y / v.w;
  long double best = INFINITY;
  for (size_t i = 0; i < ref.size(); ++i) {
    const LVtx &a = ref[i], &b = ref[(i + 1) % ref.size()];
    if (a.c[3] <= 0 || b.c[3] <= 0) return std::nullopt;
    const long double ax = a.c[0] / a.c[3], ay = a.c[1] / a.c[3], bx = b.c[0] / b.c[3], by = b.c[1] / b.c[3];
    const long double ab2 = (bx - ax) * (bx - ax) + (by - ay) * (by - ay);
    const long double s = ab2 > 0 ? std::clamp(((px - ax) * (bx - ax) + (py - ay) * (by - ay)) / ab2, 0.0L, 1.0L) : 0;
    best = std::min(best, std::hypot(px - (ax + s * (bx - ax)), py - (ay + s * (by - ay))));
  }
  return best * v.w;
}

struct EndToEnd {
  size_t clipped = 0, count_mismatch = 0;
  long double worst_pixels = 0;  // on a 4096-pixel viewport (2048 pixels per NDC unit)
  std::vector<long double> vertex_dev, outline_dev, screen_dev;
  void add(const Tri& t, const ClipOutcome& o) {
    if (o.kind != ClipKind::Clipped) return;
    ++clipped;
    const auto ref = ref_clip(t);
    if (auto dv = deviation(o, ref)) vertex_dev.push_back(*dv);
    else ++count_mismatch;
    if (ref.empty()) return;
    long double worst = 0, worst_screen = 0;
    for (const Vtx& v : polygon(o)) {
      worst = std::max(worst, boundary_distance(v, ref));
      if (auto sd = screen_distance_times_w(v, ref)) {
        worst_screen = std::max(worst_screen, *sd);
        worst_pixels = std::max(worst_pixels, *sd / v.w * 2048);
      }
    }
    outline_dev.push_back(worst);
    screen_dev.push_back(worst_screen);
  }
  static long double at(std::vector<long double>& v, double q) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[std::min(v.size() - 1, size_t(double(v.size()) * q))];
  }
  void print(const char* what) {
    std::cout << what << ": " << clipped << " clipped, " << count_mismatch
              << " with another vertex count than the exact clip\n  vertex vs exact vertex (4D): median "
              << double(at(vertex_dev, 0.5)) << ", 99.9% " << double(at(vertex_dev, 0.999)) << ", max "
              << double(at(vertex_dev, 1.0)) << " LSB\n  vertex vs exact outline (4D): 99.9% "
              << double(at(outline_dev, 0.999)) << ", max " << double(at(outline_dev, 1.0))
              << " LSB\n  projected vertex vs projected exact outline, times w: 99.9% "
              << double(at(screen_dev, 0.999)) << ", max " << double(at(screen_dev, 1.0))
              << " LSB; at most " << double(worst_pixels) << " pixels on a 4096-pixel viewport\n";
  }
};

// Screen-space error times w, for perspective input (the near plane keeps w
// >= fp). A crossing's x, y, w are within 1/2 LSB of the segment between its
// ends, which moves x/w by at most (1/2 + |x/w| / 2) / w <= 1.5 / w; t's
// error slides the point along the segment, which keeps it on the outline
// except where it slides past the exact corner (a grazing second crossing
// from a rounded first one). Not a proof, then: measured 4.2, asserted 9.
constexpr long double kScreenBoundTimesW = 9.0L;

// ---------------------------------------------------------------------------
// The crossing checked against exact rational arithmetic.
struct CrossingError {
  long double err[8];    // |computed - exact| per component (x y z w r g b a), LSB
  long double bound[8];  // the stated bound per component
};
CrossingError crossing_error(int p, const Vtx& I, const Vtx& O, const Vtx& c) {
  const int64_t di = d(p, I), dout = d(p, O);
  const i128 den = i128(di) - dout;  // > 0
  auto comp = [](const Vtx& v, int k) -> int64_t {
    return k < 4 ? std::array<int64_t, 4>{v.x, v.y, v.z, v.w}[size_t(k)] : int64_t(v.rgba[size_t(k - 4)]);
  };
  // The coordinate the plane sets from w (z for near and far, x or y for the others).
  const int forced = p < 2 ? 2 : p < 4 ? 0 : 1;
  const long double gain = p < 2 ? 1 : G;
  CrossingError e;
  for (int k = 0; k < 8; ++k) {
    const int64_t a = comp(I, k), b = comp(O, k), got = comp(c, k);
    // got - (a + (b - a) di / den), times den: exact in 128 bits.
    const i128 num = i128(got) * den - (i128(a) * den + i128(b - a) * di);
    e.err[k] = std::fabs((long double)num / (long double)den);
    e.bound[k] = std::fabs((long double)(b - a)) * std::ldexp(1.0L, -fmt::CLIP_T_BITS) + 0.5L;
  }
  e.bound[forced] = gain * e.bound[3];
  return e;
}

// ---------------------------------------------------------------------------
// A perspective camera (the lecture's P, h = -z_camera), in double.
struct Persp {
  double sx, sy, alpha, beta;
  Persp(double fov, double asp, double fp, double bp)
      : sx(1 / std::tan(fov / 2) / asp), sy(1 / std::tan(fov / 2)), alpha(-(fp + bp) / (bp - fp)),
        beta(-2 * fp * bp / (bp - fp)) {}
  // Camera-space point to fixed-point clip space.
  Vtx clip(double x, double y, double z, std::array<uint64_t, 4> rgba = {0, 0, 0, 0}) const {
    Vtx v = vu(x * sx, y * sy, alpha * z + beta, -z);
    v.rgba = rgba;
    return v;
  }
};

// ===========================================================================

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
        ASSERT_GT(c.w, 0);
        EXPECT_GE(d(0, c), 0);
        EXPECT_GE(d(1, c), 0);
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
  EXPECT_EQ(rs_clip_intersect(0, I, O), vu(0.25, 0, -1, 1));
}

// w at and next to 0: the apex of the clip volume, where every plane meets.
TEST(Clip, WNearZero) {
  const Vtx a = vu(0.5, 0.5, 0.2, 1), b = vu(-0.5, 0.25, -0.3, 1);
  // w = 1 LSB, on the view axis: inside every plane, passed unchanged.
  {
    const Tri t = tri(vtx(0, 0, 0, 1), a, b);
    const ClipOutcome o = clip_checked(t);
    EXPECT_EQ(o.kind, ClipKind::Accepted);
  }
  // w = 1 LSB at a corner of the guard band (x = y = 2w, z = -w): inside, on three planes.
  {
    const Tri t = tri(vtx(2, 2, -1, 1), a, b);
    EXPECT_EQ(clip_checked(t).kind, ClipKind::Accepted);
  }
  // w = 1 LSB just outside: (3, 0, 0, 1) is outside right; the crossing is on x = 2w.
  {
    const Tri t = tri(vtx(3, 0, 0, 1), a, b);
    const ClipOutcome o = clip_checked(t);
    EXPECT_EQ(o.kind, ClipKind::Clipped);
    for (const Vtx& v : polygon(o)) EXPECT_GE(d(3, v), 0);
  }
  // w = 0: (0, 0, 0, 0) satisfies every plane with equality, so the clipper
  // passes it; the viewport then drops the triangle (w <= 0). Only a vertex
  // within a few LSB of the clip-space origin can be the apex: a perspective
  // camera never puts one there (the eye is at (0, 0, beta, 0)).
  {
    const Tri t = tri(vtx(0, 0, 0, 0), a, b);
    EXPECT_EQ(clip_checked(t).kind, ClipKind::Accepted);
    fmt::cfg_t cfg;
    cfg.fb_w = 64;
    cfg.fb_h = 64;
    cfg.depth_test = 1;
    cfg.depth_write = 1;
    ModelCore m(cfg);
    m.clear();
    m.draw(t);
    EXPECT_EQ(m.counts().dropped_range, 1u);
  }
  // w = 0 off the apex is outside some plane and is clipped away.
  for (const Vtx& apexless : {vtx(ONE, 0, 0, 0), vtx(0, -ONE, 0, 0), vtx(0, 0, ONE, 0), vtx(0, 0, -ONE, 0)}) {
    const ClipOutcome o = clip_checked(tri(apexless, a, b));
    EXPECT_EQ(o.kind, ClipKind::Clipped);
    for (const Vtx& v : polygon(o)) EXPECT_GT(v.w, 0);
  }
  // A near crossing can round onto the apex: from (0, 0, 0, 1) towards
  // (0, 0, -1, -3), t = 1/5 and w = 1 - round(4/5) = 0.
  EXPECT_EQ(rs_clip_intersect(0, vtx(0, 0, 0, 1), vtx(0, 0, -1, -3)), vtx(0, 0, 0, 0));
  // Tiny triangles around the apex, coordinates in [-4, 4] LSB: no crash,
  // at most nine vertices, w >= 0 and inside every plane (up to kGuardDrift).
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int64_t> D(-4, 4);
  std::array<size_t, 3> kinds{};
  for (int it = 0; it < 50000; ++it) {
    Tri t;
    for (Vtx& v : t.v) v = vtx(D(rng), D(rng), D(rng), D(rng));
    ++kinds[size_t(clip_checked(t).kind)];
    if (::testing::Test::HasFailure()) FAIL() << "at iteration " << it;
  }
  EXPECT_GT(kinds[2], 1000u);
}

// One vertex outside three planes at once (left, bottom and near: a corner
// of the clip volume), the other two inside.
TEST(Clip, VertexOutsideThreePlanes) {
  for (double w : {1.0, 0.01, 1000.0}) {
    const Vtx c = vu(-3 * w, -2.5 * w, -1.5 * w, w);
    const Vtx a = vu(0.5, 0.25, 0, 1), b = vu(0.25, 0.75, 0.5, 1.5);
    ASSERT_LT(d(0, c), 0);
    ASSERT_LT(d(2, c), 0);
    ASSERT_LT(d(4, c), 0);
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
        EXPECT_TRUE(d(0, v) == 0 || d(2, v) == 0 || d(4, v) == 0);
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
    EXPECT_EQ(rs_clip_intersect(3, I, O), vtx(2 * ONE, ONE / 2, ONE / 4, ONE));
  }
  // d = 0 at the inside end: t = 0, the crossing is the inside vertex itself.
  {
    const Vtx I = vtx(2 * ONE, 5, 7, ONE), O = vtx(2 * ONE + 1, ONE, ONE, ONE);
    EXPECT_EQ(rs_clip_intersect(3, I, O), I);
  }
  // Random slivers along all six planes: long edges (up to 2^37 LSB) whose
  // ends are within 16 LSB of the plane; the third vertex is as close.
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int64_t> small(-16, 16);
  long double worst_ratio = 0, worst_err = 0;
  for (int it = 0; it < 30000; ++it) {
    const int p = it % kPlanes;
    const int64_t span = int64_t(1) << (10 + it % 28);
    auto on_plane = [&](int64_t w, int64_t a, int64_t b, int64_t off) {
      // A point with d_p = off: put the plane's coordinate on the plane, then shift.
      switch (p) {
        case 0: return vtx(a, b, -w + off, w);
        case 1: return vtx(a, b, w - off, w);
        case 2: return vtx(-G * w + off, a, b, w);
        case 3: return vtx(G * w - off, a, b, w);
        case 4: return vtx(a, -G * w + off, b, w);
        default: return vtx(a, G * w - off, b, w);
      }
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
        ASSERT_LE(e.err[k], e.bound[k]) << kPlaneName[p] << " component " << k;
        worst_err = std::max(worst_err, e.err[k]);
        worst_ratio = std::max(worst_ratio, e.err[k] / e.bound[k]);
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
  EXPECT_EQ(d(0, on_near.v[0]), 0);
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
  cfg.depth_test = 1;
  cfg.depth_write = 1;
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

// The largest polygon: a triangle in the plane x/2 + y/2 + z = 0 (w = 1) is
// cut by the clip box [-2, 2]^2 x [-1, 1] in a hexagon; a triangle rotated
// against it, each vertex beyond two planes, loses its three corners to six
// planes and each edge is cut twice: 3 + 6 = 9 vertices, 7 fan triangles,
// the CLIP_MAX_VERTS the RTL's arrays hold.
TEST(Clip, NineVerticesSevenTriangles) {
  static_assert(fmt::CLIP_MAX_VERTS == 9);
  const double T[3][3] = {{1, -1, 0}, {0, 1, -1}, {-1, 0, 1}};  // towards alternate hexagon corners
  for (double w : {1.0, 3.5, 1000.0, 0.001}) {
    for (double s : {1.75, 1.85, 1.95}) {
      Tri t;
      for (int i = 0; i < 3; ++i) t.v[size_t(i)] = vu(2 * s * T[i][0] * w, 2 * s * T[i][1] * w, s * T[i][2] * w, w);
      for (const Vtx& v : t.v) {
        int out = 0;
        for (int p = 0; p < kPlanes; ++p) out += d(p, v) < 0;
        ASSERT_EQ(out, 2);
      }
      const ClipOutcome o = clip_checked(t);
      ASSERT_EQ(o.kind, ClipKind::Clipped);
      EXPECT_EQ(o.tris.size(), size_t(fmt::CLIP_MAX_VERTS - 2)) << "w " << w << " s " << s;
      EXPECT_EQ(o.crossings, 12);
      const std::vector<Vtx> poly = polygon(o);
      ASSERT_EQ(poly.size(), size_t(fmt::CLIP_MAX_VERTS));
      std::set<std::tuple<int64_t, int64_t, int64_t, int64_t>> distinct;
      std::array<int, kPlanes> on{};
      for (const Vtx& v : poly) {
        distinct.insert({v.x, v.y, v.z, v.w});
        for (int p = 0; p < kPlanes; ++p) on[size_t(p)] += d(p, v) == 0;
      }
      EXPECT_EQ(distinct.size(), poly.size());
      for (int p = 0; p < kPlanes; ++p) EXPECT_GE(on[size_t(p)], 1) << kPlaneName[p];
      const auto ref = ref_clip(t);
      ASSERT_EQ(ref.size(), poly.size());
      EXPECT_LE(*deviation(o, ref), 2.0L);
    }
  }
}

// However awkward the input (tiny, on planes, at the apex, on corners, behind
// the eye), the polygon never outgrows CLIP_MAX_VERTS.
TEST(Clip, NeverMoreThanNineVertices) {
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

// Trivial accept, trivial reject and the guard band.
TEST(Clip, TrivialAcceptPassesUnchanged) {
  Tri t = tri(vu(0.1, 0.2, 0.3, 1), vu(-0.5, 0.4, -0.2, 2), vu(0.3, -0.7, 0.9, 1));
  t.v[1].rgba = {1, 2, 3, 4};
  const ClipOutcome o = clip_checked(t);
  EXPECT_EQ(o.kind, ClipKind::Accepted);
  ASSERT_EQ(o.tris.size(), 1u);
  EXPECT_EQ(o.tris[0], t);
  EXPECT_EQ(o.crossings, 0);
}

TEST(Clip, TrivialRejectBeyondAViewPlaneInsideTheGuardBand) {
  // All three at 1 < x/w <= 2: inside the guard band, outside the right view
  // plane: nothing of it is in view, so reject wins over accept (in the RTL
  // too: tests/rtl/clipper_test.cpp, RejectWinsInsideTheGuardBand).
  for (int p = 2; p < kPlanes; ++p) {
    Tri t;
    const double q[3][2] = {{1.5, 0}, {1.9, 0.5}, {1.2, -0.8}};
    for (int i = 0; i < 3; ++i) {
      const double e = (p % 2 ? 1 : -1) * q[i][0], o = q[i][1];
      t.v[size_t(i)] = p < 4 ? vu(e, o, 0.1, 1) : vu(o, e, 0.1, 1);
    }
    for (const Vtx& v : t.v) {
      ASSERT_LT(rs_view_distance(p, v), 0);
      for (int k = 0; k < kPlanes; ++k) ASSERT_GE(d(k, v), 0) << "inside the guard band";
    }
    const ClipOutcome o = clip_checked(t);
    EXPECT_EQ(o.kind, ClipKind::Rejected) << kPlaneName[p];
  }
  // Outside near (or far) with all three: rejected, whatever x and y.
  EXPECT_EQ(clip_checked(tri(vu(0, 0, -2, 1), vu(9, 0, -3, 2), vu(0, -9, -1.5, 1))).kind, ClipKind::Rejected);
  EXPECT_EQ(clip_checked(tri(vu(0, 0, 2, 1), vu(9, 0, 3, 2), vu(0, -9, 1.5, 1))).kind, ClipKind::Rejected);
  // Outside different view planes (left, right, top): not rejected.
  EXPECT_NE(clip_checked(tri(vu(-1.5, 0, 0, 1), vu(1.5, 0, 0, 1), vu(0, 1.5, 0, 1))).kind, ClipKind::Rejected);
}

TEST(Clip, PartlyOutsideTheViewInsideTheGuardBandIsAccepted) {
  // Corners beyond the screen (|x/w|, |y/w| up to 2) but inside the guard band.
  const Tri t = tri(vu(-2, -2, 0, 1), vu(3.9, -0.5, 0.5, 2), vu(0.2, 1.95, -0.9, 1));
  const ClipOutcome o = clip_checked(t);
  EXPECT_EQ(o.kind, ClipKind::Accepted);
  EXPECT_EQ(o.crossings, 0);
  // One LSB further out is clipped.
  Tri u = t;
  u.v[0].x -= 1;
  EXPECT_EQ(clip_checked(u).kind, ClipKind::Clipped);
}

// What the clipper makes of segment a b, crossing by crossing, as
// Sutherland-Hodgman does for that edge of any polygon holding it.
std::optional<std::pair<Vtx, Vtx>> clip_segment(Vtx a, Vtx b) {
  for (int p = 0; p < kPlanes; ++p) {
    const bool ain = d(p, a) >= 0, bin = d(p, b) >= 0;
    if (!ain && !bin) return std::nullopt;
    if (ain && bin) continue;
    if (!ain) a = rs_clip_intersect(p, b, a);
    else b = rs_clip_intersect(p, a, b);
  }
  return std::pair{a, b};
}

// The undirected edges of a clipper's output.
std::set<std::pair<std::vector<int64_t>, std::vector<int64_t>>> edges(const ClipOutcome& o) {
  auto key = [](const Vtx& v) {
    return std::vector<int64_t>{v.x, v.y, v.z, v.w, int64_t(v.rgba[0]), int64_t(v.rgba[1]), int64_t(v.rgba[2]),
                                int64_t(v.rgba[3])};
  };
  std::set<std::pair<std::vector<int64_t>, std::vector<int64_t>>> e;
  for (const Tri& t : o.tris)
    for (int i = 0; i < 3; ++i) {
      auto a = key(t.v[size_t(i)]), b = key(t.v[size_t((i + 1) % 3)]);
      if (b < a) std::swap(a, b);
      e.insert({a, b});
    }
  return e;
}

// Crack freedom: two triangles sharing an edge, each stored in either
// direction and in every rotation, clip that edge to the same two points,
// bit for bit, and both outputs hold that edge.
TEST(Clip, SharedEdgeClipsToIdenticalPoints) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> U(-1, 1);
  std::uniform_int_distribution<uint64_t> C(0, kColorOne);
  const Persp cam(1.2, 1.5, 0.05, 30);
  size_t checked = 0, cut = 0;
  for (int it = 0; it < 4000; ++it) {
    auto point = [&] {
      // Camera space, from behind the eye to beyond the far plane, wide.
      return cam.clip(10 * U(rng), 10 * U(rng), -25 * (U(rng) + 0.9), {C(rng), C(rng), C(rng), C(rng)});
    };
    const Vtx A = point(), B = point(), P = point(), Q = point();
    const auto seg = clip_segment(A, B);
    std::vector<ClipOutcome> outs;
    for (const Tri& base : {tri(A, B, P), tri(B, A, Q), tri(A, P, B), tri(B, Q, A)})
      for (int rot = 0; rot < 3; ++rot) {
        Tri t = base;
        std::rotate(t.v.begin(), t.v.begin() + rot, t.v.end());
        outs.push_back(clip_checked(t));
      }
    if (!seg || same_pos(seg->first, seg->second)) continue;
    auto k = [](const Vtx& v) {
      return std::vector<int64_t>{v.x, v.y, v.z, v.w, int64_t(v.rgba[0]), int64_t(v.rgba[1]), int64_t(v.rgba[2]),
                                  int64_t(v.rgba[3])};
    };
    auto e = std::pair{k(seg->first), k(seg->second)};
    if (e.second < e.first) std::swap(e.first, e.second);
    cut += !(same_pos(seg->first, A) && same_pos(seg->second, B));
    for (const ClipOutcome& o : outs) {
      if (o.kind == ClipKind::Rejected) continue;  // the whole triangle is off screen
      ++checked;
      ASSERT_TRUE(edges(o).count(e)) << "iteration " << it << ": shared edge not in the output";
    }
  }
  EXPECT_GT(checked, 5000u);
  EXPECT_GT(cut, 1000u) << "the shared edges were clipped";
  std::cout << "shared edges: " << checked << " outputs checked, " << cut << " edges cut\n";
}

// A flat tessellated grid that spans the screen and reaches behind the eye,
// drawn by the model with culling off: every pixel is covered at most once,
// and every pixel whose centre sees the visible part of the plane (more than
// two pixels from the near-plane cut) exactly once.
TEST(Clip, ClippedGridIsWatertight) {
  const int W = 320, H = 240;
  const double fp = 0.5, bp = 400, fov = 1.2, asp = double(W) / H;
  const Persp cam(fov, asp, fp, bp);
  fmt::cfg_t cfg;
  cfg.fb_w = W;
  cfg.fb_h = H;
  cfg.cull_back = 0;
  cfg.depth_test = 1;
  cfg.depth_write = 1;
  cfg.clear_depth = (1u << fmt::DEPTH_BITS) - 1;
  struct Plane {
    glm::dvec3 o, u, v;  // origin and the two grid directions, camera space
  };
  // Tilted planes whose near-plane cut crosses the screen; the grids run
  // 30 behind the eye to 120 in front and 80 to each side.
  const Plane planes[] = {
      // A floor a little below the view axis at the near distance.
      {{0, -0.15, -0.5}, glm::normalize(glm::dvec3(1, 0.1, 0.2)), glm::normalize(glm::dvec3(0, 0.05, -1))},
      // A slanted wall on the right, a ceiling rolled to the left.
      {{0.12, 0.05, -0.5}, glm::normalize(glm::dvec3(0.3, 1, 0.1)), glm::normalize(glm::dvec3(0.6, -0.1, -1))},
      {{-0.05, 0.1, -0.5}, glm::normalize(glm::dvec3(1, 0.4, -0.3)), glm::normalize(glm::dvec3(-0.2, 0.3, -1))},
  };
  for (size_t pi = 0; pi < std::size(planes); ++pi) {
    SCOPED_TRACE("plane " + std::to_string(pi));
    const Plane& pl = planes[pi];
    const glm::dvec3 u = pl.u, v = glm::normalize(pl.v - glm::dot(pl.v, u) * u);  // orthonormal
    // Graded: cells of about 0.1 around the plane's origin (at the near
    // distance on the view axis), growing geometrically to 80 at the sides,
    // 30 behind the eye and 120 in front, so that many triangles cross the
    // near plane on screen and the far ones are large.
    const int N = 32;
    const double u0 = -80, u1 = 80, v0 = -30, v1 = 120;
    auto graded = [&](int i, double lo, double hi) {
      const double t = 2.0 * i / N - 1, k = 6;
      return (t < 0 ? lo : hi) * std::expm1(k * std::fabs(t)) / std::expm1(k);
    };
    auto grid = [&](int i, int j) {
      const glm::dvec3 p = pl.o + graded(i, u0, u1) * u + graded(j, v0, v1) * v;
      return cam.clip(p.x, p.y, p.z, {uint64_t(i) << 18, uint64_t(j) << 18, 0, kColorOne});
    };
    ModelCore m(cfg);
    m.clear();
    uint64_t id = 0;
    size_t with_w_le_0 = 0;
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) {
        const Vtx a = grid(i, j), b = grid(i + 1, j), c = grid(i + 1, j + 1), e = grid(i, j + 1);
        // Alternate the diagonal and the vertex order, so shared edges are
        // stored both ways round and start anywhere.
        Tri t1 = (i + j) % 2 ? tri(a, b, c, id++) : tri(a, b, e, id++);
        Tri t2 = (i + j) % 2 ? tri(c, e, a, id++) : tri(e, b, c, id++);
        std::rotate(t1.v.begin(), t1.v.begin() + (i % 3), t1.v.end());
        std::rotate(t2.v.begin(), t2.v.begin() + (j % 3), t2.v.end());
        for (const Tri& t : {t1, t2}) {
          for (const Vtx& x : t.v) with_w_le_0 += x.w <= 0;
          m.draw(t);
        }
      }
    ASSERT_GT(with_w_le_0, 20u) << "the grid does not reach behind the eye";
    EXPECT_GT(m.counts().clip_clipped, 10u);
    EXPECT_EQ(m.counts().dropped_range, 0u);
    const Frame f = m.frame();

    // Where the ray through pixel centre (x, y) meets the plane: depth s along
    // the view axis (camera z = -s) and the grid coordinates, or nothing.
    const glm::dvec3 n = glm::cross(u, v);
    auto hit = [&](double px, double py, double& s, double& gu, double& gv) {
      const glm::dvec3 dir((2 * px / W - 1) * std::tan(fov / 2) * asp, (1 - 2 * py / H) * std::tan(fov / 2), -1);
      const double den = glm::dot(n, dir);
      if (std::fabs(den) < 1e-12) return false;
      s = glm::dot(n, pl.o) / den;
      const glm::dvec3 q = s * dir - pl.o;
      gu = glm::dot(q, u);
      gv = glm::dot(q, v);
      return true;
    };
    size_t interior = 0, outside = 0, cut = 0, over = 0, holes = 0, covered = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const uint32_t od = f.overdraw[size_t(f.index(x, y))];
        covered += od > 0;
        if (od > 1) ++over;
        // Classify by the pixel centre and its neighbours two pixels away.
        int vis = 0, hidden = 0, behind_near = 0;
        for (int dy = -2; dy <= 2; dy += 2)
          for (int dx = -2; dx <= 2; dx += 2) {
            double s, gu, gv;
            const bool h = hit(x + 0.5 + dx, y + 0.5 + dy, s, gu, gv);
            const bool on_grid = h && s > 0 && gu > u0 && gu < u1 && gv > v0 && gv < v1;
            const bool in = on_grid && s >= fp && s <= bp;
            (in ? vis : hidden)++;
            behind_near += on_grid && s < fp;
          }
        cut += behind_near == 9;
        if (vis == 9) {
          ++interior;
          if (od != 1) ++holes;
        } else if (hidden == 9) {
          ++outside;
          EXPECT_EQ(od, 0u) << "pixel " << x << "," << y << " drawn where the plane is not visible";
        }
      }
    EXPECT_EQ(over, 0u) << "pixels drawn twice";
    EXPECT_EQ(holes, 0u) << "holes in the interior";
    EXPECT_GT(interior, size_t(W * H / 20));
    EXPECT_GT(cut, size_t(W * H / 20)) << "the near plane does not cut the plane on screen";
    std::cout << "grid " << pi << ": " << m.counts().clip_clipped << " clipped, " << with_w_le_0
              << " vertices with w <= 0; " << covered << " pixels covered, " << interior
              << " interior all covered once, " << outside << " empty where the plane is not visible (" << cut
              << " of them cut away by the near plane)\n";
  }
}

// The crossing against the exact intersection (rational arithmetic in 128
// bits) for random segments of every plane and magnitude: each interpolated
// component within |O - I| 2^-32 + 1/2 LSB (t is floored to 32 fraction
// bits: error < 2^-32; the component is rounded: 1/2), the plane's own
// coordinate within G times the bound of w, and d_p = 0 exactly.
TEST(Clip, CrossingWithinBoundOfExactIntersection) {
  std::mt19937_64 rng(32);
  long double worst[8] = {}, worst_ratio = 0, worst_forced = 0, worst_forced_vs_interp = 0;
  size_t n = 0;
  for (int it = 0; it < 200000; ++it) {
    const int p = it % kPlanes;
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
    ASSERT_EQ(d(p, c), 0) << kPlaneName[p];
    const CrossingError e = crossing_error(p, I, O, c);
    for (int k = 0; k < 8; ++k) {
      ASSERT_LE(e.err[k], e.bound[k]) << kPlaneName[p] << " component " << k << " iteration " << it;
      worst[k] = std::max(worst[k], e.err[k]);
      worst_ratio = std::max(worst_ratio, e.err[k] / e.bound[k]);
    }
    // The forced coordinate against the interpolation bound of that same
    // component (what the README states for every component).
    const int forced = p < 2 ? 2 : p < 4 ? 0 : 1;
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
// ends, for at most six planes). Asserted is that distance as the rasterizer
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
      for (auto& c : v.rgba) c = it % 3 ? C(rng) : (rng() & 1 ? 0 : kColorOne);  // also the extremes
    }
    const ClipOutcome o = clip_checked(t);
    for (const Tri& out : o.tris)
      for (const Vtx& v : out.v)
        for (int c = 0; c < 4; ++c) {
          const uint64_t lo = std::min({t.v[0].rgba[c], t.v[1].rgba[c], t.v[2].rgba[c]});
          const uint64_t hi = std::max({t.v[0].rgba[c], t.v[1].rgba[c], t.v[2].rgba[c]});
          ASSERT_GE(v.rgba[c], lo);
          ASSERT_LE(v.rgba[c], hi);
        }
    // Each input edge's own crossings.
    for (int p = 0; p < kPlanes; ++p)
      for (int i = 0; i < 3; ++i) {
        const Vtx &a = t.v[size_t(i)], &b = t.v[size_t((i + 1) % 3)];
        if ((d(p, a) >= 0) == (d(p, b) >= 0)) continue;
        const Vtx& I = d(p, a) >= 0 ? a : b;
        const Vtx& O = d(p, a) >= 0 ? b : a;
        const Vtx x = rs_clip_intersect(p, I, O);
        ++n;
        for (int c = 0; c < 4; ++c) {
          ASSERT_GE(x.rgba[c], std::min(I.rgba[c], O.rgba[c]));
          ASSERT_LE(x.rgba[c], std::max(I.rgba[c], O.rgba[c]));
        }
      }
  }
  EXPECT_GT(n, 10000u);
}

}  // namespace
}  // namespace rs
