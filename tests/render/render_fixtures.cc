// Render test fixtures.
#include "tests/render/render_fixtures.h"

#include "engine/sim/trace_reader.h"
#include "tests/support/source_paths.h"

namespace flotilla::render::testing {

std::string small_trace_path() {
  return test_support::source_dir() + "/tests/render/data/small.trace";
}

sim::Trace small_trace() {
  sim::Trace t = sim::read_trace(small_trace_path());
  for (sim::TraceBoat& b : t.header.boats) {
    b.model_path = test_support::source_dir() + "/" + b.model_path;
  }
  return t;
}

RenderOptions small_options(const std::string& camera) {
  RenderOptions o;
  o.width = 320;
  o.height = 180;
  o.camera = parse_camera(camera);
  return o;
}

}  // namespace flotilla::render::testing
