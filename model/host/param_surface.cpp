#include "host/param_surface.hpp"
#include "host/stop.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>

namespace rs {

double sin_pi(double x) {
  // Reduce to [0, 2) first: fmod is exact, and it makes x and x + 2 give
  // identical results, which std::sin(π·x) would not.
  double r = std::fmod(x, 2.0);
  if (r < 0.0) r += 2.0;
  if (r == 0.0 || r == 1.0) return 0.0;
  if (r == 0.5) return 1.0;
  if (r == 1.5) return -1.0;
  return std::sin(std::numbers::pi * r);
}

double cos_pi(double x) { return sin_pi(x + 0.5); }

std::string triangle_estimate(uint64_t triangles) {
  auto gb = [](double n) {
    char b[32];
    std::snprintf(b, sizeof b, "%.1f GB", n * kBytesPerStreamTriangle / 1e9);
    return std::string(b);
  };
  return std::to_string(triangles) + " triangles, about " + gb(double(triangles)) + "; the limit is " +
         std::to_string(kMaxStreamTriangles) + " triangles (about " + gb(double(kMaxStreamTriangles)) + ")";
}

void check_stream_triangles(uint64_t triangles, const std::string& what) {
  if (triangles > kMaxStreamTriangles) throw TessellationError(what + " makes " + triangle_estimate(triangles));
}

void ParamSurface::Create(int N, int M) {
  if (N < 1 || M < 1) {
    throw std::invalid_argument("ParamSurface::Create: N and M must be >= 1, got " +
                                std::to_string(N) + " x " + std::to_string(M));
  }
  check_stream_triangles(2 * uint64_t(N) * uint64_t(M), "tessellation " + std::to_string(N) + " x " + std::to_string(M));
  auto vertex = [&](int i, int j) {
    const float u = static_cast<float>(i) / static_cast<float>(N);
    const float v = static_cast<float>(j) / static_cast<float>(M);
    const SurfacePoint p = eval(u, v);
    VertexData d;
    d.position = p.position;
    const float len = glm::length(p.normal);
    d.normal = len > 0.0f ? p.normal / len : glm::vec3(0.0f, 0.0f, 1.0f);
    d.texcoord = glm::vec2(u, v);
    return d;
  };
  auto emit = [&](const VertexData& a, const VertexData& b, const VertexData& c) {
    const glm::vec3 geometric = glm::cross(b.position - a.position, c.position - a.position);
    const bool counter_clockwise = glm::dot(geometric, a.normal + b.normal + c.normal) >= 0.0f;
    vtx_.push_back(a);
    vtx_.push_back(counter_clockwise ? b : c);
    vtx_.push_back(counter_clockwise ? c : b);
  };

  vtx_.clear();
  vtx_.reserve(static_cast<std::size_t>(N) * static_cast<std::size_t>(M) * 6);
  for (int i = 0; i < N; ++i) {
    throw_if_interrupted();  // a fine cut takes seconds: a stop request is seen at each column
    for (int j = 0; j < M; ++j) {
      emit(vertex(i, j), vertex(i + 1, j), vertex(i, j + 1));
      emit(vertex(i + 1, j), vertex(i + 1, j + 1), vertex(i, j + 1));
    }
  }
}

Sphere::Sphere(glm::vec3 center_, float radius_, int N, int M) : center(center_), radius(radius_) {
  Create(N, M);
}

SurfacePoint Sphere::eval(float u, float v) const {
  const double su = sin_pi(2.0 * u), cu = cos_pi(2.0 * u);
  const double sv = sin_pi(v), cv = cos_pi(v);
  const glm::vec3 n(static_cast<float>(cu * sv), static_cast<float>(su * sv), static_cast<float>(cv));
  return {center + radius * n, n};
}

Ellipsoid::Ellipsoid(glm::vec3 center_, glm::vec3 radii_, int N, int M) : center(center_), radii(radii_) {
  Create(N, M);
}

SurfacePoint Ellipsoid::eval(float u, float v) const {
  // The sphere's exact trigonometry, so the seam and the poles close exactly.
  const double su = sin_pi(2.0 * u), cu = cos_pi(2.0 * u);
  const double sv = sin_pi(v), cv = cos_pi(v);
  const double sx = cu * sv, sy = su * sv, sz = cv;
  const glm::vec3 pos(center.x + static_cast<float>(radii.x * sx), center.y + static_cast<float>(radii.y * sy),
                      center.z + static_cast<float>(radii.z * sz));
  const glm::vec3 grad(static_cast<float>(sx / radii.x), static_cast<float>(sy / radii.y),
                       static_cast<float>(sz / radii.z));
  return {pos, grad};
}

Flag::Flag(float W_, float H_, float D_, float K_, float phase_, int N, int M)
    : W(W_), H(H_), D(D_), K(K_), phase(phase_) {
  Create(N, M);
}

SurfacePoint Flag::eval(float u, float v) const {
  const double angle = K * std::numbers::pi * u + phase;
  const glm::vec3 pos(u * W, v * H, static_cast<float>(std::sin(angle) * D));
  // ∂r/∂u × ∂r/∂v = [W, 0, K·π·cos·D] × [0, H, 0].
  const glm::vec3 n(static_cast<float>(-K * std::numbers::pi * H * std::cos(angle) * D), 0.0f, W * H);
  return {pos, n};
}

Torus::Torus(float R_, float r_, int N, int M) : R(R_), r(r_) { Create(N, M); }

SurfacePoint Torus::eval(float u, float v) const {
  // u runs around the z axis, v around the tube.
  const double su = sin_pi(2.0 * u), cu = cos_pi(2.0 * u);
  const double sv = sin_pi(2.0 * v), cv = cos_pi(2.0 * v);
  const glm::vec3 n(static_cast<float>(cv * cu), static_cast<float>(cv * su), static_cast<float>(sv));
  const double ring = R + r * cv;
  const glm::vec3 pos(static_cast<float>(ring * cu), static_cast<float>(ring * su), static_cast<float>(r * sv));
  return {pos, n};
}

}  // namespace rs
