// A recorded trace played back into frames (`flotilla render --trace`): the job's schedule over the
// trace, a frame at a time, with the stop request, progress and messages of the caller's
// JobControl, the same types a session::RunSession takes.
#pragma once

#include <string>

#include "engine/core/run_control.h"
#include "engine/sim/trace_format.h"
#include "render/render_job.h"

namespace flotilla::render {

// Reads `trace_path` (a relative model path that does not exist from here is looked for next to
// the trace, then among the built-in models) and renders it. Returns the exit status: 0; 2 bad
// input (the trace, --at outside it, an output that cannot be written, reported through
// `control`); 130 stopped, the video finalised with the frames so far.
int render_trace_file(const std::string& trace_path, const RenderJob& job,
                      const JobControl& control);

// The same for a trace in memory; `name` (its path) is what the messages call it.
int render_trace(const sim::Trace& trace, const std::string& name, const RenderJob& job,
                 const JobControl& control);

// The model paths of a trace recorded elsewhere, found from here (see render_trace_file).
void resolve_model_paths(const std::string& trace_path, sim::TraceHeader* header);

}  // namespace flotilla::render
