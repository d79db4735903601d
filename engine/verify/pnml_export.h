// PNML (ISO/IEC 15909-2, P/T net type) export of plans whose semantics fit a Place/Transition net:
// one plan without sub-missions, generic tokens only, fixed counts (docs/plan-verification.md,
// "PNML export"). What does not fit is an error at the plan element that uses it.
#pragma once

#include <optional>
#include <string>

#include "engine/core/diagnostics.h"
#include "engine/spn/net.h"
#include "engine/spn/pt_net.h"

namespace flotilla::verify {

// The P/T net of the plan (places and transitions in plan order, ids "p_<place>",
// "t_<transition>"); nullopt, with errors in `sink`, when the plan does not fit.
std::optional<spn::PtNet> plan_as_pt_net(const spn::PlanLibrary& library, DiagnosticSink& sink);

// The PNML document of a P/T net (what spn::import_pnml reads back).
std::string to_pnml(const spn::PtNet& net);

}  // namespace flotilla::verify
