// The sand of the snakes' scene (SEED section 10): a procedural height field
// y = h(x, z) over the rectangle [x0, x0 + W] x [z0, z0 + D], as a sum of
// plane waves:
//   h(x, z) = Σ_k A_k sin(kx_k x + kz_k z + φ_k),
// with the analytic gradient
//   ∂h/∂x = Σ_k A_k kx_k cos(kx_k x + kz_k z + φ_k), ∂h/∂z likewise with kz_k.
// Parameterisation: x = x0 + u W, z = z0 + v D, r(u, v) = (x, h(x, z), z), so
// ∂r/∂u × ∂r/∂v = W D (∂h/∂x, −1, ∂h/∂z) points down; the normal is the
// upward one, normalize(−∂h/∂x, 1, −∂h/∂z), and Create swaps the lecture's order.
//
// dune_waves() draws the waves from a seed (SplitMix64, the same field on
// every platform): wave k has wavelength λ·0.6^k and amplitude A·0.5^k (the
// ridges of the first dominate, the others ripple them), a direction within
// ±20° (first wave) or ±45° of the wind along +x, so the crests run roughly
// along z, and a uniform phase. The waves are a plain member: a scene may set
// its own.
#pragma once

#include "host/param_surface.hpp"

#include <cstdint>
#include <vector>

namespace rs {

class HeightField final : public ParamSurface {
 public:
  struct Wave {
    double amplitude = 0.0;
    double kx = 0.0, kz = 0.0;  // wave vector (2π / wavelength along its direction)
    double phase = 0.0;
  };

  // `count` waves from `seed`, the first of wavelength `wavelength` and
  // amplitude `amplitude`.
  static std::vector<Wave> dune_waves(double amplitude, double wavelength, int count, uint64_t seed);

  explicit HeightField(glm::vec2 origin = glm::vec2(-4.0f), glm::vec2 size = glm::vec2(8.0f),
                       std::vector<Wave> waves = dune_waves(0.25, 3.0, 5, 1), int N = 64, int M = 64);
  SurfacePoint eval(float u, float v) const override;

  double height(double x, double z) const;
  glm::dvec2 gradient(double x, double z) const;  // (∂h/∂x, ∂h/∂z)

  glm::vec2 origin;  // (x0, z0)
  glm::vec2 size;    // (W, D)
  std::vector<Wave> waves;
};

}  // namespace rs
