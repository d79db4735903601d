// Counterexample files: the steps of a counterexample as JSON (`flotilla plan verify --out DIR`
// writes them) and their replay on a fresh runtime (`flotilla plan replay PLAN TRACE`), which
// checks that the marking reached is the one the verifier reported.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/core/diagnostics.h"
#include "engine/verify/counterexample.h"

namespace flotilla::verify {

struct TraceFile {
  int boats = 0;
  std::string plan;      // the plan path as given to the verifier
  std::string property;  // which property it is a counterexample of
  std::string summary;
  std::vector<EnvironmentStep> steps;
  std::vector<std::string> marking;  // the marking the verifier says the steps reach
};

std::string write_trace(const spn::PlanLibrary& library, const TraceFile& trace);

// Reads a trace; problems go to `sink` with path:line:col (nullopt on errors). Event classes and
// field types are checked against `library`'s catalogue, boats against `trace.boats`.
std::optional<TraceFile> read_trace(const std::string& text, const std::string& path,
                                    const spn::PlanLibrary& library, DiagnosticSink& sink);

struct ReplayResult {
  std::vector<std::string> step_text;  // describe_step() of each step
  std::vector<std::string> marking;    // marking_lines() at the end
  bool matches = false;                // marking == trace.marking
  std::string records_jsonl;           // the runtime's records of the whole replay
};
ReplayResult replay_trace(std::shared_ptr<const spn::PlanLibrary> library, const TraceFile& trace);

}  // namespace flotilla::verify
