// The procedural height field (height_field.hpp).
#include "host/height_field.hpp"

#include "host/splitmix.hpp"

#include <cmath>
#include <numbers>

namespace rs {

std::vector<HeightField::Wave> HeightField::dune_waves(double amplitude, double wavelength, int count,
                                                       uint64_t seed) {
  constexpr double kPi = std::numbers::pi;
  SplitMix64 rng(seed);
  std::vector<Wave> w;
  double lambda = wavelength, a = amplitude;
  for (int k = 0; k < count; ++k) {
    const double spread = (k == 0 ? 20.0 : 45.0) * kPi / 180.0;
    const double dir = rng.uniform(-spread, spread);
    const double phase = rng.uniform(0.0, 2.0 * kPi);
    const double kk = 2.0 * kPi / lambda;
    w.push_back({a, kk * std::cos(dir), kk * std::sin(dir), phase});
    lambda *= 0.6;
    a *= 0.5;
  }
  return w;
}

HeightField::HeightField(glm::vec2 origin_, glm::vec2 size_, std::vector<Wave> waves_, int N, int M)
    : origin(origin_), size(size_), waves(std::move(waves_)) {
  Create(N, M);
}

double HeightField::height(double x, double z) const {
  double h = 0.0;
  for (const Wave& w : waves) h += w.amplitude * std::sin(w.kx * x + w.kz * z + w.phase);
  return h;
}

glm::dvec2 HeightField::gradient(double x, double z) const {
  glm::dvec2 g(0.0);
  for (const Wave& w : waves) {
    const double c = w.amplitude * std::cos(w.kx * x + w.kz * z + w.phase);
    g += glm::dvec2(c * w.kx, c * w.kz);
  }
  return g;
}

SurfacePoint HeightField::eval(float u, float v) const {
  const double x = origin.x + static_cast<double>(u) * size.x;
  const double z = origin.y + static_cast<double>(v) * size.y;
  const glm::dvec2 g = gradient(x, z);
  return {glm::vec3(glm::dvec3(x, height(x, z), z)), glm::vec3(glm::dvec3(-g.x, 1.0, -g.y))};
}

}  // namespace rs
