// The line chart with a shaded band: both files are written, the band is a translucent filled
// polygon in the SVG (absent without a band), and series of unequal sizes or negative bands are
// refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>

#include "engine/plot/charts.h"
#include "tests/support/temp_dir.h"

namespace flotilla::plot {
namespace {

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

LineChart curve(bool with_band) {
  LineChart c;
  c.title = "learning curve";
  c.x_label = "episode";
  c.y_label = "reward";
  LineSeries s;
  s.label = "oq";
  for (int i = 0; i < 50; ++i) {
    s.x.push_back(i * 100.0);
    s.y.push_back(-200.0 + 2.0 * i);
    if (with_band) s.band.push_back(5.0 + 0.1 * i);
  }
  c.series.push_back(s);
  c.x_marks.push_back(2150.0);
  return c;
}

TEST(LineChart, WritesPngAndSvgWithATranslucentBand) {
  test_support::TempDir dir;
  const std::string banded = dir.file("banded");
  const std::string plain = dir.file("plain");
  draw(curve(true), banded);
  draw(curve(false), plain);
  for (const std::string& stem : {banded, plain}) {
    EXPECT_GT(std::filesystem::file_size(stem + ".png"), 1000U) << stem;
    EXPECT_GT(std::filesystem::file_size(stem + ".svg"), 1000U) << stem;
  }
  // cairo writes the band's quarter opacity into the style of its filled polygon.
  const std::string with = read(banded + ".svg");
  const std::string without = read(plain + ".svg");
  EXPECT_TRUE(with.find("fill-opacity:0.25") != std::string::npos);
  EXPECT_TRUE(without.find("fill-opacity:0.25") == std::string::npos);
}

// cairo numbers its surfaces per process ("surface49"); everything else must be the same.
std::string without_surface_ids(std::string svg) {
  return std::regex_replace(svg, std::regex("surface[0-9]+"), "surface");
}

TEST(LineChart, DrawingIsReproducible) {
  test_support::TempDir dir;
  draw(curve(true), dir.file("a"));
  draw(curve(true), dir.file("b"));
  const std::string a = without_surface_ids(read(dir.file("a.svg")));
  const std::string b = without_surface_ids(read(dir.file("b.svg")));
  EXPECT_TRUE(a == b) << "the two drawings differ";
}

TEST(LineChart, RefusesSeriesOfUnequalSizesAndNegativeBands) {
  test_support::TempDir dir;
  LineChart c = curve(true);
  c.series[0].y.pop_back();
  EXPECT_THROW(draw(c, dir.file("x")), std::invalid_argument);
  c = curve(true);
  c.series[0].band[3] = -1.0;
  try {
    draw(c, dir.file("y"));
    FAIL() << "a negative band was drawn";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("series 'oq'"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("y.png")));
}

}  // namespace
}  // namespace flotilla::plot
