// The exact reference of the rasterizer's arithmetic, independent of the
// model: coverage of snapped triangles with the Direct3D 11 top-left rule,
// and the exact rational plane value of an attribute at a pixel centre.
// Used by the precision tests and by `rastersim report stability`.
//
// Everything is exact integer arithmetic (__int128): snapped coordinates
// are 16.8 subpixels inside the guard band, so an edge function is below
// 2^47 and a plane numerator below 2^(40 + 47 + 2).
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "rs_formats.hpp"

namespace rs::exact {

using i128 = __int128;

inline constexpr int64_t kSub = int64_t(1) << fmt::SUBPIX_BITS;  // subpixels per pixel
inline constexpr int64_t kHalf = kSub / 2;                       // pixel centre offset

// Pixel centre of pixel index p, in subpixels.
constexpr int64_t centre(int64_t p) { return p * kSub + kHalf; }

// Written from the rule's wording, not from the model's bias trick: a sample
// is inside when, for every edge, it lies strictly on the side of the third
// vertex, or exactly on the edge's line and the edge is a top edge (exactly
// horizontal, third vertex below it: larger Y, row 0 at the top) or a left
// edge (not horizontal, third vertex to its right at the third vertex's
// height). Zero-area triangles cover nothing. Vertex order does not matter.
struct RefTri {
  int64_t x[3], y[3];
  bool degenerate = false;
  bool top_left[3] = {false, false, false};  // edge k: vertex k -> vertex k+1
  int side[3] = {0, 0, 0};                    // sign of the third vertex for edge k

  static i128 cross(i128 ax, i128 ay, i128 bx, i128 by) { return ax * by - ay * bx; }
  // Side of point p relative to the line through vertex i -> vertex j (exact).
  i128 edge_fn(int k, i128 px, i128 py) const {
    const int i = k, j = (k + 1) % 3;
    return cross(i128(x[j]) - x[i], i128(y[j]) - y[i], px - x[i], py - y[i]);
  }

  // Tri: anything with v[3] of snapped .x, .y (screen_tri_t, cull_tri_t).
  template <typename Tri>
  explicit RefTri(const Tri& t) {
    for (int i = 0; i < 3; ++i) {
      x[i] = t.v[i].x;
      y[i] = t.v[i].y;
    }
    const i128 a2 = cross(i128(x[1]) - x[0], i128(y[1]) - y[0], i128(x[2]) - x[0], i128(y[2]) - y[0]);
    if (a2 == 0) {
      degenerate = true;
      return;
    }
    for (int k = 0; k < 3; ++k) {
      const int i = k, j = (k + 1) % 3, o = (k + 2) % 3;
      const i128 s = edge_fn(k, x[o], y[o]);
      side[k] = s > 0 ? 1 : -1;
      if (y[i] == y[j]) {
        top_left[k] = y[o] > y[i];  // horizontal, and the triangle lies below: a top edge
      } else {
        // Is the third vertex to the right of the edge's line at its own height?
        // x_line(y_o) = x_i + (y_o - y_i) (x_j - x_i) / (y_j - y_i); compare x_o with it.
        const i128 dy = i128(y[j]) - y[i];
        const i128 lhs = (i128(x[o]) - x[i]) * dy - (i128(y[o]) - y[i]) * (i128(x[j]) - x[i]);
        top_left[k] = dy > 0 ? lhs > 0 : lhs < 0;
      }
    }
  }
  // Coverage of the sample at (sx, sy) in subpixels.
  bool covers_sample(int64_t sx, int64_t sy) const {
    if (degenerate) return false;
    for (int k = 0; k < 3; ++k) {
      const i128 e = edge_fn(k, sx, sy) * side[k];
      if (e < 0) return false;
      if (e == 0 && !top_left[k]) return false;
    }
    return true;
  }
  bool covers_pixel(int64_t px, int64_t py) const { return covers_sample(centre(px), centre(py)); }
};

struct Pixel {
  int64_t x, y;
  bool operator==(const Pixel&) const = default;
  bool operator<(const Pixel& o) const { return y != o.y ? y < o.y : x < o.x; }
};

// The pixels of a width x height viewport whose centres the triangle covers, row-major.
template <typename Tri>
std::vector<Pixel> coverage(int64_t width, int64_t height, const Tri& t) {
  std::vector<Pixel> out;
  RefTri r(t);
  if (r.degenerate) return out;
  // Pixel range that can contain samples: computed with floor division, independently of rs_setup.
  auto fdiv = [](int64_t a, int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); };
  const int64_t xmin = std::min({r.x[0], r.x[1], r.x[2]}), xmax = std::max({r.x[0], r.x[1], r.x[2]});
  const int64_t ymin = std::min({r.y[0], r.y[1], r.y[2]}), ymax = std::max({r.y[0], r.y[1], r.y[2]});
  const int64_t px0 = std::max<int64_t>(0, fdiv(xmin, kSub) - 1);
  const int64_t px1 = std::min<int64_t>(width - 1, fdiv(xmax, kSub) + 1);
  const int64_t py0 = std::max<int64_t>(0, fdiv(ymin, kSub) - 1);
  const int64_t py1 = std::min<int64_t>(height - 1, fdiv(ymax, kSub) + 1);
  for (int64_t py = py0; py <= py1; ++py)
    for (int64_t px = px0; px <= px1; ++px)
      if (r.covers_pixel(px, py)) out.push_back({px, py});
  return out;
}

// The exact value num / den of attribute row k's plane through the three
// snapped vertices, at the centre of pixel (px, py), in units of
// 2^-ATTR_FRAC_BITS output LSB (den > 0; den = 0 for a zero-area triangle):
//   A(P) = sum_i A_i E_i(P) / area2,  E_i(P) = cross(v_{i+1} - P, v_{i+2} - P),
// A_i the vertex value shifted to plane units by ATTR_FRAC_BITS - ATTR_VTX_FRAC[k].
struct Rational {
  i128 num = 0, den = 0;
};
template <typename Tri>
Rational plane_value(const Tri& t, size_t k, int64_t px, int64_t py) {
  const auto& v = t.v;
  const i128 area2 =
      (i128(v[1].x) - v[0].x) * (i128(v[2].y) - v[0].y) - (i128(v[2].x) - v[0].x) * (i128(v[1].y) - v[0].y);
  if (area2 == 0) return {};
  const i128 sgn = area2 < 0 ? -1 : 1;
  const i128 Px = centre(px), Py = centre(py);
  const int s = int(fmt::ATTR_FRAC_BITS - fmt::ATTR_VTX_FRAC[k]);
  i128 num = 0;
  for (int i = 0; i < 3; ++i) {
    const auto& a = v[(i + 1) % 3];
    const auto& b = v[(i + 2) % 3];
    const i128 E = ((i128(a.x) - Px) * (i128(b.y) - Py) - (i128(a.y) - Py) * (i128(b.x) - Px)) * sgn;
    num += (i128(v[i].attr[k]) << s) * E;
  }
  return {num, area2 * sgn};
}

// |q 2^ATTR_FRAC_BITS - num / den| in output LSBs, for an output value q.
inline long double error_lsb(uint64_t q, const Rational& r) {
  const i128 d = (i128(q) << fmt::ATTR_FRAC_BITS) * r.den - r.num;
  return (long double)(d < 0 ? -d : d) / ((long double)r.den * (long double)(i128(1) << fmt::ATTR_FRAC_BITS));
}

}  // namespace rs::exact
