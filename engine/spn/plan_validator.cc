// Structural checks of a parsed plan (the original editor's "assistant agents", plus the errors it
// missed): start and end places, transitions without input edges, criteria that cannot apply, and
// warnings for unreachable places, places without a way to an end, and moving boats without
// BatteryCritical handling.
#include <algorithm>
#include <deque>
#include <map>

#include "engine/spn/plan_loader.h"

namespace flotilla::spn {
namespace {

bool suppressed(const PlaceSpec& p, const char* id) {
  return std::find(p.suppressed.begin(), p.suppressed.end(), id) != p.suppressed.end();
}

bool uses(const TransitionSpec& t, Criterion c) {
  for (const InEdge& e : t.in_edges) {
    for (const InRequirement& r : e.requirements) {
      if (r.criterion == c && r.op != InOp::kNone) return true;
    }
  }
  for (const OutEdge& e : t.out_edges) {
    for (const OutRequirement& r : e.requirements) {
      if (r.criterion == c) return true;
    }
  }
  return false;
}

void check_start_and_end(const PlanModel& plan, DiagnosticSink& sink) {
  const SourceLocation file_start{plan.path, 1, 1};
  std::vector<const PlaceSpec*> starts;
  for (const PlaceSpec& p : plan.places) {
    if (p.is_start) starts.push_back(&p);
    if (p.is_start && p.is_end) {
      sink.error(p.where, "place '" + p.name + "' is both the start place and an end place");
    }
  }
  if (starts.empty()) {
    sink.error(file_start, "plan '" + plan.name + "' has no start place",
               "mark exactly one place with `start: true`");
  }
  for (std::size_t i = 1; i < starts.size(); ++i) {
    sink.error(starts[i]->where,
               "several start places: '" + starts[0]->name + "' and '" + starts[i]->name + "'",
               "a plan has exactly one start place");
  }
  if (plan.end_places.empty()) {
    sink.error(file_start, "plan '" + plan.name + "' has no end place",
               "mark at least one place with `end: true`");
  }
}

void check_transitions(const PlanModel& plan, DiagnosticSink& sink) {
  for (const TransitionSpec& t : plan.transitions) {
    if (t.in_edges.empty()) {
      sink.error(t.where, "transition '" + t.name + "' has no input edges",
                 "add `from: {PLACE: REQUIREMENT}`");
    }
    if (t.inputs.empty() && uses(t, Criterion::kRelevantToken)) {
      sink.error(t.where, "transition '" + t.name +
                              "' uses relevant tokens (RT) but has no input events to name them");
    }
    if (uses(t, Criterion::kSubMissionToken)) {
      const bool any_sub = std::any_of(t.in_places.begin(), t.in_places.end(), [&](int p) {
        return !plan.places[static_cast<std::size_t>(p)].submissions.empty();
      });
      if (!any_sub) {
        sink.error(t.where, "transition '" + t.name +
                                "' uses sub-mission tokens (SMT) but none of its input places has "
                                "a sub-mission");
      }
    }
  }
}

void warn_unreachable(const PlanModel& plan, DiagnosticSink& sink) {
  if (plan.start_place < 0) return;
  std::vector<bool> seen(plan.places.size(), false);
  std::deque<int> queue{plan.start_place};
  seen[static_cast<std::size_t>(plan.start_place)] = true;
  if (plan.join_place >= 0 && !seen[static_cast<std::size_t>(plan.join_place)]) {
    // Joining proxies enter there: it is reachable, and so is what follows.
    seen[static_cast<std::size_t>(plan.join_place)] = true;
    queue.push_back(plan.join_place);
  }
  while (!queue.empty()) {
    const int p = queue.front();
    queue.pop_front();
    for (int tid : plan.places[static_cast<std::size_t>(p)].out_transitions) {
      for (int q : plan.transitions[static_cast<std::size_t>(tid)].out_places) {
        if (!seen[static_cast<std::size_t>(q)]) {
          seen[static_cast<std::size_t>(q)] = true;
          queue.push_back(q);
        }
      }
    }
  }
  for (std::size_t i = 0; i < plan.places.size(); ++i) {
    const PlaceSpec& p = plan.places[i];
    if (!seen[i] && !suppressed(p, kWarnUnreachable)) {
      sink.warning(p.where, "place '" + p.name + "' is unreachable from the start place '" +
                                plan.places[static_cast<std::size_t>(plan.start_place)].name + "'");
    }
  }
}

void warn_no_end_path(const PlanLibrary& lib, const PlanModel& plan, DiagnosticSink& sink) {
  std::vector<bool> ok(plan.places.size(), false);
  std::deque<int> queue;
  for (std::size_t i = 0; i < plan.places.size(); ++i) {
    const PlaceSpec& p = plan.places[i];
    bool terminal = p.is_end || p.is_terminal;
    for (const OutputEventSpec& o : p.outputs) {
      const Builtin b = lib.catalogue->at(o.class_id).builtin;
      terminal = terminal || b == Builtin::kAbortMission || b == Builtin::kCompleteMission;
    }
    if (terminal) {
      ok[i] = true;
      queue.push_back(static_cast<int>(i));
    }
  }
  while (!queue.empty()) {
    const int p = queue.front();
    queue.pop_front();
    for (int tid : plan.places[static_cast<std::size_t>(p)].in_transitions) {
      for (int q : plan.transitions[static_cast<std::size_t>(tid)].in_places) {
        if (!ok[static_cast<std::size_t>(q)]) {
          ok[static_cast<std::size_t>(q)] = true;
          queue.push_back(q);
        }
      }
    }
  }
  for (std::size_t i = 0; i < plan.places.size(); ++i) {
    const PlaceSpec& p = plan.places[i];
    if (!ok[i] && !suppressed(p, kWarnNoEndPath)) {
      sink.warning(p.where, "place '" + p.name + "' has no path to an end place or an abort",
                   "tokens that reach it can never finish the plan");
    }
  }
}

void warn_battery(const PlanLibrary& lib, const PlanModel& plan, DiagnosticSink& sink) {
  const ClassId critical = lib.catalogue->find("BatteryCritical");
  const ClassId interrupt = lib.catalogue->find("ProxyInterruptReceived");
  for (const PlaceSpec& p : plan.places) {
    const OutputEventSpec* moving = nullptr;
    for (const OutputEventSpec& o : p.outputs) {
      if (lib.catalogue->at(o.class_id).moves_proxies) moving = &o;
    }
    if (!moving || suppressed(p, kWarnNoBatteryHandling)) continue;
    bool handled = false;
    for (int tid : p.out_transitions) {
      for (const InputEventSpec& in : plan.transitions[static_cast<std::size_t>(tid)].inputs) {
        handled = handled || in.class_id == critical || in.class_id == interrupt;
      }
    }
    if (!handled) {
      sink.warning(p.where,
                   "boats can be in place '" + p.name + "' (" +
                       lib.catalogue->at(moving->class_id).name +
                       ") without any BatteryCritical handling",
                   "add a transition on BatteryCritical or a proxy interrupt "
                   "(ProxyInterruptReceived), or `suppress: [no_battery_handling]`");
    }
  }
}

// R24 (review D11): a transition waiting for a reply class that no output event of its input
// places asks for can fire only on an unsolicited event, which the environment never sends.
void warn_unrequested_reply(const PlanLibrary& lib, const PlanModel& plan, DiagnosticSink& sink) {
  const EventCatalogue& cat = *lib.catalogue;
  std::map<ClassId, std::vector<std::string>> asked_by;  // reply class -> output classes
  for (std::size_t c = 0; c < cat.size(); ++c) {
    const EventClass& ec = cat.at(static_cast<ClassId>(c));
    for (const std::string& r : ec.replies) asked_by[cat.find(r)].push_back(ec.name);
  }
  for (const TransitionSpec& t : plan.transitions) {
    for (const InputEventSpec& in : t.inputs) {
      const EventClass& ec = cat.at(in.class_id);
      auto asked = asked_by.find(in.class_id);
      if (ec.observable || asked == asked_by.end()) continue;
      bool requested = false;
      bool quiet = false;
      for (int p : t.in_places) {
        const PlaceSpec& place = plan.places[static_cast<std::size_t>(p)];
        quiet = quiet || suppressed(place, kWarnUnrequestedReply);
        for (const OutputEventSpec& o : place.outputs) {
          const auto& replies = cat.at(o.class_id).replies;
          requested =
              requested || std::find(replies.begin(), replies.end(), ec.name) != replies.end();
        }
      }
      if (requested || quiet) continue;
      std::string askers;
      for (const std::string& a : asked->second) {
        if (!askers.empty()) askers += " or ";
        askers += a;
      }
      sink.warning(in.where_loc,
                   "transition '" + t.name + "' waits for " + ec.name +
                       ", but none of its input places sends " + askers,
                   "a reply matches the place whose output event it answers (R3); send that "
                   "event from an input place, or `suppress: [unrequested_reply]` on one");
    }
  }
}

}  // namespace

void validate_plan(const PlanLibrary& library, int plan_index, DiagnosticSink& sink) {
  const PlanModel& plan = library.plans[static_cast<std::size_t>(plan_index)];
  check_start_and_end(plan, sink);
  check_transitions(plan, sink);
  warn_unreachable(plan, sink);
  warn_no_end_path(library, plan, sink);
  warn_battery(library, plan, sink);
  warn_unrequested_reply(library, plan, sink);
}

}  // namespace flotilla::spn
