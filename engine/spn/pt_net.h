// Plain Place/Transition nets imported from PNML (the Model Checking Contest's P/T nets), and an
// explicit-state reachability analysis of them: the state-space check the original SAMI never had,
// validated against the contest's reference answers.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/diagnostics.h"

namespace flotilla::spn {

struct PtArc {
  int place = -1;
  int weight = 1;
};

struct PtTransition {
  std::string id;
  std::vector<PtArc> pre;   // tokens needed and consumed (read arcs appear in pre and post)
  std::vector<PtArc> post;  // tokens produced
};

struct PtNet {
  std::string name;
  std::vector<std::string> places;  // place ids
  std::vector<int> initial;         // initial marking per place
  std::vector<PtTransition> transitions;
};

// Parses a PNML document of net type ptnet. Problems (not XML, another net type, arcs naming
// unknown nodes, bad numbers) go to `sink` with `path:line:col`; returns nullopt on errors.
std::optional<PtNet> import_pnml(const std::string& text, const std::string& path,
                                 DiagnosticSink& sink);

struct PtAnalysis {
  bool complete = false;           // false when max_states was reached first
  std::uint64_t states = 0;        // reachable markings
  std::uint64_t edges = 0;         // (m, t, m') edges of the reachability graph
  int max_tokens_in_place = 0;     // max m(p)
  int max_tokens_per_marking = 0;  // max sum of m(p)
  bool deadlock = false;           // some reachable marking enables nothing
  bool quasi_live = false;         // every transition fires somewhere
  bool live = false;               // every bottom SCC enables every transition
  bool one_safe = false;           // every place <= 1 everywhere
  bool stable_marking = false;     // some place keeps its initial count everywhere
};

// Breadth-first exploration from the initial marking, in transition order.
PtAnalysis analyse(const PtNet& net, std::uint64_t max_states = 2'000'000);

}  // namespace flotilla::spn
