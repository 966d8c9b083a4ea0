// The stiff and extreme cases of `rastersim report stability`, in report
// order: what each is, the stream it draws and the checks of its own.
#include "report/stability.hpp"

#include "report/common.hpp"

#include <cmath>
#include <cstdio>
#include <random>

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
