// Three charts for experiment reports, each written as PNG and SVG through PLplot's cairo driver:
// values per category with error bars (e.g. the gain per configuration, ours beside the thesis'),
// the distribution of a sample per category and series (e.g. completion times per condition), and
// lines over a numeric x with a shaded band (e.g. a learning curve's mean +- SEM over seeds).
// Not thread-safe (PLplot keeps global state): draw from one thread.
#pragma once

#include <string>
#include <vector>

namespace flotilla::plot {

// One series of a point chart: y[i] at category i, with +-err[i] bars when err is not empty. A
// NaN y leaves the category out.
struct PointSeries {
  std::string label;
  std::vector<double> y, err;
};

struct PointChart {
  std::string title, y_label;
  std::vector<std::string> categories;
  std::vector<PointSeries> series;  // drawn side by side within each category
};

// One series of a strip chart: the sample of each category.
struct StripSeries {
  std::string label;
  std::vector<std::vector<double>> samples;  // per category
};

struct StripChart {
  std::string title, y_label;
  std::vector<std::string> categories;
  std::vector<StripSeries> series;
};

// One line of a line chart: y[i] at x[i], shaded between y[i] - band[i] and y[i] + band[i] when
// band is not empty (band has x's size then, and is >= 0).
struct LineSeries {
  std::string label;
  std::vector<double> x, y, band;
};

struct LineChart {
  std::string title, x_label, y_label;
  std::vector<LineSeries> series;
  std::vector<double> x_marks;  // dashed vertical lines (e.g. the episode of a switch)
};

// Writes `path_stem`.png and `path_stem`.svg. Throws std::runtime_error when a file cannot be
// written, std::invalid_argument when a line series' sizes differ or a band is negative or NaN.
void draw(const PointChart& chart, const std::string& path_stem);
void draw(const StripChart& chart, const std::string& path_stem);
void draw(const LineChart& chart, const std::string& path_stem);

}  // namespace flotilla::plot
