// Plain Place/Transition nets imported from PNML (the Model Checking Contest's P/T nets), and an
// explicit-state reachability analysis of them: the state-space check the original SAMI never had,
// validated against the contest's reference answers.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/diagnostics.h"
#include "engine/core/run_control.h"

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

// What a long search reports now and then (every 65 536 explored states).
struct PtProgress {
  std::uint64_t states = 0;       // stored so far
  std::uint64_t explored = 0;     // of which expanded (the rest wait in the queue)
  std::uint64_t edges = 0;        // edges counted so far
  std::uint64_t store_bytes = 0;  // memory held by the state store
};

struct PtSearchOptions {
  std::uint64_t max_states = 100'000'000;  // stop (incomplete) rather than store more
  // Deadlock-preserving stubborn sets: only the reduced graph's states and edges and the deadlock
  // verdict mean anything.
  bool stubborn = false;
  // Hash compaction (pt_state_store.h): the table keeps 64-bit hashes instead of markings, so a
  // look-up is one cache miss instead of two, but two markings with one hash count as one. The
  // answers are what the states found prove (as for an incomplete search), never a FALSE that
  // needs every state; no Liveness pass.
  bool hash_compaction = false;
  // Decide Liveness by a second pass over the stored states (Tarjan's SCCs) when a deadlock or a
  // dead transition has not already decided it.
  bool liveness = true;
  const StopFlag* stop = nullptr;  // checked every 1 024 states: a stop gives what was found
  std::function<void(const PtProgress&)> progress;
};

struct PtAnalysis {
  bool complete = false;         // every reachable marking was stored and expanded
  bool interrupted = false;      // the stop flag ended the search (or the liveness pass)
  bool reduced = false;          // a stubborn-set search (states and edges of the reduced graph)
  bool hash_compaction = false;  // states and edges are lower bounds (see PtSearchOptions)
  double omission_bound = 0;     // hash compaction: P(some state was missed) <= this
  std::uint64_t states = 0;      // reachable markings (stored ones when not complete)
  std::uint64_t edges = 0;       // (m, t, m') edges of the reachability graph
  int max_tokens_in_place = 0;   // max m(p)
  std::int64_t max_tokens_per_marking = 0;  // max sum of m(p)
  bool deadlock = false;                    // some reachable marking enables nothing
  bool quasi_live = false;                  // every transition fires somewhere
  bool live = false;                        // every bottom SCC enables every transition
  bool live_known = false;                  // `live` was decided (not skipped or interrupted)
  bool one_safe = false;                    // every place <= 1 everywhere
  bool stable_marking = false;              // some place keeps its initial count everywhere
  // The state store: packed bytes per marking, memory held at the end, times the markings were
  // re-packed because a place outgrew its bits, memory of the liveness pass.
  int state_bytes = 0;
  std::uint64_t store_bytes = 0;
  int repacks = 0;
  std::uint64_t liveness_bytes = 0;
};

// Breadth-first exploration from the initial marking, in transition order, over packed markings
// (engine/spn/pt_state_store.h) with enabling updated incrementally from marking to marking.
PtAnalysis analyse(const PtNet& net, const PtSearchOptions& options);
PtAnalysis analyse(const PtNet& net, std::uint64_t max_states = 2'000'000);

// The contest's examinations as answers: TRUE/FALSE, or UNKNOWN when the search was incomplete
// and what it found so far proves nothing (a deadlock found is TRUE however far it got).
enum class PtVerdict { kFalse, kTrue, kUnknown };
struct PtContestAnswers {
  PtVerdict deadlock = PtVerdict::kUnknown;        // ReachabilityDeadlock
  PtVerdict liveness = PtVerdict::kUnknown;        // Liveness
  PtVerdict one_safe = PtVerdict::kUnknown;        // OneSafe
  PtVerdict quasi_liveness = PtVerdict::kUnknown;  // QuasiLiveness
  PtVerdict stable_marking = PtVerdict::kUnknown;  // StableMarking
};
PtContestAnswers contest_answers(const PtAnalysis& a);
const char* verdict_name(PtVerdict v);  // "TRUE", "FALSE", "UNKNOWN"

}  // namespace flotilla::spn
