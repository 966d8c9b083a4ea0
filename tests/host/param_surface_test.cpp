// Tessellation: vertex layout as the lecture's Create(N, M), sphere and flag
// geometry, winding and closedness.
#include "host/param_surface.hpp"
#include "mesh_checks.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>
#include <numbers>
#include <stdexcept>
#include <tuple>

namespace rs {
namespace {

constexpr double kPi = std::numbers::pi;

bool same_bits(const glm::vec3& a, const glm::vec3& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The lecture's triangles of cell (i, j), in grid coordinates.
using GridPoint = std::pair<int, int>;
std::array<GridPoint, 3> lecture_triangle(int i, int j, int second) {
  if (second == 0) return {{{i, j}, {i + 1, j}, {i, j + 1}}};
  return {{{i + 1, j}, {i + 1, j + 1}, {i, j + 1}}};
}

// Checks that `surf` holds the lecture's N·M·6 vertices, cell by cell, each
// triangle starting with the lecture's first vertex and holding its other
// two (possibly swapped for winding), with u = i/N, v = j/M.
void expect_lecture_layout(const ParamSurface& surf, int N, int M, bool expect_unswapped) {
  const auto& vtx = surf.vertices();
  ASSERT_EQ(vtx.size(), static_cast<std::size_t>(N * M * 6));
  std::size_t k = 0;
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < M; ++j) {
      for (int t = 0; t < 2; ++t, k += 3) {
        const auto want = lecture_triangle(i, j, t);
        auto uv = [&](GridPoint g) { return glm::vec2(float(g.first) / float(N), float(g.second) / float(M)); };
        ASSERT_EQ(vtx[k].texcoord, uv(want[0])) << "cell " << i << "," << j;
        const bool unswapped = vtx[k + 1].texcoord == uv(want[1]) && vtx[k + 2].texcoord == uv(want[2]);
        const bool swapped = vtx[k + 1].texcoord == uv(want[2]) && vtx[k + 2].texcoord == uv(want[1]);
        ASSERT_TRUE(unswapped || swapped) << "cell " << i << "," << j;
        if (expect_unswapped) {
          ASSERT_TRUE(unswapped) << "cell " << i << "," << j;
        }
        for (int c = 0; c < 3; ++c) {
          const glm::vec2 tc = vtx[k + c].texcoord;
          const SurfacePoint p = surf.eval(tc.x, tc.y);
          ASSERT_TRUE(same_bits(vtx[k + c].position, p.position));
        }
      }
    }
  }
}

using test::expect_ccw_about_normals;
using test::expect_closed;

TEST(ParamSurface, ExactTrigHelpers) {
  EXPECT_EQ(sin_pi(0.0), 0.0);
  EXPECT_EQ(sin_pi(1.0), 0.0);
  EXPECT_EQ(sin_pi(2.0), 0.0);
  EXPECT_EQ(sin_pi(0.5), 1.0);
  EXPECT_EQ(cos_pi(2.0), 1.0);
  EXPECT_EQ(cos_pi(1.0), -1.0);
  EXPECT_EQ(sin_pi(0.3125), sin_pi(2.3125));  // both exact in binary
  EXPECT_NEAR(sin_pi(0.3), std::sin(kPi * 0.3), 1e-15);
  EXPECT_NEAR(cos_pi(0.3), std::cos(kPi * 0.3), 1e-15);
}

TEST(ParamSurface, CreateRejectsEmptyGrid) {
  EXPECT_THROW(Sphere(glm::vec3(0), 1.0f, 0, 8), std::invalid_argument);
  EXPECT_THROW(Sphere(glm::vec3(0), 1.0f, 16, -1), std::invalid_argument);
}

TEST(Sphere, LectureTessellation16x8) {
  const Sphere s;
  EXPECT_EQ(s.vertices().size(), 16u * 8u * 6u);
  EXPECT_EQ(s.triangle_count(), 16u * 8u * 2u);
  expect_lecture_layout(s, 16, 8, false);
}

TEST(Sphere, UnitRadiusAndRadialNormals) {
  const Sphere s;
  for (const VertexData& v : s.vertices()) {
    EXPECT_NEAR(glm::length(v.position), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::distance(v.position, v.normal), 0.0f, 1e-6f);
    // The lecture's parameterization, evaluated independently.
    const double u = v.texcoord.x, w = v.texcoord.y;
    EXPECT_NEAR(v.normal.x, std::cos(2 * kPi * u) * std::sin(kPi * w), 1e-6);
    EXPECT_NEAR(v.normal.y, std::sin(2 * kPi * u) * std::sin(kPi * w), 1e-6);
    EXPECT_NEAR(v.normal.z, std::cos(kPi * w), 1e-6);
  }
}

TEST(Sphere, CentreAndRadius) {
  const Sphere s(glm::vec3(1, -2, 3), 2.5f, 12, 6);
  EXPECT_EQ(s.vertices().size(), 12u * 6u * 6u);
  for (const VertexData& v : s.vertices()) {
    EXPECT_NEAR(glm::distance(v.position, glm::vec3(1, -2, 3)), 2.5f, 1e-5f);
  }
}

TEST(Sphere, SeamAndPolesAreExact) {
  const Sphere s;
  for (float v : {0.0f, 0.125f, 0.5f, 0.875f, 1.0f}) {
    EXPECT_TRUE(same_bits(s.eval(0.0f, v).position, s.eval(1.0f, v).position)) << "v = " << v;
  }
  for (float u : {0.0f, 0.3f, 0.5f, 0.9375f}) {
    EXPECT_EQ(s.eval(u, 0.0f).position, glm::vec3(0, 0, 1));
    EXPECT_EQ(s.eval(u, 1.0f).position, glm::vec3(0, 0, -1));
  }
}

TEST(Sphere, CounterClockwiseFromOutsideAndClosed) {
  expect_ccw_about_normals(Sphere());
  expect_closed(Sphere());
  expect_closed(Sphere(glm::vec3(0), 1.0f, 40, 20));
}

TEST(Flag, LectureTessellationAndNormals) {
  const Flag f(2.0f, 1.2f, 0.15f, 3.0f, 0.4f);
  expect_lecture_layout(f, 60, 40, true);  // the lecture's order is already CCW
  expect_ccw_about_normals(f);
  // n is parallel to ∂r/∂u × ∂r/∂v (central differences) and unit length.
  for (float u : {0.1f, 0.37f, 0.8f}) {
    for (float v : {0.2f, 0.6f}) {
      const float e = 1e-3f;
      const glm::vec3 du = (f.eval(u + e, v).position - f.eval(u - e, v).position) / (2 * e);
      const glm::vec3 dv = (f.eval(u, v + e).position - f.eval(u, v - e).position) / (2 * e);
      const glm::vec3 want = glm::normalize(glm::cross(du, dv));
      const glm::vec3 got = glm::normalize(f.eval(u, v).normal);
      EXPECT_NEAR(glm::distance(got, want), 0.0f, 1e-3f);
    }
  }
  for (const VertexData& v : f.vertices()) EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-6f);
  const SurfacePoint p = f.eval(0.5f, 0.25f);
  EXPECT_FLOAT_EQ(p.position.x, 1.0f);
  EXPECT_FLOAT_EQ(p.position.y, 0.3f);
  EXPECT_NEAR(p.position.z, std::sin(3 * kPi * 0.5 + 0.4) * 0.15, 1e-6);
}

TEST(Torus, OutwardNormalsCounterClockwiseAndClosed) {
  const Torus t(1.0f, 0.3f, 24, 12);
  EXPECT_EQ(t.vertices().size(), 24u * 12u * 6u);
  for (const VertexData& v : t.vertices()) {
    // Distance from the tube's centre circle is r; the normal points away from it.
    const glm::vec2 radial = glm::normalize(glm::vec2(v.position));
    const glm::vec3 centre(radial * 1.0f, 0.0f);
    EXPECT_NEAR(glm::distance(v.position, centre), 0.3f, 1e-5f);
    EXPECT_NEAR(glm::distance(glm::normalize(v.position - centre), v.normal), 0.0f, 1e-5f);
  }
  expect_ccw_about_normals(t);
  expect_closed(t);
}

}  // namespace
}  // namespace rs
