#include "host/shading.hpp"

#include <cmath>

namespace rs {

template <class T>
glm::vec<3, T> blinn_phong(const glm::vec<3, T>& N, const glm::vec<3, T>& L, const glm::vec<3, T>& V,
                           const Material& mat, const Light& light, BlinnPhongTerms<T>* terms) {
  using V3 = glm::vec<3, T>;
  // When the light is exactly behind the surface as seen from the eye, L + V
  // is zero and the half vector undefined (NaN in the lecture's shader); there
  // is no highlight then, so let H be zero.
  const V3 LV = L + V;
  const T lv2 = glm::dot(LV, LV);
  const V3 H = lv2 > T(0) ? LV / std::sqrt(lv2) : V3(0);

  const T cost = std::max(glm::dot(N, L), T(0));
  const T cosd = std::max(glm::dot(N, H), T(0));
  const T spec = std::pow(cosd, T(mat.shine));
  if (terms) *terms = {cost, spec};
  const V3 color = V3(mat.ka) * V3(light.La) + (V3(mat.kd) * cost + V3(mat.ks) * spec) * V3(light.Le);
  return glm::clamp(color, V3(0), V3(1));
}

template <class T>
glm::vec<3, T> light_direction(const Light& light, const glm::vec<4, T>& wPos) {
  using V3 = glm::vec<3, T>;
  const glm::vec<4, T> lp(light.wLightPos);
  return glm::normalize(V3(lp) * wPos.w - V3(wPos) * lp.w);
}

template glm::vec3 blinn_phong(const glm::vec3&, const glm::vec3&, const glm::vec3&, const Material&,
                               const Light&, BlinnPhongTerms<float>*);
template glm::dvec3 blinn_phong(const glm::dvec3&, const glm::dvec3&, const glm::dvec3&, const Material&,
                                const Light&, BlinnPhongTerms<double>*);
template glm::vec3 light_direction(const Light&, const glm::vec4&);
template glm::dvec3 light_direction(const Light&, const glm::dvec4&);

void GouraudShader::Bind(const RenderState& state) {
  state_ = state;
  MVP_ = state.P * state.V * state.M;
}

VertexFrame vertex_frame(const RenderState& state, const VertexData& vtx) {
  const glm::vec4 wPos = state.M * glm::vec4(vtx.position, 1.0f);
  VertexFrame f;
  f.L = light_direction(state.light, wPos);
  f.V = glm::normalize(state.wEye * wPos.w - glm::vec3(wPos));
  // The lecture's GLSL writes Minv * vec4(n, 0) with matrices meant for row
  // vectors, which is [n, 0] multiplied by the transpose of its Minv: the
  // inverse transpose that keeps normals perpendicular under non-uniform
  // scaling. With column-vector matrices that is transpose(Minv) * [n, 0].
  f.N = glm::normalize(glm::vec3(glm::transpose(state.Minv) * glm::vec4(vtx.normal, 0.0f)));
  return f;
}

ClipVertex GouraudShader::Vertex(const VertexData& vtx) const {
  const Material& mat = state_.material;
  const Light& light = state_.light;
  const auto [N, L, V] = vertex_frame(state_, vtx);
  BlinnPhongTerms<float> terms;
  const glm::vec3 color = blinn_phong(N, L, V, mat, light, &terms);

  ClipVertex out;
  out.pos = MVP_ * glm::vec4(vtx.position, 1.0f);
  out.rgba = glm::vec4(color, state_.material.alpha);
  out.uv = vtx.texcoord;
  out.normal = N;
  out.generic = glm::vec3(terms.diffuse, std::min(terms.specular, 1.0f), 0.0f);
  return out;
}

void PhongShader::Bind(const RenderState& state) {
  state_ = state;
  MVP_ = state.P * state.V * state.M;
}

ClipVertex PhongShader::Vertex(const VertexData& vtx) const {
  const auto [N, L, V] = vertex_frame(state_, vtx);
  ClipVertex out;
  out.pos = MVP_ * glm::vec4(vtx.position, 1.0f);
  out.rgba = glm::vec4(glm::clamp(state_.material.kd, 0.0f, 1.0f), state_.material.alpha);
  out.uv = vtx.texcoord;
  out.normal = N;
  out.light = L;
  out.view = V;
  out.generic = glm::vec3(0.0f);
  return out;
}

}  // namespace rs
