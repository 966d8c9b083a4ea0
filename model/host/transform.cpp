#include "host/transform.hpp"

#include <cmath>

namespace rs {

namespace {

template <class T>
glm::mat<4, 4, T> translate_t(const glm::vec<3, T>& t) {
  glm::mat<4, 4, T> m(T(1));
  m[3] = glm::vec<4, T>(t, T(1));  // GLM is column-major: m[3] is the last column
  return m;
}

template <class T>
glm::mat<4, 4, T> scale_t(const glm::vec<3, T>& s) {
  glm::mat<4, 4, T> m(T(1));
  m[0][0] = s.x;
  m[1][1] = s.y;
  m[2][2] = s.z;
  return m;
}

template <class T>
glm::mat<4, 4, T> rotate_t(T angle, const glm::vec<3, T>& axis) {
  using V3 = glm::vec<3, T>;
  const V3 w0 = glm::normalize(axis);
  const T c = std::cos(angle);
  const T s = std::sin(angle);
  // Column k of the matrix is the image of the k-th basis vector.
  auto rodrigues = [&](const V3& r) { return r * c + w0 * glm::dot(r, w0) * (T(1) - c) + glm::cross(w0, r) * s; };
  glm::mat<4, 4, T> m(T(1));
  m[0] = glm::vec<4, T>(rodrigues({1, 0, 0}), 0);
  m[1] = glm::vec<4, T>(rodrigues({0, 1, 0}), 0);
  m[2] = glm::vec<4, T>(rodrigues({0, 0, 1}), 0);
  return m;
}

}  // namespace

glm::mat4 translate_matrix(const glm::vec3& t) { return translate_t(t); }
glm::mat4 scale_matrix(const glm::vec3& s) { return scale_t(s); }
glm::mat4 rotate_matrix(float angle, const glm::vec3& axis) { return rotate_t(angle, axis); }
glm::dmat4 translate_matrix(const glm::dvec3& t) { return translate_t(t); }
glm::dmat4 scale_matrix(const glm::dvec3& s) { return scale_t(s); }
glm::dmat4 rotate_matrix(double angle, const glm::dvec3& axis) { return rotate_t(angle, axis); }

glm::mat4 ModelTransform::M() const {
  return translate_matrix(pos) * rotate_matrix(rotAngle, rotAxis) * scale_matrix(scale);
}

glm::mat4 ModelTransform::Minv() const {
  return scale_matrix(1.0f / scale) * rotate_matrix(-rotAngle, rotAxis) * translate_matrix(-pos);
}

glm::dmat4 ModelTransform::Md() const {
  return translate_matrix(glm::dvec3(pos)) * rotate_matrix(double(rotAngle), glm::dvec3(rotAxis)) *
         scale_matrix(glm::dvec3(scale));
}

glm::dmat4 ModelTransform::Minvd() const {
  return scale_matrix(1.0 / glm::dvec3(scale)) * rotate_matrix(-double(rotAngle), glm::dvec3(rotAxis)) *
         translate_matrix(-glm::dvec3(pos));
}

}  // namespace rs
