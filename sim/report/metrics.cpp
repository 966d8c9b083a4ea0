#include "report/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace rs::report {

ImageError compare_with_ideal(const Frame& frame, const IdealFrame& ideal) {
  if (frame.width != ideal.width || frame.height != ideal.height)
    throw std::invalid_argument("compare_with_ideal: frame " + std::to_string(frame.width) + "x" +
                                std::to_string(frame.height) + " against ideal " + std::to_string(ideal.width) +
                                "x" + std::to_string(ideal.height));
  ImageError e;
  e.pixels = size_t(frame.width) * size_t(frame.height);
  double sq = 0.0, depth_sum = 0.0, sq_in = 0.0;
  for (size_t i = 0; i < e.pixels; ++i) {
    const bool ours = frame.ids[i] != 0, truth = ideal.centre_hit[i] != 0;
    e.coverage_missing += truth && !ours;
    e.coverage_extra += ours && !truth;
    for (int c = 0; c < 3; ++c) {
      const double got = double((frame.color[i] >> (8 * c)) & 0xFFu);
      const double want = 255.0 * ideal.centre_color[i][c];
      const double d = got - want;
      sq += d * d;
      if (ours && truth) sq_in += d * d;
      e.color_max = std::max(e.color_max, std::abs(d));
    }
    e.interior_pixels += ours && truth;
    if (ours && truth) {
      const double d = std::abs(double(frame.depth[i] & 0xFFFFFFu) - ideal.centre_depth[i]);
      ++e.depth_pixels;
      depth_sum += d;
      e.depth_max = std::max(e.depth_max, d);
    }
  }
  e.coverage_wrong = e.coverage_missing + e.coverage_extra;
  e.color_rmse = e.pixels ? std::sqrt(sq / double(3 * e.pixels)) : 0.0;
  e.interior_rmse = e.interior_pixels ? std::sqrt(sq_in / double(3 * e.interior_pixels)) : 0.0;
  e.psnr_db = e.color_rmse > 0.0 ? 20.0 * std::log10(255.0 / e.color_rmse) : INFINITY;
  e.depth_mean = e.depth_pixels ? depth_sum / double(e.depth_pixels) : 0.0;
  return e;
}

double loglog_slope(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<double> lx, ly;
  for (size_t i = 0; i < x.size() && i < y.size(); ++i)
    if (x[i] > 0.0 && y[i] > 0.0) lx.push_back(std::log10(x[i])), ly.push_back(std::log10(y[i]));
  if (lx.size() < 2) return NAN;
  const double n = double(lx.size());
  const double mx = std::accumulate(lx.begin(), lx.end(), 0.0) / n, my = std::accumulate(ly.begin(), ly.end(), 0.0) / n;
  double sxy = 0.0, sxx = 0.0;
  for (size_t i = 0; i < lx.size(); ++i) sxy += (lx[i] - mx) * (ly[i] - my), sxx += (lx[i] - mx) * (lx[i] - mx);
  return sxx > 0.0 ? sxy / sxx : NAN;
}

std::vector<size_t> pareto_front(const std::vector<double>& cost, const std::vector<double>& error) {
  std::vector<size_t> idx(std::min(cost.size(), error.size()));
  std::iota(idx.begin(), idx.end(), size_t(0));
  std::sort(idx.begin(), idx.end(), [&](size_t a, size_t b) {
    return cost[a] != cost[b] ? cost[a] < cost[b] : error[a] < error[b];
  });
  std::vector<size_t> front;
  double best = INFINITY;
  for (size_t i : idx)
    if (error[i] < best) {
      front.push_back(i);
      best = error[i];
    }
  return front;
}

}  // namespace rs::report
