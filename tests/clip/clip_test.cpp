// The clipper at model level (model/rs_clipper.cpp, mirrored by
// rtl/rs_clipper.sv): outcodes, Sutherland-Hodgman, the crossing arithmetic.
//
// Figures worth knowing (printed by the tests that measure them):
// * a crossing's components are within |O - I| 2^-32 + 1/2 LSB of the exact
//   intersection of the segment I O with the plane; the plane's own
//   coordinate (set from the rounded w) within G (|O_w - I_w| 2^-32 + 1/2),
//   G = 1 for near and far, CLIP_GUARD for the x and y planes; the W plane's
//   w = CLIP_W_MIN is exact;
// * a clipped vertex is exactly inside the plane that made it, never below
//   the W plane (w >= CLIP_W_MIN: it is clipped first, and an interpolated w
//   lies between its ends) and never outside near or far, but the rounding
//   of a later plane's crossing can leave it outside an earlier guard-band
//   plane by up to 2 LSB (left, right) or 1 LSB (bottom); see kGuardDrift.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <map>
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
using ClipPlane = fmt::clip_plane_e;
using enum fmt::clip_plane_e;

constexpr int64_t ONE = int64_t(1) << fmt::CLIP_FRAC_BITS;  // 1.0 in clip space
constexpr int64_t G = fmt::CLIP_GUARD;
constexpr int kPlanes = fmt::CLIP_PLANES;
constexpr int64_t kWMin = fmt::CLIP_W_MIN;
// Every plane, in the clipper's order.
constexpr std::array<ClipPlane, kPlanes> kAllPlanes = {PlaneWMin,  PlaneNear,   PlaneFar, PlaneLeft,
                                                       PlaneRight, PlaneBottom, PlaneTop};
const char* name(ClipPlane p) { return fmt::to_string(p); }
constexpr int64_t kMaxInput = (int64_t(1) << (fmt::CLIP_BITS - 2)) - 1;  // largest |coordinate| the host sends
constexpr uint64_t kColorOne = ((uint64_t(1) << fmt::COLOR_BITS) - 1) << fmt::VTX_COLOR_FRAC_BITS;  // 1.0 (8.16)

// How far (LSB) a clipped vertex may lie outside each plane. A crossing made
// by plane p is exactly on p. For a plane q clipped before p, the crossing's
// exact position (a convex combination of two vertices inside q) has
// d_q >= m, m the smaller d_q of the two; rounding each component to nearest
// moves d_q by less than 1/2 + 1/2 for near and far (z + w, w - z: and since
// both round the same rational pair, the sum never drops below floor(m)),
// and less than 1/2 + G/2 = 3/2 for x + G w, so d_q >= m - 1. Right's
// crossings set x = G w, which leaves left at 2 G w >= 0 (likewise bottom
// and top), so only bottom and top add to left and right, top to bottom.
// The W plane never drifts: an interpolated w lies between its ends.
constexpr std::array<int64_t, kPlanes> kGuardDrift = {0, 0, 0, 2, 2, 1, 0};  // in kAllPlanes order
int64_t drift(ClipPlane p) { return kGuardDrift[size_t(p)]; }

Vtx vtx(int64_t x, int64_t y, int64_t z, int64_t w, std::array<uint64_t, 4> rgba = {0, 0, 0, 0}) {
  Vtx v;
  v.x = x;
  v.y = y;
  v.z = z;
  v.w = w;
  for (size_t c = 0; c < 4; ++c) v.attr[COLOR_ROWS[c]] = rgba[c];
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
int64_t d(ClipPlane p, const Vtx& v) { return rs_clip_distance(p, v); }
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
// inside every plane up to kGuardDrift, with w >= CLIP_W_MIN.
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
      EXPECT_GE(v.w, kWMin);
      for (ClipPlane p : kAllPlanes) EXPECT_GE(d(p, v), -drift(p)) << name(p);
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
  return {{(long double)v.x, (long double)v.y, (long double)v.z, (long double)v.w, (long double)v.attr[fmt::ATTR_R],
           (long double)v.attr[fmt::ATTR_G], (long double)v.attr[fmt::ATTR_B], (long double)v.attr[fmt::ATTR_A]}};
}
long double ld(ClipPlane p, const LVtx& v) {
  const long double x = v.c[0], y = v.c[1], z = v.c[2], w = v.c[3];
  switch (p) {
    case PlaneWMin: return w - kWMin;
    case PlaneNear: return z + w;
    case PlaneFar: return w - z;
    case PlaneLeft: return x + G * w;
    case PlaneRight: return G * w - x;
    case PlaneBottom: return y + G * w;
    case PlaneTop: return G * w - y;
  }
  return 0;
}
std::vector<LVtx> ref_clip(const Tri& t) {
  std::vector<LVtx> poly = {to_l(t.v[0]), to_l(t.v[1]), to_l(t.v[2])}, next;
  for (ClipPlane p : kAllPlanes) {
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
  long double bound[8];  // the stated bound per component (0: exact)
};
// The component (x y z w) a plane's crossing sets on the plane.
int forced_component(ClipPlane p) {
  switch (p) {
    case PlaneWMin: return 3;
    case PlaneNear:
    case PlaneFar: return 2;
    case PlaneLeft:
    case PlaneRight: return 0;
    default: return 1;
  }
}
CrossingError crossing_error(ClipPlane p, const Vtx& I, const Vtx& O, const Vtx& c) {
  const int64_t di = d(p, I), dout = d(p, O);
  const i128 den = i128(di) - dout;  // > 0
  auto comp = [](const Vtx& v, int k) -> int64_t {
    return k < 4 ? std::array<int64_t, 4>{v.x, v.y, v.z, v.w}[size_t(k)] : int64_t(v.attr[COLOR_ROWS[size_t(k - 4)]]);
  };
  // The coordinate the plane sets from w (z for near and far, x or y for the
  // others), or w itself, which the W plane sets to the exact CLIP_W_MIN.
  const int forced = forced_component(p);
  const long double gain = p == PlaneNear || p == PlaneFar ? 1 : G;
  CrossingError e;
  for (int k = 0; k < 8; ++k) {
    const int64_t a = comp(I, k), b = comp(O, k), got = comp(c, k);
    // got - (a + (b - a) di / den), times den: exact in 128 bits.
    const i128 num = i128(got) * den - (i128(a) * den + i128(b - a) * di);
    e.err[k] = std::fabs((long double)num / (long double)den);
    e.bound[k] = std::fabs((long double)(b - a)) * std::ldexp(1.0L, -fmt::CLIP_T_BITS) + 0.5L;
  }
  e.bound[forced] = p == PlaneWMin ? 0 : gain * e.bound[3];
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
    for (size_t c = 0; c < 4; ++c) v.attr[COLOR_ROWS[c]] = rgba[c];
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

// A render state for the model core, culling off: what the viewport and
// the rasterizer make of what the clipper emits.
fmt::cfg_t core_cfg(int w, int h) {
  fmt::cfg_t cfg;
  cfg.fb_w = uint64_t(w);
  cfg.fb_h = uint64_t(h);
  cfg.clear_depth = (1u << fmt::DEPTH_BITS) - 1;
  return cfg;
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

// Trivial accept, trivial reject and the guard band.
TEST(Clip, TrivialAcceptPassesUnchanged) {
  Tri t = tri(vu(0.1, 0.2, 0.3, 1), vu(-0.5, 0.4, -0.2, 2), vu(0.3, -0.7, 0.9, 1));
  for (size_t c = 0; c < 4; ++c) t.v[1].attr[COLOR_ROWS[c]] = c + 1;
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
  for (ClipPlane p : {PlaneLeft, PlaneRight, PlaneBottom, PlaneTop}) {
    Tri t;
    const double q[3][2] = {{1.5, 0}, {1.9, 0.5}, {1.2, -0.8}};
    for (int i = 0; i < 3; ++i) {
      const double e = (p == PlaneRight || p == PlaneTop ? 1 : -1) * q[i][0], o = q[i][1];
      t.v[size_t(i)] = p == PlaneLeft || p == PlaneRight ? vu(e, o, 0.1, 1) : vu(o, e, 0.1, 1);
    }
    for (const Vtx& v : t.v) {
      ASSERT_LT(rs_view_distance(p, v), 0);
      for (ClipPlane k : kAllPlanes) ASSERT_GE(d(k, v), 0) << "inside the guard band";
    }
    const ClipOutcome o = clip_checked(t);
    EXPECT_EQ(o.kind, ClipKind::Rejected) << name(p);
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
// Sutherland-Hodgman does for that edge of any polygon holding it; cut, if
// given, says which planes cut it.
std::optional<std::pair<Vtx, Vtx>> clip_segment(Vtx a, Vtx b, std::array<bool, kPlanes>* cut = nullptr) {
  for (ClipPlane p : kAllPlanes) {
    const bool ain = d(p, a) >= 0, bin = d(p, b) >= 0;
    if (!ain && !bin) return std::nullopt;
    if (ain && bin) continue;
    if (cut) (*cut)[size_t(p)] = true;
    if (!ain) a = rs_clip_intersect(p, b, a);
    else b = rs_clip_intersect(p, a, b);
  }
  return std::pair{a, b};
}

// The undirected edges of a clipper's output.
std::set<std::pair<std::vector<int64_t>, std::vector<int64_t>>> edges(const ClipOutcome& o) {
  auto key = [](const Vtx& v) {
    return std::vector<int64_t>{v.x, v.y, v.z, v.w, int64_t(v.attr[fmt::ATTR_R]), int64_t(v.attr[fmt::ATTR_G]), int64_t(v.attr[fmt::ATTR_B]),
                                int64_t(v.attr[fmt::ATTR_A])};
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
      return std::vector<int64_t>{v.x, v.y, v.z, v.w, int64_t(v.attr[fmt::ATTR_R]), int64_t(v.attr[fmt::ATTR_G]), int64_t(v.attr[fmt::ATTR_B]),
                                  int64_t(v.attr[fmt::ATTR_A])};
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
// The pixel at (x, y) and its neighbours two pixels away, seen through
// hit(px, py, depth, u, v) (the ray through a screen point meets the grid's
// plane at `depth` along the view axis, at grid coordinates u, v): how many
// see the grid between fp and bp, how many do not, and how many see it in
// front of the near plane.
struct PixelView {
  int vis = 0, hidden = 0, behind_near = 0;
};
template <typename Hit>
PixelView classify_pixel(const Hit& hit, int x, int y, double fp, double bp, double u0, double u1, double v0,
                         double v1) {
  PixelView p;
  for (int dy = -2; dy <= 2; dy += 2)
    for (int dx = -2; dx <= 2; dx += 2) {
      double depth, gu, gv;
      const bool h = hit(x + 0.5 + dx, y + 0.5 + dy, depth, gu, gv);
      const bool on_grid = h && depth > 0 && gu > u0 && gu < u1 && gv > v0 && gv < v1;
      const bool in = on_grid && depth >= fp && depth <= bp;
      (in ? p.vis : p.hidden)++;
      p.behind_near += on_grid && depth < fp;
    }
  return p;
}

TEST(Clip, ClippedGridIsWatertight) {
  const int W = 320, H = 240;
  const double fp = 0.5, bp = 400, fov = 1.2, asp = double(W) / H;
  const Persp cam(fov, asp, fp, bp);
  fmt::cfg_t cfg;
  cfg.fb_w = W;
  cfg.fb_h = H;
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
        const auto [vis, hidden, behind_near] = classify_pixel(hit, x, y, fp, bp, u0, u1, v0, v1);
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

// A consistently oriented mesh (every triangle counter-clockwise, so each
// shared edge is stored one way round in one triangle and the other way in
// its neighbour, and Sutherland-Hodgman walks it inside-to-outside in one
// and outside-to-inside in the other) whose shared edges cross the W plane,
// the near plane and a guard-band plane, drawn by the model with culling
// off. ClippedGridIsWatertight's planes, 512 times smaller about the eye
// (the near plane at 2^-10, four times CLIP_W_MIN), as 64 long thin columns
// from a row 20000 behind the eye to 0.23 in front of it. Where a clipped
// edge ends depends on the direction it is clipped in only through t's
// floor to 32 fraction bits (2^-32 of the edge, along it) and rounding
// ties, which vanish on short edges and after the snapping to 1/256 pixel
// (ClippedGridIsWatertight cannot see them). Here they cannot hide: over
// the edges from the far row (2^34 LSB) that slide is several LSB at the W
// plane's crossing, which rounds across the edge differently, and the near
// crossing at w of about 1024 LSB turns one LSB across the edge into 0.15
// pixel on screen. Checked: each interior shared edge is in both
// neighbours' output clipped to the same two points, bit for bit; no pixel
// is covered twice; and every pixel whose centre and its neighbours two
// pixels away see the visible part of the plane is covered exactly once.
TEST(Clip, ClippedMeshOppositeEdgesIsWatertight) {
  const int W = 320, H = 240;
  const double s = 1.0 / 512;  // the scale of the scene against ClippedGridIsWatertight's
  const double fp = 0.5 * s, bp = 400 * s, fov = 1.2, asp = double(W) / H;
  ASSERT_GE(std::llround(fp * ONE), 4 * kWMin);
  const Persp cam(fov, asp, fp, bp);
  const fmt::cfg_t cfg = core_cfg(W, H);
  struct Plane {
    glm::dvec3 o, u, v;  // origin and the two grid directions, camera space
  };
  const Plane planes[] = {
      {{0, -0.15 * s, -0.5 * s}, glm::normalize(glm::dvec3(1, 0.1, 0.2)), glm::normalize(glm::dvec3(0, 0.05, -1))},
      {{0.12 * s, 0.05 * s, -0.5 * s}, glm::normalize(glm::dvec3(0.3, 1, 0.1)),
       glm::normalize(glm::dvec3(0.6, -0.1, -1))},
      {{-0.05 * s, 0.1 * s, -0.5 * s}, glm::normalize(glm::dvec3(1, 0.4, -0.3)),
       glm::normalize(glm::dvec3(-0.2, 0.3, -1))},
  };
  for (size_t pi = 0; pi < std::size(planes); ++pi) {
    SCOPED_TRACE("plane " + std::to_string(pi));
    const Plane& pl = planes[pi];
    const glm::dvec3 u = pl.u, v = glm::normalize(pl.v - glm::dot(pl.v, u) * u);  // orthonormal
    // Columns across u, rows along v: the first far behind the eye, the
    // second in front of the near plane, the rest ahead of it.
    const int N = 64;
    const double rows[] = {-20000, 6 * s, 12 * s, 24 * s, 48 * s, 96 * s, 120 * s};
    const int M = int(std::size(rows)) - 1;
    const double u0 = -8 * s, u1 = 8 * s, v0 = rows[0], v1 = rows[M];
    std::vector<Vtx> vert;
    for (int j = 0; j <= M; ++j)
      for (int i = 0; i <= N; ++i) {
        const glm::dvec3 p = pl.o + (u0 + (u1 - u0) * i / N) * u + rows[j] * v;
        vert.push_back(cam.clip(p.x, p.y, p.z, {uint64_t(i) << 17, uint64_t(j) << 20, 0, kColorOne}));
      }
    auto at = [&](int i, int j) { return j * (N + 1) + i; };
    // Two counter-clockwise triangles a quad (in u, v; the diagonal
    // alternates), each starting at another vertex.
    std::vector<std::array<int, 3>> mesh;
    for (int j = 0; j < M; ++j)
      for (int i = 0; i < N; ++i) {
        const int a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), e = at(i, j + 1);
        std::array<int, 3> t1 = (i + j) % 2 ? std::array{a, b, c} : std::array{a, b, e};
        std::array<int, 3> t2 = (i + j) % 2 ? std::array{a, c, e} : std::array{b, c, e};
        std::rotate(t1.begin(), t1.begin() + (i + 2 * j) % 3, t1.end());
        std::rotate(t2.begin(), t2.begin() + (2 * i + j + 1) % 3, t2.end());
        mesh.push_back(t1);
        mesh.push_back(t2);
      }
    // Every interior edge: once each way round.
    std::map<std::pair<int, int>, std::vector<size_t>> stored;  // directed edge -> triangles
    for (size_t k = 0; k < mesh.size(); ++k)
      for (int e = 0; e < 3; ++e) stored[{mesh[k][size_t(e)], mesh[k][size_t((e + 1) % 3)]}].push_back(k);
    ModelCore m(cfg);
    m.clear();
    std::vector<ClipOutcome> out;
    for (size_t k = 0; k < mesh.size(); ++k) {
      const Tri t = tri(vert[size_t(mesh[k][0])], vert[size_t(mesh[k][1])], vert[size_t(mesh[k][2])], k);
      out.push_back(rs_clipper(t));
      m.draw(t);
    }
    EXPECT_EQ(m.counts().dropped_range, 0u);
    size_t shared = 0, w_near_guard = 0, checked = 0, split = 0;
    for (const auto& [edge, tris] : stored) {
      ASSERT_EQ(tris.size(), 1u) << "a directed edge twice: not consistently oriented";
      if (edge.first > edge.second) continue;
      const auto back = stored.find({edge.second, edge.first});
      if (back == stored.end()) continue;  // the mesh's border
      ++shared;
      const size_t ta = tris[0], tb = back->second[0];
      if (out[ta].kind == ClipKind::Rejected && out[tb].kind == ClipKind::Rejected) continue;
      std::array<bool, kPlanes> cut{};
      const Vtx &A = vert[size_t(edge.first)], &B = vert[size_t(edge.second)];
      const auto seg = clip_segment(A, B, &cut);
      if (!seg || same_pos(seg->first, seg->second)) continue;
      const bool guard = cut[size_t(PlaneLeft)] || cut[size_t(PlaneRight)] || cut[size_t(PlaneBottom)] ||
                         cut[size_t(PlaneTop)];
      w_near_guard += cut[size_t(PlaneWMin)] && cut[size_t(PlaneNear)] && guard;
      // The one triangle stores it A -> B, the other B -> A; with one end
      // inside a plane and the other outside, one walks it in to out, the other out to in.
      const bool crossed = std::find(cut.begin(), cut.end(), true) != cut.end();
      auto k = [](const Vtx& x) {
        return std::vector<int64_t>{x.x, x.y, x.z, x.w, int64_t(x.attr[fmt::ATTR_R]), int64_t(x.attr[fmt::ATTR_G]), int64_t(x.attr[fmt::ATTR_B]),
                                    int64_t(x.attr[fmt::ATTR_A])};
      };
      auto e = std::pair{k(seg->first), k(seg->second)};
      if (e.second < e.first) std::swap(e.first, e.second);
      for (size_t t : {ta, tb}) {
        if (out[t].kind == ClipKind::Rejected) continue;
        checked += crossed;
        if (!edges(out[t]).count(e)) ++split;
      }
    }
    EXPECT_EQ(split, 0u) << "shared edges clipped to different points by the two neighbours";
    EXPECT_GT(w_near_guard, 40u) << "too few shared edges cross the W, near and guard-band planes";
    EXPECT_GT(checked, 100u);
    const Frame f = m.frame();

    const glm::dvec3 n = glm::cross(u, v);
    auto hit = [&](double px, double py, double& depth, double& gu, double& gv) {
      const glm::dvec3 dir((2 * px / W - 1) * std::tan(fov / 2) * asp, (1 - 2 * py / H) * std::tan(fov / 2), -1);
      const double den = glm::dot(n, dir);
      if (std::fabs(den) < 1e-12) return false;
      depth = glm::dot(n, pl.o) / den;
      const glm::dvec3 q = depth * dir - pl.o;
      gu = glm::dot(q, u);
      gv = glm::dot(q, v);
      return true;
    };
    size_t interior = 0, cut_away = 0, over = 0, holes = 0, drawn_outside = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const uint32_t od = f.overdraw[f.index(x, y)];
        over += od > 1;
        const auto [vis, hidden, behind_near] = classify_pixel(hit, x, y, fp, bp, u0, u1, v0, v1);
        cut_away += behind_near == 9;
        if (vis == 9) {
          ++interior;
          holes += od != 1;
        } else if (hidden == 9) {
          drawn_outside += od != 0;
        }
      }
    EXPECT_EQ(over, 0u) << "pixels drawn twice";
    EXPECT_EQ(holes, 0u) << "holes in the interior";
    EXPECT_EQ(drawn_outside, 0u) << "pixels drawn where the plane is not visible";
    EXPECT_GT(interior, size_t(W * H / 20));
    EXPECT_GT(cut_away, size_t(W * H / 20)) << "the near plane does not cut the plane on screen";
    std::cout << "mesh " << pi << ": " << shared << " shared edges, " << w_near_guard
              << " of them cut by the W, near and a guard-band plane; " << m.counts().clip_clipped
              << " triangles clipped; " << interior << " interior pixels covered once, " << over
              << " covered twice, " << holes << " holes\n";
  }
}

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
