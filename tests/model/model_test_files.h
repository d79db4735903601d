// Helpers for model tests: in-memory test files (registered as builtin: files) and error capture.
#pragma once

#include <string>

#include "tests/support/builtin_files.h"

namespace flotilla::model::testing {

// Registers `text` as "builtin:test/<name>" and returns that path.
using test_support::add_builtin_file;

// what() of the LoadError that load_boat_model(path) throws, or "no error".
std::string load_error(const std::string& path);

// A minimal valid URDF; `link_body` replaces the default inside <link name="base">.
std::string urdf_with_link(const std::string& link_body, const std::string& sidecar = "boat.yaml");

// Registers the FLOTILLA_SOURCE_DIR files under models/ as builtin: files, like the CLI does.
void register_shipped_models();

}  // namespace flotilla::model::testing
