// The gridded current file: a CSV with one row per sample `x_m,y_m,u_mps,v_mps` on a regular square
// grid (any row order), checked with file:line:col errors. Interpolation is the physics' job.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "engine/core/diagnostics.h"
#include "engine/world/world_spec.h"

namespace flotilla::world {

inline constexpr const char* kGridCsvHeader = "x_m,y_m,u_mps,v_mps";
// The most samples a grid may have (e.g. 2000 x 2000); checked before the grid is allocated.
inline constexpr std::size_t kMaxGridSamples = 4'000'000;

// Parses `text` (the contents of `path`) into a grid; nullopt after reporting errors.
std::optional<GridCurrent> parse_grid_csv(const std::string& text, const std::string& path,
                                          DiagnosticSink& sink);

}  // namespace flotilla::world
