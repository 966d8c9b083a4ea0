// The surfaces of the "writhing snakes" scene (SEED section 10): the
// ellipsoid (heads, eyes), the Bezier sweep (bodies) and the height field
// (sand). Positions and normals against their formulas evaluated here
// independently, normals against finite-difference tangents of eval(),
// winding, closedness and outward normals on the tessellation.
#include "host/param_surface.hpp"
#include "mesh_checks.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace rs
