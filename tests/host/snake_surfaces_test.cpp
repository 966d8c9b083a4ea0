// The surfaces of the "writhing snakes" scene (SEED section 10): the
// ellipsoid (heads, eyes), the Bezier sweep (bodies) and the height field
// (sand). Positions and normals against their formulas evaluated here
// independently, normals against finite-difference tangents of eval(),
// winding, closedness and outward normals on the tessellation.
#include "host/bezier_sweep.hpp"
#include "host/height_field.hpp"
#include "host/param_surface.hpp"
#include "mesh_checks.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rs {
namespace {

constexpr double kPi = std::numbers::pi;

using test::expect_ccw_about_normals;
using test::expect_closed;
using test::signed_volume;

// ∂r/∂u and ∂r/∂v of eval() by central differences (step e).
struct Tangents {
  glm::vec3 du, dv;
};
Tangents fd_tangents(const ParamSurface& s, float u, float v, float e = 1e-3f) {
  return {(s.eval(u + e, v).position - s.eval(u - e, v).position) / (2 * e),
          (s.eval(u, v + e).position - s.eval(u, v - e).position) / (2 * e)};
}

// The angle (radians) between the two vectors' directions.
double angle_between(glm::dvec3 a, glm::dvec3 b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// ---------------------------------------------------------------- Ellipsoid

TEST(Ellipsoid, PositionsOnTheQuadricAndTheFormula) {
  const glm::vec3 c(0.5f, -1.0f, 2.0f), r(2.0f, 0.75f, 1.25f);
  const Ellipsoid e(c, r, 20, 10);
  for (float u : {0.0f, 0.1f, 0.33f, 0.5f, 0.77f, 1.0f}) {
    for (float v : {0.0f, 0.05f, 0.4f, 0.5f, 0.9f, 1.0f}) {
      const glm::dvec3 p = e.eval(u, v).position;
      const glm::dvec3 want(c.x + r.x * std::cos(2 * kPi * u) * std::sin(kPi * v),
                            c.y + r.y * std::sin(2 * kPi * u) * std::sin(kPi * v), c.z + r.z * std::cos(kPi * v));
      EXPECT_NEAR(glm::distance(p, want), 0.0, 1e-5) << u << "," << v;
      const glm::dvec3 q = (p - glm::dvec3(c)) / glm::dvec3(r);
      EXPECT_NEAR(glm::dot(q, q), 1.0, 1e-5);
    }
  }
}

TEST(Ellipsoid, NormalIsTheOutwardGradient) {
  const glm::vec3 c(0.5f, -1.0f, 2.0f), r(2.0f, 0.75f, 1.25f);
  const Ellipsoid e(c, r, 20, 10);
  for (float u : {0.0f, 0.1f, 0.33f, 0.5f, 0.77f}) {
    for (float v : {0.0f, 0.05f, 0.4f, 0.5f, 0.9f, 1.0f}) {
      const SurfacePoint p = e.eval(u, v);
      // ∇((x/a)² + (y/b)² + (z/c)²) = 2 (x/a², y/b², z/c²), at the surface point.
      const glm::dvec3 d = glm::dvec3(p.position) - glm::dvec3(c);
      const glm::dvec3 grad = 2.0 * d / (glm::dvec3(r) * glm::dvec3(r));
      EXPECT_LT(angle_between(p.normal, grad), 1e-5) << u << "," << v;
      EXPECT_GT(glm::dot(glm::dvec3(p.normal), d), 0.0);  // outwards
      if (v > 0.01f && v < 0.99f) {  // away from the poles, where ∂r/∂u vanishes
        const Tangents t = fd_tangents(e, u, v);
        EXPECT_NEAR(glm::dot(glm::normalize(t.du), glm::normalize(p.normal)), 0.0f, 1e-3f);
        EXPECT_NEAR(glm::dot(glm::normalize(t.dv), glm::normalize(p.normal)), 0.0f, 1e-3f);
      }
    }
  }
}

TEST(Ellipsoid, ClosedCounterClockwiseFromOutside) {
  const glm::vec3 c(0.5f, -1.0f, 2.0f), r(2.0f, 0.75f, 1.25f);
  const Ellipsoid e(c, r, 64, 32);
  EXPECT_EQ(e.vertices().size(), 64u * 32u * 6u);
  expect_closed(e);
  expect_ccw_about_normals(e);
  for (const VertexData& v : e.vertices()) {
    EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-6f);
    EXPECT_GT(glm::dot(v.normal, v.position - c), 0.0f);
  }
  // CCW seen from outside gives a positive enclosed volume; an inscribed
  // polyhedron is a little smaller than 4/3 π a b c.
  const double exact = 4.0 / 3.0 * kPi * r.x * r.y * r.z;
  const double vol = signed_volume(e);
  EXPECT_LT(vol, exact);
  EXPECT_GT(vol, 0.99 * exact);
}


// ------------------------------------------------------------- BezierSweep

// A spine that leaves the plane (so the frame turns about every axis) and
// radii that vary (so α′, β′ enter the normal).
BezierSweep curly_sweep(int N = 64, int M = 16) {
  return BezierSweep({glm::vec3(-1.2f, 0.0f, 0.1f), glm::vec3(-0.4f, 0.9f, 1.1f), glm::vec3(0.6f, -0.5f, -1.0f),
                      glm::vec3(1.4f, 0.4f, 0.3f)},
                     {0.10f, 0.22f, 0.14f, 0.12f}, {0.16f, 0.12f, 0.25f, 0.18f}, glm::vec3(0, 1, 0), N, M);
}

// De Casteljau, independent of the class's Bernstein form: the point and,
// from the last level, the derivative 3 (b1 − b0).
std::pair<glm::dvec3, glm::dvec3> de_casteljau(const std::array<glm::vec3, 4>& p, double t) {
  glm::dvec3 b[4] = {p[0], p[1], p[2], p[3]};
  for (int n = 3; n >= 2; --n)
    for (int i = 0; i < n; ++i) b[i] = glm::mix(b[i], b[i + 1], t);
  return {glm::mix(b[0], b[1], t), 3.0 * (b[1] - b[0])};
}

const float kUs[] = {0.02f, 0.1f, 0.25f, 0.4f, 0.5f, 0.61f, 0.8f, 0.93f, 0.98f};
const float kVs[] = {0.0f, 0.1f, 0.25f, 0.4f, 0.5f, 0.66f, 0.75f, 0.9f};

TEST(BezierSweep, StraightEvenSpineWithConstantRadiiIsAnEllipsoid) {
  // B(u) = (2u − 1, 0, 0): length 2, so the surface is the ellipsoid of
  // semi-axes (1, α, β) (the end factor s² = 1 − (2u − 1)²).
  const float al = 0.3f, be = 0.2f;
  const BezierSweep s({glm::vec3(-1, 0, 0), glm::vec3(-1.0f / 3, 0, 0), glm::vec3(1.0f / 3, 0, 0), glm::vec3(1, 0, 0)},
                      {al, al, al, al}, {be, be, be, be}, glm::vec3(0, 1, 0), 48, 16);
  for (float u : {0.0f, 0.01f, 0.1f, 0.3f, 0.5f, 0.77f, 0.99f, 1.0f}) {
    for (float v : kVs) {
      const SurfacePoint p = s.eval(u, v);
      const glm::dvec3 q = p.position;
      EXPECT_NEAR(q.x * q.x + (q.y / al) * (q.y / al) + (q.z / be) * (q.z / be), 1.0, 2e-5) << u << "," << v;
      EXPECT_NEAR(q.x, 2.0 * u - 1.0, 1e-6);
      const glm::dvec3 grad(q.x, q.y / (al * al), q.z / (be * be));
      EXPECT_LT(angle_between(p.normal, grad), 2e-4) << u << "," << v;
    }
  }
  // Inscribed: each ring of 16 is a polygon of area (16 / 2π) sin(2π / 16)
  // of the ellipse's, and the rings are 48 along the axis.
  const double vol = signed_volume(s), exact = 4.0 / 3.0 * kPi * al * be;
  const double ring = 16.0 / (2 * kPi) * std::sin(2 * kPi / 16);
  EXPECT_LT(vol, ring * exact);
  EXPECT_GT(vol, 0.99 * ring * exact);
}

TEST(BezierSweep, PositionsOnTheEllipseAroundTheSpine) {
  const BezierSweep s = curly_sweep();
  for (float u : kUs) {
    const auto [b, d1] = de_casteljau(s.control, u);
    const BezierSweep::Frame f = s.frame(u);
    EXPECT_NEAR(glm::distance(f.point, b), 0.0, 1e-12);
    EXPECT_LT(angle_between(f.tangent, d1), 1e-12);
    // Orthonormal and right-handed.
    EXPECT_NEAR(glm::length(f.normal), 1.0, 1e-12);
    EXPECT_NEAR(glm::dot(f.normal, f.tangent), 0.0, 1e-12);
    EXPECT_NEAR(glm::distance(glm::cross(f.tangent, f.normal), f.binormal), 0.0, 1e-12);
    const double su = 2.0 * std::sqrt(double(u) * (1.0 - u));
    const double a = su * s.alpha(u), bb = su * s.beta(u);
    for (float v : kVs) {
      const glm::dvec3 d = glm::dvec3(s.eval(u, v).position) - b;
      EXPECT_NEAR(glm::dot(d, f.tangent), 0.0, 1e-6);  // the profile is normal to the spine
      const double x = glm::dot(d, f.normal) / a, y = glm::dot(d, f.binormal) / bb;
      EXPECT_NEAR(x * x + y * y, 1.0, 1e-4) << u << "," << v;
      EXPECT_NEAR(std::remainder(std::atan2(y, x) - 2 * kPi * v, 2 * kPi), 0.0, 1e-4);
    }
  }
  // The radii: Bernstein coefficients, equal to the ends' ones at u = 0 and 1.
  EXPECT_DOUBLE_EQ(s.alpha(0.0), 0.10f);
  EXPECT_DOUBLE_EQ(s.beta(1.0), 0.18f);
  EXPECT_NEAR(s.alpha(0.5), (0.10 + 3 * 0.22 + 3 * 0.14 + 0.12) / 8, 1e-7);
}

TEST(BezierSweep, FrameIsRotationMinimizingAndDoesNotFlip) {
  // Planar S-shaped spine in y = 0 with up = +y: the frame's N must stay +y
  // through the inflection (where the Frenet normal flips sides).
  const BezierSweep flat;
  for (int k = 0; k <= 50; ++k) {
    const BezierSweep::Frame f = flat.frame(k / 50.0);
    EXPECT_NEAR(glm::distance(f.normal, glm::dvec3(0, 1, 0)), 0.0, 1e-9) << k;
  }
  // Non-planar spine: no twist about T (dN/du · Bn = 0), no jumps.
  const BezierSweep s = curly_sweep();
  glm::dvec3 prev = s.frame(0.0).normal;
  double turning = 0.0;
  for (int k = 1; k < 100; ++k) {
    const double u = k / 100.0, h = 1e-4;
    const glm::dvec3 dn = (s.frame(u + h).normal - s.frame(u - h).normal) / (2 * h);
    const BezierSweep::Frame f = s.frame(u);
    EXPECT_NEAR(glm::dot(dn, f.binormal), 0.0, 1e-4) << "u = " << u;
    turning = std::max(turning, glm::length(dn));
    EXPECT_GT(glm::dot(f.normal, prev), 0.95);
    prev = f.normal;
  }
  EXPECT_GT(turning, 0.5);  // the frame does turn (so the test has teeth)
}

TEST(BezierSweep, NormalIsPerpendicularToFiniteDifferenceTangents) {
  for (const BezierSweep& s : {curly_sweep(), BezierSweep()}) {
    for (float u : kUs) {
      for (float v : kVs) {
        const float vv = v == 0.0f ? 0.02f : v;  // central differences inside (0, 1)
        const SurfacePoint p = s.eval(u, vv);
        const Tangents t = fd_tangents(s, u, vv, 2e-4f);
        const glm::vec3 n = glm::normalize(p.normal);
        EXPECT_NEAR(glm::dot(glm::normalize(t.du), n), 0.0f, 2e-3f) << u << "," << vv;
        EXPECT_NEAR(glm::dot(glm::normalize(t.dv), n), 0.0f, 2e-3f) << u << "," << vv;
        // Outwards: away from the spine point at that u.
        EXPECT_GT(glm::dot(glm::dvec3(p.normal), glm::dvec3(p.position) - s.spine(u)), 0.0);
      }
    }
  }
}

TEST(BezierSweep, ClosedEndsOutwardNormalsCounterClockwise) {
  for (const BezierSweep& s : {curly_sweep(64, 16), BezierSweep(), curly_sweep(7, 5)}) {
    expect_closed(s);
    expect_ccw_about_normals(s);
    EXPECT_GT(signed_volume(s), 0.0);
    for (const VertexData& v : s.vertices()) {
      EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-5f);
      const double u = v.texcoord.x;
      const glm::dvec3 from_spine = glm::dvec3(v.position) - s.spine(u);
      if (u == 0.0 || u == 1.0) {
        // The ends are single points (exactly), their normals along ∓T.
        EXPECT_EQ(glm::dvec3(v.position), glm::dvec3(glm::vec3(s.spine(u))));
        EXPECT_LT(angle_between(v.normal, (u == 0.0 ? -1.0 : 1.0) * s.tangent(u)), 1e-5);
      } else {
        EXPECT_GT(glm::dot(glm::dvec3(v.normal), from_spine), 0.0) << "u = " << u;
      }
    }
  }
}

TEST(BezierSweep, ControlPointsAnimate) {
  BezierSweep s = curly_sweep(32, 12);
  const auto before = s.vertices();
  s.control[1] += glm::vec3(0.0f, 0.3f, -0.2f);
  s.control[3] = glm::vec3(1.0f, 1.0f, 1.0f);
  s.Create(32, 12);
  ASSERT_EQ(s.vertices().size(), before.size());
  EXPECT_NE(s.vertices()[100].position, before[100].position);
  EXPECT_NEAR(glm::distance(glm::dvec3(s.eval(1.0f, 0.3f).position), glm::dvec3(1, 1, 1)), 0.0, 1e-6);
  expect_closed(s);
  expect_ccw_about_normals(s);
}


// ------------------------------------------------------------- HeightField

// h(x, z) = Σ A sin(kx x + kz z + φ), summed here from the waves alone.
double sum_of_waves(const std::vector<HeightField::Wave>& waves, double x, double z) {
  double h = 0.0;
  for (const auto& w : waves) h += w.amplitude * std::sin(w.kx * x + w.kz * z + w.phase);
  return h;
}

TEST(HeightField, PositionsAreTheSumOfWaves) {
  const HeightField f(glm::vec2(-3.0f, -2.0f), glm::vec2(6.0f, 5.0f), HeightField::dune_waves(0.3, 2.5, 5, 7), 40, 30);
  ASSERT_EQ(f.waves.size(), 5u);
  double bound = 0.0;
  for (const auto& w : f.waves) bound += std::abs(w.amplitude);
  EXPECT_NEAR(bound, 0.3 * (1 + 0.5 + 0.25 + 0.125 + 0.0625), 1e-12);
  double lo = 1e9, hi = -1e9;
  for (float u : {0.0f, 0.13f, 0.5f, 0.71f, 1.0f}) {
    for (float v : {0.0f, 0.2f, 0.45f, 0.9f, 1.0f}) {
      const glm::dvec3 p = f.eval(u, v).position;
      EXPECT_NEAR(p.x, -3.0 + 6.0 * u, 1e-6);
      EXPECT_NEAR(p.z, -2.0 + 5.0 * v, 1e-6);
      EXPECT_NEAR(p.y, sum_of_waves(f.waves, p.x, p.z), 1e-6);
    }
  }
  for (const VertexData& v : f.vertices()) {
    EXPECT_LE(std::abs(v.position.y), bound + 1e-6);
    lo = std::min(lo, double(v.position.y));
    hi = std::max(hi, double(v.position.y));
  }
  EXPECT_GT(hi - lo, 0.3);  // dunes, not a plane
}

TEST(HeightField, NormalFromTheAnalyticDerivatives) {
  const HeightField f(glm::vec2(-3.0f, -2.0f), glm::vec2(6.0f, 5.0f), HeightField::dune_waves(0.3, 2.5, 5, 7), 40, 30);
  for (float u : {0.05f, 0.13f, 0.5f, 0.71f, 0.95f}) {
    for (float v : {0.05f, 0.2f, 0.45f, 0.9f}) {
      const SurfacePoint p = f.eval(u, v);
      const double x = p.position.x, z = p.position.z, e = 1e-5;
      // The derivatives of the wave sum by central differences (in double).
      const double hx = (sum_of_waves(f.waves, x + e, z) - sum_of_waves(f.waves, x - e, z)) / (2 * e);
      const double hz = (sum_of_waves(f.waves, x, z + e) - sum_of_waves(f.waves, x, z - e)) / (2 * e);
      const glm::dvec3 want = glm::normalize(glm::dvec3(-hx, 1.0, -hz));
      EXPECT_NEAR(glm::distance(glm::normalize(glm::dvec3(p.normal)), want), 0.0, 1e-6) << u << "," << v;
      EXPECT_NEAR(f.gradient(x, z).x, hx, 1e-6);
      EXPECT_NEAR(f.gradient(x, z).y, hz, 1e-6);
      // And perpendicular to the tangents of eval() itself.
      const Tangents t = fd_tangents(f, u, v, 1e-3f);
      EXPECT_NEAR(glm::dot(glm::normalize(t.du), glm::normalize(p.normal)), 0.0f, 2e-3f);
      EXPECT_NEAR(glm::dot(glm::normalize(t.dv), glm::normalize(p.normal)), 0.0f, 2e-3f);
    }
  }
}

TEST(HeightField, UpwardNormalsCounterClockwiseFromAbove) {
  const HeightField f;
  EXPECT_EQ(f.vertices().size(), 64u * 64u * 6u);
  expect_ccw_about_normals(f);
  const auto& vtx = f.vertices();
  for (std::size_t k = 0; k < vtx.size(); k += 3) {
    EXPECT_GT(vtx[k].normal.y, 0.0f);
    EXPECT_NEAR(glm::length(vtx[k].normal), 1.0f, 1e-6f);
    // Seen from above (+y), the triangle's projection onto the ground is CCW.
    const glm::vec3 n = glm::cross(vtx[k + 1].position - vtx[k].position, vtx[k + 2].position - vtx[k].position);
    EXPECT_GT(n.y, 0.0f) << "triangle " << k / 3;
  }
}

TEST(HeightField, WavesFromTheSeed) {
  const auto a = HeightField::dune_waves(0.25, 3.0, 4, 11), b = HeightField::dune_waves(0.25, 3.0, 4, 11);
  const auto c = HeightField::dune_waves(0.25, 3.0, 4, 12);
  ASSERT_EQ(a.size(), 4u);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].kx, b[k].kx);
    EXPECT_EQ(a[k].phase, b[k].phase);
    EXPECT_NE(a[k].phase, c[k].phase);
    // Wavelength λ 0.6^k, within ±45° of the wind (+x).
    EXPECT_NEAR(2 * kPi / std::hypot(a[k].kx, a[k].kz), 3.0 * std::pow(0.6, double(k)), 1e-9);
    EXPECT_GT(a[k].kx, std::abs(a[k].kz) - 1e-12);
  }
}

}  // namespace
}  // namespace rs
