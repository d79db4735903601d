// Helpers for world tests: a temporary folder with a placeholder boat model, and loading
// scenario text there with the error diagnostics returned as one string.
#pragma once

#include <string>

#include "engine/world/scenario_loader.h"
#include "tests/support/temp_dir.h"

namespace flotilla::world::testing {

// A test_support::TempDir ("flotilla-world-...") that holds `boat.urdf`, a placeholder file: the
// scenario loader only checks that a model file exists.
class TempDir : public test_support::TempDir {
 public:
  TempDir();
};

// Loads `text` as the scenario file `name` in `dir`. Returns the formatted error diagnostics (one
// per line, warnings left out), or "" when the scenario loaded.
std::string load_errors(const TempDir& dir, const std::string& text,
                        const std::string& name = "s.yaml");
// The start of an error line at `line`:`col` of dir/name: "<path>:<line>:<col>: error: ".
std::string error_at(const TempDir& dir, int line, int col, const std::string& name = "s.yaml");
// The formatted warnings of a scenario that loads (fails the test when it does not).
std::string load_warnings(const TempDir& dir, const std::string& text,
                          const std::string& name = "s.yaml");

// A valid scenario header: format, a 100 x 100 m square lake (0..100) and `world_extra` appended
// to the world section (indented by the caller with two spaces).
std::string square_world(const std::string& world_extra = "");
// One boat 'a' at (50, 50) using boat.urdf.
inline const char* kOneBoat = "boats:\n  - {name: a, model: boat.urdf, position: [50, 50]}\n";

}  // namespace flotilla::world::testing
