// In-memory files for the model tests.
#include "tests/model/model_test_files.h"

#include "engine/core/diagnostics.h"
#include "engine/model/boat_model.h"

namespace flotilla::model::testing {

std::string load_error(const std::string& path) {
  try {
    load_boat_model(path);
  } catch (const LoadError& e) {
    return e.what();
  }
  return "no error";
}

std::string urdf_with_link(const std::string& link_body, const std::string& sidecar) {
  return "<robot name=\"test\">\n"
         "  <flotilla sidecar=\"" +
         sidecar +
         "\"/>\n"
         "  <link name=\"base\">\n" +
         link_body +
         "  </link>\n"
         "</robot>\n";
}

void register_shipped_models() {
  static const bool done = [] {
    for (const char* rel :
         {"models/airboat/airboat.urdf", "models/airboat/airboat.yaml",
          "models/airboat/meshes/hull.obj", "models/airboat/meshes/fan_guard.obj",
          "models/airboat_twin/airboat_twin.urdf", "models/airboat_twin/airboat_twin.yaml"}) {
      test_support::register_source_file(rel);
    }
    return true;
  }();
  (void)done;
}

}  // namespace flotilla::model::testing
