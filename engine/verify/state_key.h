// The identity of a runtime state for the plan verifier: canonical bytes of everything in a
// spn::RuntimeState that can change what the plan does next, with ids renamed to their rank (so two
// states that differ only in how many ids were used before are one state) and variable values and
// absolute time left out (docs/plan-verification.md, "What is abstracted").
#pragma once

#include <string>

#include "engine/spn/runtime_state.h"

namespace flotilla::verify {

// Equal keys <=> the states behave alike: same markings (with entries), received input events,
// armed transitions, live output events, sub-mission instances, task allocations and pending
// timers (relative to now). Not in the key: variable values, now_s, the id counters, retired
// instances.
// The bytes are binary (state_key.cc says how they are laid out).
std::string canonical_key(const spn::RuntimeState& state);
// The same into `out` (its capacity reused: no allocation once it is large enough).
void canonical_key(const spn::RuntimeState& state, std::string& out);

}  // namespace flotilla::verify
