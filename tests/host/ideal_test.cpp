// The ideal renderer (model/reference/ideal.hpp) against independent formulas:
// polynomial roots against roots the polynomial was built from, each
// surface's hits against its implicit equation and a brute-force sign scan,
// and whole frames against the sphere's closed-form silhouette; then the
// rasterizer's frames converge to it as the tessellation is refined.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "host/scenes.hpp"
#include "host/to_hardware.hpp"
#include "reference/ideal.hpp"
#include "rs_core.hpp"
#include "rs_formats.hpp"

namespace rs {
namespace {

// The coefficients, lowest first, of prod (t - r_k).
std::vector<double> from_roots(const std::vector<double>& roots) {
  std::vector<double> c{1.0};
  for (double r : roots) {
    std::vector<double> n(c.size() + 1, 0.0);
    for (size_t k = 0; k < c.size(); ++k) {
      n[k + 1] += c[k];
      n[k] -= r * c[k];
    }
    c = n;
  }
  return c;
}

TEST(IdealRoots, FindsEveryDistinctRootOfBuiltPolynomials) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const int degree = 1 + trial % 4;
    std::vector<double> roots;
    while (int(roots.size()) < degree) {
      const double r = u(rng);
      bool apart = true;
      for (double q : roots) apart = apart && std::abs(q - r) > 1e-2;
      if (apart) roots.push_back(r);
    }
    std::sort(roots.begin(), roots.end());
    const std::vector<double> found = real_roots(from_roots(roots), -20.0, 20.0);
    ASSERT_EQ(found.size(), roots.size()) << "trial " << trial;
    for (size_t k = 0; k < roots.size(); ++k) EXPECT_NEAR(found[k], roots[k], 1e-9) << "trial " << trial;
  }
}

TEST(IdealRoots, RootsOfWidelyDifferentMagnitudeAndTheInterval) {
  const std::vector<double> roots{1e-6, 1.0, 1e3, 1e6};
  const std::vector<double> found = real_roots(from_roots(roots), 0.0, 2e6);
  ASSERT_EQ(found.size(), 4u);
  for (size_t k = 0; k < 4; ++k) EXPECT_NEAR(found[k] / roots[k], 1.0, 1e-9);
  // Only what lies in the interval, ends included.
  EXPECT_EQ(real_roots(from_roots(roots), 0.5, 999.0).size(), 1u);
  EXPECT_EQ(real_roots(from_roots({1.0, 2.0}), 1.0, 2.0).size(), 2u);
  EXPECT_TRUE(real_roots(from_roots({1.0, 2.0}), 3.0, 4.0).empty());
  // No real root at all.
  EXPECT_TRUE(real_roots(std::vector<double>{1.0, 0.0, 0.0, 0.0, 1.0}, -10.0, 10.0).empty());
  // A double root next to simple ones: the simple ones are always found.
  const std::vector<double> d = real_roots(from_roots({-2.0, 1.0, 1.0, 3.0}), -10.0, 10.0);
  EXPECT_NEAR(d.front(), -2.0, 1e-12);
  EXPECT_NEAR(d.back(), 3.0, 1e-12);
}

Ray random_ray(std::mt19937& rng, double spread) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Ray r;
  r.o = glm::dvec3(u(rng), u(rng), u(rng)) * 4.0;
  r.o.z += 6.0;
  const glm::dvec3 target(u(rng) * spread, u(rng) * spread, u(rng) * spread);
  r.d = (target - r.o) * (0.5 + std::abs(u(rng)));  // any length
  return r;
}

TEST(IdealSurfaces, SphereHitsAgainstTheDistanceOfTheLine) {
  const glm::dvec3 c(0.2, -0.1, 0.3);
  const AnalyticSphere s(c, 1.0);
  std::mt19937 rng(5);
  int hits = 0;
  for (int k = 0; k < 20000; ++k) {
    const Ray r = random_ray(rng, 1.5);
    const glm::dvec3 du = glm::normalize(r.d);
    const double dist = glm::length(glm::cross(c - r.o, du));  // line to centre
    const std::vector<SurfaceHit> h = s.intersect(r, 0.0, INFINITY);
    if (std::abs(dist - 1.0) < 1e-9) continue;  // grazing: either answer
    ASSERT_EQ(h.size(), dist < 1.0 ? 2u : 0u) << "ray " << k;
    for (const SurfaceHit& x : h) {
      const glm::dvec3 p = r.o + x.t * r.d;
      EXPECT_NEAR(glm::length(p - c), 1.0, 1e-12);
      EXPECT_NEAR(glm::length(x.n - (p - c)), 0.0, 1e-12);
    }
    hits += !h.empty();
  }
  EXPECT_GT(hits, 2000);
}

TEST(IdealSurfaces, EllipsoidHitsLieOnItAndNormalsFollowTheGradient) {
  const glm::dvec3 c(0.0, 0.5, 0.0), a(1.5, 0.5, 0.8);
  const AnalyticEllipsoid e(c, a);
  std::mt19937 rng(6);
  int hits = 0;
  for (int k = 0; k < 20000; ++k) {
    const Ray r = random_ray(rng, 1.5);
    for (const SurfaceHit& x : e.intersect(r, 0.0, INFINITY)) {
      const glm::dvec3 q = (r.o + x.t * r.d - c) / a;
      EXPECT_NEAR(glm::dot(q, q), 1.0, 1e-11);
      const glm::dvec3 grad = glm::normalize(q / a);
      EXPECT_NEAR(glm::length(x.n - grad), 0.0, 1e-12);
      ++hits;
    }
  }
  EXPECT_GT(hits, 2000);
  // With equal radii it is the sphere.
  const AnalyticEllipsoid round(c, glm::dvec3(1.0));
  const AnalyticSphere sphere(c, 1.0);
  for (int k = 0; k < 1000; ++k) {
    const Ray r = random_ray(rng, 1.5);
    const auto he = round.intersect(r, 0.0, INFINITY), hs = sphere.intersect(r, 0.0, INFINITY);
    ASSERT_EQ(he.size(), hs.size());
    for (size_t i = 0; i < he.size(); ++i) EXPECT_NEAR(he[i].t, hs[i].t, 1e-12);
  }
}

TEST(IdealSurfaces, PlaneIsAParallelogram) {
  const AnalyticPlane p({0.0, 0.0, 0.0}, {2.0, 0.0, 0.0}, {0.0, 1.0, 0.0});
  auto hit = [&](double x, double y) {
    return p.intersect({{x, y, 3.0}, {0.0, 0.0, -1.0}}, 0.0, INFINITY);
  };
  ASSERT_EQ(hit(1.0, 0.5).size(), 1u);
  EXPECT_DOUBLE_EQ(hit(1.0, 0.5)[0].t, 3.0);
  EXPECT_EQ(hit(1.0, 0.5)[0].n, glm::dvec3(0.0, 0.0, 1.0));
  EXPECT_TRUE(hit(2.1, 0.5).empty());
  EXPECT_TRUE(hit(1.0, -0.1).empty());
  EXPECT_TRUE(p.intersect({{1.0, 0.5, 3.0}, {1.0, 0.0, 0.0}}, 0.0, INFINITY).empty());  // parallel
  EXPECT_TRUE(p.intersect({{1.0, 0.5, 3.0}, {0.0, 0.0, -1.0}}, 0.0, 2.0).empty());      // beyond t_max
}

TEST(IdealSurfaces, TorusAlongItsAxesAndAgainstASignScan) {
  const double R = 1.0, r = 0.35;
  const AnalyticTorus t(R, r);
  // Through the hole along z: no hit. Along x in its plane: four.
  EXPECT_TRUE(t.intersect({{0.0, 0.0, 5.0}, {0.0, 0.0, -1.0}}, 0.0, INFINITY).empty());
  const auto h = t.intersect({{-5.0, 0.0, 0.0}, {2.0, 0.0, 0.0}}, 0.0, INFINITY);
  ASSERT_EQ(h.size(), 4u);
  const double want[4] = {5.0 - R - r, 5.0 - R + r, 5.0 + R - r, 5.0 + R + r};
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(h[k].t * 2.0, want[k], 1e-12);
  EXPECT_NEAR(glm::length(h[0].n - glm::dvec3(-1.0, 0.0, 0.0)), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(h[1].n - glm::dvec3(1.0, 0.0, 0.0)), 0.0, 1e-12);

  // Random rays: every hit on the surface, and as many hits as sign changes
  // of the implicit function along the ray on a fine grid.
  auto f = [&](const glm::dvec3& p) {
    const double s = glm::dot(p, p) + R * R - r * r;
    return s * s - 4.0 * R * R * (p.x * p.x + p.y * p.y);
  };
  std::mt19937 rng(8);
  int total = 0;
  for (int k = 0; k < 300; ++k) {
    const Ray ray = random_ray(rng, 1.2);
    const auto hits = t.intersect(ray, 0.0, 3.0);
    for (const SurfaceHit& x : hits) {
      const glm::dvec3 p = ray.o + x.t * ray.d;
      const double rho = std::hypot(p.x, p.y);
      EXPECT_NEAR(std::hypot(rho - R, p.z), r, 1e-10) << "ray " << k;
    }
    int changes = 0;
    const int steps = 200000;
    double prev = f(ray.o);
    for (int i = 1; i <= steps; ++i) {
      const double v = f(ray.o + (3.0 * i / steps) * ray.d);
      changes += (v < 0.0) != (prev < 0.0);
      prev = v;
    }
    EXPECT_EQ(int(hits.size()), changes) << "ray " << k;
    total += changes;
  }
  EXPECT_GT(total, 100);
}

// The flag has no closed-form intersection: every crossing found by the
// root finder lies on the surface, its normal is the flag's, and there are
// as many as the height difference changes sign along the ray on a fine grid
// (rays at grazing angles along the waves included).
TEST(IdealSurfaces, FlagHitsEveryCrossingOnTheSurface) {
  const double W = 1.0, H = 0.7, D = 0.1, K = 3.0, phase = 0.4;
  const AnalyticFlag flag(W, H, D, K, phase);
  const double pi = std::numbers::pi;
  auto height = [&](const glm::dvec3& p) { return p.z - D * std::sin(K * pi * p.x / W + phase); };
  auto inside = [&](const glm::dvec3& p) { return p.x >= 0.0 && p.x <= W && p.y >= 0.0 && p.y <= H; };
  // Straight down through x = 0.3: one hit at the height of the wave there.
  const auto down = flag.intersect({{0.3, 0.2, 5.0}, {0.0, 0.0, -1.0}}, 0.0, 100.0);
  ASSERT_EQ(down.size(), 1u);
  EXPECT_NEAR(down[0].t, 5.0 - D * std::sin(K * pi * 0.3 + phase), 1e-14);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int total = 0, several = 0;
  for (int k = 0; k < 400; ++k) {
    // From above or below the flag, mostly shallow, so that a ray crosses several waves.
    const glm::dvec3 o(-0.2 + 1.4 * u(rng), -0.1 + 0.9 * u(rng), (u(rng) < 0.5 ? -1.0 : 1.0) * (0.02 + 0.3 * u(rng)));
    const glm::dvec3 target(u(rng) * W, u(rng) * H, D * (2.0 * u(rng) - 1.0));
    const Ray ray{o, target - o};
    const double t_max = 3.0;
    const auto hits = flag.intersect(ray, 0.0, t_max);
    for (const SurfaceHit& h : hits) {
      const glm::dvec3 p = ray.o + h.t * ray.d;
      EXPECT_NEAR(height(p), 0.0, 1e-13) << "ray " << k;
      EXPECT_TRUE(inside(p)) << "ray " << k;
      const glm::dvec3 n(-K * pi * H * std::cos(K * pi * p.x / W + phase) * D, 0.0, W * H);
      EXPECT_NEAR(glm::length(h.n - glm::normalize(n)), 0.0, 1e-12) << "ray " << k;
    }
    int changes = 0;
    const int steps = 200000;
    glm::dvec3 prev_p = ray.o;
    double prev = height(prev_p);
    for (int i = 1; i <= steps; ++i) {
      const glm::dvec3 p = ray.o + (t_max * i / steps) * ray.d;
      const double v = height(p);
      changes += (v < 0.0) != (prev < 0.0) && inside(p) && inside(prev_p);
      prev = v;
      prev_p = p;
    }
    EXPECT_EQ(int(hits.size()), changes) << "ray " << k;
    total += changes;
    several += changes > 1;
  }
  EXPECT_GT(total, 200);
  EXPECT_GT(several, 20);  // rays that cross the waves more than once
  // Flat (D = 0): the rectangle z = 0.
  const AnalyticFlag flat(2.0, 1.0, 0.0, 3.0, 0.0);
  const auto h = flat.intersect({{0.5, 0.5, 1.0}, {0.1, 0.0, -1.0}}, 0.0, 10.0);
  ASSERT_EQ(h.size(), 1u);
  EXPECT_NEAR(h[0].t, 1.0, 1e-15);
  EXPECT_TRUE(flat.intersect({{2.5, 0.5, 1.0}, {0.0, 0.0, -1.0}}, 0.0, 10.0).empty());  // off the rectangle
}

TEST(IdealSurfaces, GeometryMapsToItsAnalyticForm) {
  EXPECT_NO_THROW(analytic_surface(Sphere()));
  EXPECT_NO_THROW(analytic_surface(Torus(1.0f, 0.3f, 8, 4)));
  EXPECT_NO_THROW(analytic_surface(Flag()));
  struct Soup final : Geometry {};  // a polygon soup has no analytic form
  EXPECT_THROW(analytic_surface(Soup()), std::invalid_argument);
}

// The sphere scene's silhouette in closed form: the centre ray of a pixel
// hits the unit sphere iff its angle to the eye-to-centre direction is below
// asin(r / d). Its depth and colour follow from the hit point.
TEST(IdealFrame, SphereSceneAgainstItsClosedForm) {
  const int W = 96, H = 72;
  const Scene scene = sphere_scene(W, H);
  IdealOptions opt;
  opt.samples_per_axis = 4;
  const IdealFrame f = render_ideal(scene, W, H, opt);
  const glm::dvec3 eye(scene.camera.wEye);
  const double d = glm::length(eye), half = std::asin(1.0 / d);
  const glm::dmat4 PV = scene.camera.Pd() * scene.camera.Vd();
  int inside = 0, edge = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const size_t i = size_t(y) * W + x;
      const Ray ray = camera_ray(scene.camera, W, H, x + 0.5, y + 0.5);
      const double angle = std::acos(std::clamp(glm::dot(ray.d, -eye / d), -1.0, 1.0));
      if (std::abs(angle - half) < 1e-9) continue;
      ASSERT_EQ(bool(f.centre_hit[i]), angle < half) << x << "," << y;
      EXPECT_GE(f.coverage[i], 0.0);
      EXPECT_LE(f.coverage[i], 1.0);
      if (!f.centre_hit[i]) continue;
      ++inside;
      edge += f.coverage[i] < 1.0;
      // The nearer root of |eye + t d| = 1, its depth and its shade.
      const double b = glm::dot(eye, ray.d), t = -b - std::sqrt(b * b - (d * d - 1.0));
      const glm::dvec3 p = eye + t * ray.d;
      const glm::dvec4 clip = PV * glm::dvec4(p, 1.0);
      EXPECT_NEAR(f.centre_depth[i], (clip.z / clip.w + 1.0) / 2.0 * double((uint64_t(1) << fmt::DEPTH_BITS) - 1), 1e-3);
      const glm::dvec3 c = blinn_phong(glm::normalize(p), light_direction(scene.light, glm::dvec4(p, 1.0)),
                                       glm::normalize(eye - p), scene.objects[0].material, scene.light);
      EXPECT_NEAR(glm::length(f.centre_color[i] - c), 0.0, 1e-12);
      EXPECT_EQ(f.centre_object[i], 0);
    }
  EXPECT_GT(inside, W * H / 8);
  EXPECT_GT(edge, 20);  // the silhouette's pixels are partly covered
}

// The rasterized sphere converges to the ideal one as its tessellation is
// refined: the vertices lie on the sphere, so the polygon's silhouette lies
// inside the true one by the sagitta r (1 - cos(pi / N)), which shrinks as
// 1/N^2. Twice as fine quarters the sagitta, so it must at least cut the
// pixels whose centre coverage is wrong to a third (measured: 96, 11, 0 at
// 16 x 8, 32 x 16, 64 x 32 and 160 x 120 pixels).
TEST(IdealFrame, TessellatedSphereConvergesToTheIdeal) {
  const int W = 160, H = 120;
  Scene scene = sphere_scene(W, H);
  IdealOptions opt;
  opt.samples_per_axis = 1;
  const IdealFrame ideal = render_ideal(scene, W, H, opt);
  auto wrong_pixels = [&](int N, int M) {
    scene.objects[0].geometry = std::make_shared<Sphere>(glm::vec3(0.0f), 1.0f, N, M);
    const ClipStream s = scene.Render(W, H);
    const fmt::cfg_t cfg = make_cfg(s);
    ModelCore core(cfg);
    core.clear();
    for (const fmt::clip_beat_t& t : to_hardware(s, cfg)) core.draw(t);
    const Frame fr = core.frame();
    int wrong = 0;
    for (size_t i = 0; i < fr.ids.size(); ++i) wrong += (fr.ids[i] != 0) != bool(ideal.centre_hit[i]);
    return wrong;
  };
  const int n16 = wrong_pixels(16, 8), n32 = wrong_pixels(32, 16), n64 = wrong_pixels(64, 32);
  EXPECT_GT(n16, 50);
  EXPECT_LT(n32 * 3, n16) << "16x8: " << n16 << " wrong, 32x16: " << n32;
  EXPECT_LE(n64, n32);
}

TEST(IdealFrame, BadArgumentsAreRefused) {
  const Scene scene = sphere_scene(8, 8);
  EXPECT_THROW(render_ideal(scene, 0, 8), std::invalid_argument);
  IdealOptions opt;
  opt.samples_per_axis = 0;
  EXPECT_THROW(render_ideal(scene, 8, 8, opt), std::invalid_argument);
}

}  // namespace
}  // namespace rs
