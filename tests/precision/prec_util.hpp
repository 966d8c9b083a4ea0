// Shared helpers of the precision tests: an independent exact reference
// (integer edge functions with the Direct3D 11 top-left rule, from
// reference/exact_raster.hpp; exact rational plane values), the model pipeline driven from snapped screen-space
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

#include "reference/exact_raster.hpp"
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

using exact::kSub;   // subpixels per pixel
using exact::kHalf;  // pixel centre offset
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
using exact::centre;

// ---------------------------------------------------------------------------
// Independent reference: exact coverage with the Direct3D 11 top-left rule
// (model/reference/exact_raster.hpp, shared with `rastersim report stability`).
using exact::Pixel;
using exact::RefTri;
inline std::vector<Pixel> ref_coverage(const cfg_t& cfg, const screen_tri_t& t) {
  return exact::coverage(int64_t(cfg.fb_w), int64_t(cfg.fb_h), t);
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
