#include "host/camera.hpp"

#include "host/transform.hpp"

#include <cmath>

namespace rs {

namespace {

template <class T>
glm::mat<4, 4, T> view_matrix(const Camera& cam) {
  using V3 = glm::vec<3, T>;
  using V4 = glm::vec<4, T>;
  const V3 eye(cam.wEye);
  const V3 w = glm::normalize(eye - V3(cam.wLookat));
  const V3 u = glm::normalize(glm::cross(V3(cam.wVup), w));
  const V3 v = glm::cross(w, u);
  // Rows u, v, w (the lecture's columns, transposed). GLM's constructor takes
  // columns, so each argument below is one column of that matrix.
  const glm::mat<4, 4, T> rot(V4(u.x, v.x, w.x, 0), V4(u.y, v.y, w.y, 0), V4(u.z, v.z, w.z, 0),
                              V4(0, 0, 0, 1));
  return rot * translate_matrix(-eye);
}

template <class T>
glm::mat<4, 4, T> projection_matrix(const Camera& cam) {
  using V4 = glm::vec<4, T>;
  const T fp = cam.fp, bp = cam.bp, asp = cam.asp;
  const T sy = T(1) / std::tan(T(cam.fov) / T(2));
  const T alpha = -(fp + bp) / (bp - fp);
  const T beta = T(-2) * fp * bp / (bp - fp);
  // Written exactly as the lecture's rows: GLM reads each vec4 as a column,
  // which transposes the lecture's row-vector matrix into the column-vector
  // one we need.
  return glm::mat<4, 4, T>(V4(sy / asp, 0, 0, 0), V4(0, sy, 0, 0), V4(0, 0, alpha, -1),
                           V4(0, 0, beta, 0));
}

}  // namespace

glm::mat4 Camera::V() const { return view_matrix<float>(*this); }
glm::dmat4 Camera::Vd() const { return view_matrix<double>(*this); }
glm::mat4 Camera::P() const { return projection_matrix<float>(*this); }
glm::dmat4 Camera::Pd() const { return projection_matrix<double>(*this); }

}  // namespace rs
