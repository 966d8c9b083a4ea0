// Test 5: watertightness, through ModelCore and its FrameMonitor overdraw
// image (fragments generated per pixel, before the depth test).
//
// * The 'fan' scene tiles the screen: overdraw == 1 at every pixel, any size.
// * Random fans built in exact snapped coordinates (clip inputs that project
//   exactly onto them, clip_exact): centre anywhere on the screen (sometimes
//   on a pixel centre), outer vertices on or beyond the screen boundary within
//   the guard band, chosen so that the fan provably contains every pixel
//   centre (each chord leaves all four corner pixel centres strictly on the
//   centre's side): overdraw == 1 everywhere, in any vertex order.
// * Closed meshes (the 'sphere' scene, the 'mesh' scene's sphere and torus):
//   with culling off, at every pixel the number of front-facing fragments
//   equals the number of back-facing ones (a closed, consistently oriented
//   surface has projection degree 0, and the top-left rule is a consistent
//   tie-break, so this holds sample by sample, exactly); with culling on the
//   convex sphere's front faces cover no pixel twice; and there are no cracks
//   (no uncovered pixel whose 4 neighbours are covered).
#include "prec_util.hpp"

#include "host/scenes.hpp"
#include "host/to_hardware.hpp"

#include <cmath>
#include <map>

namespace rs::prec {
namespace {

Frame render(const ClipStream& cs, bool cull_back, StageSink* sink = nullptr) {
  ClipStream s = cs;
  s.first_state().cull = cull_back ? fmt::cull_mode_e::CullBack : fmt::cull_mode_e::CullNone;
  const cfg_t cfg = make_cfg(s);
  const auto hw = to_hardware(s, cfg);
  ModelCore core(cfg);
  core.clear();
  for (const auto& t : hw) core.draw(t, sink);
  return core.frame();
}

TEST(PrecWatertight, FanSceneCoversEveryPixelOnce) {
  const int sizes[][2] = {{640, 480}, {333, 217}, {1, 1}, {4096, 16}, {16, 4096}, {1, 4096}, {4096, 1},
                          {2, 2},     {3, 1},     {1023, 767}, {1920, 1080}};
  for (const auto& sz : sizes) {
    const ClipStream cs = build_scene("fan", sz[0], sz[1]);
    const Frame f = render(cs, cs.first_state().cull == fmt::cull_mode_e::CullBack);
    ASSERT_EQ(f.width, sz[0]);
    uint64_t bad = 0;
    int bx = -1, by = -1;
    for (int y = 0; y < f.height; ++y)
      for (int x = 0; x < f.width; ++x)
        if (f.overdraw[f.index(x, y)] != 1 && !bad++) bx = x, by = y;
    EXPECT_EQ(bad, 0u) << sz[0] << "x" << sz[1] << ": first pixel not covered exactly once: (" << bx << ", " << by
                       << ") overdraw " << (bad ? f.overdraw[f.index(bx, by)] : 0);
  }
}

// A random fan around a centre, in snapped coordinates, provably covering every pixel centre once.
struct Fan {
  int64_t cx, cy;
  std::vector<std::array<int64_t, 2>> outer;  // in order of increasing angle
};

std::optional<Fan> random_fan(std::mt19937_64& rng, int W, int H) {
  auto uni = [&](int64_t lo, int64_t hi) { return std::uniform_int_distribution<int64_t>(lo, hi)(rng); };
  auto unif = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  const int64_t SW = int64_t(W) * kSub, SH = int64_t(H) * kSub;
  Fan f;
  if (uni(0, 3) == 0) {
    f.cx = centre(uni(0, W - 1));
    f.cy = centre(uni(0, H - 1));
  } else {
    f.cx = uni(0, SW);
    f.cy = uni(0, SH);
  }
  std::vector<double> ang;
  const int n = int(uni(3, 40));
  const double a0 = unif(0, 2 * M_PI);
  for (int i = 0; i < n; ++i) ang.push_back(a0 + unif(0, 2 * M_PI));
  const bool corners = uni(0, 1);
  std::vector<std::array<int64_t, 2>> fixed;  // exact screen corners, when used
  if (corners)
    for (auto c : {std::array<int64_t, 2>{0, 0}, {SW, 0}, {SW, SH}, {0, SH}})
      if (c[0] != f.cx || c[1] != f.cy) ang.push_back(1000 + std::atan2(double(c[1] - f.cy), double(c[0] - f.cx))), fixed.push_back(c);
  // Normalize to [0, 2 pi) and sort (corner entries are tagged by +1000 until here).
  struct A {
    double a;
    int fixed;  // index into fixed or -1
    double scale;
  };
  std::vector<A> as;
  size_t fi = 0;
  for (double a : ang) {
    int fx = -1;
    if (a >= 1000) {
      a -= 1000;
      fx = int(fi++);
    }
    a = std::fmod(a, 2 * M_PI);
    if (a < 0) a += 2 * M_PI;
    // On the boundary (30 %) or beyond it.
    as.push_back({a, fx, uni(0, 9) < 3 ? 1.0 : 1.0 + std::ldexp(unif(0.01, 1.0), int(uni(-4, 2)))});
  }
  std::sort(as.begin(), as.end(), [](const A& x, const A& y) { return x.a < y.a; });
  for (size_t i = 0; i < as.size(); ++i) {
    const double gap = (i + 1 < as.size() ? as[i + 1].a : as[0].a + 2 * M_PI) - as[i].a;
    if (gap > 0.9 * M_PI || gap < 1e-6) return std::nullopt;
  }
  // Corners of the pixel-centre rectangle.
  const int64_t qx[4] = {kHalf, SW - kHalf, SW - kHalf, kHalf}, qy[4] = {kHalf, kHalf, SH - kHalf, SH - kHalf};
  auto point = [&](const A& a) -> std::array<int64_t, 2> {
    if (a.fixed >= 0 && a.scale == 1.0) return fixed[size_t(a.fixed)];
    const double dx = std::cos(a.a), dy = std::sin(a.a);
    // Distance from the centre to the screen boundary along (dx, dy).
    double t = 1e30;
    if (dx > 0) t = std::min(t, (SW - f.cx) / dx);
    if (dx < 0) t = std::min(t, -f.cx / dx);
    if (dy > 0) t = std::min(t, (SH - f.cy) / dy);
    if (dy < 0) t = std::min(t, -f.cy / dy);
    t *= a.scale;
    auto cl = [](double v) { return std::clamp<int64_t>(int64_t(std::llround(v)), -kGuard, kGuard - 1); };
    return {cl(f.cx + t * dx), cl(f.cy + t * dy)};
  };
  for (int attempt = 0; attempt < 40; ++attempt) {
    f.outer.clear();
    for (const A& a : as) f.outer.push_back(point(a));
    bool ok = true;
    for (size_t i = 0; i < as.size(); ++i) {
      const size_t j = (i + 1) % as.size();
      const auto& a = f.outer[i];
      const auto& b = f.outer[j];
      // Consistent orientation of (c, a, b) (angles increase: positive cross in Y-down coordinates).
      const i128 o = (i128(a[0]) - f.cx) * (b[1] - f.cy) - (i128(a[1]) - f.cy) * (b[0] - f.cx);
      bool good = o > 0;
      // Every corner pixel centre strictly on the centre's side of the chord a -> b.
      const i128 sc = (i128(b[0]) - a[0]) * (f.cy - a[1]) - (i128(b[1]) - a[1]) * (f.cx - a[0]);
      for (int k = 0; k < 4 && good; ++k) {
        const i128 s = (i128(b[0]) - a[0]) * (qy[k] - a[1]) - (i128(b[1]) - a[1]) * (qx[k] - a[0]);
        good = (s > 0 && sc > 0) || (s < 0 && sc < 0);
      }
      if (!good) {
        ok = false;
        as[i].scale *= 1.25;  // push both end points outward and retry
        as[j].scale *= 1.25;
      }
    }
    if (ok) return f;
  }
  return std::nullopt;
}

TEST(PrecWatertight, RandomFansCoverEveryPixelOnce) {
  std::mt19937_64 rng(test_seed(0xfa000001));
  const int sizes[][2] = {{64, 48}, {333, 217}, {1, 1}, {5, 3}, {256, 256}, {4096, 8}, {8, 4096}, {1000, 20}};
  uint64_t fans = 0, tris = 0, on_boundary = 0, far_out = 0;
  for (const auto& sz : sizes) {
    const int W = sz[0], H = sz[1];
    // One core per size (its memories are 128 MiB): after the j-th fan every pixel has overdraw j.
    const cfg_t cfg = make_test_cfg(W, H);
    ModelCore core(cfg);
    core.clear();
    for (uint32_t j = 1; j <= 50;) {
      const auto fan = random_fan(rng, W, H);
      if (!fan) continue;
      ++fans;
      // k scales w (the projection stays the same), from the least k that
      // puts w = 128 W H k LSB on or above the clipper's W plane.
      const int64_t k0 = (fmt::CLIP_W_MIN + 128 * W * H - 1) / (128 * W * H);
      const int64_t k = k0 * std::uniform_int_distribution<int64_t>(1, 8)(rng);
      const int m = int(fan->outer.size());
      for (int i = 0; i < m; ++i) {
        fmt::clip_tri_t t;
        t.tri_id = uint64_t(i);
        const auto& a = fan->outer[size_t(i)];
        const auto& b = fan->outer[size_t((i + 1) % m)];
        if (a[0] == 0 || a[1] == 0 || a[0] == int64_t(W) * kSub || a[1] == int64_t(H) * kSub) ++on_boundary;
        if (a[0] < -kSub * W || a[0] > 2 * kSub * W || a[1] < -kSub * H || a[1] > 2 * kSub * H) ++far_out;
        fmt::clip_vtx_t vc = clip_exact(fan->cx, fan->cy, W, H, k, -1, 4);
        fmt::clip_vtx_t va = clip_exact(a[0], a[1], W, H, k, i % 3 - 1, 2);
        fmt::clip_vtx_t vb = clip_exact(b[0], b[1], W, H, k, (i + 1) % m % 3 - 1, 2);
        std::array<fmt::clip_vtx_t, 3> vs = {vc, va, vb};
        // Random vertex order: rotation and reflection.
        const int rot = int(std::uniform_int_distribution<int>(0, 2)(rng));
        std::rotate(vs.begin(), vs.begin() + rot, vs.end());
        if (std::uniform_int_distribution<int>(0, 1)(rng)) std::swap(vs[1], vs[2]);
        t.v = vs;
        core.draw(t);
        ++tris;
      }
      // (Zero-area triangles can appear: pieces of triangles clipped at the guard band.)
      EXPECT_EQ(core.counts().dropped_range, 0u);
      const Frame f = core.frame();
      for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x)
          ASSERT_EQ(f.overdraw[f.index(x, y)], j)
              << W << "x" << H << " pixel (" << x << ", " << y << ") fan centre " << fan->cx << "," << fan->cy
              << " with " << m << " outer vertices";
      ++j;
    }
  }
  std::printf("[watertight] %llu random fans, %llu triangles, %llu outer vertices exactly on the screen boundary, "
              "%llu more than a screen size beyond it: every pixel covered exactly once by each fan\n",
              (unsigned long long)fans, (unsigned long long)tris, (unsigned long long)on_boundary,
              (unsigned long long)far_out);
  EXPECT_GT(on_boundary, 50u);
}

// Counts front- and back-facing fragments per pixel (orientation from the
// screen-space beat of the same triangle, before culling reorders it).
struct FaceCounter : StageSink {
  int W, H;
  bool front = false;
  std::vector<uint32_t> nfront, nback;
  FaceCounter(int w, int h) : W(w), H(h), nfront(size_t(w) * h), nback(size_t(w) * h) {}
  void screen(const fmt::screen_beat_t& b) override {
    if (b.kind != fmt::beat_kind_e::BeatPrim) return;
    const fmt::screen_tri_t& t = b.prim;
    const i128 a2 = (i128(t.v[1].x) - t.v[0].x) * (t.v[2].y - t.v[0].y) - (i128(t.v[2].x) - t.v[0].x) * (t.v[1].y - t.v[0].y);
    front = a2 < 0;  // counter-clockwise in NDC (Y up) is clockwise with Y down
  }
  void frag(const fmt::frag_beat_t& b) override {
    if (b.kind == fmt::beat_kind_e::BeatPrim) ++(front ? nfront : nback)[size_t(b.prim.y) * W + b.prim.x];
  }
};

struct CrackReport {
  uint64_t cracks = 0;
  std::string first;
};
// Uncovered pixels whose 4 neighbours are all covered.
CrackReport find_cracks(const std::vector<uint32_t>& cov, int W, int H) {
  CrackReport r;
  for (int y = 1; y + 1 < H; ++y)
    for (int x = 1; x + 1 < W; ++x) {
      auto c = [&](int xx, int yy) { return cov[size_t(yy) * W + xx] > 0; };
      if (!c(x, y) && c(x - 1, y) && c(x + 1, y) && c(x, y - 1) && c(x, y + 1) && !r.cracks++)
        r.first = std::to_string(x) + ", " + std::to_string(y);
    }
  return r;
}

ClipStream only_object(Scene scene, size_t k, int W, int H) {
  scene.objects = {scene.objects[k]};
  return scene.Render(W, H);
}

// Closed meshes, culling off: front == back at every pixel. Records how many
// pixels are covered exactly twice and how many more than twice.
void check_closed_mesh(const ClipStream& cs, const std::string& name, bool convex) {
  const int W = cs.width, H = cs.height;
  FaceCounter fc(W, H);
  const Frame f = render(cs, false, &fc);
  uint64_t covered = 0, twice = 0, more = 0, unbalanced = 0;
  std::string first_unbalanced, first_more;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const size_t i = f.index(x, y);
      ASSERT_EQ(f.overdraw[i], fc.nfront[i] + fc.nback[i]);
      if (f.overdraw[i]) ++covered;
      if (f.overdraw[i] == 2) ++twice;
      if (f.overdraw[i] > 2 && !more++) first_more = std::to_string(x) + "," + std::to_string(y);
      if (fc.nfront[i] != fc.nback[i] && !unbalanced++)
        first_unbalanced = std::to_string(x) + "," + std::to_string(y) + " front " + std::to_string(fc.nfront[i]) +
                           " back " + std::to_string(fc.nback[i]);
    }
  const CrackReport cr = find_cracks(f.overdraw, W, H);
  std::printf("[watertight %s %dx%d, culling off] covered %llu px: exactly twice %llu, more than twice %llu%s%s; "
              "front != back at %llu px; cracks %llu\n",
              name.c_str(), W, H, (unsigned long long)covered, (unsigned long long)twice, (unsigned long long)more,
              more ? " first at " : "", first_more.c_str(), (unsigned long long)unbalanced, (unsigned long long)cr.cracks);
  EXPECT_GT(covered, 0u);
  EXPECT_EQ(unbalanced, 0u) << name << ": a closed mesh must have as many front as back fragments at every pixel; "
                            << first_unbalanced;
  EXPECT_EQ(cr.cracks, 0u) << name << " first crack " << cr.first;
  if (convex) {
    EXPECT_EQ(twice, covered) << name << ": convex closed mesh, every covered pixel exactly twice";
  }
}

// Culling on: front faces of a convex mesh cover no pixel twice and leave no cracks.
void check_front_faces(const ClipStream& cs, const std::string& name, bool convex) {
  const int W = cs.width, H = cs.height;
  const Frame f = render(cs, true);
  uint64_t covered = 0, twice = 0, row_gaps = 0;
  std::string first_twice;
  for (int y = 0; y < H; ++y) {
    int runs = 0;
    for (int x = 0; x < W; ++x) {
      const uint32_t o = f.overdraw[f.index(x, y)];
      if (o) ++covered;
      if (o > 1 && !twice++) first_twice = std::to_string(x) + "," + std::to_string(y);
      if (o && (x == 0 || !f.overdraw[f.index(x - 1, y)])) ++runs;
    }
    if (runs > 1) ++row_gaps;
  }
  const CrackReport cr = find_cracks(f.overdraw, W, H);
  std::printf("[watertight %s %dx%d, culling on] covered %llu px, covered twice %llu, cracks %llu, "
              "rows with a gap %llu\n",
              name.c_str(), W, H, (unsigned long long)covered, (unsigned long long)twice, (unsigned long long)cr.cracks,
              (unsigned long long)row_gaps);
  EXPECT_GT(covered, 0u);
  EXPECT_EQ(cr.cracks, 0u) << name << " first crack " << cr.first;
  if (convex) {
    EXPECT_EQ(twice, 0u) << name << ": front faces of a convex mesh overlap at " << first_twice;
    EXPECT_EQ(row_gaps, 0u) << name << ": the silhouette of a convex mesh has a gap in a row";
  }
}

const int kMeshSizes[][2] = {{640, 480}, {333, 217}, {1920, 1080}, {97, 61}};

TEST(PrecWatertight, SphereSceneFrontFaces) {
  for (const auto& sz : kMeshSizes) check_front_faces(build_scene("sphere", sz[0], sz[1]), "sphere", true);
}

TEST(PrecWatertight, SphereSceneClosedWithCullingOff) {
  for (const auto& sz : kMeshSizes) check_closed_mesh(build_scene("sphere", sz[0], sz[1]), "sphere", true);
}

TEST(PrecWatertight, MeshSceneSphereFrontFaces) {
  for (const auto& sz : kMeshSizes)
    check_front_faces(only_object(mesh_scene(sz[0], sz[1]), 0, sz[0], sz[1]), "mesh/sphere", true);
}

TEST(PrecWatertight, MeshSceneClosedWithCullingOff) {
  for (const auto& sz : kMeshSizes) {
    check_closed_mesh(only_object(mesh_scene(sz[0], sz[1]), 0, sz[0], sz[1]), "mesh/sphere", true);
    check_closed_mesh(only_object(mesh_scene(sz[0], sz[1]), 1, sz[0], sz[1]), "mesh/torus", false);
    check_closed_mesh(build_scene("mesh", sz[0], sz[1]), "mesh", false);
  }
}

TEST(PrecWatertight, MeshSceneCulledHasNoCracks) {
  for (const auto& sz : kMeshSizes) check_front_faces(build_scene("mesh", sz[0], sz[1]), "mesh", false);
}

}  // namespace
}  // namespace rs::prec
