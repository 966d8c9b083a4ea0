// Shared by the clipper's model-level tests (tests/clip/*_test.cpp): the
// clipper at model level (model/rs_clipper.cpp, mirrored by rtl/rs_clipper.sv),
// a long double reference clip, crossing errors, the perspective set-up.
//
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
#pragma once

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

namespace rs::clip_test {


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
inline const char* name(ClipPlane p) { return fmt::to_string(p); }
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
inline int64_t drift(ClipPlane p) { return kGuardDrift[size_t(p)]; }

inline Vtx vtx(int64_t x, int64_t y, int64_t z, int64_t w, std::array<uint64_t, 4> rgba = {0, 0, 0, 0}) {
  Vtx v;
  v.x = x;
  v.y = y;
  v.z = z;
  v.w = w;
  for (size_t c = 0; c < 4; ++c) v.attr[COLOR_ROWS[c]] = rgba[c];
  return v;
}
// From clip-space units.
inline Vtx vu(double x, double y, double z, double w) {
  return vtx(std::llround(x * ONE), std::llround(y * ONE), std::llround(z * ONE), std::llround(w * ONE));
}
inline Tri tri(const Vtx& a, const Vtx& b, const Vtx& c, uint64_t id = 7) {
  Tri t;
  t.tri_id = id;
  t.v = {a, b, c};
  return t;
}
inline int64_t d(ClipPlane p, const Vtx& v) { return rs_clip_distance(p, v); }
inline bool same_pos(const Vtx& a, const Vtx& b) { return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w; }

// The polygon the fan was cut from: v0, then v1 of the first triangle, then v2 of each.
inline std::vector<Vtx> polygon(const ClipOutcome& o) {
  std::vector<Vtx> p;
  if (o.tris.empty()) return p;
  p = {o.tris[0].v[0], o.tris[0].v[1]};
  for (const Tri& t : o.tris) p.push_back(t.v[2]);
  return p;
}

// The fan structure, the parent's id, the vertex bound, and every vertex
// inside every plane up to kGuardDrift, with w >= CLIP_W_MIN.
inline void expect_valid_output(const Tri& in, const ClipOutcome& o) {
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

inline ClipOutcome clip_checked(const Tri& t) {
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
inline LVtx to_l(const Vtx& v) {
  return {{(long double)v.x, (long double)v.y, (long double)v.z, (long double)v.w, (long double)v.attr[fmt::ATTR_R],
           (long double)v.attr[fmt::ATTR_G], (long double)v.attr[fmt::ATTR_B], (long double)v.attr[fmt::ATTR_A]}};
}
inline long double ld(ClipPlane p, const LVtx& v) {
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
inline std::vector<LVtx> ref_clip(const Tri& t) {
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
inline std::optional<long double> deviation(const ClipOutcome& o, const std::vector<LVtx>& ref) {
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
inline long double boundary_distance(const Vtx& v, const std::vector<LVtx>& ref) {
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
inline std::optional<long double> screen_distance_times_w(const Vtx& v, const std::vector<LVtx>& ref) {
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
inline int forced_component(ClipPlane p) {
  switch (p) {
    case PlaneWMin: return 3;
    case PlaneNear:
    case PlaneFar: return 2;
    case PlaneLeft:
    case PlaneRight: return 0;
    default: return 1;
  }
}
inline CrossingError crossing_error(ClipPlane p, const Vtx& I, const Vtx& O, const Vtx& c) {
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


// A render state for the model core, culling off: what the viewport and
// the rasterizer make of what the clipper emits.
inline fmt::cfg_t core_cfg(int w, int h) {
  fmt::cfg_t cfg;
  cfg.fb_w = uint64_t(w);
  cfg.fb_h = uint64_t(h);
  cfg.clear_depth = (1u << fmt::DEPTH_BITS) - 1;
  return cfg;
}

// What the clipper makes of segment a b, crossing by crossing, as
// Sutherland-Hodgman does for that edge of any polygon holding it; cut, if
// given, says which planes cut it.
inline std::optional<std::pair<Vtx, Vtx>> clip_segment(Vtx a, Vtx b, std::array<bool, kPlanes>* cut = nullptr) {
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
inline std::set<std::pair<std::vector<int64_t>, std::vector<int64_t>>> edges(const ClipOutcome& o) {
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

}  // namespace rs::clip_test
