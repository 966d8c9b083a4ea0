// The snakes' bodies (SEED section 10): a tube swept along a cubic Bezier
// spine with an elliptic cross-section whose radii vary along it.
//
// Spine: B(u) = (1−u)³ P0 + 3(1−u)²u P1 + 3(1−u)u² P2 + u³ P3, tangent
// T = B′/|B′|. Frame: a rotation-minimizing frame (T, N, Bn) along B, so the
// tube does not twist about its spine and, unlike the Frenet frame, does not
// flip at an inflection of the spine or spin where its curvature vanishes.
// It is the frame of parallel transport, N′ = −(T′·N) T and
// Bn′ = −(T′·Bn) T; there is no closed form for a cubic, so frame(u)
// integrates it by the double reflection method (Wang, Jüttler, Zheng and
// Liu, "Computation of rotation minimizing frames", ACM TOG 2008) in
// kFrameSteps equal steps of u from u = 0 (plus the part-step to u), an
// O(h⁴) approximation. N(0) is `up` made perpendicular to T(0) (with a
// spine in a horizontal plane and up = +y, N stays +y along the whole
// body: the profile's first radius is the height).
//
// Surface, θ = 2πv:
//   r(u, v) = B(u) + s(u) · (α(u) cos θ · N(u) + β(u) sin θ · Bn(u)),
// α, β: the profile's semi-axes along N and Bn, each a cubic in Bernstein
// form of four coefficients (radius_n, radius_b), like the spine, so that
// positive coefficients give a positive radius on all of [0, 1] (the convex
// hull property; an interpolating cubic through four positive radii can dip
// below 0). They equal the first and last coefficient at u = 0 and 1.
//
// Ends: s(u) = 2·sqrt(u (1 − u)) takes the profile to a point at u = 0 and
// u = 1, so the body is closed (watertight without caps): every vertex of
// an end ring is exactly B(0) or B(1). The end shape is that of an ellipsoid:
// for a straight, evenly parameterised spine of length L and constant radii
// the surface is exactly the ellipsoid of semi-axes (L/2, α, β), and near
// the tips the body is rounded with the normal along ∓T.
//
// Normal: from the analytic partial derivatives, with κn = T′·N, κb = T′·Bn:
//   ∂r/∂u = (|B′| − a κn cos θ − b κb sin θ) T + a′ cos θ N + b′ sin θ Bn,
//   ∂r/∂v = 2π (−a sin θ N + b cos θ Bn),   a = s α, b = s β.
// ∂r/∂u has the factor s′, infinite at the ends, and ∂r/∂v the factor s,
// 0 there; eval() forms the outward normal as (∂r/∂v / s) × (s ∂r/∂u),
// the same cross product with both factors finite everywhere (s s′ = 2(1 − 2u)).
// ∂r/∂u × ∂r/∂v points into the tube, so Create swaps the lecture's order.
// At u = 0 the normal is −4π αβ T, at u = 1 +4π αβ T. Valid while the
// radius stays below the spine's radius of curvature (the tube does not fold)
// and B′ ≠ 0 (a spine with P0 = P1 or P2 = P3 falls back to the limit
// direction of B′, ±B″).
//
// Animation: the control points and radii are plain members; move them
// (the snakes' spines follow closed curves) and call Create again.
#pragma once

#include "host/param_surface.hpp"

#include <array>

namespace rs {

class BezierSweep final : public ParamSurface {
 public:
  static constexpr int kFrameSteps = 128;  // double-reflection steps over u in [0, 1]

  // The spine's frame at u: B(u), T, N, Bn (orthonormal, right-handed:
  // Bn = T × N).
  struct Frame {
    glm::dvec3 point{0.0}, tangent{1, 0, 0}, normal{0, 1, 0}, binormal{0, 0, 1};
  };

  explicit BezierSweep(const std::array<glm::vec3, 4>& control = default_spine(),
                       const std::array<float, 4>& radius_n = {0.10f, 0.16f, 0.16f, 0.13f},
                       const std::array<float, 4>& radius_b = {0.14f, 0.22f, 0.22f, 0.18f},
                       glm::vec3 up = glm::vec3(0.0f, 1.0f, 0.0f), int N = 64, int M = 16);
  SurfacePoint eval(float u, float v) const override;

  // The spine and its first two derivatives with respect to u.
  glm::dvec3 spine(double u) const;
  glm::dvec3 spine_d1(double u) const;
  glm::dvec3 spine_d2(double u) const;
  // T(u) = B′/|B′| (or the limit direction where B′ = 0).
  glm::dvec3 tangent(double u) const;
  // The rotation-minimizing frame at u (see above).
  Frame frame(double u) const;
  // The profile's semi-axes α(u), β(u) before the end factor s(u).
  double alpha(double u) const;
  double beta(double u) const;
  // s(u) = 2 sqrt(u (1 − u)).
  static double end_factor(double u);

  // An S-shaped body of length 3 in the y = 0 plane, along +x.
  static std::array<glm::vec3, 4> default_spine();

  std::array<glm::vec3, 4> control;  // P0 .. P3 (P0 the tail, P3 the head end)
  std::array<float, 4> radius_n;     // Bernstein coefficients of α (along N)
  std::array<float, 4> radius_b;     // Bernstein coefficients of β (along Bn)
  glm::vec3 up;                      // fixes N(0): up minus its part along T(0)
};

}  // namespace rs
