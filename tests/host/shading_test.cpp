// The Gouraud vertex shader against hand-evaluated Blinn-Phong.
#include "host/object.hpp"
#include "host/shading.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace rs {
namespace {

RenderState base_state() {
  RenderState s;
  s.material.kd = {0.5f, 0.4f, 0.3f};
  s.material.ks = {0.2f, 0.2f, 0.2f};
  s.material.ka = {0.1f, 0.2f, 0.3f};
  s.material.shine = 10.0f;
  s.light.La = {0.5f, 0.5f, 0.5f};
  s.light.Le = {1.0f, 1.0f, 1.0f};
  return s;
}

VertexData vertex(glm::vec3 p, glm::vec3 n) {
  VertexData v;
  v.position = p;
  v.normal = n;
  return v;
}

TEST(Gouraud, HeadOnLightAndEye) {
  RenderState s = base_state();
  s.light.wLightPos = {0, 0, 5, 1};
  s.wEye = {0, 0, 3};
  GouraudShader sh;
  sh.Bind(s);
  const ClipVertex out = sh.Vertex(vertex({0, 0, 0}, {0, 0, 1}));
  // L = V = N = H: ka·La + kd + ks.
  EXPECT_NEAR(out.rgba.r, 0.05f + 0.5f + 0.2f, 1e-6f);
  EXPECT_NEAR(out.rgba.g, 0.10f + 0.4f + 0.2f, 1e-6f);
  EXPECT_NEAR(out.rgba.b, 0.15f + 0.3f + 0.2f, 1e-6f);
  EXPECT_EQ(out.rgba.a, 1.0f);
}

TEST(Gouraud, ObliqueDirectionalLight) {
  RenderState s = base_state();
  // Directional light (w = 0) at 60 degrees from the normal, eye on the normal.
  const float th = 1.0471976f;
  s.light.wLightPos = {std::sin(th), 0, std::cos(th), 0};
  s.wEye = {0, 0, 10};
  GouraudShader sh;
  sh.Bind(s);
  const ClipVertex out = sh.Vertex(vertex({0, 0, 0}, {0, 0, 1}));
  const double cost = std::cos(th);        // N·L = 0.5
  const double cosd = std::cos(th / 2.0);  // H halves the angle between L and V
  const double spec = 0.2 * std::pow(cosd, 10.0);
  EXPECT_NEAR(out.rgba.r, 0.05 + 0.5 * cost + spec, 1e-5);
  EXPECT_NEAR(out.rgba.g, 0.10 + 0.4 * cost + spec, 1e-5);
  EXPECT_NEAR(out.rgba.b, 0.15 + 0.3 * cost + spec, 1e-5);
}

TEST(Gouraud, LightBehindSurfaceLeavesAmbientOnly) {
  RenderState s = base_state();
  s.light.wLightPos = {0, 0, -5, 1};
  s.wEye = {0, 0, 3};
  GouraudShader sh;
  sh.Bind(s);
  const ClipVertex out = sh.Vertex(vertex({0, 0, 0}, {0, 0, 1}));
  // max(N·L, 0) = 0, and L = −V leaves no half vector: no NaN, no highlight.
  EXPECT_NEAR(out.rgba.r, 0.05f, 1e-6f);
  EXPECT_NEAR(out.rgba.g, 0.10f, 1e-6f);
  EXPECT_NEAR(out.rgba.b, 0.15f, 1e-6f);
}

TEST(Gouraud, ClampsToOne) {
  RenderState s = base_state();
  s.light.Le = {5, 5, 5};
  s.light.wLightPos = {0, 0, 5, 1};
  s.wEye = {0, 0, 3};
  GouraudShader sh;
  sh.Bind(s);
  const ClipVertex out = sh.Vertex(vertex({0, 0, 0}, {0, 0, 1}));
  EXPECT_EQ(out.rgba, glm::vec4(1, 1, 1, 1));
}

TEST(Gouraud, NormalsUseInverseTranspose) {
  // A plane x + y = 0 with normal (1,1,0)/√2, squashed along x by 1/4: the
  // transformed plane is 4x' + y = 0, whose normal is along (4, 1, 0).
  ModelTransform t;
  t.scale = {0.25f, 1.0f, 1.0f};
  RenderState s = base_state();
  s.M = t.M();
  s.Minv = t.Minv();
  s.material.ks = glm::vec3(0.0f);
  s.material.ka = glm::vec3(0.0f);
  s.material.kd = glm::vec3(1.0f);
  const glm::vec3 n_world = glm::normalize(glm::vec3(4, 1, 0));
  s.light.wLightPos = glm::vec4(n_world, 0.0f);  // light along the true normal: N·L = 1
  s.wEye = {0, 0, 5};
  GouraudShader sh;
  sh.Bind(s);
  const ClipVertex out = sh.Vertex(vertex({0, 0, 0}, glm::normalize(glm::vec3(1, 1, 0))));
  EXPECT_NEAR(out.rgba.r, 1.0f, 1e-5f);
}

TEST(Gouraud, PositionIsPvmTimesVertex) {
  RenderState s = base_state();
  Camera cam;
  cam.wEye = {1, 2, 6};
  ModelTransform t;
  t.pos = {0.5f, 0, 0};
  t.rotAngle = 0.4f;
  s.M = t.M();
  s.Minv = t.Minv();
  s.V = cam.V();
  s.P = cam.P();
  GouraudShader sh;
  sh.Bind(s);
  const glm::vec3 p(0.3f, -0.2f, 0.1f);
  const glm::vec4 want = cam.P() * (cam.V() * (t.M() * glm::vec4(p, 1)));
  const glm::vec4 got = sh.Vertex(vertex(p, {0, 0, 1})).pos;
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(got[k], want[k], 1e-5f);
}

}  // namespace
}  // namespace rs
