// The plan's environment for the verifier: every input event the boats, services and operator may
// send in a runtime state (a nondeterministic choice each), and time passing to the next timer.
// docs/plan-verification.md ("The environment") says exactly which events are offered.
#pragma once

#include <string>
#include <vector>

#include "engine/spn/event.h"
#include "engine/spn/net.h"
#include "engine/spn/runtime.h"
#include "engine/spn/runtime_state.h"

namespace flotilla::verify {

struct EnvironmentStep {
  enum class Kind : unsigned char { kEvent, kTimer } kind = Kind::kEvent;
  spn::InputEvent event;  // kEvent: posted, then run_pending()
  double time_s = 0.0;    // kTimer: advance_to(time_s), which expires the next timer

  friend bool operator==(const EnvironmentStep&, const EnvironmentStep&) = default;
};

// A reply-expecting output event that no transition of its place listens for (a dropped event).
struct UnheardOutput {
  int plan = -1;
  int place = -1;
  spn::ClassId output_class = -1;
};

// The steps the environment can take in `state`, in a fixed order: replies to the live output
// events (id order), then observations (class order), then the next timer.
// Classes in `without` (input class ids) are never sent.
std::vector<EnvironmentStep> environment_steps(const spn::PlanLibrary& library,
                                               const spn::RuntimeState& state,
                                               const std::vector<spn::ClassId>& without = {});

// Applies one step to a runtime (usually just restored to the state the step was computed for).
void apply_step(spn::Runtime& runtime, const EnvironmentStep& step);

// One line: "ProxyPathCompleted reply to #7 ProxyExecutePath (clv_standard/execute) [boat0]".
std::string describe_step(const spn::PlanLibrary& library, const spn::RuntimeState& before,
                          const EnvironmentStep& step);

// Reply-expecting output classes of `library` that a place sends but none of its outgoing
// transitions listens for (static: the same for every state).
std::vector<UnheardOutput> unheard_outputs(const spn::PlanLibrary& library);

// Input classes the environment sends unsolicited (observations): those marked observable in the
// catalogue and those that are no output class's reply, except the runtime's own CheckReturn and
// TimerExpired.
bool is_observation_class(const spn::EventCatalogue& catalogue, spn::ClassId input_class);

}  // namespace flotilla::verify
