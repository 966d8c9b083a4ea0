// Error measures of a rendered frame against the ideal one
// (model/reference/ideal.hpp), and the fits the reports draw.
#pragma once

#include <cstddef>
#include <vector>

#include "frame.hpp"
#include "reference/ideal.hpp"

namespace rs::report {

// All measured at the pixel centres, the rasterizer's sample points, so
// that they measure what the pipeline computes (tessellation, snapping,
// interpolation, rounding) and not aliasing.
struct ImageError {
  size_t pixels = 0;
  // Coverage: pixels whose centre is covered in one frame and not the other.
  size_t coverage_wrong = 0;
  size_t coverage_missing = 0;  // covered in the ideal frame only
  size_t coverage_extra = 0;    // covered in the rendered frame only
  // Colour, R, G and B in UNORM8 LSBs, over every pixel (the ideal's
  // background where it hits nothing; the rendered frame's clear colour
  // must be the same for the background to count as no error).
  double color_rmse = 0.0;
  double color_max = 0.0;
  double psnr_db = 0.0;  // 20 log10(255 / rmse); infinite for rmse 0
  // Colour where both frames cover the centre (the shading's error, without
  // the silhouette's): RMSE over R, G, B of those pixels.
  size_t interior_pixels = 0;
  double interior_rmse = 0.0;
  // Depth, in depth-buffer LSBs, where both frames cover the centre.
  size_t depth_pixels = 0;
  double depth_mean = 0.0;
  double depth_max = 0.0;
};

// Throws std::invalid_argument when the sizes differ.
ImageError compare_with_ideal(const Frame& frame, const IdealFrame& ideal);

// The least-squares line log10 y = a + slope log10 x through the points
// with positive x and y; NaN with fewer than two of them.
double loglog_slope(const std::vector<double>& x, const std::vector<double>& y);

// The indices of the points no other point beats in both coordinates (the
// Pareto front of "lower cost and lower error"), in increasing cost.
std::vector<size_t> pareto_front(const std::vector<double>& cost, const std::vector<double>& error);

}  // namespace rs::report
