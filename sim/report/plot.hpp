// Plots for the reports, drawn by PLplot (its C++ binding, cairo PNG driver):
// log-log scatter and line plots of measured series, one PNG each.
#pragma once

#include <string>
#include <vector>

namespace rs::report {

struct Series {
  std::string label;
  std::vector<double> x, y;  // points; only positive values can be shown on log axes
  int color = 1;             // index into the palette: 1 black, 2 blue, 3 red, 4 green, 5 orange, 6 purple
  bool line = true;          // join the points in order
  bool points = true;        // mark each point
  bool dashed = false;
};

struct Plot {
  std::string title, xlabel, ylabel;
  std::vector<Series> series;
  std::vector<std::string> notes;  // lines of text in the top right corner (a fitted slope, ...)
  int width = 900, height = 600;   // pixels
};

// A stacked bar chart: one horizontal bar per category (a unit), split into
// segments (busy, stalled, idle, ...) with a colour and a legend entry each.
struct BarChart {
  std::string title, xlabel;
  std::vector<std::string> categories;          // one bar each, top to bottom
  std::vector<std::string> segments;            // the legend, in stacking order
  std::vector<int> colors;                      // palette index per segment
  std::vector<std::vector<double>> values;      // values[category][segment], >= 0
  int width = 900, height = 600;
};

// Writes the chart, bars from 0 to the largest total. Throws
// std::runtime_error naming the path if it cannot be written, and
// std::invalid_argument if the values do not match the categories and segments.
void write_stacked_bars_png(const std::string& path, const BarChart& chart);

// Writes the plot with both axes logarithmic (decades spanning every
// positive value; points at or below zero are left out and counted in a
// note). Throws std::runtime_error naming the path if it cannot be written.
void write_loglog_png(const std::string& path, const Plot& plot);

}  // namespace rs::report
