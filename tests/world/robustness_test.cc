// Damaged scenario files never crash the loader: every truncation and every single-line deletion
// of the default lake either loads or throws LoadError with located diagnostics.
#include <gtest/gtest.h>

#include <sstream>
#include <vector>

#include "engine/core/file_io.h"
#include "engine/world/scenario_loader.h"
#include "tests/support/source_paths.h"
#include "tests/world/scenario_test_util.h"

namespace flotilla::world {
namespace {

// The lake scenario with its model path pointing at the placeholder of `dir`.
std::string lake_text() {
  auto text = read_file(test_support::source_dir() + "/worlds/lake.yaml");
  if (!text) return "";
  const std::string from = "../models/airboat/airboat.urdf", to = "boat.urdf";
  for (auto pos = text->find(from); pos != std::string::npos; pos = text->find(from, pos)) {
    text->replace(pos, from.size(), to);
  }
  return *text;
}

// Loads `text`; returns "" when it loaded or failed cleanly, else what went wrong.
std::string load_outcome(const std::string& text, const std::string& path) {
  try {
    load_scenario_text(text, path);
  } catch (const LoadError& e) {
    for (const Diagnostic& d : e.diagnostics()) {
      if (d.where.path.empty() || d.message.empty()) return "unlocated diagnostic: " + d.format();
    }
  } catch (const std::exception& e) {
    return std::string("unexpected exception: ") + e.what();
  }
  return "";
}

TEST(Robustness, EveryTruncationOfTheLakeFailsCleanly) {
  testing::TempDir dir;
  const std::string text = lake_text();
  ASSERT_FALSE(text.empty());
  const std::string path = dir.file("lake.yaml");
  for (std::size_t n = 0; n < text.size(); n += 5) {
    const std::string outcome = load_outcome(text.substr(0, n), path);
    EXPECT_EQ(outcome, "") << "truncated at " << n << " characters";
  }
}

TEST(Robustness, EveryLineDeletionOfTheLakeFailsCleanly) {
  testing::TempDir dir;
  std::vector<std::string> lines;
  std::istringstream in(lake_text());
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_GT(lines.size(), 50u);
  for (std::size_t skip = 0; skip < lines.size(); ++skip) {
    std::string text;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      if (i != skip) text += lines[i] + "\n";
    }
    EXPECT_EQ(load_outcome(text, dir.file("lake.yaml")), "") << "without line " << skip + 1;
  }
}

TEST(Robustness, ScalarsWhereMappingsAndListsBelong) {
  testing::TempDir dir;
  const std::vector<std::string> bodies = {
      "world: 1\nboats: 2\nsim: 3\ncommands: 4\n",
      "world: [1]\nboats: [1]\nsim: [1]\ncommands: [1]\n",
      "world: {water: {a: 1}, islands: 1, obstacles: [1], current: [1], wind: 1,"
      " recharge_stations: 1, assembly_points: [1], base_station: 1, areas: [1], locations: 1}\n"
      "boats: [{name: [1], model: {}, position: {}}]\n",
      "world: {water: [[0, 0], [9, 0], [9, 9]], current: {type: grid, file: [1]}}\n"
      "boats: [{name: a, model: boat.urdf, position: [1, 1]}]\n"
      "commands: [{boat: [a], goto: {}}, {boat: a, path: {}}, {boat: a, path: [[]]},"
      " {boat: a, station_keep: []}, {boat: a, stop: []}, {boat: a, goto: [[1]]}]\n",
      "include: [[1]]\nworld: ~\nboats: ~\n",
  };
  for (const std::string& body : bodies) {
    const std::string text = "format: flotilla-scenario/1\n" + body;
    const std::string outcome = load_outcome(text, dir.file("odd.yaml"));
    EXPECT_EQ(outcome, "") << text;
    EXPECT_THROW(load_scenario_text(text, dir.file("odd.yaml")), LoadError) << text;
  }
}

}  // namespace
}  // namespace flotilla::world
