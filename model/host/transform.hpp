// Affine transforms of the lecture (SEED section 3), for GLM column vectors.
//
// The lecture multiplies row vectors from the left, [x,y,z,1] · T, so its
// matrices are the transposes of the ones here: a lecture product A · B
// becomes B * A in GLM, and clip = P * V * M * pos instead of
// pos · M · V · P.
#pragma once

#include <glm/glm.hpp>

namespace rs {

// p -> p + t
glm::mat4 translate_matrix(const glm::vec3& t);

// p -> (sx·x, sy·y, sz·z)
glm::mat4 scale_matrix(const glm::vec3& s);

// Rotation by `angle` radians about `axis` (need not be unit length), built
// column by column from the lecture's Rodrigues formula
//   r' = r cos φ + w0 (r·w0)(1 − cos φ) + (w0 × r) sin φ,
// i.e. counter-clockwise when looking down the axis towards the origin.
glm::mat4 rotate_matrix(float angle, const glm::vec3& axis);

// The same in double precision, for the ideal renderer (model/reference/ideal.hpp).
glm::dmat4 translate_matrix(const glm::dvec3& t);
glm::dmat4 scale_matrix(const glm::dvec3& s);
glm::dmat4 rotate_matrix(double angle, const glm::dvec3& axis);

// An object's placement, as the lecture's Object {scale, pos, rotAxis,
// rotAngle}. The lecture's T_model = scale · rotate · translate (row
// vectors): scale first, then rotate, then move into place.
struct ModelTransform {
  glm::vec3 scale{1.0f, 1.0f, 1.0f};
  glm::vec3 rotAxis{0.0f, 0.0f, 1.0f};
  float rotAngle = 0.0f;  // radians
  glm::vec3 pos{0.0f, 0.0f, 0.0f};

  // Model -> world: T(pos) * R(rotAngle) * S(scale).
  glm::mat4 M() const;
  // World -> model, in closed form (the lecture's translate(−p) ·
  // rotate(−angle) · scale(1/s)): S(1/scale) * R(−rotAngle) * T(−pos).
  glm::mat4 Minv() const;
  // Both in double precision, from the same parameters.
  glm::dmat4 Md() const;
  glm::dmat4 Minvd() const;
};

}  // namespace rs
