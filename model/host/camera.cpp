#include "host/camera.hpp"

#include "host/transform.hpp"

#include <cmath>

namespace rs {

glm::mat4 Camera::V() const {
  const glm::vec3 w = glm::normalize(wEye - wLookat);
  const glm::vec3 u = glm::normalize(glm::cross(wVup, w));
  const glm::vec3 v = glm::cross(w, u);
  // Rows u, v, w (the lecture's columns, transposed). GLM's constructor takes
  // columns, so each argument below is one column of that matrix.
  const glm::mat4 rot(glm::vec4(u.x, v.x, w.x, 0.0f),
                      glm::vec4(u.y, v.y, w.y, 0.0f),
                      glm::vec4(u.z, v.z, w.z, 0.0f),
                      glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  return rot * translate_matrix(-wEye);
}

glm::mat4 Camera::P() const {
  const float sy = 1.0f / std::tan(fov / 2.0f);
  const float alpha = -(fp + bp) / (bp - fp);
  const float beta = -2.0f * fp * bp / (bp - fp);
  // Written exactly as the lecture's rows: GLM reads each vec4 as a column,
  // which transposes the lecture's row-vector matrix into the column-vector
  // one we need.
  return glm::mat4(glm::vec4(sy / asp, 0.0f, 0.0f, 0.0f),
                   glm::vec4(0.0f, sy, 0.0f, 0.0f),
                   glm::vec4(0.0f, 0.0f, alpha, -1.0f),
                   glm::vec4(0.0f, 0.0f, beta, 0.0f));
}

}  // namespace rs
