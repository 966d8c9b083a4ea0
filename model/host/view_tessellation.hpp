// Tessellation chosen from an object's projected size (SEED section 2: a
// surface is cut into triangles as fine as the picture needs, no finer).
//
// The surface's parameter grid is sampled 32 x 32 cells and projected into
// the viewport; N is the longest projected u line (v fixed) in pixels over
// the target edge length, M the same for the v lines, each rounded up and
// clamped to [min, max]. A grid step counts only if one of its ends lies in
// the view volume (steps wholly outside cost the picture nothing); an end
// behind the eye is taken at the near distance and every end is clamped to
// twice the screen, so that a step through the eye stays bounded.
#pragma once

#include "host/param_surface.hpp"

#include <glm/glm.hpp>

#include <array>

namespace rs {

struct ViewTessellation {
  double edge_pixels = 12.0;  // the target projected length of a triangle's grid edge, > 0
  int min = 4, max = 256;     // bounds on N and on M, 1 <= min <= max
  bool operator==(const ViewTessellation&) const = default;
};

// N x M for the surface drawn with the clip-space transform PVM (projection
// times view times model) into a width x height viewport.
std::array<int, 2> view_tessellation(const ParamSurface& surface, const glm::dmat4& PVM, int width, int height,
                                     const ViewTessellation& v);

}  // namespace rs
