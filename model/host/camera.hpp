// The lecture's pinhole camera (SEED section 3): right-handed world, the
// camera looks down its −z axis.
#pragma once

#include <glm/glm.hpp>

namespace rs {

struct Camera {
  // Extrinsic parameters.
  glm::vec3 wEye{0.0f, 0.0f, 4.0f};     // eye position, world space
  glm::vec3 wLookat{0.0f, 0.0f, 0.0f};  // point the camera looks at
  glm::vec3 wVup{0.0f, 1.0f, 0.0f};     // roughly "up"; need not be orthogonal
  // Intrinsic parameters.
  float fov = 1.0471976f;  // vertical field of view, radians (60 degrees)
  float asp = 1.0f;        // viewport width / height
  float fp = 1.0f;         // front (near) plane distance, > 0
  float bp = 20.0f;        // back (far) plane distance, > fp

  // World -> camera. The lecture's V = translate(−eye) · [u v w as columns]
  // (row vectors); here its transpose: camera = (u·d, v·d, w·d), d = p − eye,
  // with w = normalize(eye − lookat), u = normalize(vup × w), v = w × u.
  glm::mat4 V() const;

  // Camera -> clip. The lecture's matrix
  //   [[sy/asp,0,0,0],[0,sy,0,0],[0,0,α,−1],[0,0,β,0]],
  //   sy = 1/tan(fov/2), α = −(fp+bp)/(bp−fp), β = −2·fp·bp/(bp−fp),
  // transposed for column vectors, so Xh = x·sy/asp, Yh = y·sy,
  // Zh = α·z + β, h = −z; after the division z* = −α − β/z, which maps
  // z = −fp to −1 and z = −bp to +1.
  glm::mat4 P() const;

  // The same two matrices computed in double precision, for the ideal
  // renderer (model/reference/ideal.hpp): one formula, two scalar types.
  glm::dmat4 Vd() const;
  glm::dmat4 Pd() const;
};

}  // namespace rs
