// The gridded current CSV: layout, any row order, comments, and every error with file:line:col.
#include "engine/world/grid_csv.h"

#include <gtest/gtest.h>

namespace flotilla::world {
namespace {

// The formatted errors of parsing `text` as g.csv ("" when it parsed).
std::string csv_errors(const std::string& text) {
  DiagnosticSink sink;
  auto grid = parse_grid_csv(text, "g.csv", sink);
  std::string out;
  for (const Diagnostic& d : sink.diagnostics()) out += (out.empty() ? "" : "\n") + d.format();
  EXPECT_EQ(grid.has_value(), out.empty());
  return out;
}

TEST(GridCsv, ParsesRowsInAnyOrderWithCommentsAndCrLf) {
  DiagnosticSink sink;
  auto g = parse_grid_csv(
      "# bay\r\nx_m, y_m, u_mps, v_mps\r\n\r\n10,20,1,2\r\n15,25,7,8\r\n15,20,3,4\r\n"
      "10,25,5,6\r\n",
      "g.csv", sink);
  ASSERT_TRUE(g) << (sink.diagnostics().empty() ? "" : sink.diagnostics()[0].format());
  EXPECT_EQ(g->nx, 2);
  EXPECT_EQ(g->ny, 2);
  EXPECT_EQ(g->origin_m, Vec2(10, 20));
  EXPECT_DOUBLE_EQ(g->spacing_m, 5.0);
  EXPECT_EQ(g->samples, (std::vector<Vec2>{{1, 2}, {3, 4}, {5, 6}, {7, 8}}));
  EXPECT_EQ(g->source_path, "g.csv");
}

TEST(GridCsvError, Empty) {
  EXPECT_EQ(csv_errors("# nothing\n"),
            "g.csv:1:1: error: the current grid file is empty\n"
            "  hint: write the header 'x_m,y_m,u_mps,v_mps' and one row per sample");
}

TEST(GridCsvError, WrongHeader) {
  EXPECT_EQ(csv_errors("x,y,u,v\n0,0,0,0\n"),
            "g.csv:1:1: error: expected the header 'x_m,y_m,u_mps,v_mps', got 'x,y,u,v'\n"
            "  hint: the first line that is not a comment names the columns");
}

TEST(GridCsvError, WrongNumberOfValues) {
  EXPECT_EQ(csv_errors("x_m,y_m,u_mps,v_mps\n0,0,1\n"),
            "g.csv:2:1: error: expected 4 values (x_m,y_m,u_mps,v_mps), got 3");
}

TEST(GridCsvError, NotANumberPointsAtTheColumn) {
  EXPECT_EQ(csv_errors("x_m,y_m,u_mps,v_mps\n0,0,0,0\n5, 0, fast,0\n"),
            "g.csv:3:7: error: u_mps must be a finite number, got 'fast'");
}

TEST(GridCsvError, RowsOnADiagonalAreTooLargeAGridNotABadAlloc) {
  std::string text = "x_m,y_m,u_mps,v_mps\n";
  for (int i = 0; i < 50000; ++i) text += std::to_string(i) + "," + std::to_string(i) + ",0,0\n";
  EXPECT_EQ(csv_errors(text),
            "g.csv:1:1: error: the grid spans 50000 x 50000 = 2500000000 samples, more than the "
            "4000000 a current grid may have\n"
            "  hint: its 50000 rows must give one sample for every (x_m, y_m) of a regular grid");
}

TEST(GridCsvError, ASpanThatOverflowsIsAnErrorNotAnOutOfRangeIndex) {
  EXPECT_EQ(csv_errors("x_m,y_m,u_mps,v_mps\n-1e308,0,0,0\n1e308,0,0,0\n-1e308,1,0,0\n"
                       "1e308,1,0,0\n"),
            "g.csv:2:1: error: x_m spans -1e+308 to 1e+308 m, too far for a grid");
}

TEST(GridCsvError, NonFiniteNumber) {
  EXPECT_EQ(csv_errors("x_m,y_m,u_mps,v_mps\n0,0,nan,0\n"),
            "g.csv:2:5: error: u_mps must be a finite number, got 'nan'");
}

TEST(GridCsvError, TooFewSamples) {
  EXPECT_EQ(csv_errors("x_m,y_m,u_mps,v_mps\n0,0,0,0\n5,0,0,0\n"),
            "g.csv:1:1: error: a current grid needs at least 2 x 2 samples, got 2 x 1");
}

TEST(GridCsvError, IrregularSpacing) {
  EXPECT_EQ(csv_errors("x_m,y_m,u_mps,v_mps\n0,0,0,0\n5,0,0,0\n12,0,0,0\n"
                       "0,6,0,0\n5,6,0,0\n12,6,0,0\n"),
            "g.csv:3:1: error: x_m = 5 is not on a regular grid: expected steps of 6 m from 0\n"
            "  hint: every row must lie on one rectangular grid of equally spaced samples");
}

TEST(GridCsvError, CellsNotSquare) {
  EXPECT_EQ(csv_errors("x_m,y_m,u_mps,v_mps\n0,0,0,0\n5,0,0,0\n0,10,0,0\n5,10,0,0\n"),
            "g.csv:1:1: error: grid spacing differs between x (5 m) and y (10 m)\n"
            "  hint: the grid cells must be square");
}

TEST(GridCsvError, DuplicateSample) {
  EXPECT_EQ(csv_errors("x_m,y_m,u_mps,v_mps\n0,0,0,0\n5,0,0,0\n0,5,0,0\n5,5,0,0\n0,0,1,1\n"),
            "g.csv:6:1: error: duplicate sample at (0, 0), first given on line 2");
}

TEST(GridCsvError, MissingSample) {
  EXPECT_EQ(csv_errors("x_m,y_m,u_mps,v_mps\n0,0,0,0\n5,0,0,0\n0,5,0,0\n10,5,0,0\n10,0,0,0\n"),
            "g.csv:1:1: error: the grid is missing 1 of its 6 samples, the first at (5, 5)\n"
            "  hint: give one row for every (x_m, y_m) of the 3 x 2 grid");
}

}  // namespace
}  // namespace flotilla::world
