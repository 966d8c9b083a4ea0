#include "report/plot.hpp"

#include <plplot/plstream.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>

namespace rs::report {

namespace {

// Palette (cmap0): 0 the white background, then the series colours.
constexpr int kPalette[][3] = {{255, 255, 255}, {0, 0, 0},     {31, 119, 180}, {214, 39, 40},
                               {44, 160, 44},   {255, 127, 14}, {148, 103, 189}, {140, 140, 140}};
constexpr int kColors = int(sizeof(kPalette) / sizeof(kPalette[0]));

// PLplot ends the process when it cannot open its file: make sure it can.
void check_writable(const std::string& path) {
  if (!std::ofstream(path, std::ios::binary | std::ios::trunc)) throw std::runtime_error("cannot write plot " + path);
}

// A PLplot stream for a PNG of width x height with the palette.
std::unique_ptr<plstream> open_png(const std::string& path, int width, int height) {
  auto stream = std::make_unique<plstream>();
  plstream& p = *stream;
  int r[kColors], g[kColors], b[kColors];
  for (int k = 0; k < kColors; ++k) r[k] = kPalette[k][0], g[k] = kPalette[k][1], b[k] = kPalette[k][2];
  p.scmap0(r, g, b, kColors);
  p.sdev("pngcairo");
  p.sfnam(path.c_str());
  p.spage(0, 0, width, height, 0, 0);
  p.init();
  return stream;
}

// Ends the plot (the file is written then) and checks that it was.
void close_png(std::unique_ptr<plstream>& stream, const std::string& path) {
  stream.reset();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec) || std::filesystem::file_size(path, ec) == 0)
    throw std::runtime_error("cannot write plot " + path);
}

}  // namespace

void write_stacked_bars_png(const std::string& path, const BarChart& chart) {
  const size_t nc = chart.categories.size(), ns = chart.segments.size();
  if (chart.values.size() != nc || chart.colors.size() != ns)
    throw std::invalid_argument("bar chart " + path + ": values or colours do not match the categories and segments");
  double top = 0.0;
  for (const auto& row : chart.values) {
    if (row.size() != ns) throw std::invalid_argument("bar chart " + path + ": a row has the wrong number of segments");
    double t = 0.0;
    for (double v : row) {
      if (!(v >= 0.0)) throw std::invalid_argument("bar chart " + path + ": a negative or NaN value");
      t += v;
    }
    top = std::max(top, t);
  }
  if (top == 0.0) top = 1.0;
  check_writable(path);
  auto stream = open_png(path, chart.width, chart.height);
  plstream& p = *stream;
  // Room on the left for the category names.
  p.adv(0);
  p.vpor(0.25, 0.95, 0.12, 0.80);
  p.wind(0.0, top * 1.02, 0.0, double(std::max<size_t>(nc, 1)));
  p.col0(1);
  p.box("bcnstg", 0.0, 0, "bc", 1.0, 0);
  p.lab(chart.xlabel.c_str(), "", "");
  p.mtex("t", 3.2, 0.5, 0.5, chart.title.c_str());
  for (size_t c = 0; c < nc; ++c) {
    const double y1 = double(nc - c) - 0.15, y0 = double(nc - c - 1) + 0.15;
    double x = 0.0;
    for (size_t k = 0; k < ns; ++k) {
      const double w = chart.values[c][k];
      if (w > 0.0) {
        PLFLT bx[4] = {x, x + w, x + w, x}, by[4] = {y0, y0, y1, y1};
        p.col0(std::clamp(chart.colors[k], 1, kColors - 1));
        p.fill(4, bx, by);
      }
      x += w;
    }
    p.col0(1);
    // The name left of its bar, right-aligned against the axis.
    p.mtex("lv", 0.8, (double(nc - c) - 0.5) / double(nc), 1.0, chart.categories[c].c_str());
  }
  // The legend above the bars, one entry per segment, left to right.
  for (size_t k = 0; k < ns; ++k) {
    p.col0(std::clamp(chart.colors[k], 1, kColors - 1));
    p.mtex("t", 1.0, double(k) / double(std::max<size_t>(ns, 1)), 0.0, chart.segments[k].c_str());
  }
  close_png(stream, path);
}

void write_loglog_png(const std::string& path, const Plot& plot) {
  check_writable(path);

  // The range of the positive values, widened to whole decades.
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  int dropped = 0;
  for (const Series& s : plot.series)
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!(s.x[i] > 0.0 && s.y[i] > 0.0)) {
        ++dropped;
        continue;
      }
      x0 = std::min(x0, s.x[i]), x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i]), y1 = std::max(y1, s.y[i]);
    }
  if (!(x0 <= x1)) x0 = 1.0, x1 = 10.0, y0 = 1.0, y1 = 10.0;  // nothing to show: an empty frame
  const double lx0 = std::floor(std::log10(x0)), lx1 = std::max(std::ceil(std::log10(x1)), lx0 + 1.0);
  const double ly0 = std::floor(std::log10(y0)), ly1 = std::max(std::ceil(std::log10(y1)), ly0 + 1.0);

  auto stream = open_png(path, plot.width, plot.height);
  plstream& p = *stream;
  p.col0(1);
  p.env(lx0, lx1, ly0, ly1, 0, 30);  // 30: both axes logarithmic, with a grid at the decades
  p.lab(plot.xlabel.c_str(), plot.ylabel.c_str(), plot.title.c_str());

  // Legend and notes, inside the top right corner, one line each.
  int line = 0;
  auto text = [&](const std::string& t, int color) {
    p.col0(color);
    p.mtex("t", -1.5 - 1.4 * line++, 0.98, 1.0, t.c_str());
  };
  for (const Series& s : plot.series) {
    std::vector<PLFLT> lx, ly;
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
      if (s.x[i] > 0.0 && s.y[i] > 0.0) lx.push_back(std::log10(s.x[i])), ly.push_back(std::log10(s.y[i]));
    p.col0(std::clamp(s.color, 1, kColors - 1));
    p.lsty(s.dashed ? 2 : 1);
    if (s.line && lx.size() > 1) p.line(int(lx.size()), lx.data(), ly.data());
    p.lsty(1);
    if (s.points && !lx.empty()) p.poin(int(lx.size()), lx.data(), ly.data(), 17);
    if (!s.label.empty()) text(s.label, std::clamp(s.color, 1, kColors - 1));
  }
  for (const std::string& n : plot.notes) text(n, 1);
  if (dropped) text(std::to_string(dropped) + " point(s) at 0 not shown", 7);
  close_png(stream, path);
}

}  // namespace rs::report
