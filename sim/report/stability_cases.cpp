// The stiff and extreme cases of `rastersim report stability`, in report
// order: what each is, the stream it draws and the checks of its own.
#include "report/stability.hpp"

#include "report/common.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <random>

#include "host/texture.hpp"
#include "host/to_hardware.hpp"

namespace rs::report {

namespace {

using glm::dvec4;
using glm::vec4;

const vec4 kBlack{0.0f, 0.0f, 0.0f, 0.0f};
const vec4 kWhite{1.0f, 1.0f, 1.0f, 1.0f};

// A vertex at pixel position (X, Y) of a W x H viewport (row 0 at the top,
// pixel centres at k + 1/2), NDC depth z, clip-space w.
ClipVertex at(int W, int H, double X, double Y, double z = 0.0, double w = 1.0, vec4 rgba = kWhite) {
  ClipVertex v;
  v.pos = dvec4((2.0 * X / W - 1.0) * w, (1.0 - 2.0 * Y / H) * w, z * w, w);
  v.rgba = rgba;
  derive_surface_values(v);
  return v;
}
// A vertex given in clip space.
ClipVertex clip(double x, double y, double z, double w, vec4 rgba = kWhite) {
  ClipVertex v;
  v.pos = dvec4(x, y, z, w);
  v.rgba = rgba;
  derive_surface_values(v);
  return v;
}

ClipStream stream(int W, int H, std::vector<ClipTriangle> tris) {
  ClipStream s;
  s.width = W;
  s.height = H;
  s.tris = std::move(tris);
  return s;
}

// Two triangles of the quad a b c d (in order around it).
void quad(std::vector<ClipTriangle>& out, const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
          const ClipVertex& d) {
  out.push_back({{a, b, c}});
  out.push_back({{a, c, d}});
}

vec4 grey(double t) { return vec4(float(t), float(1.0 - t), float(0.5 * t + 0.25), 1.0f); }

// ---- Checks of a case's own
Check no_fragments() {
  return {"no fragment", [](const CaseRun& r) {
            return Verdict{std::to_string(r.counts.fragments) + " fragments", r.counts.fragments == 0};
          }};
}
Check fragments_at_least(uint64_t n) {
  return {"at least " + std::to_string(n) + " fragments (the case draws what it claims)", [n](const CaseRun& r) {
            return Verdict{std::to_string(r.counts.fragments) + " fragments", r.counts.fragments >= n};
          }};
}
Check clipped_at_least(uint64_t n) {
  return {"at least " + std::to_string(n) + " triangle(s) through the clipping engine", [n](const CaseRun& r) {
            return Verdict{std::to_string(r.counts.clip_clipped) + " clipped", r.counts.clip_clipped >= n};
          }};
}
Check rejected_all() {
  return {"every triangle trivially rejected", [](const CaseRun& r) {
            return Verdict{std::to_string(r.counts.clip_rejected) + " of " + std::to_string(r.counts.triangles_in) +
                               " rejected",
                           r.counts.clip_rejected == r.counts.triangles_in};
          }};
}
Check culled_zero(uint64_t n) {
  return {std::to_string(n) + " triangle(s) culled for zero area", [n](const CaseRun& r) {
            return Verdict{std::to_string(r.counts.culled_zero) + " culled", r.counts.culled_zero == n};
          }};
}
Check longest_span_at_least(uint64_t n) {
  return {"a span of " + std::to_string(n) + " pixels", [n](const CaseRun& r) {
            return Verdict{"longest " + std::to_string(r.longest_span), r.longest_span >= n};
          }};
}
Check no_double_hits() {
  return {"watertight: no pixel gets two fragments", [](const CaseRun& r) {
            return Verdict{std::to_string(r.double_hits) + " pixels hit twice", r.double_hits == 0};
          }};
}
// Every pixel of the rectangle [x0, x1] x [y0, y1] got a fragment.
Check no_holes(int x0, int y0, int x1, int y1) {
  return {"no hole in pixels [" + std::to_string(x0) + ", " + std::to_string(x1) + "] x [" + std::to_string(y0) +
              ", " + std::to_string(y1) + "]",
          [=](const CaseRun& r) {
            uint64_t holes = 0;
            for (int y = y0; y <= y1; ++y)
              for (int x = x0; x <= x1; ++x) holes += r.frame.overdraw[r.frame.index(x, y)] == 0;
            return Verdict{std::to_string(holes) + " holes", holes == 0};
          }};
}
// The group's values are exact (error 0): flat values must come out as they went in.
Check exact_values(fmt::attr_group_e g, const std::string& name) {
  return {name + " exact (0 LSB)", [g, name](const CaseRun& r) {
            const double e = r.max_error[size_t(g)];
            return Verdict{name + " " + fmt_num(e) + " LSB", e == 0.0};
          }};
}
Check no_overflow() {
  return {"nothing out of range", [](const CaseRun& r) {
            return Verdict{std::to_string(r.overflowed) + " overflowed", r.overflowed == 0};
          }};
}

// ---- Texturing
// A stream of one draw with texture t and state d (TexReplace unless d says otherwise).
ClipStream textured(ClipStream s, host::Texture t, TexDraw d) {
  s.textures = {std::make_shared<const host::Texture>(std::move(t))};
  if (d.combine == fmt::tex_combine_e::TexOff) d.combine = fmt::tex_combine_e::TexReplace;
  d.texture = 0;
  DrawState st;
  st.tex = d;
  s.draws = {Draw{st, 0}};
  return s;
}
// A screen-aligned quad [X0, X1] x [Y0, Y1] at w = 1, u from u0 to u1 along x, v from v0 to v1 along y.
void uv_quad(std::vector<ClipTriangle>& t, int W, int H, double X0, double Y0, double X1, double Y1, double u0,
             double v0, double u1, double v1) {
  auto v = [&](double X, double Y, double u, double vv) {
    ClipVertex c = at(W, H, X, Y);
    c.uv = {float(u), float(vv)};
    return c;
  };
  quad(t, v(X0, Y0, u0, v0), v(X1, Y0, u1, v0), v(X1, Y1, u1, v1), v(X0, Y1, u0, v1));
}
// The exact u at the centre of pixel column x of such a quad.
double quad_u(double X0, double X1, double u0, double u1, int x) { return u0 + (x + 0.5 - X0) / (X1 - X0) * (u1 - u0); }
// A texture whose texel (x, y) has red 16 x + 8 and green 16 y + 8 (16 x 16 at most), blue 0.
host::Texture index_texture(int log2_w, int log2_h, int levels = 0) {
  return host::procedural_texture(
      log2_w, log2_h,
      [](int w, int h) {
        std::vector<uint32_t> t(size_t(w) * size_t(h));
        for (int y = 0; y < h; ++y)
          for (int x = 0; x < w; ++x) t[size_t(y) * size_t(w) + size_t(x)] = 0xFF000000u | uint32_t(16 * y + 8) << 8 | uint32_t(16 * x + 8);
        return t;
      },
      levels);
}
uint32_t red(uint32_t c) { return c & 0xFFu; }
Check tex_coords_within_bound() {
  return {"perspective-correct u, v within (w / w_min) 2.2 + 0.6 LSB of 2^-19 of the exact quotient of the planes",
          [](const CaseRun& r) {
            return Verdict{r.tex_values == 0 ? "no texture coordinate"
                                             : "max " + fmt_num(r.tex_coord_error, 3) + " LSB, " +
                                                   fmt_num(r.tex_coord_rel, 3) + " of the bound, " +
                                                   std::to_string(r.tex_values) + " values",
                           r.tex_values > 0 && r.tex_coord_rel <= 1.0};
          }};
}
// Every pixel the frame covers has exactly colour c (RGB).
Check every_covered_pixel(uint32_t c, const std::string& what) {
  return {"every covered pixel is " + what, [c](const CaseRun& r) {
            uint64_t bad = 0, n = 0;
            for (size_t i = 0; i < r.frame.color.size(); ++i) {
              if (r.frame.ids[i] == 0) continue;
              ++n;
              bad += (r.frame.color[i] & 0xFFFFFFu) != (c & 0xFFFFFFu);
            }
            return Verdict{std::to_string(bad) + " of " + std::to_string(n) + " pixels differ", n > 0 && bad == 0};
          }};
}

// ---- Shading and blending
// A stream of one draw shaded per pixel (mode) with white light, ks white, no ambient.
ClipStream shaded(ClipStream s, fmt::shade_mode_e mode, int shine, glm::vec3 kd = glm::vec3(1.0f, 0.8f, 0.6f)) {
  DrawState st;
  st.shade.mode = mode;
  st.shade.kd = kd;
  st.shade.ks = glm::vec3(1.0f);
  st.shade.le = glm::vec3(1.0f);
  st.shade.shine = shine;
  s.draws = {Draw{st, 0}};
  return s;
}
// A screen-aligned quad [X0, X1] x [Y0, Y1] whose normal, light and view directions run linearly
// from the left edge's (n0, l0, v0) to the right edge's (n1, l1, v1).
void dir_quad(std::vector<ClipTriangle>& t, int W, int H, double X0, double Y0, double X1, double Y1,
              glm::vec3 n0, glm::vec3 l0, glm::vec3 v0, glm::vec3 n1, glm::vec3 l1, glm::vec3 v1) {
  auto v = [&](double X, double Y, bool right) {
    ClipVertex cv = at(W, H, X, Y);
    cv.normal = right ? n1 : n0;
    cv.light = right ? l1 : l0;
    cv.view = right ? v1 : v0;
    return cv;
  };
  quad(t, v(X0, Y0, false), v(X1, Y0, true), v(X1, Y1, true), v(X0, Y1, false));
}
// The highlight reached and not saturated everywhere: its peak at 250 or more, its flanks below 64.
Check every_covered_pixel_is_bright_somewhere() {
  return {"the highlight's peak reaches 250, its flanks stay below 64", [](const CaseRun& r) {
            uint32_t best = 0, least = 255;
            for (size_t i = 0; i < r.frame.color.size(); ++i) {
              if (r.frame.ids[i] == 0) continue;
              best = std::max(best, (r.frame.color[i] >> 8) & 0xFFu);
              least = std::min(least, (r.frame.color[i] >> 8) & 0xFFu);
            }
            return Verdict{"green from " + std::to_string(least) + " to " + std::to_string(best),
                           best >= 250 && least < 64};
          }};
}
Check shading_within_spec() {
  return {"every shaded channel within 1 LSB of the double formula on its interpolated inputs on 99.9 %, 2 LSB on all",
          [](const CaseRun& r) {
            const double within = r.shade_values ? 1.0 - double(r.shade_over1) / double(r.shade_values) : 0.0;
            return Verdict{"max " + fmt_num(r.shade_error, 3) + " LSB, " + fmt_num(100.0 * within, 4) +
                               " % within 1 LSB, " + std::to_string(r.shade_values) + " channels",
                           r.shade_values > 0 && within >= 0.999 && r.shade_error <= 2.0};
          }};
}

}  // namespace

std::vector<StabilityCase> stability_cases() {
  std::vector<StabilityCase> c;

  // ---- Slivers
  c.push_back({"sliver-1e4-horizontal", "slivers",
               "a 4000-pixel triangle 0.4 pixels high and a 4000 x 0.4 pixel band (aspect 1:10^4), colour and "
               "depth ramps along them",
               4096, 8,
               [](int W, int H) {
                 std::vector<ClipTriangle> t;
                 t.push_back({{at(W, H, 40, 3.3, -0.8, 1, kBlack), at(W, H, 4040, 3.3, 0.8, 1, kWhite),
                               at(W, H, 4040, 3.7, 0.8, 1, kWhite)}});
                 quad(t, at(W, H, 40, 5.3, -0.9, 1, kBlack), at(W, H, 4040, 5.3, 0.9, 1, kWhite),
                      at(W, H, 4040, 5.7, 0.9, 1, kWhite), at(W, H, 40, 5.7, -0.9, 1, kBlack));
                 return stream(W, H, t);
               },
               {fragments_at_least(5000), no_double_hits()}});
  c.push_back({"sliver-1e4-diagonal", "slivers",
               "a band 693 pixels long and 0.069 wide along the diagonal (aspect 1:10^4)", 512, 512,
               [](int W, int H) {
                 std::vector<ClipTriangle> t;
                 const double o = 0.0245;  // half the width along each axis: 0.069 px across
                 quad(t, at(W, H, 10 + o, 10 - o, -0.5, 1, kBlack), at(W, H, 500 + o, 500 - o, 0.5, 1, kWhite),
                      at(W, H, 500 - o, 500 + o, 0.5, 1, kWhite), at(W, H, 10 - o, 10 + o, -0.5, 1, kBlack));
                 return stream(W, H, t);
               },
               {fragments_at_least(100), no_double_hits()}});
  c.push_back({"sliver-needle-fan", "slivers",
               "360 needles 250 pixels long sharing a centre and their edges, 10^-3 degrees each (1:5.7 10^4 at "
               "the rim)",
               512, 512,
               [](int W, int H) {
                 std::vector<ClipTriangle> t;
                 const double cx = 256.3, cy = 255.7, r = 250.0, step = 1e-3 * M_PI / 180.0;
                 for (int i = 0; i < 360; ++i) {
                   const double a0 = 0.3 + i * step, a1 = a0 + step;
                   t.push_back({{at(W, H, cx, cy, 0.0, 1, grey(0.0)),
                                 at(W, H, cx + r * std::cos(a0), cy + r * std::sin(a0), 0.5, 1, grey(i / 360.0)),
                                 at(W, H, cx + r * std::cos(a1), cy + r * std::sin(a1), 0.5, 1, grey((i + 1) / 360.0))}});
                 }
                 return stream(W, H, t);
               },
               {fragments_at_least(1), no_double_hits()}});
  c.push_back({"long-vertical-sliver", "slivers", "a 4116-pixel vertical sliver 0.4 pixels wide, depth 0 to 1",
               8, 4096,
               [](int W, int H) {
                 std::vector<ClipTriangle> t;
                 t.push_back({{at(W, H, 3.3, -10, -1.0, 1, kBlack), at(W, H, 3.7, 4106, 1.0, 1, kWhite),
                               at(W, H, 3.3, 4106, 1.0, 1, kWhite)}});
                 return stream(W, H, t);
               },
               {fragments_at_least(1500)}});

  // ---- Sub-pixel triangles
  c.push_back({"subpixel-random", "subpixel", "20,000 random triangles within 0.8 pixels of a point", 256, 256,
               [](int W, int H) {
                 std::mt19937_64 rng(7);
                 std::uniform_real_distribution<double> pos(2.0, 254.0), off(-0.8, 0.8), col(0.0, 1.0);
                 std::vector<ClipTriangle> t;
                 for (int i = 0; i < 20000; ++i) {
                   const double x = pos(rng), y = pos(rng);
                   ClipTriangle tri;
                   for (auto& v : tri.v)
                     v = at(W, H, x + off(rng), y + off(rng), col(rng) * 2 - 1, 1,
                            vec4(float(col(rng)), float(col(rng)), float(col(rng)), 1.0f));
                   t.push_back(tri);
                 }
                 return stream(W, H, t);
               },
               {fragments_at_least(1000)}});
  c.push_back({"subpixel-lattice-ties", "subpixel",
               "a mesh of half-pixel right triangles: every pixel centre is a vertex of six of them (top-left ties)",
               48, 48,
               [](int W, int H) {
                 std::vector<ClipTriangle> t;
                 for (int j = 0; j < 64; ++j)
                   for (int i = 0; i < 64; ++i) {
                     const double x = 8 + 0.5 * i, y = 8 + 0.5 * j;
                     quad(t, at(W, H, x, y, 0, 1, grey(i / 64.0)), at(W, H, x + 0.5, y, 0, 1, grey((i + 1) / 64.0)),
                          at(W, H, x + 0.5, y + 0.5, 0, 1, grey((i + 1) / 64.0)), at(W, H, x, y + 0.5, 0, 1, grey(i / 64.0)));
                   }
                 return stream(W, H, t);
               },
               {no_double_hits(), no_holes(8, 8, 39, 39)}});

  // ---- Depth slopes
  c.push_back({"edge-on", "depth",
               "a triangle 490 pixels long seen nearly edge-on: depth from near to far across 0.7 pixels (2^24.5 "
               "LSB per pixel)",
               512, 64,
               [](int W, int H) {
                 std::vector<ClipTriangle> t;
                 t.push_back({{at(W, H, 10, 20.2, -0.99, 1, kBlack), at(W, H, 500, 20.2, -0.99, 1, kWhite),
                               at(W, H, 255, 20.9, 0.99, 1, grey(0.5))}});
                 return stream(W, H, t);
               },
               {fragments_at_least(200)}});
  c.push_back({"steep-depth-2^32", "depth",
               "depth from 0 to 1 across one subpixel: a gradient of 2^32 LSB per pixel, planes modulo 2^ATTR_BITS",
               64, 64,
               [](int W, int H) {
                 std::vector<ClipTriangle> t;
                 t.push_back({{at(W, H, 20.5, 5, -1.0, 1, kBlack), at(W, H, 20.5 + 1.0 / 256, 5, 1.0, 1, kWhite),
                               at(W, H, 20.5, 60, 0.0, 1, grey(0.5))}});
                 return stream(W, H, t);
               },
               {fragments_at_least(10)}});
  c.push_back({"depth-near-far", "depth", "face-on quads exactly on the near plane (z = -w) and the far plane (z = w)",
               64, 64,
               [](int W, int H) {
                 std::vector<ClipTriangle> t;
                 quad(t, at(W, H, 4, 4, -1, 2), at(W, H, 30, 4, -1, 2), at(W, H, 30, 60, -1, 2), at(W, H, 4, 60, -1, 2));
                 quad(t, at(W, H, 34, 4, 1, 3), at(W, H, 60, 4, 1, 3), at(W, H, 60, 60, 1, 3), at(W, H, 34, 60, 1, 3));
                 return stream(W, H, t);
               },
               {exact_values(fmt::attr_group_e::AttrDepth, "depth"), fragments_at_least(2000)}});

  // ---- Long spans
  c.push_back({"span-4096", "spans",
               "a triangle wider than a 4096-pixel viewport: 4096-pixel spans, colour 0 to 1 and depth near to far "
               "along them",
               4096, 64,
               [](int W, int H) {
                 std::vector<ClipTriangle> t;
                 t.push_back({{at(W, H, -100, 0, -1, 1, kBlack), at(W, H, 4200, 0, 1, 1, kWhite),
                               at(W, H, 2048, 60, 0, 1, grey(0.5))}});
                 return stream(W, H, t);
               },
               {longest_span_at_least(4096)}});

  // ---- Vertices near, on and behind the eye
  c.push_back({"near-eye", "eye", "a vertex at w = 2^-11, just in front of the eye, the others at w = 1", 256, 256,
               [](int W, int H) {
                 std::vector<ClipTriangle> t;
                 t.push_back({{clip(0.0, 0.0, 0.0, std::ldexp(1.0, -11), kBlack), clip(0.9, -0.2, 0.5, 1.0, kWhite),
                               clip(0.3, 0.8, 0.5, 1.0, grey(0.5))}});
                 return stream(W, H, t);
               },
               {fragments_at_least(100)}});
  c.push_back({"at-w-min", "eye", "a vertex exactly at the W plane, w = 2^-12 (CLIP_W_MIN)", 256, 256,
               [](int W, int H) {
                 std::vector<ClipTriangle> t;
                 t.push_back({{clip(0.0, 0.0, 0.0, std::ldexp(1.0, -12), kBlack), clip(0.9, -0.2, 0.5, 1.0, kWhite),
                               clip(0.3, 0.8, 0.5, 1.0, grey(0.5))}});
                 return stream(W, H, t);
               },
               {fragments_at_least(100)}});
  c.push_back({"at-eye", "eye",
               "a vertex at the eye, (0, 0, 0, 0): the triangle projects onto the segment between the others", 256,
               256,
               [](int W, int H) {
                 std::vector<ClipTriangle> t;
                 t.push_back({{clip(0.0, 0.0, 0.0, 0.0, kBlack), clip(0.9, -0.2, 0.5, 1.0, kWhite),
                               clip(0.3, 0.8, 0.5, 1.0, grey(0.5))}});
                 return stream(W, H, t);
               },
               {clipped_at_least(1)}});
  c.push_back({"on-eye-plane", "eye", "a vertex on the eye plane w = 0 away from the eye, (0.5, -0.4, 0.1, 0)", 256,
               256,
               [](int W, int H) {
                 std::vector<ClipTriangle> t;
                 t.push_back({{clip(0.5, -0.4, 0.1, 0.0, kBlack), clip(0.9, -0.2, 0.5, 1.0, kWhite),
                               clip(-0.3, 0.8, 0.5, 1.0, grey(0.5))}});
                 return stream(W, H, t);
               },
               {clipped_at_least(1), fragments_at_least(100)}});
  c.push_back({"behind-eye", "eye", "a vertex behind the eye (w = -1), cut at the W and near planes", 256, 256,
               [](int W, int H) {
                 std::vector<ClipTriangle> t;
                 t.push_back({{clip(0.5, 0.3, 0.2, -1.0, kBlack), clip(0.9, -0.2, 0.5, 1.0, kWhite),
                               clip(-0.3, 0.8, 0.5, 1.0, grey(0.5))}});
                 return stream(W, H, t);
               },
               {clipped_at_least(1), fragments_at_least(100)}});
  c.push_back({"all-behind", "eye", "every vertex behind the eye", 256, 256,
               [](int W, int H) {
                 std::vector<ClipTriangle> t;
                 t.push_back({{clip(0.5, 0.3, 0.2, -1.0), clip(0.9, -0.2, 0.5, -2.0), clip(-0.3, 0.8, 0.5, -0.5)}});
                 return stream(W, H, t);
               },
               {rejected_all(), no_fragments()}});
  c.push_back({"near-plane-straddle", "eye", "a triangle through the near plane (one vertex at z = -1.5 w)", 256,
               256,
               [](int W, int H) {
                 std::vector<ClipTriangle> t;
                 t.push_back({{clip(0.1, 0.1, -1.5, 1.0, kBlack), clip(0.9, -0.2, 0.5, 1.0, kWhite),
                               clip(-0.3, 0.8, 0.9, 1.0, grey(0.5))}});
                 return stream(W, H, t);
               },
               {clipped_at_least(1), fragments_at_least(100)}});

  // ---- The edge of the accepted range
  c.push_back({"range-edge", "range",
               "coordinates one input step inside the accepted clip-space range +-2^18: on the guard band at w = "
               "2^17, and far beyond it at w = 1",
               256, 256,
               [](int W, int H) {
                 const double L = CLIP_INPUT_LIMIT - std::ldexp(1.0, -int(fmt::CLIP_FRAC_BITS));
                 std::vector<ClipTriangle> t;
                 t.push_back({{clip(-L, -L, 0.0, L / 2, kBlack), clip(L, -L, 0.0, L / 2, kWhite),
                               clip(0.0, L, 0.0, L / 2, grey(0.5))}});
                 t.push_back({{clip(L, 0.0, 0.0, 1.0, kBlack), clip(-0.5, 0.5, 0.0, 1.0, kWhite),
                               clip(-0.5, -0.5, 0.0, 1.0, grey(0.5))}});
                 return stream(W, H, t);
               },
               {fragments_at_least(10000), no_overflow()}});
  c.push_back({"guard-band-full", "range", "a triangle reaching +-1.99 w, just inside the guard band", 512, 512,
               [](int W, int H) {
                 std::vector<ClipTriangle> t;
                 t.push_back({{clip(-1.99, -1.99, -0.9, 1.0, kBlack), clip(1.99, -1.99, 0.9, 1.0, kWhite),
                               clip(0.0, 1.99, 0.0, 1.0, grey(0.5))}});
                 return stream(W, H, t);
               },
               {fragments_at_least(100000)}});
  c.push_back({"huge-coords", "range", "vertices at 10^5 w, cut at the guard band", 256, 256,
               [](int W, int H) {
                 std::vector<ClipTriangle> t;
                 t.push_back({{clip(1e5, 3e4, 0.0, 1.0, kBlack), clip(-1e5, 2e4, 0.5, 1.0, kWhite),
                               clip(0.0, -1e5, -0.5, 1.0, grey(0.5))}});
                 return stream(W, H, t);
               },
               {clipped_at_least(1), fragments_at_least(10000)}});

  // ---- Degenerate and duplicated vertices
  c.push_back({"degenerate-collinear", "degenerate", "three collinear vertices", 64, 64,
               [](int W, int H) {
                 std::vector<ClipTriangle> t;
                 t.push_back({{at(W, H, 10, 10), at(W, H, 20, 20), at(W, H, 30, 30)}});
                 t.push_back({{at(W, H, 5.25, 40), at(W, H, 60.5, 40), at(W, H, 33, 40)}});
                 return stream(W, H, t);
               },
               {culled_zero(2), no_fragments()}});
  c.push_back({"duplicated-vertices", "degenerate",
               "a strip with joining triangles of two equal vertices and one of three, between real ones", 64, 64,
               [](int W, int H) {
                 std::vector<ClipTriangle> t;
                 const ClipVertex a = at(W, H, 4, 4, 0, 1, kBlack), b = at(W, H, 30, 4, 0, 1, kWhite),
                                  c2 = at(W, H, 30, 30, 0, 1, grey(0.5)), d = at(W, H, 4, 30, 0, 1, grey(0.2));
                 t.push_back({{a, b, c2}});
                 t.push_back({{c2, c2, d}});  // joining: two equal vertices
                 t.push_back({{a, c2, d}});
                 t.push_back({{d, d, d}});    // all three equal
                 return stream(W, H, t);
               },
               {culled_zero(2), no_double_hits(), no_holes(4, 4, 29, 29)}});

  // ---- Shared-edge meshes without T-junctions
  c.push_back({"shared-edge-grid", "mesh",
               "a 16 x 16 grid of quads with jittered inner vertices, random colours and depths", 256, 256,
               [](int W, int H) {
                 std::mt19937_64 rng(11);
                 std::uniform_real_distribution<double> jit(-0.4, 0.4), col(0.0, 1.0);
                 const int n = 16;
                 const double x0 = 16, step = 14;
                 std::vector<ClipVertex> g(size_t((n + 1) * (n + 1)));
                 for (int j = 0; j <= n; ++j)
                   for (int i = 0; i <= n; ++i) {
                     const bool inner = i > 0 && j > 0 && i < n && j < n;
                     const double x = x0 + step * (i + (inner ? jit(rng) : 0.0));
                     const double y = x0 + step * (j + (inner ? jit(rng) : 0.0));
                     g[size_t(j * (n + 1) + i)] =
                         at(W, H, x, y, col(rng) * 1.8 - 0.9, 1, vec4(float(col(rng)), float(col(rng)), float(col(rng)), 1));
                   }
                 std::vector<ClipTriangle> t;
                 for (int j = 0; j < n; ++j)
                   for (int i = 0; i < n; ++i) {
                     auto v = [&](int di, int dj) { return g[size_t((j + dj) * (n + 1) + i + di)]; };
                     quad(t, v(0, 0), v(1, 0), v(1, 1), v(0, 1));
                   }
                 return stream(W, H, t);
               },
               {no_double_hits(), no_holes(16, 16, 239, 239)}});
  c.push_back({"shared-edge-fan-ties", "mesh",
               "a fan of 64 triangles around a pixel centre, its rim on a square through pixel centres", 128, 128,
               [](int W, int H) {
                 std::vector<ClipTriangle> t;
                 const double c0 = 64.5, lo = 14.5, hi = 114.5;
                 std::vector<std::pair<double, double>> rim;
                 for (int i = 0; i < 16; ++i) rim.push_back({lo + (hi - lo) * i / 16, lo});
                 for (int i = 0; i < 16; ++i) rim.push_back({hi, lo + (hi - lo) * i / 16});
                 for (int i = 0; i < 16; ++i) rim.push_back({hi - (hi - lo) * i / 16, hi});
                 for (int i = 0; i < 16; ++i) rim.push_back({lo, hi - (hi - lo) * i / 16});
                 for (size_t i = 0; i < rim.size(); ++i) {
                   const auto [x0, y0] = rim[i];
                   const auto [x1, y1] = rim[(i + 1) % rim.size()];
                   t.push_back({{at(W, H, c0, c0, 0, 1, grey(0.5)), at(W, H, x0, y0, 0.5, 1, grey(i / 64.0)),
                                 at(W, H, x1, y1, 0.5, 1, grey((i + 1) / 64.0))}});
                 }
                 return stream(W, H, t);
               },
               {no_double_hits(), no_holes(15, 15, 113, 113)}});

  // ---- Colours at 0 and 1
  c.push_back({"colors-0-1", "colour", "flat quads of colour and alpha 0 and of 1", 64, 64,
               [](int W, int H) {
                 std::vector<ClipTriangle> t;
                 quad(t, at(W, H, 4, 4, 0, 1, kBlack), at(W, H, 30, 4, 0, 1, kBlack), at(W, H, 30, 60, 0, 1, kBlack),
                      at(W, H, 4, 60, 0, 1, kBlack));
                 quad(t, at(W, H, 34, 4, 0, 1, kWhite), at(W, H, 60, 4, 0, 1, kWhite), at(W, H, 60, 60, 0, 1, kWhite),
                      at(W, H, 34, 60, 0, 1, kWhite));
                 return stream(W, H, t);
               },
               {exact_values(fmt::attr_group_e::AttrColor, "colour"), fragments_at_least(2000)}});
  c.push_back({"color-ramp-0-1", "colour", "colour ramps from exactly 0 to exactly 1 across a sliver and a quad",
               256, 64,
               [](int W, int H) {
                 std::vector<ClipTriangle> t;
                 quad(t, at(W, H, 2, 2, 0, 1, kBlack), at(W, H, 254, 2, 0, 1, kWhite), at(W, H, 254, 30, 0, 1, kWhite),
                      at(W, H, 2, 30, 0, 1, kBlack));
                 t.push_back({{at(W, H, 2, 40.3, 0, 1, kWhite), at(W, H, 254, 40.3, 0, 1, kBlack),
                               at(W, H, 254, 40.8, 0, 1, kBlack)}});
                 return stream(W, H, t);
               },
               {fragments_at_least(5000)}});

  // ---- Texturing
  {
    // 20 texels a pixel of a 16 x 16 texture, and a bias of 20 levels: lambda far past the top level (4),
    // clamped there; the top level is the pyramid's box average of the black and white checkerboard.
    const host::Texture t = host::procedural_texture(4, 4, host::checkerboard(1, 0xFF000000u, 0xFFFFFFFFu));
    const uint32_t top = t.levels.back().at(0, 0);
    c.push_back({"tex-minify-past-last-level", "texture",
                 "a 12 x 12-pixel quad showing a 16 x 16 checkerboard 15 times each way (20 texels a pixel), LOD "
                 "bias +20: trilinear far past the 1 x 1 level",
                 32, 32,
                 [t](int W, int H) {
                   std::vector<ClipTriangle> q;
                   uv_quad(q, W, H, 10, 10, 22, 22, 0.0, 0.0, 15.0, 15.0);
                   TexDraw d;
                   d.filter = fmt::tex_filter_e::TexTrilinear;
                   d.lod_bias = 20.0;
                   return textured(stream(W, H, q), t, d);
                 },
                 {every_covered_pixel(top, "the 1 x 1 level's texel"), fragments_at_least(100)}});
  }
  {
    // Two texels across 60 pixels (lambda -5.9): red ramps linearly from texel 0's 8 to texel 1's 24.
    const double X0 = 2, X1 = 62, u0 = 0.125, u1 = 0.375;  // the centres of texels 0 and 1 of 4
    c.push_back({"tex-magnify-extreme", "texture",
                 "a 60 x 60-pixel quad showing 1 x 1 texels of a 4 x 4 texture (lambda -5.9), bilinear: red "
                 "ramps from texel 0 to texel 1",
                 64, 64,
                 [=](int W, int H) {
                   std::vector<ClipTriangle> q;
                   uv_quad(q, W, H, X0, X0, X1, X1, u0, u0, u1, u1);
                   TexDraw d;
                   d.filter = fmt::tex_filter_e::TexTrilinear;
                   return textured(stream(W, H, q), index_texture(2, 2), d);
                 },
                 {{"red within 1 LSB of the exact ramp between the two texels; every value of the ramp reached",
                   [=](const CaseRun& r) {
                     double worst = 0.0;
                     std::vector<bool> seen(256);
                     uint64_t n = 0;
                     for (int y = 0; y < r.frame.height; ++y)
                       for (int x = 0; x < r.frame.width; ++x) {
                         const size_t i = r.frame.index(x, y);
                         if (r.frame.ids[i] == 0) continue;
                         const double sx = quad_u(X0, X1, u0, u1, x) * 4.0 - 0.5;  // texel space
                         const double want = 8.0 + 16.0 * std::clamp(sx, 0.0, 1.0);
                         worst = std::max(worst, std::fabs(double(red(r.frame.color[i])) - want));
                         seen[red(r.frame.color[i])] = true;
                         ++n;
                       }
                     int distinct = 0;
                     for (int v = 8; v <= 24; ++v) distinct += seen[size_t(v)];
                     return Verdict{"max " + fmt_num(worst, 3) + " LSB over " + std::to_string(n) + " pixels, " +
                                        std::to_string(distinct) + " of 17 values",
                                    n > 0 && worst <= 1.0 && distinct == 17};
                   }}}});
  }
  for (fmt::tex_wrap_e wrap :
       {fmt::tex_wrap_e::WrapRepeat, fmt::tex_wrap_e::WrapClampToEdge, fmt::tex_wrap_e::WrapMirroredRepeat}) {
    // u from -15.5 to 15.5 over 256 pixels: 31 widths of a 16-texel texture; the nearest texel of each pixel,
    // its column wrapped, against the exact u (pixels within 1/64 texel of a texel edge not judged).
    const double X0 = 0, X1 = 256, u0 = -15.5, u1 = 15.5;
    const std::string name = fmt::to_string(wrap);
    c.push_back({"tex-wrap-" + name.substr(4), "texture",
                 "u from -15.5 to 15.5 across the screen, a 16 x 16 texture, nearest, " + name, 256, 8,
                 [=](int W, int H) {
                   std::vector<ClipTriangle> q;
                   uv_quad(q, W, H, X0, 0, X1, 8, u0, 0.25, u1, 0.75);
                   TexDraw d;
                   d.filter = fmt::tex_filter_e::TexNearest;
                   d.wrap_u = wrap;
                   return textured(stream(W, H, q), index_texture(4, 4), d);
                 },
                 {{"every pixel shows the texel column " + name + " gives for the exact u",
                   [=](const CaseRun& r) {
                     uint64_t bad = 0, judged = 0;
                     for (int y = 0; y < r.frame.height; ++y)
                       for (int x = 0; x < r.frame.width; ++x) {
                         const size_t i = r.frame.index(x, y);
                         if (r.frame.ids[i] == 0) continue;
                         const double s = quad_u(X0, X1, u0, u1, x) * 16.0;
                         if (std::fabs(s - std::round(s)) < 1.0 / 64) continue;
                         const int64_t col = rs_tex_wrap(wrap, int64_t(std::floor(s)), 4);
                         bad += red(r.frame.color[i]) != uint32_t(16 * col + 8);
                         ++judged;
                       }
                     return Verdict{std::to_string(bad) + " of " + std::to_string(judged) + " pixels wrong",
                                    judged > 1000 && bad == 0};
                   }}}});
  }
  // 1/w near its limits: w from 2^-10 on the left to 2^10 on the right (w / w_min up to 2^20: the far
  // vertex's rhw is 8 LSB of 1.23), u from 0 to 1 along it, perspective-correct.
  c.push_back({"tex-rhw-limits", "texture",
               "a quad whose w runs from 2^-10 to 2^10 across the screen (rhw down to 8 LSB), textured "
               "perspective-correctly",
               128, 32,
               [](int W, int H) {
                 auto v = [&](double X, double Y, double w, double u, double vv) {
                   ClipVertex cv = at(W, H, X, Y, 0.0, w);
                   cv.uv = {float(u), float(vv)};
                   return cv;
                 };
                 const double a = std::ldexp(1.0, -10), b = std::ldexp(1.0, 10);
                 std::vector<ClipTriangle> q;
                 quad(q, v(2, 2, a, 0.0, 0.0), v(126, 2, b, 1.0, 0.0), v(126, 30, b, 1.0, 1.0), v(2, 30, a, 0.0, 1.0));
                 TexDraw d;
                 d.filter = fmt::tex_filter_e::TexTrilinear;
                 return textured(stream(W, H, q), index_texture(4, 4), d);
               },
               {tex_coords_within_bound(), fragments_at_least(3000)}});

  // ---- Shading
  c.push_back({"shade-grazing-light", "shading",
               "Phong on a face-on quad lit at grazing incidence: N = V = +z, N.L from 0.002 on the left to 0.3 "
               "on the right, shine 30",
               256, 16,
               [](int W, int H) {
                 auto l = [](double c) { return glm::vec3(float(std::sqrt(1.0 - c * c)), 0.0f, float(c)); };
                 std::vector<ClipTriangle> q;
                 const glm::vec3 z(0.0f, 0.0f, 1.0f);
                 dir_quad(q, W, H, 0, 0, 256, 16, z, l(0.002), z, z, l(0.3), z);
                 return shaded(stream(W, H, q), fmt::shade_mode_e::ShadePhong, 30);
               },
               {shading_within_spec(), fragments_at_least(4000)}});
  c.push_back({"shade-highlight-shine128", "shading",
               "Phong with shine 128 across the peak of a highlight, the specular term alone (kd 0): L = V = +z, "
               "the normal tilting from -10 to +10 degrees about y, so N.H runs up to 1 and back (x^128 from 0.14)",
               256, 16,
               [](int W, int H) {
                 const double a = 10.0 * std::numbers::pi / 180.0;
                 const glm::vec3 z(0.0f, 0.0f, 1.0f);
                 const glm::vec3 n0(float(-std::sin(a)), 0.0f, float(std::cos(a))), n1(float(std::sin(a)), 0.0f,
                                                                                       float(std::cos(a)));
                 std::vector<ClipTriangle> q;
                 dir_quad(q, W, H, 0, 0, 256, 16, n0, z, z, n1, z, z);
                 return shaded(stream(W, H, q), fmt::shade_mode_e::ShadePhong, 128, glm::vec3(0.0f));
               },
               {shading_within_spec(), every_covered_pixel_is_bright_somewhere()}});
  c.push_back({"shade-short-normals", "shading",
               "Phong and toon where the interpolated normal shrinks to nearly zero: N from (1, 0, 0.05) on the "
               "left to (-1, 0, 0.05) on the right (the middle's length 0.05 and below, down to the shortest "
               "code), light and view from +z",
               256, 16,
               [](int W, int H) {
                 const glm::vec3 z(0.0f, 0.0f, 1.0f);
                 std::vector<ClipTriangle> q;
                 dir_quad(q, W, H, 0, 0, 256, 16, glm::normalize(glm::vec3(1.0f, 0.0f, 0.05f)), z, z,
                          glm::normalize(glm::vec3(-1.0f, 0.0f, 0.05f)), z, z);
                 return shaded(stream(W, H, q), fmt::shade_mode_e::ShadePhong, 16);
               },
               {shading_within_spec(), fragments_at_least(4000)}});
  c.push_back({"shade-toon-thresholds", "shading",
               "toon across both thresholds: along a quad N.L from 0.3 to 0.7 (1/2 at the middle) and N.V from "
               "0.15 to 0.35 (0.2 at a quarter): outline, half tone, full tone",
               256, 16,
               [](int W, int H) {
                 auto dir = [](double c) { return glm::vec3(float(std::sqrt(1.0 - c * c)), 0.0f, float(c)); };
                 auto dir_y = [](double c) { return glm::vec3(0.0f, float(std::sqrt(1.0 - c * c)), float(c)); };
                 const glm::vec3 z(0.0f, 0.0f, 1.0f);
                 std::vector<ClipTriangle> q;
                 dir_quad(q, W, H, 0, 0, 256, 16, z, dir(0.3), dir_y(0.15), z, dir(0.7), dir_y(0.35));
                 return shaded(stream(W, H, q), fmt::shade_mode_e::ShadeToon, 0);
               },
               {shading_within_spec(),
                {"three bands: black, then kd / 2, then kd (R: 0, 128, 255)", [](const CaseRun& r) {
                   uint64_t bands[3] = {0, 0, 0}, other = 0;
                   for (size_t i = 0; i < r.frame.color.size(); ++i) {
                     if (r.frame.ids[i] == 0) continue;
                     const uint32_t red_c = r.frame.color[i] & 0xFFu;
                     if (red_c == 0) ++bands[0];
                     else if (red_c == 128) ++bands[1];
                     else if (red_c == 255) ++bands[2];
                     else ++other;
                   }
                   return Verdict{std::to_string(bands[0]) + " black, " + std::to_string(bands[1]) + " half, " +
                                      std::to_string(bands[2]) + " full, " + std::to_string(other) + " other",
                                  bands[0] > 500 && bands[1] > 500 && bands[2] > 1000 && other == 0};
                 }}}});

  // ---- Blending
  // An opaque grey quad, then a blended red one over it whose alpha is 0 on the left quarter,
  // 255 on the right quarter and a ramp between: alpha 0 leaves the destination exactly, 255
  // gives the source exactly.
  c.push_back({"blend-alpha-0-and-255", "blending",
               "SRC_ALPHA, ONE_MINUS_SRC_ALPHA of red over grey with alpha 0, a ramp, and 255", 256, 8,
               [](int W, int H) {
                 const vec4 grey_c(0.5f, 0.5f, 0.5f, 1.0f);
                 std::vector<ClipTriangle> q;
                 quad(q, at(W, H, 0, 0, 0.5, 1, grey_c), at(W, H, 256, 0, 0.5, 1, grey_c), at(W, H, 256, 8, 0.5, 1, grey_c),
                      at(W, H, 0, 8, 0.5, 1, grey_c));
                 auto red_a = [](float a) { return vec4(1.0f, 0.0f, 0.0f, a); };
                 quad(q, at(W, H, 0, 0, 0, 1, red_a(0)), at(W, H, 64, 0, 0, 1, red_a(0)), at(W, H, 64, 8, 0, 1, red_a(0)),
                      at(W, H, 0, 8, 0, 1, red_a(0)));
                 quad(q, at(W, H, 64, 0, 0, 1, red_a(0)), at(W, H, 192, 0, 0, 1, red_a(1)),
                      at(W, H, 192, 8, 0, 1, red_a(1)), at(W, H, 64, 8, 0, 1, red_a(0)));
                 quad(q, at(W, H, 192, 0, 0, 1, red_a(1)), at(W, H, 256, 0, 0, 1, red_a(1)),
                      at(W, H, 256, 8, 0, 1, red_a(1)), at(W, H, 192, 8, 0, 1, red_a(1)));
                 ClipStream s = stream(W, H, q);
                 DrawState blend;
                 blend.depth_write = false;
                 blend.blend = BlendDraw::alpha();
                 s.draws = {Draw{DrawState{}, 0}, Draw{blend, 2}};
                 return s;
               },
               {{"alpha 0: the destination exactly; alpha 255: the source exactly; the ramp monotone",
                 [](const CaseRun& r) {
                   uint64_t bad = 0, n = 0;
                   uint32_t last = 0;
                   for (int y = 0; y < r.frame.height; ++y)
                     for (int x = 0; x < r.frame.width; ++x) {
                       const uint32_t c = r.frame.color[r.frame.index(x, y)] & 0xFFFFFFu;
                       const uint32_t red_c = c & 0xFF;
                       ++n;
                       if (x < 64) bad += c != 0x808080u;
                       else if (x >= 192) bad += c != 0x0000FFu;
                       else {
                         if (x > 64 && red_c < last) ++bad;  // red rises, green and blue fall
                         bad += ((c >> 8) & 0xFF) != ((c >> 16) & 0xFF);
                       }
                       last = red_c;
                     }
                   return Verdict{std::to_string(bad) + " of " + std::to_string(n) + " pixels wrong", n > 0 && bad == 0};
                 }}}});
  return c;
}

std::vector<ZfightCase> zfight_cases() {
  std::vector<ZfightCase> z;
  for (int e = 1; e <= 6; ++e) z.push_back({"zfight-1e-" + std::to_string(e), std::pow(10.0, -e)});
  return z;
}

double zfight_formula(double s, double fp, double bp) {
  return s * s * (bp - fp) / (fp * bp * double((uint64_t(1) << fmt::DEPTH_BITS) - 1));
}

double zfight_input_step(double s, double fp, double bp) {
  return std::ldexp(1.0, -int(fmt::CLIP_FRAC_BITS)) * s * (bp - fp) / (fp * bp);
}

}  // namespace rs::report
