// Enumerates the environment's choices in a runtime state (environment.h). Replies speak for the
// boats the request was sent for (every subset of the sending entry's boats still in the place),
// or, for a request sent with no boat (an operator prompt, a ProxyInterrupt), for any subset of the
// team. Field values are the ones the listening transitions' `where:` filters ask for.
#include "engine/verify/environment.h"

#include <algorithm>
#include <map>
#include <set>

namespace flotilla::verify {
namespace {

using spn::ClassId;
using spn::InputEvent;
using spn::ProxyId;

using FieldChoice = std::map<std::string, spn::Value>;

// Every subset of `proxies` (ascending ids), the empty one first, in binary counting order.
std::vector<std::vector<ProxyId>> subsets(const std::vector<ProxyId>& proxies) {
  std::vector<std::vector<ProxyId>> out;
  const std::size_t n = proxies.size();
  for (std::size_t mask = 0; mask < (std::size_t{1} << n); ++mask) {
    std::vector<ProxyId> s;
    for (std::size_t i = 0; i < n; ++i) {
      if (mask & (std::size_t{1} << i)) s.push_back(proxies[i]);
    }
    out.push_back(std::move(s));
  }
  return out;
}

void add_field_choice(std::vector<FieldChoice>& choices, const spn::InputEventSpec& spec) {
  FieldChoice c(spec.where.begin(), spec.where.end());
  if (std::find(choices.begin(), choices.end(), c) == choices.end()) choices.push_back(c);
}

std::vector<ProxyId> all_proxies(const spn::RuntimeState& state) {
  std::vector<ProxyId> out;
  for (std::size_t p = 0; p < state.proxies.size(); ++p) out.push_back(static_cast<ProxyId>(p));
  return out;
}

// The output class an id of a place entry stands for: entry.outputs lists the place's output
// events in declaration order (enter_place, R13), then the return channels of the dynamic
// sub-missions it started; -1 for a channel.
ClassId class_of_output(const spn::PlaceSpec& place, const spn::PlaceEntry& entry,
                        spn::OutputId id) {
  for (std::size_t k = 0; k < entry.outputs.size(); ++k) {
    if (entry.outputs[k] != id) continue;
    return k < place.outputs.size() ? place.outputs[k].class_id : -1;
  }
  return -1;
}

// Whether some transition of the library has an input of this class (an observable reply such as
// BatteryCritical may be heard far from the place that subscribed to it).
bool listened_anywhere(const spn::PlanLibrary& library, ClassId input_class) {
  for (const spn::PlanModel& plan : library.plans) {
    for (const spn::TransitionSpec& t : plan.transitions) {
      for (const spn::InputEventSpec& in : t.inputs) {
        if (in.class_id == input_class) return true;
      }
    }
  }
  return false;
}

}  // namespace

bool is_observation_class(const spn::EventCatalogue& catalogue, ClassId input_class) {
  const spn::EventClass& ec = catalogue.at(input_class);
  if (ec.direction != spn::EventDirection::kInput) return false;
  if (ec.name == "CheckReturn" || ec.name == "TimerExpired") return false;
  if (ec.observable) return true;
  for (std::size_t c = 0; c < catalogue.size(); ++c) {
    const spn::EventClass& out = catalogue.at(static_cast<ClassId>(c));
    if (out.direction != spn::EventDirection::kOutput) continue;
    if (std::find(out.replies.begin(), out.replies.end(), ec.name) != out.replies.end()) {
      return false;
    }
  }
  return true;
}

std::vector<EnvironmentStep> environment_steps(const spn::PlanLibrary& library,
                                               const spn::RuntimeState& state,
                                               const std::vector<ClassId>& without) {
  auto excluded = [&](ClassId c) {
    return std::find(without.begin(), without.end(), c) != without.end();
  };
  const spn::EventCatalogue& cat = *library.catalogue;
  std::vector<EnvironmentStep> steps;
  auto add_event = [&](InputEvent ev) {
    EnvironmentStep st;
    st.event = std::move(ev);
    steps.push_back(std::move(st));
  };

  // Replies to live output events, in id order.
  std::vector<std::pair<spn::OutputId, spn::OutputInfo>> live(state.outputs.begin(),
                                                              state.outputs.end());
  std::sort(live.begin(), live.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [id, info] : live) {
    const spn::InstanceState& s = state.instances[info.instance - 1];
    if (s.status != spn::InstanceStatus::kRunning || info.entry == 0) continue;
    const spn::PlanModel& plan = library.plans[static_cast<std::size_t>(s.plan)];
    const spn::PlaceSpec& place = plan.places[static_cast<std::size_t>(info.place)];
    const spn::PlaceState& ps = s.places[static_cast<std::size_t>(info.place)];
    const spn::PlaceEntry* entry = nullptr;
    for (const spn::PlaceEntry& e : ps.entries) {
      if (e.id == info.entry) entry = &e;
    }
    if (!entry) continue;
    const ClassId out_class = class_of_output(place, *entry, id);
    if (out_class < 0) continue;
    // The boats the request was about and that are still there because of it (R4).
    std::vector<ProxyId> about;
    for (const spn::PlacedToken& t : ps.tokens) {
      if (t.token.kind == spn::TokenKind::kProxy && t.entry == info.entry) {
        about.push_back(t.token.proxy);
      }
    }
    std::sort(about.begin(), about.end());
    about.erase(std::unique(about.begin(), about.end()), about.end());
    const bool about_boats = !entry->proxies.empty();
    if (about_boats && about.empty()) continue;  // every boat it was sent for has left
    const auto proxy_choices = subsets(about_boats ? about : all_proxies(state));
    for (const std::string& reply : cat.at(out_class).replies) {
      if (reply == "TimerExpired") continue;  // time passing is the timer step below
      const ClassId rc = cat.find(reply);
      if (excluded(rc)) continue;
      auto slots = place.reply_slots.find(rc);
      if (slots == place.reply_slots.end()) continue;  // nobody hears it: no state change
      std::vector<FieldChoice> fields;
      for (auto [t, slot] : slots->second) {
        add_field_choice(
            fields,
            plan.transitions[static_cast<std::size_t>(t)].inputs[static_cast<std::size_t>(slot)]);
      }
      for (const FieldChoice& f : fields) {
        for (const auto& proxies : proxy_choices) {
          if (about_boats && proxies.empty()) continue;  // a reply about boats names one
          InputEvent ev;
          ev.class_name = reply;  // plan_instance stays 0: a reply is routed by its cause (R3)
          ev.cause = id;
          ev.relevant_proxies = proxies;
          ev.fields = f;
          add_event(std::move(ev));
        }
      }
    }
  }

  // Observations: classes the environment sends unsolicited that an armed transition hears.
  for (std::size_t c = 0; c < state.armed_by_class.size(); ++c) {
    const auto class_id = static_cast<ClassId>(c);
    if (state.armed_by_class[c].empty() || !is_observation_class(cat, class_id) ||
        excluded(class_id)) {
      continue;
    }
    std::vector<FieldChoice> fields;
    for (const spn::SlotKey& k : state.armed_by_class[c]) {
      const spn::InstanceState& s = state.instances[k.instance - 1];
      const spn::PlanModel& plan = library.plans[static_cast<std::size_t>(s.plan)];
      add_field_choice(fields, plan.transitions[static_cast<std::size_t>(k.transition)]
                                   .inputs[static_cast<std::size_t>(k.slot)]);
    }
    for (const FieldChoice& f : fields) {
      for (const auto& proxies : subsets(all_proxies(state))) {
        InputEvent ev;
        ev.class_name = cat.at(class_id).name;
        ev.relevant_proxies = proxies;
        ev.fields = f;
        add_event(std::move(ev));
      }
    }
  }

  if (!state.timers.empty()) {
    EnvironmentStep st;
    st.kind = EnvironmentStep::Kind::kTimer;
    st.time_s = state.timers.front().due_s;
    steps.push_back(std::move(st));
  }
  return steps;
}

void apply_step(spn::Runtime& runtime, const EnvironmentStep& step) {
  if (step.kind == EnvironmentStep::Kind::kTimer) {
    runtime.advance_to(step.time_s);
    return;
  }
  runtime.post(step.event);
  runtime.run_pending();
}

std::string describe_step(const spn::PlanLibrary& library, const spn::RuntimeState& before,
                          const EnvironmentStep& step) {
  if (step.kind == EnvironmentStep::Kind::kTimer) {
    std::string s = "time passes to ";
    s += spn::format_double(step.time_s);
    s += " s (TimerExpired";
    if (!before.timers.empty()) {
      s += " '";
      s += before.timers.front().name;
      s += "'";
    }
    s += ")";
    return s;
  }
  const InputEvent& ev = step.event;
  std::string s = ev.class_name;
  if (ev.cause != 0) {
    s += " reply to #";
    s += std::to_string(ev.cause);
    auto it = before.outputs.find(ev.cause);
    if (it != before.outputs.end()) {
      const spn::InstanceState& inst = before.instances[it->second.instance - 1];
      const spn::PlanModel& plan = library.plans[static_cast<std::size_t>(inst.plan)];
      const spn::PlaceSpec& place = plan.places[static_cast<std::size_t>(it->second.place)];
      for (const spn::PlaceEntry& e :
           inst.places[static_cast<std::size_t>(it->second.place)].entries) {
        if (e.id != it->second.entry) continue;
        const ClassId oc = class_of_output(place, e, ev.cause);
        if (oc >= 0) {
          s += " ";
          s += library.catalogue->at(oc).name;
        }
      }
      s += " (";
      s += plan.name;
      s += "/";
      s += place.name;
      s += ")";
    }
  } else {
    s += " (observation)";
  }
  s += " [";
  for (std::size_t i = 0; i < ev.relevant_proxies.size(); ++i) {
    if (i) s += " ";
    s += before.proxies[static_cast<std::size_t>(ev.relevant_proxies[i])];
  }
  s += "]";
  for (const auto& [name, value] : ev.fields) {
    s += " ";
    s += name;
    s += "=";
    s += value.type() == spn::ValueType::kString
             ? value.as_string()
             : spn::to_json(value,
                            [&](ProxyId q) { return before.proxies[static_cast<std::size_t>(q)]; });
  }
  return s;
}

std::vector<UnheardOutput> unheard_outputs(const spn::PlanLibrary& library) {
  const spn::EventCatalogue& cat = *library.catalogue;
  std::vector<UnheardOutput> out;
  for (std::size_t pl = 0; pl < library.plans.size(); ++pl) {
    const spn::PlanModel& plan = library.plans[pl];
    for (std::size_t p = 0; p < plan.places.size(); ++p) {
      for (const spn::OutputEventSpec& o : plan.places[p].outputs) {
        const spn::EventClass& ec = cat.at(o.class_id);
        if (ec.replies.empty()) continue;  // a command: the handlers consume it
        bool heard = false;
        for (const std::string& r : ec.replies) {
          const ClassId rc = cat.find(r);
          heard = heard || plan.places[p].reply_slots.count(rc) > 0 ||
                  (cat.at(rc).observable && listened_anywhere(library, rc));
        }
        if (!heard) out.push_back({static_cast<int>(pl), static_cast<int>(p), o.class_id});
      }
    }
  }
  return out;
}

}  // namespace flotilla::verify
