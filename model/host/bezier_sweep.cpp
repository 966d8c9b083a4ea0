// The Bezier sweep (bezier_sweep.hpp): spine, rotation-minimizing frame,
// elliptic profile with vanishing ends, analytic normal. Computed in double,
// returned in float.
#include "host/bezier_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rs {
namespace {

// The cubic in Bernstein form with coefficients c at t, and its derivative.
template <typename T>
T bernstein(const T& c0, const T& c1, const T& c2, const T& c3, double t) {
  const double s = 1.0 - t;
  return (s * s * s) * c0 + (3.0 * s * s * t) * c1 + (3.0 * s * t * t) * c2 + (t * t * t) * c3;
}
template <typename T>
T bernstein_d1(const T& c0, const T& c1, const T& c2, const T& c3, double t) {
  const double s = 1.0 - t;
  return (3.0 * s * s) * (c1 - c0) + (6.0 * s * t) * (c2 - c1) + (3.0 * t * t) * (c3 - c2);
}

double bernstein_d1(const std::array<float, 4>& c, double t) {
  return bernstein_d1<double>(c[0], c[1], c[2], c[3], t);
}

// A unit vector perpendicular to the unit vector t: `want` minus its part
// along t, or, if want is (nearly) parallel to t, the coordinate axis least
// aligned with t made perpendicular.
glm::dvec3 perpendicular(const glm::dvec3& t, const glm::dvec3& want) {
  glm::dvec3 r = want - glm::dot(want, t) * t;
  if (glm::length(r) > 1e-6 * glm::length(want)) return glm::normalize(r);
  const glm::dvec3 a = glm::abs(t);
  const glm::dvec3 axis = a.x <= a.y && a.x <= a.z ? glm::dvec3(1, 0, 0)
                          : a.y <= a.z             ? glm::dvec3(0, 1, 0)
                                                   : glm::dvec3(0, 0, 1);
  r = axis - glm::dot(axis, t) * t;
  return glm::normalize(r);
}

}  // namespace

BezierSweep::BezierSweep(const std::array<glm::vec3, 4>& control_, const std::array<float, 4>& radius_n_,
                         const std::array<float, 4>& radius_b_, glm::vec3 up_, int N, int M)
    : control(control_), radius_n(radius_n_), radius_b(radius_b_), up(up_) {
  Create(N, M);
}

std::array<glm::vec3, 4> BezierSweep::default_spine() {
  return {glm::vec3(-1.5f, 0.0f, 0.0f), glm::vec3(-0.5f, 0.0f, 1.2f), glm::vec3(0.5f, 0.0f, -1.2f),
          glm::vec3(1.5f, 0.0f, 0.0f)};
}

glm::dvec3 BezierSweep::spine(double u) const {
  return bernstein(glm::dvec3(control[0]), glm::dvec3(control[1]), glm::dvec3(control[2]), glm::dvec3(control[3]), u);
}

glm::dvec3 BezierSweep::spine_d1(double u) const {
  return bernstein_d1(glm::dvec3(control[0]), glm::dvec3(control[1]), glm::dvec3(control[2]),
                      glm::dvec3(control[3]), u);
}

glm::dvec3 BezierSweep::spine_d2(double u) const {
  const glm::dvec3 p0(control[0]), p1(control[1]), p2(control[2]), p3(control[3]);
  return 6.0 * ((1.0 - u) * (p2 - 2.0 * p1 + p0) + u * (p3 - 2.0 * p2 + p1));
}

glm::dvec3 BezierSweep::tangent(double u) const {
  const glm::dvec3 d1 = spine_d1(u);
  const glm::dvec3 extent = glm::dvec3(control[3]) - glm::dvec3(control[0]);
  const double scale = std::max({glm::length(extent), glm::length(spine_d2(u)), 1e-30});
  if (glm::length(d1) > 1e-9 * scale) return glm::normalize(d1);
  // B′ = 0 only at an end with a doubled control point; there B′(u) ≈ B″·(u − u_end),
  // so the direction is +B″ at u = 0 and −B″ at u = 1.
  const glm::dvec3 d2 = spine_d2(u);
  if (glm::length(d2) > 0.0) return (u < 0.5 ? 1.0 : -1.0) * glm::normalize(d2);
  return glm::length(extent) > 0.0 ? glm::normalize(extent) : glm::dvec3(1, 0, 0);
}

BezierSweep::Frame BezierSweep::frame(double u) const {
  // Double reflection: reflecting (r, t) in the plane bisecting x_i x_{i+1}
  // and then in the plane that takes the reflected tangent to t_{i+1} carries
  // r along with no rotation about the tangent (to O(h⁴) per step).
  glm::dvec3 x = spine(0.0), t = tangent(0.0);
  glm::dvec3 r = perpendicular(t, glm::dvec3(up));
  auto advance = [&](double un) {
    const glm::dvec3 xn = spine(un), tn = tangent(un);
    const glm::dvec3 v1 = xn - x;
    const double c1 = glm::dot(v1, v1);
    glm::dvec3 rl = r, tl = t;
    if (c1 > 0.0) {
      rl = r - (2.0 / c1) * glm::dot(v1, r) * v1;
      tl = t - (2.0 / c1) * glm::dot(v1, t) * v1;
    }
    const glm::dvec3 v2 = tn - tl;
    const double c2 = glm::dot(v2, v2);
    r = c2 > 0.0 ? rl - (2.0 / c2) * glm::dot(v2, rl) * v2 : rl;
    x = xn;
    t = tn;
  };
  const double uc = std::clamp(u, 0.0, 1.0);
  const int full = std::min(kFrameSteps, static_cast<int>(std::floor(uc * kFrameSteps)));
  for (int k = 1; k <= full; ++k) advance(static_cast<double>(k) / kFrameSteps);
  if (uc > static_cast<double>(full) / kFrameSteps) advance(uc);
  Frame f;
  f.point = x;
  f.tangent = t;
  f.normal = perpendicular(t, r);  // removes rounding drift only
  f.binormal = glm::cross(t, f.normal);
  return f;
}

double BezierSweep::alpha(double u) const {
  return bernstein<double>(radius_n[0], radius_n[1], radius_n[2], radius_n[3], u);
}

double BezierSweep::beta(double u) const {
  return bernstein<double>(radius_b[0], radius_b[1], radius_b[2], radius_b[3], u);
}

double BezierSweep::end_factor(double u) { return 2.0 * std::sqrt(std::max(0.0, u * (1.0 - u))); }

SurfacePoint BezierSweep::eval(float uf, float vf) const {
  const double u = uf;
  const Frame f = frame(u);
  // θ = 2πv with exact values at the seam, so v = 0 and v = 1 give the same vertex.
  const double c = cos_pi(2.0 * vf), sn = sin_pi(2.0 * vf);
  const double s = end_factor(u), s2 = 4.0 * u * (1.0 - u), ss1 = 2.0 * (1.0 - 2.0 * u);  // s, s², s·s′
  const double al = alpha(u), be = beta(u), al1 = bernstein_d1(radius_n, u), be1 = bernstein_d1(radius_b, u);
  const double a = s * al, b = s * be;

  const glm::dvec3 pos = f.point + (a * c) * f.normal + (b * sn) * f.binormal;

  // T′ = (B″ − (B″·T) T) / |B′|, and the frame's turning κn = T′·N, κb = T′·Bn.
  const glm::dvec3 d1 = spine_d1(u), d2 = spine_d2(u);
  const double speed = glm::length(d1);
  const glm::dvec3 dt = speed > 0.0 ? (d2 - glm::dot(d2, f.tangent) * f.tangent) / speed : glm::dvec3(0.0);
  const double kn = glm::dot(dt, f.normal), kb = glm::dot(dt, f.binormal);
  // s·∂r/∂u: s·a′ = s s′ α + s² α′, the same for b.
  const glm::dvec3 ru_s = (s * (speed - a * kn * c - b * kb * sn)) * f.tangent +
                          ((ss1 * al + s2 * al1) * c) * f.normal + ((ss1 * be + s2 * be1) * sn) * f.binormal;
  // ∂r/∂v / s.
  const glm::dvec3 rv_s = (2.0 * std::numbers::pi) * ((-al * sn) * f.normal + (be * c) * f.binormal);
  const glm::dvec3 n = glm::cross(rv_s, ru_s);
  return {glm::vec3(pos), glm::vec3(n)};
}

}  // namespace rs
