// Camera and model transforms against the lecture's row-vector formulas,
// written out independently of GLM here.
#include "host/camera.hpp"
#include "host/transform.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <array>
#include <cmath>

namespace rs {
namespace {

// A lecture matrix: m[row][col], applied to row vectors from the left.
using RowMat = std::array<std::array<double, 4>, 4>;

std::array<double, 4> row_times(const std::array<double, 4>& r, const RowMat& m) {
  std::array<double, 4> out{};
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k < 4; ++k) out[c] += r[k] * m[k][c];
  return out;
}

RowMat row_mul(const RowMat& a, const RowMat& b) {
  RowMat out{};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      for (int k = 0; k < 4; ++k) out[r][c] += a[r][k] * b[k][c];
  return out;
}

RowMat row_translate(glm::dvec3 t) {
  return {{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {t.x, t.y, t.z, 1}}};
}

// The lecture's view matrix: translate(−eye) · [u v w as columns].
RowMat lecture_V(const Camera& c) {
  const glm::dvec3 eye(c.wEye), lookat(c.wLookat), vup(c.wVup);
  const glm::dvec3 w = glm::normalize(eye - lookat);
  const glm::dvec3 u = glm::normalize(glm::cross(vup, w));
  const glm::dvec3 v = glm::cross(w, u);
  const RowMat rot = {{{u.x, v.x, w.x, 0}, {u.y, v.y, w.y, 0}, {u.z, v.z, w.z, 0}, {0, 0, 0, 1}}};
  return row_mul(row_translate(-eye), rot);
}

RowMat lecture_P(const Camera& c) {
  const double sy = 1.0 / std::tan(c.fov / 2.0);
  const double fp = c.fp, bp = c.bp;
  return {{{sy / c.asp, 0, 0, 0},
           {0, sy, 0, 0},
           {0, 0, -(fp + bp) / (bp - fp), -1},
           {0, 0, -2 * fp * bp / (bp - fp), 0}}};
}

Camera test_camera() {
  Camera c;
  c.wEye = {2.0f, 3.0f, 5.0f};
  c.wLookat = {0.5f, -0.5f, 0.25f};
  c.wVup = {0.1f, 1.0f, 0.0f};
  c.fov = 0.9f;
  c.asp = 1.6f;
  c.fp = 1.5f;
  c.bp = 30.0f;
  return c;
}

const glm::vec3 kPoints[] = {{0, 0, 0}, {1, 2, 3}, {-4, 0.5f, 2}, {0.3f, -2, -7}, {10, 10, -10}};

TEST(Camera, ViewMatchesLectureFormula) {
  const Camera cam = test_camera();
  const glm::mat4 V = cam.V();
  const RowMat LV = lecture_V(cam);
  for (const glm::vec3& p : kPoints) {
    const glm::vec4 got = V * glm::vec4(p, 1.0f);
    const auto want = row_times({p.x, p.y, p.z, 1.0}, LV);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(got[k], want[k], 1e-5) << "component " << k;
  }
}

TEST(Camera, ViewPutsEyeAtOriginLookingDownMinusZ) {
  const Camera cam = test_camera();
  const glm::mat4 V = cam.V();
  const glm::vec4 eye = V * glm::vec4(cam.wEye, 1.0f);
  EXPECT_NEAR(glm::length(glm::vec3(eye)), 0.0f, 1e-5f);
  const glm::vec4 at = V * glm::vec4(cam.wLookat, 1.0f);
  const float d = glm::length(cam.wEye - cam.wLookat);
  EXPECT_NEAR(at.x, 0.0f, 1e-5f);
  EXPECT_NEAR(at.y, 0.0f, 1e-5f);
  EXPECT_NEAR(at.z, -d, 1e-5f);
  // vup maps into the camera's y-z plane with a positive y component.
  const glm::vec4 up = V * glm::vec4(cam.wVup, 0.0f);
  EXPECT_NEAR(up.x, 0.0f, 1e-6f);
  EXPECT_GT(up.y, 0.0f);
  // A rigid motion: the rotation part is orthonormal with determinant +1.
  EXPECT_NEAR(glm::determinant(glm::mat3(V)), 1.0f, 1e-5f);
}

TEST(Camera, PerspectiveMatchesLectureFormula) {
  const Camera cam = test_camera();
  const glm::mat4 P = cam.P();
  const RowMat LP = lecture_P(cam);
  const glm::vec4 cam_points[] = {{0, 0, -1.5f, 1}, {1, 2, -3, 1}, {-4, 0.5f, -20, 1}, {0.3f, -2, -30, 1}};
  for (const glm::vec4& p : cam_points) {
    const glm::vec4 got = P * p;
    const auto want = row_times({p.x, p.y, p.z, p.w}, LP);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(got[k], want[k], 1e-4 * (1 + std::abs(want[k]))) << "component " << k;
  }
}

TEST(Camera, PerspectiveDepthIsMinusAlphaMinusBetaOverZ) {
  const Camera cam = test_camera();
  const glm::mat4 P = cam.P();
  const double fp = cam.fp, bp = cam.bp;
  const double alpha = -(fp + bp) / (bp - fp), beta = -2 * fp * bp / (bp - fp);
  const double sy = 1.0 / std::tan(cam.fov / 2.0);
  for (double z : {-1.5, -2.0, -5.0, -12.5, -29.0, -30.0}) {
    const glm::vec4 c = P * glm::vec4(0.7f, -0.4f, static_cast<float>(z), 1.0f);
    EXPECT_NEAR(c.w, -z, 1e-5) << "h = -z_camera";
    EXPECT_NEAR(c.z / c.w, -alpha - beta / z, 1e-5) << "z* at z = " << z;
    EXPECT_NEAR(c.x, 0.7 * sy / cam.asp, 1e-5);
    EXPECT_NEAR(c.y, -0.4 * sy, 1e-5);
  }
  EXPECT_NEAR((P * glm::vec4(0, 0, -cam.fp, 1)).z / cam.fp, -1.0f, 1e-5f) << "front plane -> -1";
  EXPECT_NEAR((P * glm::vec4(0, 0, -cam.bp, 1)).z / cam.bp, 1.0f, 1e-5f) << "back plane -> +1";
}

TEST(Camera, FieldOfViewEdgesMapToNdcBoundary) {
  Camera cam = test_camera();
  const glm::mat4 P = cam.P();
  const float z = -10.0f;
  const float top = -z * std::tan(cam.fov / 2.0f);
  const glm::vec4 c = P * glm::vec4(top * cam.asp, top, z, 1.0f);
  EXPECT_NEAR(c.x / c.w, 1.0f, 1e-5f);
  EXPECT_NEAR(c.y / c.w, 1.0f, 1e-5f);
}

TEST(Transform, RodriguesMatchesGlmRotate) {
  const glm::vec3 axes[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 2, -0.5f}};
  for (const glm::vec3& axis : axes) {
    for (float angle : {0.0f, 0.3f, 1.5707964f, -2.0f, 3.0f}) {
      const glm::mat4 got = rotate_matrix(angle, axis);
      const glm::mat4 want = glm::rotate(glm::mat4(1.0f), angle, axis);
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(got[c][r], want[c][r], 1e-6f);
    }
  }
  // Counter-clockwise about +z: x goes to y.
  const glm::vec4 x = rotate_matrix(1.5707964f, {0, 0, 1}) * glm::vec4(1, 0, 0, 0);
  EXPECT_NEAR(x.y, 1.0f, 1e-6f);
}

TEST(Transform, ModelIsScaleThenRotateThenTranslate) {
  ModelTransform t;
  t.scale = {2.0f, 0.5f, 3.0f};
  t.rotAxis = {0.3f, 1.0f, 0.2f};
  t.rotAngle = 0.8f;
  t.pos = {1.0f, -2.0f, 4.0f};
  const glm::mat4 R = rotate_matrix(t.rotAngle, t.rotAxis);
  for (const glm::vec3& p : kPoints) {
    const glm::vec3 want = glm::vec3(R * glm::vec4(p * t.scale, 1.0f)) + t.pos;
    const glm::vec4 got = t.M() * glm::vec4(p, 1.0f);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], 1e-4f);
    EXPECT_EQ(got.w, 1.0f);
  }
  const glm::mat4 I = t.M() * t.Minv();
  const glm::mat4 J = t.Minv() * t.M();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) {
      EXPECT_NEAR(I[c][r], c == r ? 1.0f : 0.0f, 1e-5f);
      EXPECT_NEAR(J[c][r], c == r ? 1.0f : 0.0f, 1e-5f);
    }
}

}  // namespace
}  // namespace rs
