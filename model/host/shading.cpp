#include "host/shading.hpp"

#include <cmath>

namespace rs {

void GouraudShader::Bind(const RenderState& state) {
  state_ = state;
  MVP_ = state.P * state.V * state.M;
}

ClipVertex GouraudShader::Vertex(const VertexData& vtx) const {
  const Material& mat = state_.material;
  const Light& light = state_.light;

  const glm::vec4 wPos = state_.M * glm::vec4(vtx.position, 1.0f);
  const glm::vec3 L = glm::normalize(glm::vec3(light.wLightPos) * wPos.w - glm::vec3(wPos) * light.wLightPos.w);
  const glm::vec3 V = glm::normalize(state_.wEye * wPos.w - glm::vec3(wPos));
  // The lecture's GLSL writes Minv * vec4(n, 0) with matrices meant for row
  // vectors, which is [n, 0] multiplied by the transpose of its Minv: the
  // inverse transpose that keeps normals perpendicular under non-uniform
  // scaling. With column-vector matrices that is transpose(Minv) * [n, 0].
  const glm::vec3 N = glm::normalize(glm::vec3(glm::transpose(state_.Minv) * glm::vec4(vtx.normal, 0.0f)));
  // When the light is exactly behind the surface as seen from the eye, L + V
  // is zero and the half vector undefined (NaN in the lecture's shader); there
  // is no highlight then, so let H be zero.
  const glm::vec3 LV = L + V;
  const float lv2 = glm::dot(LV, LV);
  const glm::vec3 H = lv2 > 0.0f ? LV / std::sqrt(lv2) : glm::vec3(0.0f);

  const float cost = std::max(glm::dot(N, L), 0.0f);
  const float cosd = std::max(glm::dot(N, H), 0.0f);
  const float spec = std::pow(cosd, mat.shine);
  const glm::vec3 color = mat.ka * light.La + (mat.kd * cost + mat.ks * spec) * light.Le;

  ClipVertex out;
  out.pos = MVP_ * glm::vec4(vtx.position, 1.0f);
  out.rgba = glm::vec4(glm::clamp(color, glm::vec3(0.0f), glm::vec3(1.0f)), 1.0f);
  out.uv = vtx.texcoord;
  out.normal = N;
  out.generic = glm::vec3(cost, std::min(spec, 1.0f), 0.0f);
  return out;
}

}  // namespace rs
