// Shared fixtures of the render tests: the fixed small trace, small options, and the support
// library's temporary folder.
#pragma once

#include <string>

#include "engine/sim/trace_format.h"
#include "render/renderer.h"
#include "tests/support/temp_dir.h"

namespace flotilla::render::testing {

// tests/render/data/small.trace (two boats, 20 s, every mission record kind), with the boats'
// model paths made absolute.
sim::Trace small_trace();
std::string small_trace_path();

// 320x180, the given camera, HUD on.
RenderOptions small_options(const std::string& camera = "top");

// A temporary folder removed after the test.
using test_support::TempDir;

}  // namespace flotilla::render::testing
