// Counterexamples of failed properties: the shortest step sequence from the initial marking as
// text, the marking it reaches, and a Graphviz drawing of the plan at that marking with the
// offending places (or never-firing transitions) highlighted.
#pragma once

#include <string>
#include <vector>

#include "engine/spn/runtime.h"
#include "engine/verify/environment.h"
#include "engine/verify/properties.h"
#include "engine/verify/state_space.h"

namespace flotilla::verify {

struct Counterexample {
  std::vector<EnvironmentStep> steps;
  std::vector<std::string> step_text;  // describe_step() of each, in the state before it
  std::vector<std::string> marking;    // marking_lines() of the state reached
};

// nullopt-like: an empty Counterexample with no marking when the property has none.
bool has_counterexample(const PropertyResult& result);
Counterexample counterexample_of(const StateSpace& space, const PropertyResult& result);

// "clv_interrupts#1/execute: P:boat0 P:boat1", one line per marked place of each live instance
// (instance ids as the runtime numbers them), and "clv_interrupts#1: completed" for stopped ones.
std::vector<std::string> marking_lines(const spn::Runtime& runtime);

// The text block printed by `flotilla plan verify` for one failed property.
std::string counterexample_text(const Counterexample& cx);

// DOT of the root plan at the counterexample's marking, highlighted places in red (the root plan
// is drawn unless every highlighted place belongs to one sub-mission plan, then that plan).
std::string counterexample_dot(const StateSpace& space, const PropertyResult& result);

}  // namespace flotilla::verify
