// In-memory files for the model tests.
#include "tests/model/model_test_files.h"

#include <deque>

#include "engine/core/diagnostics.h"
#include "engine/core/file_io.h"
#include "engine/model/boat_model.h"

namespace flotilla::model::testing {

std::string add_file(const std::string& name, const std::string& text) {
  static std::deque<std::string> storage;  // the registry keeps views: the bytes must stay alive
  storage.push_back(text);
  register_builtin_file("test/" + name, storage.back());
  return "builtin:test/" + name;
}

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
      static std::deque<std::string> storage;
      storage.push_back(read_file(std::string(FLOTILLA_SOURCE_DIR) + "/" + rel).value_or(""));
      register_builtin_file(rel, storage.back());
    }
    return true;
  }();
  (void)done;
}

}  // namespace flotilla::model::testing
