// Per-vertex (Gouraud) Blinn-Phong lighting, as the lecture's vertex shader
// (SEED section 6), and the render state it reads (section 9).
#pragma once

#include "host/clip_stream.hpp"
#include "host/param_surface.hpp"

#include <glm/glm.hpp>

namespace rs {

struct Material {
  glm::vec3 kd{0.8f, 0.8f, 0.8f};  // diffuse
  glm::vec3 ks{0.5f, 0.5f, 0.5f};  // specular
  glm::vec3 ka{0.2f, 0.2f, 0.2f};  // ambient
  float shine = 30.0f;             // Blinn-Phong exponent
  float alpha = 1.0f;              // opacity: the colour's alpha (what a blending draw's SRC_ALPHA reads)
};

struct Light {
  glm::vec3 La{0.1f, 0.1f, 0.1f};  // ambient radiance
  glm::vec3 Le{1.0f, 1.0f, 1.0f};  // radiance of the light
  // Homogeneous position: w = 1 is a point light, w = 0 a direction
  // (pointing towards the light); the shader's formula handles both.
  glm::vec4 wLightPos{5.0f, 5.0f, 5.0f, 1.0f};
};

// What Scene::Render puts in the state and Object::Draw completes. Passed by
// value so objects do not disturb each other.
struct RenderState {
  glm::mat4 M{1.0f}, V{1.0f}, P{1.0f}, Minv{1.0f};
  Material material;
  Light light;
  glm::vec3 wEye{0.0f};
};

// The lecture's lighting formula at one surface point, with unit vectors N
// (normal), L (towards the light) and V (towards the eye):
//   H = normalize(L + V)   (zero when L = -V, instead of NaN)
//   color = ka·La + (kd·max(N·L, 0) + ks·max(N·H, 0)^shine)·Le,
// clamped to [0, 1] per channel (what a UNORM colour output does). The
// Gouraud shader evaluates it per vertex in float, the ideal renderer
// (reference/ideal.hpp) per sample in double.
template <class T>
struct BlinnPhongTerms {
  T diffuse = 0, specular = 0;  // max(N·L, 0) and max(N·H, 0)^shine
};
template <class T>
glm::vec<3, T> blinn_phong(const glm::vec<3, T>& N, const glm::vec<3, T>& L, const glm::vec<3, T>& V,
                           const Material& mat, const Light& light, BlinnPhongTerms<T>* terms = nullptr);

// The direction from a world-space point towards the light (point or
// directional, by wLightPos.w), normalized.
template <class T>
glm::vec<3, T> light_direction(const Light& light, const glm::vec<4, T>& wPos);

// The lecture's GouraudShader: Bind() takes the uniforms from the state,
// Vertex() runs the vertex shader on one vertex.
class GouraudShader {
 public:
  void Bind(const RenderState& state);

  // gl_Position = P·V·M·[pos, 1], and with wPos = M·[pos, 1]
  //   L = normalize(wLiPos.xyz·wPos.w − wPos.xyz·wLiPos.w)
  //   V = normalize(wEye·wPos.w − wPos.xyz)
  //   N = normalize((Minv·[n, 0]).xyz)   (inverse transpose, see .cpp)
  //   color = blinn_phong(N, L, V), alpha = the material's.
  // The vertex's other values: uv = texcoord, normal = N, generic = (the diffuse
  // factor max(N·L, 0), the specular factor max(N·H, 0)^shine, 0).
  ClipVertex Vertex(const VertexData& vtx) const;

 private:
  RenderState state_;
  glm::mat4 MVP_{1.0f};
};

// The lecture's PhongShader's vertex stage: the same N, L and V as the
// Gouraud shader's, handed on to be interpolated (perspective-correctly) and
// renormalized per fragment, where the hardware's shading unit evaluates the
// lighting formula (rs_shade, with the material and light as draw state).
class PhongShader {
 public:
  void Bind(const RenderState& state);

  // gl_Position = P·V·M·[pos, 1]; normal = N, light = L, view = V as above;
  // colour = (kd, alpha) of the material (the base colour a draw with kd from
  // the fragment's colour takes as kd); uv = texcoord; generic = 0.
  ClipVertex Vertex(const VertexData& vtx) const;

 private:
  RenderState state_;
  glm::mat4 MVP_{1.0f};
};

// N, L and V of a vertex as both shaders compute them (world space, unit).
struct VertexFrame {
  glm::vec3 N, L, V;
};
VertexFrame vertex_frame(const RenderState& state, const VertexData& vtx);

}  // namespace rs
