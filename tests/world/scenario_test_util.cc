// Temporary folders and error capture for the world tests.
#include "tests/world/scenario_test_util.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <vector>

#include "engine/core/diagnostics.h"

namespace flotilla::world::testing {

TempDir::TempDir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "flotilla_world_XXXXXX").string();
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  if (!mkdtemp(buf.data())) throw std::runtime_error("mkdtemp failed");
  path_ = buf.data();
  write("boat.urdf", "<robot name='placeholder'/>\n");
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::string TempDir::write(const std::string& name, const std::string& text) const {
  const std::filesystem::path p = std::filesystem::path(path_) / name;
  std::filesystem::create_directories(p.parent_path());
  std::ofstream out(p, std::ios::binary);
  out << text;
  return p.string();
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

std::string square_world(const std::string& world_extra) {
  return "format: flotilla-scenario/1\n"
         "world:\n"
         "  water: [[0, 0], [100, 0], [100, 100], [0, 100]]\n" +
         world_extra;
}

}  // namespace flotilla::world::testing
