// Reads a trace file back (for the renderer and for analysis). A truncated last line (a killed
// run) is ignored and reported in Trace::truncated; anything else malformed is a LoadError with the
// file and line.
#pragma once

#include <string>

#include "engine/sim/trace_format.h"

namespace flotilla::sim {

Trace read_trace(const std::string& path);
Trace parse_trace(const std::string& text, const std::string& path_for_messages);

}  // namespace flotilla::sim
