#include "host/view_tessellation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace rs {

namespace {

constexpr int kCells = 32;  // samples of the parameter grid, per direction

struct Projected {
  glm::dvec2 px;  // pixels, clamped to twice the screen around its centre
  bool inside;    // in the view volume
};

}  // namespace

std::array<int, 2> view_tessellation(const ParamSurface& surface, const glm::dmat4& PVM, int width, int height,
                                     const ViewTessellation& v) {
  if (!(v.edge_pixels > 0.0) || v.min < 1 || v.max < v.min)
    throw std::invalid_argument("view tessellation: edge_pixels must be > 0 and 1 <= min <= max");
  const double hw = 0.5 * double(width), hh = 0.5 * double(height);
  std::vector<Projected> grid(size_t(kCells + 1) * size_t(kCells + 1));
  for (int i = 0; i <= kCells; ++i)
    for (int j = 0; j <= kCells; ++j) {
      const SurfacePoint sp = surface.eval(float(i) / kCells, float(j) / kCells);
      const glm::dvec4 c = PVM * glm::dvec4(glm::dvec3(sp.position), 1.0);
      const bool inside = c.w > 0.0 && std::abs(c.x) <= c.w && std::abs(c.y) <= c.w && std::abs(c.z) <= c.w;
      // Behind the eye or on it: as if at a small positive w (the step through the eye is long, not infinite).
      const double w = std::max(c.w, 1e-6 * (std::abs(c.x) + std::abs(c.y) + 1e-30));
      const glm::dvec2 ndc = glm::clamp(glm::dvec2(c.x, c.y) / w, -2.0, 2.0);
      grid[size_t(i) * size_t(kCells + 1) + size_t(j)] = {{ndc.x * hw, ndc.y * hh}, inside};
    }
  auto at = [&](int i, int j) -> const Projected& { return grid[size_t(i) * size_t(kCells + 1) + size_t(j)]; };
  auto step = [](const Projected& a, const Projected& b) {
    return a.inside || b.inside ? glm::length(b.px - a.px) : 0.0;
  };
  double lu = 0.0, lv = 0.0;  // the longest u line and v line, pixels
  for (int j = 0; j <= kCells; ++j) {
    double l = 0.0;
    for (int i = 0; i < kCells; ++i) l += step(at(i, j), at(i + 1, j));
    lu = std::max(lu, l);
  }
  for (int i = 0; i <= kCells; ++i) {
    double l = 0.0;
    for (int j = 0; j < kCells; ++j) l += step(at(i, j), at(i, j + 1));
    lv = std::max(lv, l);
  }
  auto count = [&](double length) {
    const double n = std::ceil(length / v.edge_pixels);
    return int(std::clamp(n, double(v.min), double(v.max)));
  };
  return {count(lu), count(lv)};
}

}  // namespace rs
