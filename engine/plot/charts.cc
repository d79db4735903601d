// The charts on PLplot (pngcairo and svgcairo devices): one plot stream per file, begun and ended
// here, so nothing of PLplot's state outlives a call.
#include "engine/plot/charts.h"

#include <plplot.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <stdexcept>

namespace flotilla::plot {
namespace {

constexpr int kColours[] = {9, 1, 3, 8, 13, 4};  // blue, red, green, brown, purple, aquamarine
constexpr const char* kSymbols[] = {"#(851)", "#(852)", "#(853)", "#(854)", "#(855)", "#(856)"};

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  void finish() {
    if (!std::isfinite(lo)) lo = 0.0, hi = 1.0;
    lo = std::min(lo, 0.0);
    const double pad = std::max(1e-9, (hi - lo) * 0.08);
    hi += pad;
    if (lo < 0.0) lo -= pad;
  }
};

// Draws with `body` into one file of the device ("pngcairo", "svgcairo").
void draw_file(const std::string& device, const std::string& path,
               const std::function<void()>& body) {
  plsstrm(0);
  plsdev(device.c_str());
  plsfnam(path.c_str());
  plspage(0.0, 0.0, 1000, 560, 0, 0);
  plscolbg(255, 255, 255);
  plscol0(15, 0, 0, 0);  // "white" (the default foreground on a white page) becomes black
  plinit();
  body();
  plend1();
  if (!std::filesystem::exists(path)) throw std::runtime_error("cannot write '" + path + "'");
}

void frame(const std::string& title, const std::string& y_label,
           const std::vector<std::string>& categories, const Range& r) {
  pladv(0);
  plvpor(0.1, 0.97, 0.25, 0.9);
  plwind(0.0, static_cast<double>(categories.size()) + 1.0, r.lo, r.hi);
  plcol0(15);
  plbox("bc", 0.0, 0, "bcnstgv", 0.0, 0);
  pllab("", y_label.c_str(), title.c_str());
  plschr(0.0, 0.75);
  for (std::size_t i = 0; i < categories.size(); ++i) {
    const double pos =
        (static_cast<double>(i) + 1.0) / (static_cast<double>(categories.size()) + 1.0);
    plmtex("b", 1.5, pos, 0.5, categories[i].c_str());
  }
  plschr(0.0, 1.0);
  if (r.lo < 0.0 && r.hi > 0.0) {
    const double x[] = {0.0, static_cast<double>(categories.size()) + 1.0};
    const double y[] = {0.0, 0.0};
    plline(2, x, y);
  }
}

void legend(const std::vector<std::string>& labels) {
  plschr(0.0, 0.8);
  for (std::size_t s = 0; s < labels.size(); ++s) {
    plcol0(kColours[s % 6]);
    const std::string text = std::string(kSymbols[s % 6]) + " " + labels[s];
    plmtex("b", 3.5 + 1.4 * static_cast<double>(s), 0.0, 0.0, text.c_str());
  }
  plschr(0.0, 1.0);
  plcol0(15);
}

double offset(std::size_t s, std::size_t n) {
  return n <= 1 ? 0.0 : -0.15 + 0.3 * static_cast<double>(s) / static_cast<double>(n - 1);
}

void body(const PointChart& c) {
  Range r;
  for (const PointSeries& s : c.series) {
    for (std::size_t i = 0; i < s.y.size(); ++i) {
      const double e = i < s.err.size() && std::isfinite(s.err[i]) ? s.err[i] : 0.0;
      r.add(s.y[i] - e);
      r.add(s.y[i] + e);
    }
  }
  r.finish();
  frame(c.title, c.y_label, c.categories, r);
  std::vector<std::string> labels;
  for (std::size_t s = 0; s < c.series.size(); ++s) {
    const PointSeries& ser = c.series[s];
    labels.push_back(ser.label);
    plcol0(kColours[s % 6]);
    for (std::size_t i = 0; i < ser.y.size() && i < c.categories.size(); ++i) {
      if (!std::isfinite(ser.y[i])) continue;
      const double x = static_cast<double>(i) + 1.0 + offset(s, c.series.size());
      const double y = ser.y[i];
      plstring(1, &x, &y, kSymbols[s % 6]);
      if (i < ser.err.size() && std::isfinite(ser.err[i]) && ser.err[i] > 0.0) {
        const double lo = y - ser.err[i];
        const double hi = y + ser.err[i];
        plerry(1, &x, &lo, &hi);
      }
    }
  }
  legend(labels);
}

void body(const StripChart& c) {
  Range r;
  for (const StripSeries& s : c.series) {
    for (const auto& sample : s.samples) {
      for (double v : sample) r.add(v);
    }
  }
  r.finish();
  frame(c.title, c.y_label, c.categories, r);
  std::vector<std::string> labels;
  for (std::size_t s = 0; s < c.series.size(); ++s) {
    const StripSeries& ser = c.series[s];
    labels.push_back(ser.label);
    plcol0(kColours[s % 6]);
    for (std::size_t i = 0; i < ser.samples.size() && i < c.categories.size(); ++i) {
      const auto& sample = ser.samples[i];
      if (sample.empty()) continue;
      const double x0 = static_cast<double>(i) + 1.0 + offset(s, c.series.size());
      for (std::size_t k = 0; k < sample.size(); ++k) {
        // A fixed spread (no randomness) keeps equal values apart and the files reproducible.
        const double x = x0 + 0.05 * (static_cast<double>(k % 5) - 2.0) / 2.0;
        plstring(1, &x, &sample[k], kSymbols[s % 6]);
      }
      std::vector<double> sorted = sample;
      std::sort(sorted.begin(), sorted.end());
      const double median = sorted.size() % 2 == 1
                                ? sorted[sorted.size() / 2]
                                : 0.5 * (sorted[sorted.size() / 2 - 1] + sorted[sorted.size() / 2]);
      const double xs[] = {x0 - 0.1, x0 + 0.1};
      const double ys[] = {median, median};
      plline(2, xs, ys);
    }
  }
  legend(labels);
}

void check(const LineChart& c) {
  for (const LineSeries& s : c.series) {
    if (s.y.size() != s.x.size() || (!s.band.empty() && s.band.size() != s.x.size())) {
      throw std::invalid_argument("line chart series '" + s.label +
                                  "': x, y and band must have one value per point");
    }
    for (double b : s.band) {
      if (!(b >= 0.0)) {
        throw std::invalid_argument("line chart series '" + s.label +
                                    "': a band half-width is negative or NaN");
      }
    }
  }
}

void body(const LineChart& c) {
  Range xr, yr;
  for (const LineSeries& s : c.series) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      const double b = s.band.empty() ? 0.0 : s.band[i];
      xr.add(s.x[i]);
      yr.add(s.y[i] - b);
      yr.add(s.y[i] + b);
    }
  }
  if (!std::isfinite(xr.lo)) xr.lo = 0.0, xr.hi = 1.0;
  if (xr.hi <= xr.lo) xr.hi = xr.lo + 1.0;
  // The y range follows the data (a learning curve's rewards need not straddle zero).
  if (!std::isfinite(yr.lo)) yr.lo = 0.0, yr.hi = 1.0;
  const double pad = std::max(1e-9, (yr.hi - yr.lo) * 0.08);
  yr.lo -= pad;
  yr.hi += pad;
  pladv(0);
  plvpor(0.1, 0.97, 0.25, 0.9);
  plwind(xr.lo, xr.hi, yr.lo, yr.hi);
  plcol0(15);
  plbox("bcnst", 0.0, 0, "bcnstgv", 0.0, 0);
  pllab(c.x_label.c_str(), c.y_label.c_str(), c.title.c_str());
  std::vector<std::string> labels;
  for (std::size_t s = 0; s < c.series.size(); ++s) {
    const LineSeries& ser = c.series[s];
    labels.push_back(ser.label);
    if (ser.x.empty()) continue;
    const int colour = kColours[s % 6];
    if (!ser.band.empty()) {
      // The band: one polygon along y + band and back along y - band, in the line's colour at
      // a quarter opacity (cmap0 entry 14 is free for it).
      PLINT r = 0, g = 0, b = 0;
      PLFLT alpha = 1.0;
      plgcol0a(colour, &r, &g, &b, &alpha);
      plscol0a(14, r, g, b, 0.25);
      std::vector<double> px, py;
      for (std::size_t i = 0; i < ser.x.size(); ++i) {
        px.push_back(ser.x[i]);
        py.push_back(ser.y[i] + ser.band[i]);
      }
      for (std::size_t i = ser.x.size(); i-- > 0;) {
        px.push_back(ser.x[i]);
        py.push_back(ser.y[i] - ser.band[i]);
      }
      plcol0(14);
      plfill(static_cast<PLINT>(px.size()), px.data(), py.data());
    }
    plcol0(colour);
    plwidth(2.0);
    plline(static_cast<PLINT>(ser.x.size()), ser.x.data(), ser.y.data());
    plwidth(1.0);
  }
  plcol0(15);
  pllsty(2);
  for (double m : c.x_marks) {
    const double x[] = {m, m};
    const double y[] = {yr.lo, yr.hi};
    plline(2, x, y);
  }
  pllsty(1);
  legend(labels);
}

template <typename Chart>
void draw_both(const Chart& chart, const std::string& stem) {
  draw_file("pngcairo", stem + ".png", [&] { body(chart); });
  draw_file("svgcairo", stem + ".svg", [&] { body(chart); });
}

}  // namespace

void draw(const PointChart& chart, const std::string& path_stem) {
  draw_both(chart, path_stem);
}
void draw(const StripChart& chart, const std::string& path_stem) {
  draw_both(chart, path_stem);
}
void draw(const LineChart& chart, const std::string& path_stem) {
  check(chart);
  draw_both(chart, path_stem);
}

}  // namespace flotilla::plot
