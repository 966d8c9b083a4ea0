#include "host/transform.hpp"

#include <cmath>

namespace rs {

glm::mat4 translate_matrix(const glm::vec3& t) {
  glm::mat4 m(1.0f);
  m[3] = glm::vec4(t, 1.0f);  // GLM is column-major: m[3] is the last column
  return m;
}

glm::mat4 scale_matrix(const glm::vec3& s) {
  glm::mat4 m(1.0f);
  m[0][0] = s.x;
  m[1][1] = s.y;
  m[2][2] = s.z;
  return m;
}

glm::mat4 rotate_matrix(float angle, const glm::vec3& axis) {
  const glm::vec3 w0 = glm::normalize(axis);
  const float c = std::cos(angle);
  const float s = std::sin(angle);
  // Column k of the matrix is the image of the k-th basis vector.
  auto rodrigues = [&](const glm::vec3& r) {
    return r * c + w0 * glm::dot(r, w0) * (1.0f - c) + glm::cross(w0, r) * s;
  };
  glm::mat4 m(1.0f);
  m[0] = glm::vec4(rodrigues({1.0f, 0.0f, 0.0f}), 0.0f);
  m[1] = glm::vec4(rodrigues({0.0f, 1.0f, 0.0f}), 0.0f);
  m[2] = glm::vec4(rodrigues({0.0f, 0.0f, 1.0f}), 0.0f);
  return m;
}

glm::mat4 ModelTransform::M() const {
  return translate_matrix(pos) * rotate_matrix(rotAngle, rotAxis) * scale_matrix(scale);
}

glm::mat4 ModelTransform::Minv() const {
  return scale_matrix(1.0f / scale) * rotate_matrix(-rotAngle, rotAxis) * translate_matrix(-pos);
}

}  // namespace rs
