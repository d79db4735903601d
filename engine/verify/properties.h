// The properties a plan is verified for (docs/plan-verification.md), each with a verdict and, when
// it fails, the shortest counterexample: minimal, effective, bounded, deadlock-free, interrupts
// resumable, no dropped events.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "engine/verify/state_space.h"

namespace flotilla::verify {

enum class Verdict : unsigned char { kHolds, kFails, kUnknown };
const char* to_string(Verdict v);

struct PropertyResult {
  std::string name;  // "minimal", "effective", "bounded", "deadlock_free", ...
  Verdict verdict = Verdict::kUnknown;
  std::string summary;               // one line: why it holds or fails
  std::vector<std::string> details;  // e.g. the transitions that never fire, with file:line:col
  // The counterexample: the shortest path to `node` (then, when `edge` >= 0, that edge of it).
  int node = -1;
  int edge = -1;
  std::vector<std::pair<int, int>> places;       // (plan, place) to highlight
  std::vector<std::pair<int, int>> transitions;  // (plan, transition) to highlight
};

struct VerifyReport {
  std::vector<PropertyResult> properties;  // in the order above
  bool all_hold() const;
  const PropertyResult* find(const std::string& name) const;
};

VerifyReport check_properties(const StateSpace& space);

// The interrupt places of a plan: places with sub-missions, with the places their boats come from
// (the input places of the transitions into them, other than themselves).
struct InterruptPlace {
  int plan = -1;
  int place = -1;
  std::vector<int> sources;
};
std::vector<InterruptPlace> interrupt_places(const spn::PlanLibrary& library);

}  // namespace flotilla::verify
