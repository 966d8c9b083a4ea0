// Shared helpers of the precision tests: an independent exact reference
// (integer edge functions with the Direct3D 11 top-left rule, exact rational
// plane values), the model pipeline driven from snapped screen-space
// triangles, and clip-space inputs that project exactly onto chosen snapped
// coordinates.
//
// Everything here is exact integer arithmetic (__int128) unless a name says
// otherwise; nothing is taken from the model except the unit under test.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "rs_core.hpp"
#include "rs_model.hpp"

namespace rs::prec {

using i128 = __int128;
using fmt::cfg_t;
using fmt::frag_t;
using fmt::screen_tri_t;
using fmt::span_t;
using fmt::beat_kind_e;
using fmt::cull_mode_e;
using fmt::draw_state_t;

constexpr int64_t kSub = int64_t(1) << fmt::SUBPIX_BITS;                         // subpixels per pixel
constexpr int64_t kHalf = kSub / 2;                                                // pixel centre offset
constexpr int64_t kGuard = int64_t(fmt::GUARD_BAND_PIXELS) << fmt::SUBPIX_BITS;    // |X| bound, subpixels
constexpr int64_t kDepthMax = (int64_t(1) << fmt::DEPTH_BITS) - 1;
constexpr int64_t kColorMax = (int64_t(1) << fmt::COLOR_BITS) - 1;                 // 255
constexpr int64_t kColorOne = kColorMax << fmt::VTX_COLOR_FRAC_BITS;               // 1.0 in 8.16

inline std::string to_string(i128 v) {
  if (v == 0) return "0";
  bool neg = v < 0;
  unsigned __int128 m = neg ? (unsigned __int128)(-v) : (unsigned __int128)v;
  char buf[48];
  int n = 0;
  while (m) {
    buf[n++] = char('0' + int(m % 10));
    m /= 10;
  }
  std::string s = neg ? "-" : "";
  while (n) s += buf[--n];
  return s;
}

// Seed of the random tests: fixed, overridable with RS_PREC_SEED for exploration.
inline uint64_t test_seed(uint64_t dflt) {
  if (const char* s = std::getenv("RS_PREC_SEED")) return std::strtoull(s, nullptr, 0) ^ dflt;
  return dflt;
}

inline cfg_t make_test_cfg(int w, int h) {
  cfg_t c;
  c.fb_w = uint64_t(w);
  c.fb_h = uint64_t(h);
  c.clear_color = 0xFF000000u;
  c.clear_depth = uint64_t(kDepthMax);
  return c;
}
// The reset draw state (no culling, LESS with writes, every row), back faces culled if asked.
inline draw_state_t make_test_state(bool cull_back = false) {
  draw_state_t s = draw_state_reset();
  if (cull_back) s.cull_mode = cull_mode_e::CullBack;
  return s;
}

// A snapped screen-space vertex with attributes: X, Y in subpixels (16.8),
// Z in UNORM24 LSBs, colours in 8.16; every other attribute 0.
inline fmt::screen_vtx_t svtx(int64_t x, int64_t y, uint64_t z = 0, uint64_t r = 0, uint64_t g = 0,
                              uint64_t b = 0, uint64_t a = 0) {
  fmt::screen_vtx_t v;
  v.x = x;
  v.y = y;
  v.attr[fmt::ATTR_Z] = z;
  const uint64_t rgba[4] = {r, g, b, a};
  for (size_t c = 0; c < 4; ++c) v.attr[COLOR_ROWS[c]] = rgba[c];
  return v;
}
inline screen_tri_t stri(const fmt::screen_vtx_t& a, const fmt::screen_vtx_t& b, const fmt::screen_vtx_t& c,
                         uint64_t id = 0) {
  screen_tri_t t;
  t.tri_id = id;
  t.v = {a, b, c};
  return t;
}
// Pixel centre of pixel index p, in subpixels.
constexpr int64_t centre(int64_t p) { return p * kSub + kHalf; }

// ---------------------------------------------------------------------------
// Independent reference: exact coverage with the Direct3D 11 top-left rule.
//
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

  explicit RefTri(const screen_tri_t& t) {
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

// Coverage of the triangle over the viewport, row-major list of (x, y).
struct Pixel {
  int64_t x, y;
  bool operator==(const Pixel&) const = default;
  bool operator<(const Pixel& o) const { return y != o.y ? y < o.y : x < o.x; }
};
inline std::vector<Pixel> ref_coverage(const cfg_t& cfg, const screen_tri_t& t) {
  std::vector<Pixel> out;
  RefTri r(t);
  if (r.degenerate) return out;
  // Pixel range that can contain samples: computed with floor division, independently of rs_setup.
  auto fdiv = [](int64_t a, int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); };
  const int64_t xmin = std::min({r.x[0], r.x[1], r.x[2]}), xmax = std::max({r.x[0], r.x[1], r.x[2]});
  const int64_t ymin = std::min({r.y[0], r.y[1], r.y[2]}), ymax = std::max({r.y[0], r.y[1], r.y[2]});
  const int64_t px0 = std::max<int64_t>(0, fdiv(xmin, kSub) - 1);
  const int64_t px1 = std::min<int64_t>(int64_t(cfg.fb_w) - 1, fdiv(xmax, kSub) + 1);
  const int64_t py0 = std::max<int64_t>(0, fdiv(ymin, kSub) - 1);
  const int64_t py1 = std::min<int64_t>(int64_t(cfg.fb_h) - 1, fdiv(ymax, kSub) + 1);
  for (int64_t py = py0; py <= py1; ++py)
    for (int64_t px = px0; px <= px1; ++px)
      if (r.covers_pixel(px, py)) out.push_back({px, py});
  return out;
}

// ---------------------------------------------------------------------------
// The model pipeline from a snapped triangle: rs_cull -> rs_setup -> rs_span -> rs_interp.
struct Raster {
  std::optional<fmt::cull_tri_t> cull;
  std::optional<fmt::setup_tri_t> setup;
  std::vector<span_t> spans;
};
inline Raster raster_setup(const cfg_t& cfg, const screen_tri_t& t, const draw_state_t& st = draw_state_reset()) {
  Raster r;
  r.cull = rs_cull(st, t);
  if (!r.cull) return r;
  r.setup = rs_setup(cfg, *r.cull);
  if (!r.setup) return r;
  rs_span(*r.setup, r.spans);
  return r;
}
// Calls fn(span, frags of that span) span by span (memory stays small for big triangles).
inline Raster raster_each(const cfg_t& cfg, const screen_tri_t& t,
                          const std::function<void(const span_t&, const std::vector<frag_t>&)>& fn,
                          const draw_state_t& st = draw_state_reset()) {
  Raster r = raster_setup(cfg, t, st);
  std::vector<frag_t> frags;
  for (const span_t& s : r.spans) {
    frags.clear();
    rs_interp(s, frags);
    fn(s, frags);
  }
  return r;
}
inline std::vector<Pixel> model_coverage(const cfg_t& cfg, const screen_tri_t& t,
                                         const draw_state_t& st = draw_state_reset()) {
  std::vector<Pixel> out;
  raster_each(cfg, t, [&](const span_t&, const std::vector<frag_t>& fr) {
    for (const frag_t& f : fr) out.push_back({int64_t(f.x), int64_t(f.y)});
  }, st);
  return out;
}

// ---------------------------------------------------------------------------
// Clip-space input that projects exactly onto the snapped (X, Y) in a W x H
// viewport: w = 128 W H k (raw fixed point), x = (X - 128 W) H k,
// y = (128 H - Y) W k, so (x / w + 1) W / 2 * 256 = X exactly and likewise Y.
// z is given as a fraction zn / zd of w (zd divides nothing in particular:
// the depth is whatever the viewport unit computes from it); the colour rows
// get rgba, every other attribute 0.
inline fmt::clip_vtx_t clip_exact(int64_t X, int64_t Y, int W, int H, int64_t k, int64_t z_num = 0,
                                  int64_t z_den = 1, std::array<uint64_t, 4> rgba = {kColorOne, kColorOne,
                                                                                      kColorOne, kColorOne}) {
  fmt::clip_vtx_t v;
  v.w = int64_t(128) * W * H * k;
  v.x = (X - int64_t(128) * W) * H * k;
  v.y = (int64_t(128) * H - Y) * W * k;
  v.z = int64_t(i128(v.w) * z_num / z_den);
  for (size_t c = 0; c < 4; ++c) v.attr[COLOR_ROWS[c]] = rgba[c];
  return v;
}

}  // namespace rs::prec
