// Temporary folders and error capture for the world tests.
#include "tests/world/scenario_test_util.h"

#include <gtest/gtest.h>

#include "engine/core/diagnostics.h"

namespace flotilla::world::testing {

TempDir::TempDir() : test_support::TempDir("flotilla-world") {
  write("boat.urdf", "<robot name='placeholder'/>\n");
}

std::string load_errors(const TempDir& dir, const std::string& text, const std::string& name) {
  const std::string path = dir.write(name, text);
  try {
    load_scenario(path);
  } catch (const LoadError& e) {
    std::string out;
    for (const Diagnostic& d : e.diagnostics()) {
      if (d.severity != Severity::kError) continue;
      if (!out.empty()) out += '\n';
      out += d.format();
    }
    return out;
  }
  return "";
}

std::string load_warnings(const TempDir& dir, const std::string& text, const std::string& name) {
  const std::string path = dir.write(name, text);
  try {
    const ScenarioSpec s = load_scenario(path);
    std::string out;
    for (const Diagnostic& d : s.warnings) {
      if (!out.empty()) out += '\n';
      out += d.format();
    }
    return out;
  } catch (const LoadError& e) {
    ADD_FAILURE() << "unexpected load error:\n" << e.what();
    return "";
  }
}

std::string error_at(const TempDir& dir, int line, int col, const std::string& name) {
  return dir.file(name) + ":" + std::to_string(line) + ":" + std::to_string(col) + ": error: ";
}

std::string square_world(const std::string& world_extra) {
  return "format: flotilla-scenario/1\n"
         "world:\n"
         "  water: [[0, 0], [100, 0], [100, 100], [0, 100]]\n" +
         world_extra;
}

}  // namespace flotilla::world::testing
