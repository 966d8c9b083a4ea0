// Random streams for the fuzzer (random_stream.hpp).
#include "fuzz/random_stream.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "host/splitmix.hpp"
#include "host/texture.hpp"
#include "host/to_hardware.hpp"
#include "rs_formats.hpp"

namespace rs::fuzz {

namespace {

// The draws' attribute groups by name (triangle_file.hpp's attrs= words).
constexpr std::array<const char*, 8> kGroups = {"depth", "rhw",    "color", "texcoord",
                                                "normal", "generic", "light", "view"};

class Rng {
 public:
  explicit Rng(uint64_t seed) : g_(seed) {}
  uint64_t next() { return g_.next(); }
  // Uniform in [0, n), n > 0 (the top bits, by multiplication: no modulo bias worth the name at these n).
  uint64_t below(uint64_t n) { return uint64_t((unsigned __int128)(next()) * n >> 64); }
  int range(int lo, int hi) { return lo + int(below(uint64_t(hi - lo + 1))); }  // [lo, hi]
  double uniform() { return g_.uniform(); }
  double uniform(double lo, double hi) { return g_.uniform(lo, hi); }
  bool chance(double p) { return uniform() < p; }
  template <typename T, size_t N>
  T pick(const std::array<T, N>& a) {
    return a[size_t(below(N))];
  }
  // Uniform in log scale between lo and hi (both > 0).
  double log_uniform(double lo, double hi) { return lo * std::pow(hi / lo, uniform()); }

 private:
  SplitMix64 g_;
};

// A value on the hardware's input grid, inside its range (to_hardware()
// refuses what rounds outside (-2^18, 2^18)).
double on_grid(double v) {
  constexpr double step = 1.0 / double(int64_t(1) << fmt::CLIP_FRAC_BITS);
  const double lim = CLIP_INPUT_LIMIT - 2 * step;
  return std::round(std::clamp(v, -lim, lim) / step) * step;
}

glm::vec3 unit_vector(Rng& r) {
  for (;;) {
    const glm::vec3 v(float(r.uniform(-1, 1)), float(r.uniform(-1, 1)), float(r.uniform(-1, 1)));
    const float n = glm::length(v);
    if (n > 0.05f && n <= 1.0f) return v / n;
  }
}

// A colour component: mostly anywhere in [0, 1], sometimes its ends.
float unorm(Rng& r) {
  const double p = r.uniform();
  if (p < 0.08) return 0.0f;
  if (p < 0.16) return 1.0f;
  return float(r.uniform());
}

// A texture coordinate: a few repeats of the texture, [0, 1], or the ends of [-16, 16).
float texcoord(Rng& r) {
  const double p = r.uniform();
  if (p < 0.6) return float(r.uniform(-2.0, 3.0));
  if (p < 0.8) return float(r.uniform());
  if (p < 0.9) return float(-16.0 + r.uniform(0.0, 0.01));
  return float(16.0 - r.uniform(0.0, 0.01));  // reads back clamped below 16 (texcoord_to_vertex)
}

// The vertex values that are not the position.
void surface(Rng& r, ClipVertex& v) {
  v.rgba = glm::vec4(unorm(r), unorm(r), unorm(r), unorm(r));
  v.uv = glm::vec2(texcoord(r), texcoord(r));
  v.normal = unit_vector(r);
  v.generic = glm::vec3(unorm(r), unorm(r), unorm(r));
  // Mostly towards the viewer (lit), sometimes anywhere (grazing, behind).
  v.light = r.chance(0.7) ? glm::normalize(glm::vec3(unit_vector(r)) + glm::vec3(0, 0, 1.5f)) : unit_vector(r);
  v.view = r.chance(0.7) ? glm::normalize(glm::vec3(unit_vector(r)) + glm::vec3(0, 0, 1.5f)) : unit_vector(r);
}

// A vertex at NDC (x, y, z) with clip w.
ClipVertex at_ndc(double x, double y, double z, double w) {
  ClipVertex v;
  v.pos = glm::dvec4(on_grid(x * w), on_grid(y * w), on_grid(z * w), on_grid(w));
  return v;
}

struct Viewport {
  int w, h;
  double px() const { return 2.0 / w; }  // a pixel's width in NDC
  double py() const { return 2.0 / h; }
};

// The kinds of triangle, in the order of kWeights.
enum class Kind { Inside, Sliver, SubPixel, BeyondPlanes, NearW, Huge, LongRow, OnePixelRun, Count };
using Weights = std::array<double, size_t(Kind::Count)>;
constexpr Weights kMixed = {30, 10, 12, 14, 8, 4, 8, 6};
constexpr Weights kFrontEnd = {0, 18, 34, 28, 6, 4, 0, 10};

Kind pick_kind(Rng& r, const Weights& weights) {
  double total = 0;
  for (double w : weights) total += w;
  double x = r.uniform(0, total);
  for (size_t k = 0; k < weights.size(); ++k) {
    if (x < weights[k]) return Kind(k);
    x -= weights[k];
  }
  return Kind::Inside;
}

double depth_ndc(Rng& r) { return r.chance(0.9) ? r.uniform(-1.0, 1.0) : r.uniform(-1.2, 1.2); }

// Appends one triangle of `kind` (OnePixelRun: several) to tris. `small`:
// the front-end profile's, where a triangle past the planes spans at most 1.2
// NDC units past the planes and w-near and huge ones about one point (they are
// clipped or take the wide arithmetic all the same, but rarely cover the screen).
void add_triangles(Rng& r, Kind kind, const Viewport& vp, bool small, std::vector<ClipTriangle>& tris) {
  ClipTriangle t;
  switch (kind) {
    case Kind::Inside:
    case Kind::Count: {
      for (auto& v : t.v)
        v = at_ndc(r.uniform(-1.1, 1.1), r.uniform(-1.1, 1.1), depth_ndc(r), r.log_uniform(0.25, 8.0));
      break;
    }
    case Kind::Sliver: {
      // Two vertices far apart, the third off their line by 10^-4 .. 10^-2 of its length.
      const double x0 = r.uniform(-1, 1), y0 = r.uniform(-1, 1), a = r.uniform(0, 6.283185307179586);
      const double len = r.uniform(0.3, 2.0), x1 = x0 + len * std::cos(a), y1 = y0 + len * std::sin(a);
      const double off = len * r.log_uniform(1e-4, 1e-2), s = r.uniform(0.05, 0.95);
      const double x2 = x0 + s * (x1 - x0) - off * std::sin(a), y2 = y0 + s * (y1 - y0) + off * std::cos(a);
      const double w = r.log_uniform(0.5, 4.0);
      t.v[0] = at_ndc(x0, y0, depth_ndc(r), w);
      t.v[1] = at_ndc(x1, y1, depth_ndc(r), w * r.uniform(0.8, 1.25));
      t.v[2] = at_ndc(x2, y2, depth_ndc(r), w * r.uniform(0.8, 1.25));
      break;
    }
    case Kind::SubPixel: {
      const double cx = r.uniform(-1, 1), cy = r.uniform(-1, 1), s = r.uniform(0.05, 1.0);
      const double w = r.log_uniform(0.5, 4.0), z = depth_ndc(r);
      for (auto& v : t.v) v = at_ndc(cx + r.uniform(-s, s) * vp.px(), cy + r.uniform(-s, s) * vp.py(), z, w);
      break;
    }
    case Kind::BeyondPlanes: {
      // Anywhere around the view volume, past its planes and corners, some
      // vertices behind the eye.
      const double cx = small ? r.uniform(-6, 6) : 0, cy = small ? r.uniform(-6, 6) : 0;
      const double cz = small ? r.uniform(-3, 3) : 0, ext = small ? 0.6 : 8;
      for (auto& v : t.v) {
        const double w = r.chance(0.2) ? -r.log_uniform(0.01, 8.0) : r.log_uniform(0.05, 8.0);
        v = at_ndc(cx + r.uniform(-ext, ext), cy + r.uniform(-ext, ext), cz + r.uniform(-ext, ext) / 2, w);
      }
      break;
    }
    case Kind::NearW: {
      // One or more vertices with w about the W plane's 2^-12, the others inside.
      // (small: the vertices about one point of the screen, 0.3 NDC units apart at most)
      const double wmin = 1.0 / 4096.0, cx = r.uniform(-1, 1), cy = r.uniform(-1, 1);
      const auto ndc = [&](double c) { return small ? c + r.uniform(-0.15, 0.15) : r.uniform(-2, 2); };
      for (auto& v : t.v) {
        if (r.chance(0.6)) {
          const double w = wmin * r.uniform(0.25, 4.0) * (r.chance(0.1) ? -1 : 1);
          v.pos = glm::dvec4(on_grid(ndc(cx) * wmin), on_grid(ndc(cy) * wmin), on_grid(r.uniform(-1, 1) * wmin),
                             on_grid(w));
        } else {
          v = at_ndc(small ? ndc(cx) : r.uniform(-1, 1), small ? ndc(cy) : r.uniform(-1, 1), depth_ndc(r),
                     r.log_uniform(0.5, 4.0));
        }
      }
      break;
    }
    case Kind::Huge: {
      // Coordinates up to the input limit 2^18, w as large (or small).
      // (small: w from 2^10 up and the vertices about one point of the screen)
      const double lim = CLIP_INPUT_LIMIT * 0.999, cx = r.uniform(-1.2, 1.2), cy = r.uniform(-1.2, 1.2);
      for (auto& v : t.v) {
        if (small) {
          const double w = r.log_uniform(1024.0, lim);
          v.pos = glm::dvec4(on_grid((cx + r.uniform(-0.1, 0.1)) * w), on_grid((cy + r.uniform(-0.1, 0.1)) * w),
                             on_grid(r.uniform(-1, 1) * w), on_grid(w));
          continue;
        }
        const double w = r.chance(0.5) ? r.log_uniform(1.0, lim) : r.uniform(-lim, lim);
        v.pos = glm::dvec4(on_grid(r.uniform(-lim, lim)), on_grid(r.uniform(-lim, lim)),
                           on_grid(r.uniform(-1, 1) * std::abs(w)), on_grid(w));
      }
      break;
    }
    case Kind::LongRow: {
      // As wide as the viewport, a few rows tall: the longest spans.
      const double cy = r.uniform(-1, 1), hgt = r.uniform(0.5, 4.0) * vp.py(), w = r.log_uniform(0.5, 2.0);
      t.v[0] = at_ndc(-1.05, cy - hgt / 2, depth_ndc(r), w);
      t.v[1] = at_ndc(1.05, cy + r.uniform(-0.5, 0.5) * hgt, depth_ndc(r), w);
      t.v[2] = at_ndc(r.uniform(-1.05, 1.05), cy + hgt / 2, depth_ndc(r), w);
      if (r.chance(0.5)) std::swap(t.v[1], t.v[2]);
      break;
    }
    case Kind::OnePixelRun: {
      // Triangles that each cover one pixel's centre and little else, back to
      // back on the same pixel: fragments of one pixel in consecutive clocks
      // (the blend interlock, the depth unit's forwarding).
      const int px = r.range(0, vp.w - 1), py = r.range(0, vp.h - 1), n = r.range(2, 8);
      const double cx = -1 + (px + 0.5) * vp.px(), cy = -1 + (py + 0.5) * vp.py();
      for (int k = 0; k < n; ++k) {
        const double z = depth_ndc(r), s = r.uniform(0.6, 1.2);
        ClipTriangle u;
        u.v[0] = at_ndc(cx - s * vp.px(), cy - s * vp.py(), z, 1.0);
        u.v[1] = at_ndc(cx + s * vp.px(), cy - s * vp.py(), z, 1.0);
        u.v[2] = at_ndc(cx, cy + s * vp.py(), z, 1.0);
        if (r.chance(0.5)) std::swap(u.v[1], u.v[2]);
        for (auto& v : u.v) surface(r, v);
        tris.push_back(u);
      }
      return;
    }
  }
  for (auto& v : t.v) surface(r, v);
  tris.push_back(t);
}

Viewport random_viewport(Rng& r, int max_side) {
  const int m = std::clamp(max_side, 1, int(1) << fmt::FB_DIM_BITS);
  const double p = r.uniform();
  int w, h;
  if (p < 0.6) {
    w = r.range(8, 160), h = r.range(8, 160);
  } else if (p < 0.75) {
    w = r.range(1, 16), h = r.range(1, 16);
  } else if (p < 0.85) {
    w = m, h = r.range(1, 8);  // the longest spans
  } else if (p < 0.9) {
    w = r.range(1, 8), h = m;
  } else {
    w = r.range(160, 640), h = r.range(120, 480);
  }
  return {std::clamp(w, 1, m), std::clamp(h, 1, m)};
}

// Texels of a texture's pyramid (levels: 0 for every level).
uint64_t pyramid_texels(int lw, int lh, int levels) {
  uint64_t n = 0;
  for (int k = 0; k <= std::max(lw, lh) && (levels == 0 || k < levels); ++k)
    n += uint64_t(1) << (std::max(lw - k, 0) + std::max(lh - k, 0));
  return n;
}

std::shared_ptr<const host::Texture> random_texture(Rng& r, uint64_t& texels_left) {
  for (;;) {
    int lw, lh;
    const double p = r.uniform();
    if (p < 0.7) {
      lw = r.range(0, 6), lh = r.range(0, 6);
    } else if (p < 0.95) {
      lw = r.range(5, 9), lh = r.range(0, 9);
    } else if (p < 0.995) {
      lw = int(fmt::TEX_LOG2_MAX), lh = r.range(0, 4);  // 2048 wide
    } else {
      lw = lh = int(fmt::TEX_LOG2_MAX);  // 2048 x 2048
    }
    if (r.chance(0.5)) std::swap(lw, lh);
    const int full = std::max(lw, lh) + 1;
    const int levels = r.chance(0.7) ? 0 : r.range(1, full);
    const uint64_t n = pyramid_texels(lw, lh, levels);
    if (n > texels_left) continue;  // a smaller one
    texels_left -= n;
    const int cell = r.chance(0.3) ? 1 : r.range(1, 9);
    const auto c0 = uint32_t(r.next()), c1 = uint32_t(r.next());
    return std::make_shared<const host::Texture>(host::checker_texture(lw, lh, cell, c0, c1, levels));
  }
}

// A level of detail in 8.8 levels, inside [-128, 127.99609375].
double lod_value(Rng& r, double lo, double hi) { return std::round(r.uniform(lo, hi) * 256.0) / 256.0; }

DrawState random_state(Rng& r, size_t textures) {
  using namespace fmt;
  DrawState s;
  s.cull = r.pick(cull_mode_e_VALUES);
  s.depth_test = r.chance(0.85);
  s.depth_func = r.pick(depth_func_e_VALUES);
  s.depth_write = r.chance(0.8);
  s.color_write = r.chance(0.75) ? (1u << COLOR_CHANNELS) - 1 : unsigned(r.below(1u << COLOR_CHANNELS));
  if (r.chance(0.2))
    for (const char* g : kGroups)
      if (r.chance(0.7)) s.attrs.push_back(g);
  if (textures > 0 && r.chance(0.55)) {
    TexDraw& t = s.tex;
    t.combine = r.chance(0.5) ? tex_combine_e::TexReplace : tex_combine_e::TexModulate;
    t.texture = size_t(r.below(textures));
    t.filter = r.pick(tex_filter_e_VALUES);
    t.wrap_u = r.pick(tex_wrap_e_VALUES);
    t.wrap_v = r.pick(tex_wrap_e_VALUES);
    t.affine = r.chance(0.25);
    const double p = r.uniform();
    if (p < 0.5) t.lod_bias = 0;
    else if (p < 0.95) t.lod_bias = lod_value(r, -4, 4);
    else t.lod_bias = r.chance(0.5) ? -128.0 : 127.99609375;
    if (r.chance(0.3)) {
      t.lod_min = lod_value(r, -2, 12);
      t.lod_max = lod_value(r, -2, 12);  // sometimes below lod_min: lod_max wins
    }
  }
  if (r.chance(0.35)) {
    s.blend.en = true;
    s.blend.src_rgb = r.pick(blend_factor_e_VALUES);
    s.blend.dst_rgb = r.pick(blend_factor_e_VALUES);
    s.blend.src_a = r.pick(blend_factor_e_VALUES);
    s.blend.dst_a = r.pick(blend_factor_e_VALUES);
  }
  const double m = r.uniform();
  if (m >= 0.6) {
    ShadeDraw& sh = s.shade;
    sh.mode = m < 0.8 ? shade_mode_e::ShadePhong : shade_mode_e::ShadeToon;
    sh.kd_from_base = r.chance(0.5);
    auto rgb = [&] { return glm::vec3(unorm(r), unorm(r), unorm(r)); };
    sh.ambient = rgb() * 0.3f;
    sh.kd = rgb();
    sh.ks = rgb();
    sh.le = rgb();
    sh.shine = r.chance(0.5) ? r.range(0, 16) : r.range(0, 255);
  }
  return s;
}

}  // namespace

uint64_t stream_seed(uint64_t campaign_seed, uint64_t index) {
  SplitMix64 g(campaign_seed ^ (index * 0xD1B54A32D192ED03ull));
  g.next();
  return g.next();
}

void for_each_in_shard(uint64_t streams, uint64_t k, uint64_t n, const std::function<void(uint64_t)>& fn) {
  for (uint64_t i = k - 1; i < streams; i += n) {
    fn(i);
    if (streams - i <= n) break;  // i + n would be past the end (and might wrap)
  }
}

uint64_t shard_size(uint64_t streams, uint64_t k, uint64_t n) {
  return streams > k - 1 ? (streams - (k - 1) + n - 1) / n : 0;
}

ClipStream random_stream(uint64_t seed, const StreamShape& shape) {
  Rng r(seed);
  ClipStream s;
  const Viewport vp = random_viewport(r, shape.max_side);
  s.width = vp.w;
  s.height = vp.h;
  const double tp = r.uniform();
  const int n_tex = tp < 0.3 ? 0 : tp < 0.7 ? 1 : r.range(2, 3);
  uint64_t texels_left = uint64_t(fmt::TEX_MEM_TEXELS) * 3 / 4;  // room to spare for the banks' packing
  for (int k = 0; k < n_tex; ++k) s.textures.push_back(random_texture(r, texels_left));
  // What the banks' packing cannot place goes (the last texture first).
  while (!s.textures.empty()) {
    try {
      (void)texture_packing(s);
      break;
    } catch (const InputRangeError&) {
      s.textures.pop_back();
    }
  }
  const int n_draws = r.range(1, std::max(1, shape.max_draws));
  for (int d = 0; d < n_draws; ++d) {
    s.begin_draw(random_state(r, s.textures.size()));
    const int n = r.range(1, std::max(1, shape.max_triangles));
    const size_t first = s.tris.size();
    const Weights& w = shape.profile == Profile::FrontEnd ? kFrontEnd : kMixed;
    const bool small = shape.profile == Profile::FrontEnd;
    while (s.tris.size() - first < size_t(n)) add_triangles(r, pick_kind(r, w), vp, small, s.tris);
  }
  return s;
}

}  // namespace rs::fuzz
