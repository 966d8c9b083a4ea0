// Shared machinery of the unit benches: the verilated units, stall plans, vectors.
#include "bench_common.hpp"

#if VM_COVERAGE
#include <verilated_cov.h>
#endif

#include "coverage/coverage.hpp"

#include <algorithm>
#include <cmath>

namespace rs::bench {

// ---------------------------------------------------------------------------
// Stall plans
const std::vector<StallPlan>& stall_plans() {
  static const std::vector<StallPlan> plans = {
      {"none", 0.0, 0.0, 1, 1},
      {"gaps30_stall30", 0.3, 0.3, 1, 0x30303030u},
      {"gaps50_stall50", 0.5, 0.5, 1, 0x50505050u},
      {"bursts", 0.2, 0.2, 12, 0xB0B5u},     // gaps and stalls of 1..12 clocks
      {"stall70", 0.0, 0.7, 1, 0x70u},       // output back-pressure only
  };
  return plans;
}

std::string plan_name(const ::testing::TestParamInfo<StallPlan>& info) { return info.param.name; }

// ---------------------------------------------------------------------------
// Units
Units::Units() {
  ctx_ = std::make_unique<VerilatedContext>();
  ctx_->fatalOnError(true);
  top_ = std::make_unique<Vrs_units>(ctx_.get(), "rs_units_top");
  Vrs_units& t = *top_;
  t.clk_i = 0;
  t.rst_ni = 0;
  // Every unit's valid_i and ready_i and the inputs its file marks with RS_IN_LOW, generated
  // from tests/rtl/units/*.svh (units_idle.cmake).
#include "units_idle.inc"
  const fmt::cfg_t cfg = make_cfg(64, 64);
  put(t.vp_cfg_i, cfg);
  put(t.setup_cfg_i, cfg);
  put(t.depth_cfg_i, cfg);
  t.eval();
  for (int i = 0; i < 4; ++i) tick();
  t.rst_ni = 1;
  t.eval();
  cycle_ = 0;
}

Units::~Units() {
  // Verilator 5.006 unregisters a model's scopes from the thread's current
  // context (the one made last): make it this model's own first.
  Verilated::threadContextp(ctx_.get());
  top_->final();
#if VM_COVERAGE
  coverage::harvest(*ctx_, "rs_units");
#endif
  top_.reset();
}

void Units::settle() {
  top_->clk_i = 0;
  top_->eval();
}

void Units::edge() {
  top_->clk_i = 1;
  top_->eval();
  ++cycle_;
}

void expect_same_drops(const std::vector<Drop>& want, const std::vector<Drop>& got, const std::string& what,
                       bool complete) {
  const size_t n = std::min(want.size(), got.size());
  for (size_t i = 0; i < n; ++i) {
    if (!(want[i] == got[i])) {
      ADD_FAILURE() << what << ": drop " << i << " differs: model drops input " << want[i].index << " (events "
                    << want[i].kind << "), the RTL input " << got[i].index << " (events " << got[i].kind << ")";
      return;
    }
  }
  if (want.size() != got.size() && (complete || got.size() > want.size()))
    ADD_FAILURE() << what << ": the model drops " << want.size() << " inputs, the RTL " << got.size()
                  << (want.size() > got.size() ? "; first missing: input " + std::to_string(want[n].index)
                                               : "; first extra: input " + std::to_string(got[n].index));
}

// ---------------------------------------------------------------------------
// Vectors
fmt::cfg_t make_cfg(int w, int h) {
  fmt::cfg_t c;
  c.fb_w = uint64_t(w);
  c.fb_h = uint64_t(h);
  c.clear_color = 0xFF000000u;
  c.clear_depth = (uint64_t(1) << fmt::DEPTH_BITS) - 1;
  return c;
}

namespace {

double uni(Rng& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
int64_t uni_i(Rng& rng, int64_t lo, int64_t hi) { return std::uniform_int_distribution<int64_t>(lo, hi)(rng); }

constexpr double kGuard = double(fmt::GUARD_BAND_PIXELS);
constexpr int64_t kXyLimit = int64_t(fmt::GUARD_BAND_PIXELS) << fmt::SUBPIX_BITS;
constexpr int64_t kDepthMax = (int64_t(1) << fmt::DEPTH_BITS) - 1;
constexpr uint64_t kAttrMask = (uint64_t(1) << fmt::VTX_ATTR_BITS) - 1;

}  // namespace

uint64_t random_attr(Rng& rng, size_t k) {
  // Mostly the host's range (colours: UNORM8 in 8.16, at most 255.0), sometimes any 24-bit value.
  const int64_t one = int64_t(attr_vtx_one(k));
  if (uni_i(rng, 0, 15) == 0) return uint64_t(uni_i(rng, 0, (int64_t(1) << fmt::VTX_ATTR_BITS) - 1));
  switch (uni_i(rng, 0, 7)) {
    case 0: return 0;
    case 1: return uint64_t(one);
    default: return uint64_t(uni_i(rng, 0, one));
  }
}

void rhw_rows(fmt::screen_tri_t& t, const std::array<double, 3>& w) {
  const double w_min = std::min({w[0], w[1], w[2]});
  for (size_t k = 0; k < size_t(fmt::NUM_ATTRS); ++k) {
    if (fmt::ATTR_GROUP[k] != fmt::attr_group_e::AttrRhw) continue;
    for (int i = 0; i < 3; ++i)
      t.v[i].attr[k] = uint64_t(std::llround(std::ldexp(w_min / w[i], int(fmt::RHW_FRAC_BITS))));
  }
}

void set_colour(fmt::frag_t& f, std::array<uint64_t, 4> rgba) {
  for (size_t k = 0; k < size_t(fmt::NUM_ATTRS); ++k) {
    const uint64_t mask = (uint64_t(1) << fmt::ATTR_OUT_BITS[k]) - 1;
    if (k != size_t(fmt::ATTR_Z)) f.attr[k] = (rgba[0] * 0x9E37 + rgba[1] * 0x51 + rgba[2] + k * 0x2F1) & mask;
  }
  for (size_t c = 0; c < 4; ++c) f.attr[COLOR_ROWS[c]] = rgba[c];
}

void set_attrs(fmt::screen_vtx_t& v, uint64_t z, std::array<uint64_t, 4> rgba, uint64_t other) {
  for (auto& a : v.attr) a = other;
  v.attr[fmt::ATTR_Z] = z;
  for (size_t c = 0; c < 4; ++c) v.attr[COLOR_ROWS[c]] = rgba[c];
}

Shape random_shape(Rng& rng) {
  // Weighted: most triangles are ordinary or small, a few of each stiff kind.
  static constexpr Shape table[] = {Shape::Any,   Shape::Any,  Shape::Any,  Shape::Small, Shape::Small,
                                    Shape::Small, Shape::Tiny, Shape::Tiny, Shape::Sliver, Shape::Sliver,
                                    Shape::Huge,  Shape::Axis, Shape::Axis, Shape::Outside};
  return table[uni_i(rng, 0, int64_t(std::size(table)) - 1)];
}

ScreenTri random_screen_tri(Rng& rng, const fmt::cfg_t& cfg, Shape shape) {
  const double W = double(cfg.fb_w), H = double(cfg.fb_h);
  ScreenTri t;
  switch (shape) {
    case Shape::Any:
      for (int i = 0; i < 3; ++i) {
        t.x[i] = uni(rng, -0.25 * W, 1.25 * W);
        t.y[i] = uni(rng, -0.25 * H, 1.25 * H);
      }
      break;
    case Shape::Small:
    case Shape::Tiny: {
      const double r = shape == Shape::Small ? 4.0 : 0.6;
      const double cx = uni(rng, 0, W), cy = uni(rng, 0, H);
      for (int i = 0; i < 3; ++i) {
        t.x[i] = cx + uni(rng, -r, r);
        t.y[i] = cy + uni(rng, -r, r);
      }
      break;
    }
    case Shape::Sliver: {
      const double len = uni(rng, 2.0, std::max(W, H));
      const double ang = uni(rng, 0, 2 * M_PI);
      t.x[0] = uni(rng, 0, W);
      t.y[0] = uni(rng, 0, H);
      t.x[1] = t.x[0] + len * std::cos(ang);
      t.y[1] = t.y[0] + len * std::sin(ang);
      const double s = uni(rng, 0, 1), off = uni(rng, -0.4, 0.4);
      t.x[2] = t.x[0] + s * (t.x[1] - t.x[0]) - off * std::sin(ang);
      t.y[2] = t.y[0] + s * (t.y[1] - t.y[0]) + off * std::cos(ang);
      break;
    }
    case Shape::Huge:
      for (int i = 0; i < 3; ++i) {
        t.x[i] = uni(rng, -kGuard, kGuard);
        t.y[i] = uni(rng, -kGuard, kGuard);
      }
      break;
    case Shape::Axis: {
      // A right angle with a horizontal and a vertical edge, all vertices on pixel centres.
      const double cx = double(uni_i(rng, -2, int64_t(W) + 1)) + 0.5;
      const double cy = double(uni_i(rng, -2, int64_t(H) + 1)) + 0.5;
      const int64_t m = std::max<int64_t>(1, std::min<int64_t>(64, int64_t(std::max(W, H))));
      const double dx = double(uni_i(rng, 1, m) * (uni_i(rng, 0, 1) ? 1 : -1));
      const double dy = double(uni_i(rng, 1, m) * (uni_i(rng, 0, 1) ? 1 : -1));
      t.x = {cx, cx + dx, cx};
      t.y = {cy, cy, cy + dy};
      break;
    }
    case Shape::Outside: {
      const int side = int(uni_i(rng, 0, 3));
      for (int i = 0; i < 3; ++i) {
        t.x[i] = uni(rng, -0.5 * W, 1.5 * W);
        t.y[i] = uni(rng, -0.5 * H, 1.5 * H);
        if (side == 0) t.x[i] = uni(rng, -std::min(kGuard, 2 * W), -0.01);
        if (side == 1) t.x[i] = uni(rng, W + 0.01, std::min(kGuard - 1, 2 * W + 1));
        if (side == 2) t.y[i] = uni(rng, -std::min(kGuard, 2 * H), -0.01);
        if (side == 3) t.y[i] = uni(rng, H + 0.01, std::min(kGuard - 1, 2 * H + 1));
      }
      break;
    }
  }
  for (int i = 0; i < 3; ++i) {
    t.x[i] = std::clamp(t.x[i], -kGuard, kGuard - 1.0 / 256);
    t.y[i] = std::clamp(t.y[i], -kGuard, kGuard - 1.0 / 256);
    t.z[i] = uni_i(rng, 0, 9) == 0 ? double(uni_i(rng, 0, 1)) : uni(rng, 0, 1);
    for (size_t k = 0; k < size_t(fmt::NUM_ATTRS); ++k)
      if (attr_from_vertex(k)) t.attr[i][k] = random_attr(rng, k);
  }
  return t;
}

fmt::screen_tri_t to_screen(const ScreenTri& t, uint64_t id) {
  fmt::screen_tri_t s;
  s.tri_id = id;
  for (int i = 0; i < 3; ++i) {
    s.v[i].x = std::clamp<int64_t>(std::llround(std::ldexp(t.x[i], fmt::SUBPIX_BITS)), -kXyLimit, kXyLimit - 1);
    s.v[i].y = std::clamp<int64_t>(std::llround(std::ldexp(t.y[i], fmt::SUBPIX_BITS)), -kXyLimit, kXyLimit - 1);
    for (size_t k = 0; k < size_t(fmt::NUM_ATTRS); ++k)
      if (attr_from_vertex(k)) s.v[i].attr[k] = t.attr[i][k];
    s.v[i].attr[fmt::ATTR_Z] = uint64_t(std::clamp<int64_t>(std::llround(t.z[i] * double(kDepthMax)), 0, kDepthMax));
  }
  rhw_rows(s, {1 + 3 * t.z[0], 1 + 3 * t.z[1], 1 + 3 * t.z[2]});
  return s;
}

fmt::clip_tri_t to_clip(const ScreenTri& t, const fmt::cfg_t& cfg, uint64_t id, Rng& rng) {
  const double W = double(cfg.fb_w), H = double(cfg.fb_h);
  const double one = double(int64_t(1) << fmt::CLIP_FRAC_BITS);
  const double limit = std::ldexp(1.0, fmt::CLIP_BITS - 1 - fmt::CLIP_FRAC_BITS - 1);  // half the range
  fmt::clip_tri_t c;
  c.tri_id = id;
  for (int i = 0; i < 3; ++i) {
    const double nx = 2.0 * t.x[i] / W - 1.0, ny = 1.0 - 2.0 * t.y[i] / H, nz = 2.0 * t.z[i] - 1.0;
    const double nmax = std::max({1.0, std::fabs(nx), std::fabs(ny)});
    // w log-uniform in [2^-6, 2^8], kept so that x, y, z stay well inside the fixed-point range.
    double w = std::exp2(uni(rng, -6.0, 8.0));
    w = std::min(w, limit / nmax);
    const int64_t wf = std::max<int64_t>(1, std::llround(w * one));
    c.v[i].w = wf;
    c.v[i].x = std::llround(nx * double(wf));
    c.v[i].y = std::llround(ny * double(wf));
    c.v[i].z = std::clamp<int64_t>(std::llround(nz * double(wf)), -wf, wf);
    for (size_t k = 0; k < size_t(fmt::NUM_ATTRS); ++k)
      c.v[i].attr[k] = attr_from_vertex(k) ? t.attr[i][k] : uint64_t(wf * int64_t(k + 1)) & kAttrMask;
  }
  return c;
}

void random_attrs(Rng& rng, fmt::screen_tri_t& t) {
  std::array<double, 3> w{};
  for (int i = 0; i < 3; ++i) {
    t.v[i].attr[fmt::ATTR_Z] = uint64_t(uni_i(rng, 0, 9) == 0 ? uni_i(rng, 0, 1) * kDepthMax : uni_i(rng, 0, kDepthMax));
    for (size_t k = 0; k < size_t(fmt::NUM_ATTRS); ++k)
      if (attr_from_vertex(k)) t.v[i].attr[k] = random_attr(rng, k);
    w[i] = 1 + 3 * double(t.v[i].attr[fmt::ATTR_Z]) / double(kDepthMax);
  }
  rhw_rows(t, w);
}

fmt::screen_tri_t screen_tri(uint64_t id, std::array<int64_t, 6> xy, Rng& rng) {
  fmt::screen_tri_t s;
  s.tri_id = id;
  for (int i = 0; i < 3; ++i) {
    s.v[i].x = xy[2 * i];
    s.v[i].y = xy[2 * i + 1];
  }
  random_attrs(rng, s);
  return s;
}

fmt::draw_state_t random_draw_state(Rng& rng, uint64_t id) {
  fmt::draw_state_t s;
  s.draw_id = id & ((uint64_t(1) << fmt::DRAW_ID_BITS) - 1);
  s.cull_mode = fmt::cull_mode_e(rng() % 3);
  s.depth_test = rng() % 2;
  s.depth_func = fmt::depth_func_e(rng() % 8);
  s.depth_write = rng() % 2;
  s.color_write = rng() % (uint64_t(1) << fmt::COLOR_CHANNELS);
  const uint64_t all = (uint64_t(1) << fmt::NUM_ATTRS) - 1;
  const uint64_t r = rng() % 8;
  s.attr_en = r < 2 ? all : r == 2 ? 0 : rng() & all;
  s.tex_combine = fmt::tex_combine_e(rng() % 3);
  s.tex.proj = fmt::tex_proj_e(rng() % 2);
  s.tex.log2_w = rng() % (fmt::TEX_LOG2_MAX + 1);
  s.tex.log2_h = rng() % (fmt::TEX_LOG2_MAX + 1);
  s.tex.lod_bias = int64_t(rng() % 1024) - 512;
  s.tex.lod_min = int64_t(rng() % 1024) - 512;
  s.tex.lod_max = int64_t(rng() % 4096);
  s.sampler.filter = fmt::tex_filter_e(rng() % 5);
  s.sampler.wrap_u = fmt::tex_wrap_e(rng() % 3);
  s.sampler.wrap_v = fmt::tex_wrap_e(rng() % 3);
  s.sampler.tex = rng() % fmt::TEX_DESCS;
  return s;
}

std::optional<fmt::cull_tri_t> model_cull(const fmt::screen_tri_t& t) {
  return rs::rs_cull(draw_state_reset(), t);
}

std::vector<fmt::screen_tri_t> directed_screen_tris(const fmt::cfg_t& cfg, Rng& rng) {
  const int64_t W = int64_t(cfg.fb_w), H = int64_t(cfg.fb_h);
  auto P = [](int64_t k) { return (k << fmt::SUBPIX_BITS) + fmt::SUBPIX_HALF; };  // the centre of pixel k, in subpixels
  const int64_t G = kXyLimit;                        // the guard band: [-G, G)
  const int64_t mx = std::min<int64_t>(W - 1, 40), my = std::min<int64_t>(H - 1, 40);
  std::vector<std::array<int64_t, 6>> v = {
      // Horizontal top edge and vertical left edge, vertices on pixel centres, both windings.
      {P(1), P(1), P(5), P(1), P(1), P(5)},
      {P(1), P(1), P(1), P(5), P(5), P(1)},
      // Horizontal bottom edge, vertical right edge.
      {P(1), P(5), P(5), P(5), P(5), P(1)},
      {P(5), P(1), P(5), P(5), P(1), P(3)},
      // A quad split along its diagonal through pixel centres: shared edge, both triangles.
      {P(2), P(2), P(10), P(2), P(10), P(10)},
      {P(2), P(2), P(10), P(10), P(2), P(10)},
      // Vertices on pixel centres, general orientation.
      {P(1), P(1), P(9), P(4), P(3), P(8)},
      {P(0), P(0), P(mx), P(my / 2), P(mx / 3), P(my)},
      // Sub-pixel: one covering a centre, one covering none (setup drops it), one on a centre.
      {P(3) - 10, P(3) - 10, P(3) + 10, P(3) - 5, P(3), P(3) + 10},
      {256 * 3 + 10, 256 * 3 + 10, 256 * 3 + 50, 256 * 3 + 20, 256 * 3 + 30, 256 * 3 + 60},
      {P(2), P(2), P(2) + 3, P(2), P(2), P(2) + 3},
      // Long thin slivers across the viewport, nearly horizontal and nearly vertical.
      {0, P(2), 256 * W - 1, P(2) + 1, 256 * W - 1, P(2) + 3},
      {P(2), 0, P(2) + 2, 256 * H - 1, P(2) + 5, 256 * H - 1},
      {P(0), P(0), P(W - 1), P(H - 1), P(W - 1) - 1, P(H - 1)},
      // Huge: out to the guard band. Halves of the viewport along its diagonal, and one
      // triangle covering all of it.
      {-G, -G, G - 1, -G, G - 1, G - 1},
      {-G, -G, G - 1, G - 1, -G, G - 1},
      {-8000 * 256, -100 * 256, 8000 * 256, -100 * 256, 2048 * 256, G - 1},
      {-G, -G, G - 1, -G, -G, G - 1},  // the far corner only: covers nothing of a small viewport
      // Partly outside, and entirely outside on each side (setup drops them).
      {-100 * 256, -100 * 256, P(20), P(2), P(3), P(30)},
      {-G, P(0), -1, P(0), -1000, P(5)},
      {256 * W, P(0), G - 1, P(3), 256 * W + 7, P(9)},
      {P(0), -G, P(4), -1, P(9), -300},
      {P(0), 256 * H, P(4), G - 1, P(9), 256 * H + 1000},
      // Edges exactly through the first and last pixel centres of the viewport.
      {P(0) - 1, P(0), P(0) - 1, P(3), -1000, P(1)},  // right of it only 1/256 left of centre 0
      {P(0), P(0), P(0), P(3), -1000, P(1)},          // a vertical edge through centre 0
      {P(W - 1), P(0), P(W - 1), P(4), 256 * W + 900, P(2)},
  };
  std::vector<fmt::screen_tri_t> out;
  for (auto& xy : v) {
    for (auto& c : xy) c = std::clamp<int64_t>(c, -G, G - 1);
    out.push_back(screen_tri(out.size(), xy, rng));
  }
  // Steep attributes: a sub-pixel-wide sliver with Z and colours from 0 to full scale
  // (gradients beyond ATTR_BITS saturate).
  {
    fmt::screen_tri_t t = screen_tri(out.size(), {P(2), P(2), P(2) + 1, P(40), P(2), P(40)}, rng);
    set_attrs(t.v[0], 0, {0, 0, 0, 0}, 0);
    set_attrs(t.v[1], uint64_t(kDepthMax), {0xFFFFFF, 0xFF0000, 0, 0xFFFFFF}, kAttrMask);
    set_attrs(t.v[2], 0, {0, 0xFF0000, 0xFFFFFF, 0}, 0);
    out.push_back(t);
    fmt::screen_tri_t u = screen_tri(out.size(), {P(2), P(2), P(40), P(2) + 1, P(40), P(2)}, rng);
    set_attrs(u.v[1], uint64_t(kDepthMax), {0xFFFFFF, 0xFF0000, 0, 0xFFFFFF}, kAttrMask);
    set_attrs(u.v[0], 0, {0, 0, 0, 0}, 0);
    set_attrs(u.v[2], 0, {0, 0xFF0000, 0xFFFFFF, 0}, kAttrMask);
    out.push_back(u);
  }
  // Constant attributes (zero gradients) and extreme ones.
  {
    fmt::screen_tri_t t = screen_tri(out.size(), {P(1), P(1), P(30), P(2), P(4), P(25)}, rng);
    for (auto& vx : t.v) set_attrs(vx, 12345, {0x800000, 0x800000, 0x800000, 0x800000}, 0x800000);
    out.push_back(t);
    fmt::screen_tri_t u = screen_tri(out.size(), {P(1), P(1), P(30), P(2), P(4), P(25)}, rng);
    set_attrs(u.v[0], 0, {0, 0, 0, 0}, 0);
    set_attrs(u.v[1], uint64_t(kDepthMax), {0xFFFFFF, 0xFFFFFF, 0xFFFFFF, 0xFFFFFF}, kAttrMask);
    set_attrs(u.v[2], uint64_t(kDepthMax), {0xFFFFFF, 0, 0xFFFFFF, 0}, 0);
    out.push_back(u);
  }
  return out;
}

std::vector<fmt::cull_tri_t> setup_inputs(const fmt::cfg_t& cfg, uint64_t seed, int n_clip, int n_screen) {
  Rng rng(seed);
  std::vector<fmt::cull_tri_t> v;
  auto add = [&](const std::optional<fmt::cull_tri_t>& c) {
    if (!c) return;
    fmt::cull_tri_t t = *c;
    t.tri_id = v.size();
    v.push_back(t);
  };
  for (const fmt::screen_tri_t& t : directed_screen_tris(cfg, rng)) {
    fmt::screen_tri_t other = t;
    std::swap(other.v[1], other.v[2]);
    add(model_cull(t));
    add(model_cull(other));
  }
  for (int i = 0; i < n_clip; ++i) {
    const fmt::clip_tri_t c = to_clip(random_screen_tri(rng, cfg, random_shape(rng)), cfg, uint64_t(i), rng);
    if (auto s = rs::rs_viewport(cfg, c)) add(rs::rs_cull(draw_state_reset(), *s));
  }
  for (int i = 0; i < n_screen; ++i)
    add(model_cull(to_screen(random_screen_tri(rng, cfg, random_shape(rng)), uint64_t(i))));
  return v;
}

std::vector<fmt::setup_tri_t> span_inputs(const fmt::cfg_t& cfg, uint64_t seed, int n_clip, int n_screen) {
  std::vector<fmt::setup_tri_t> v;
  for (const fmt::cull_tri_t& c : setup_inputs(cfg, seed, n_clip, n_screen))
    if (auto s = rs::rs_setup(cfg, c)) v.push_back(*s);
  return v;
}

}  // namespace rs::bench
