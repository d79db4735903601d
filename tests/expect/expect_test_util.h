// Shared helpers of the tests/expect tests: scenario files that include a test scenario of
// tests/expect/data and add an expect: section, written to a temporary folder.
#pragma once

#include <string>

#include "tests/support/source_paths.h"
#include "tests/support/temp_dir.h"

namespace flotilla::expect::testing {

inline std::string data_path(const std::string& name) {
  return test_support::source_dir() + "/tests/expect/data/" + name;
}

// "format / include: <base> / expect: / <expect_lines>": the expect: keys start on line 4.
inline std::string scenario_text(const std::string& base, const std::string& expect_lines,
                                 const std::string& extra = "") {
  std::string s = "format: flotilla-scenario/1\ninclude: ";
  s += data_path(base);
  s += "\nexpect:\n";
  s += expect_lines;
  s += extra;
  return s;
}

// Writes the scenario as `name` in `dir` and returns its path.
inline std::string write_scenario(const test_support::TempDir& dir, const std::string& name,
                                  const std::string& base, const std::string& expect_lines,
                                  const std::string& extra = "") {
  return dir.write(name, scenario_text(base, expect_lines, extra));
}

}  // namespace flotilla::expect::testing
