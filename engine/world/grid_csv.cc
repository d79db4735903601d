// Reading and checking the CSV samples of a gridded current field.
#include "engine/world/grid_csv.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "engine/world/read_helpers.h"

namespace flotilla::world {
namespace {

constexpr double kTolerance_m = 1e-6;

struct Row {
  int line = 0;
  double x = 0, y = 0, u = 0, v = 0;
};

struct Field {
  std::string text;
  int column = 1;  // 1-based column of its first character
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

std::vector<Field> split(const std::string& line) {
  std::vector<Field> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::string raw = line.substr(start, comma == std::string::npos ? comma : comma - start);
    const std::size_t lead = raw.find_first_not_of(" \t");
    out.push_back(
        {trim(raw), static_cast<int>(start + (lead == std::string::npos ? 0 : lead)) + 1});
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

// The distinct values of one axis, sorted, merged within the tolerance.
std::vector<double> distinct(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  std::vector<double> out;
  for (double x : v) {
    if (out.empty() || x - out.back() > kTolerance_m) out.push_back(x);
  }
  return out;
}

// Checks that the distinct values are equally spaced; returns the spacing or nullopt.
std::optional<double> axis_spacing(const std::vector<double>& values, const std::vector<Row>& rows,
                                   bool is_x, const std::string& path, DiagnosticSink& sink) {
  const double step = (values.back() - values.front()) / static_cast<double>(values.size() - 1);
  if (!std::isfinite(step)) {  // e.g. -1e308 and 1e308: the span overflows
    sink.error({path, rows.front().line, 1},
               std::string(is_x ? "x_m" : "y_m") + " spans " + format_number(values.front()) +
                   " to " + format_number(values.back()) + " m, too far for a grid");
    return std::nullopt;
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double expected = values.front() + static_cast<double>(i) * step;
    if (std::abs(values[i] - expected) > kTolerance_m * std::max(1.0, std::abs(expected))) {
      const char* axis = is_x ? "x_m" : "y_m";
      auto row = std::find_if(rows.begin(), rows.end(), [&](const Row& r) {
        return std::abs((is_x ? r.x : r.y) - values[i]) <= kTolerance_m;
      });
      sink.error({path, row == rows.end() ? 0 : row->line, 1},
                 std::string(axis) + " = " + format_number(values[i]) +
                     " is not on a regular grid: expected steps of " + format_number(step) +
                     " m from " + format_number(values.front()),
                 "every row must lie on one rectangular grid of equally spaced samples");
      return std::nullopt;
    }
  }
  return step;
}

}  // namespace

std::optional<GridCurrent> parse_grid_csv(const std::string& text, const std::string& path,
                                          DiagnosticSink& sink) {
  std::vector<Row> rows;
  int header_line = 0;
  bool good = true;
  int line_no = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t nl = text.find('\n', pos);
    std::string line = text.substr(pos, nl == std::string::npos ? std::string::npos : nl - pos);
    pos = nl == std::string::npos ? text.size() + 1 : nl + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string t = trim(line);
    if (t.empty() || t.front() == '#') continue;
    const std::vector<Field> fields = split(line);
    if (header_line == 0) {
      header_line = line_no;
      std::string joined;
      for (const Field& f : fields) joined += (joined.empty() ? "" : ",") + f.text;
      if (joined != kGridCsvHeader) {
        sink.error({path, line_no, 1},
                   "expected the header '" + std::string(kGridCsvHeader) + "', got '" + t + "'",
                   "the first line that is not a comment names the columns");
        return std::nullopt;
      }
      continue;
    }
    if (fields.size() != 4) {
      sink.error({path, line_no, 1}, "expected 4 values (" + std::string(kGridCsvHeader) +
                                         "), got " + std::to_string(fields.size()));
      good = false;
      continue;
    }
    static const char* kNames[] = {"x_m", "y_m", "u_mps", "v_mps"};
    double values[4] = {0, 0, 0, 0};
    for (int i = 0; i < 4; ++i) {
      const std::string& s = fields[static_cast<std::size_t>(i)].text;
      char* end = nullptr;
      const double v = std::strtod(s.c_str(), &end);
      if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v)) {
        sink.error({path, line_no, fields[static_cast<std::size_t>(i)].column},
                   std::string(kNames[i]) + " must be a finite number, got '" + s + "'");
        good = false;
      }
      values[i] = v;
    }
    rows.push_back({line_no, values[0], values[1], values[2], values[3]});
  }
  if (header_line == 0) {
    sink.error({path, 1, 1}, "the current grid file is empty",
               "write the header '" + std::string(kGridCsvHeader) + "' and one row per sample");
    return std::nullopt;
  }
  if (!good) return std::nullopt;

  std::vector<double> xs, ys;
  for (const Row& r : rows) {
    xs.push_back(r.x);
    ys.push_back(r.y);
  }
  const std::vector<double> dx = distinct(xs), dy = distinct(ys);
  if (dx.size() < 2 || dy.size() < 2) {
    sink.error({path, header_line, 1}, "a current grid needs at least 2 x 2 samples, got " +
                                           std::to_string(dx.size()) + " x " +
                                           std::to_string(dy.size()));
    return std::nullopt;
  }
  auto sx = axis_spacing(dx, rows, true, path, sink);
  auto sy = axis_spacing(dy, rows, false, path, sink);
  if (!sx || !sy) return std::nullopt;
  if (std::abs(*sx - *sy) > kTolerance_m * std::max(1.0, *sx)) {
    sink.error({path, header_line, 1},
               "grid spacing differs between x (" + format_number(*sx) + " m) and y (" +
                   format_number(*sy) + " m)",
               "the grid cells must be square");
    return std::nullopt;
  }

  // Both axes have at most rows.size() values, so the product fits 64 bits; check it before the
  // grid is allocated (50 000 rows on a diagonal would ask for 2.5e9 samples).
  const std::size_t cells = dx.size() * dy.size();
  if (cells > kMaxGridSamples) {
    sink.error({path, header_line, 1},
               "the grid spans " + std::to_string(dx.size()) + " x " + std::to_string(dy.size()) +
                   " = " + std::to_string(cells) + " samples, more than the " +
                   std::to_string(kMaxGridSamples) + " a current grid may have",
               "its " + std::to_string(rows.size()) +
                   " rows must give one sample for every (x_m, y_m) of a regular grid");
    return std::nullopt;
  }

  GridCurrent grid;
  grid.source_path = path;
  grid.origin_m = Vec2(dx.front(), dy.front());
  grid.spacing_m = *sx;
  grid.nx = static_cast<int>(dx.size());
  grid.ny = static_cast<int>(dy.size());
  grid.samples.assign(cells, Vec2(0.0, 0.0));
  std::vector<int> line_of(cells, 0);
  for (const Row& r : rows) {
    const auto ix = static_cast<std::size_t>(std::lround((r.x - dx.front()) / *sx));
    const auto iy = static_cast<std::size_t>(std::lround((r.y - dy.front()) / *sx));
    const std::size_t k = iy * dx.size() + ix;
    if (line_of[k] != 0) {
      sink.error({path, r.line, 1}, "duplicate sample at " + format_point(Vec2(r.x, r.y)) +
                                        ", first given on line " + std::to_string(line_of[k]));
      good = false;
      continue;
    }
    line_of[k] = r.line;
    grid.samples[k] = Vec2(r.u, r.v);
  }
  const auto missing = static_cast<std::size_t>(std::count(line_of.begin(), line_of.end(), 0));
  if (good && missing > 0) {
    const std::size_t k =
        static_cast<std::size_t>(std::find(line_of.begin(), line_of.end(), 0) - line_of.begin());
    const Vec2 at(dx[k % dx.size()], dy[k / dx.size()]);
    sink.error({path, header_line, 1},
               "the grid is missing " + std::to_string(missing) + " of its " +
                   std::to_string(cells) + " samples, the first at " + format_point(at),
               "give one row for every (x_m, y_m) of the " + std::to_string(dx.size()) + " x " +
                   std::to_string(dy.size()) + " grid");
    good = false;
  }
  if (!good) return std::nullopt;
  return grid;
}

}  // namespace flotilla::world
