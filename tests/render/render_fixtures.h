// Shared fixtures of the render tests: the fixed small trace, a temporary folder, small options.
#pragma once

#include <filesystem>
#include <string>

#include "engine/sim/trace_format.h"
#include "render/renderer.h"

namespace flotilla::render::testing {

// tests/render/data/small.trace (two boats, 20 s, every mission record kind), with the boats'
// model paths made absolute.
sim::Trace small_trace();
std::string small_trace_path();

// 320x180, the given camera, HUD on.
RenderOptions small_options(const std::string& camera = "top");

// A fresh folder under the system's temporary folder, removed by the destructor.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

 private:
  std::filesystem::path dir_;
};

}  // namespace flotilla::render::testing
