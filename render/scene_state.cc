// Scene state from trace records up to t, applied by a cursor that moves forward.
#include "render/scene_state.h"

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <variant>

namespace flotilla::render {

Rgba boat_colour(int index) {
  static constexpr std::array<Rgba, 10> kPalette = {{{0.95f, 0.35f, 0.20f, 1.0f},
                                                     {0.20f, 0.65f, 0.95f, 1.0f},
                                                     {0.98f, 0.80f, 0.15f, 1.0f},
                                                     {0.55f, 0.85f, 0.25f, 1.0f},
                                                     {0.85f, 0.35f, 0.85f, 1.0f},
                                                     {0.15f, 0.85f, 0.75f, 1.0f},
                                                     {0.98f, 0.55f, 0.75f, 1.0f},
                                                     {0.60f, 0.45f, 0.95f, 1.0f},
                                                     {0.95f, 0.60f, 0.15f, 1.0f},
                                                     {0.90f, 0.90f, 0.90f, 1.0f}}};
  if (index >= 0 && index < static_cast<int>(kPalette.size())) {
    return kPalette[static_cast<std::size_t>(index)];
  }
  // HSV with the hue stepped by the golden ratio: neighbours stay far apart.
  const double h = std::fmod(0.13 + 0.618033988749895 * index, 1.0) * 6.0;
  const double s = 0.65, v = 0.95;
  const int sector = static_cast<int>(h);
  const double f = h - sector;
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r = v, g = t, b = p;
  switch (sector % 6) {
    case 0:
      r = v;
      g = t;
      b = p;
      break;
    case 1:
      r = q;
      g = v;
      b = p;
      break;
    case 2:
      r = p;
      g = v;
      b = t;
      break;
    case 3:
      r = p;
      g = q;
      b = v;
      break;
    case 4:
      r = t;
      g = p;
      b = v;
      break;
    default:
      r = v;
      g = p;
      b = q;
      break;
  }
  return {static_cast<float>(r), static_cast<float>(g), static_cast<float>(b), 1.0f};
}

std::string mode_name(int mode) {
  switch (mode) {
    case 0:
      return "idle";
    case 1:
      return "goto";
    case 2:
      return "path";
    case 3:
      return "station";
    default:
      return "mode " + std::to_string(mode);
  }
}

bool SceneStateCursor::follows(const sim::Trace& trace, double time_s) const {
  if (trace_ != &trace || time_s < time_s_ || next_ > trace.mission.size() ||
      next_event_ > trace.events.size()) {
    return false;
  }
  if (next_ == 0) return true;
  return last_ && *last_ == trace.mission[next_ - 1];
}

void SceneStateCursor::restart(const sim::Trace& trace) {
  trace_ = &trace;
  next_ = 0;
  next_event_ = 0;
  out_of_run_.clear();
  last_.reset();
  boat_names_.clear();
  for (const sim::TraceBoat& b : trace.header.boats) boat_names_.push_back(b.name);
  boat_state_.assign(boat_names_.size(), std::nullopt);
  location_visitor_.assign(trace.header.world.locations.size(), -1);
  incidents_.clear();
  operator_clicks_ = 0;
  last_operator_action_.clear();
  help_ = {};
  plans_.clear();
  plan_places_.clear();
}

int SceneStateCursor::boat_index(const std::string& name) const {
  for (std::size_t i = 0; i < boat_names_.size(); ++i) {
    if (boat_names_[i] == name) return static_cast<int>(i);
  }
  return -1;
}

void SceneStateCursor::apply(const sim::MissionRecord& m) {
  const auto& locations = trace_->header.world.locations;
  std::visit(
      [&](const auto& p) {
        using T = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<T, sim::LocationVisited>) {
          long index = p.world_index;
          if (index < 0 || index >= static_cast<long>(locations.size()) ||
              (!p.location.empty() &&
               locations[static_cast<std::size_t>(index)].name != p.location)) {
            index = -1;
            for (std::size_t k = 0; k < locations.size(); ++k) {
              if (locations[k].name == p.location) index = static_cast<long>(k);
            }
          }
          if (index >= 0) location_visitor_[static_cast<std::size_t>(index)] = boat_index(p.boat);
        } else if constexpr (std::is_same_v<T, sim::OperatorAction>) {
          operator_clicks_ += p.clicks;
          last_operator_action_ =
              p.boat.empty() ? sim::action_text(p) : sim::action_text(p) + " " + p.boat;
        } else if constexpr (std::is_same_v<T, sim::IncidentBegin>) {
          incidents_.push_back({p.incident, p.boat, p.number});
        } else if constexpr (std::is_same_v<T, sim::IncidentEnd>) {
          std::erase_if(incidents_, [&](const Incident& x) {
            return x.incident == p.incident && x.boat == p.boat && x.number == p.number;
          });
        } else if constexpr (std::is_same_v<T, sim::BoatStateChanged>) {
          const int b = boat_index(p.boat);
          if (b >= 0) boat_state_[static_cast<std::size_t>(b)] = sim::to_string(p.state);
        } else if constexpr (std::is_same_v<T, sim::PlanMarking>) {
          plan_places_ = p.places;
        } else if constexpr (std::is_same_v<T, sim::PlanStatusChanged>) {
          const std::string status = sim::to_string(p.status);
          auto it = std::find_if(plans_.begin(), plans_.end(),
                                 [&](const auto& x) { return x.first == p.plan; });
          if (it == plans_.end()) {
            plans_.emplace_back(p.plan, status);
          } else {
            it->second = status;
          }
        }
        if constexpr (std::is_base_of_v<sim::HelpRequestRef, T>) help_.any = true;
        if constexpr (std::is_same_v<T, sim::HelpJoined>) {
          help_.waiting.emplace_back(p.request, p.boat + " " + p.type);
        } else if constexpr (std::is_same_v<T, sim::HelpServed>) {
          ++help_.served;
          std::erase_if(help_.waiting, [&](const auto& w) { return w.first == p.request; });
        } else if constexpr (std::is_same_v<T, sim::HelpBalked>) {
          ++help_.balked;
        } else if constexpr (std::is_same_v<T, sim::HelpFailed>) {
          ++help_.failed;
        }
        // locations and spn records change nothing on screen.
      },
      m.payload);
}

SceneState SceneStateCursor::at(const sim::Trace& trace, double time_s, double trail_s) {
  if (!follows(trace, time_s)) restart(trace);
  time_s_ = time_s;
  // Mission records up to t, in file order, from where the last frame stopped.
  const std::size_t first = next_;
  while (next_ < trace.mission.size() && trace.mission[next_].time_s <= time_s) {
    apply(trace.mission[next_]);
    ++next_;
  }
  if (next_ != first) last_ = trace.mission[next_ - 1];
  // Capsizes and groundings up to t (the simulation's own events: with or without a mission).
  while (next_event_ < trace.events.size() && trace.events[next_event_].time_s <= time_s) {
    const sim::SimEvent& e = trace.events[next_event_++];
    if (e.boat < 0 || e.boat >= static_cast<int>(boat_names_.size())) continue;
    if (e.kind == sim::SimEventKind::kCapsized) out_of_run_.emplace_back(e.boat, "capsized");
    if (e.kind == sim::SimEventKind::kGrounded) out_of_run_.emplace_back(e.boat, "aground");
  }

  SceneState s;
  s.time_s = time_s;
  const sim::TraceSample now = sim::sample_at(trace, time_s);
  const auto& ss = trace.samples;
  auto first_at_or_after = [&](double t) {
    return static_cast<std::size_t>(
        std::lower_bound(ss.begin(), ss.end(), t,
                         [](const sim::TraceSample& a, double x) { return a.time_s < x; }) -
        ss.begin());
  };
  auto first_after = [&](double t) {
    return static_cast<std::size_t>(
        std::upper_bound(ss.begin(), ss.end(), t,
                         [](double x, const sim::TraceSample& a) { return x < a.time_s; }) -
        ss.begin());
  };
  const std::size_t trail_begin = first_at_or_after(time_s - trail_s);
  const std::size_t trail_end = first_after(time_s);
  for (std::size_t i = 0; i < boat_names_.size() && i < now.boats.size(); ++i) {
    BoatView b;
    b.name = boat_names_[i];
    b.state = now.boats[i];
    b.state_text = boat_state_[i] ? *boat_state_[i] : mode_name(b.state.mode);
    for (const auto& [boat, what] : out_of_run_) {
      if (boat == static_cast<int>(i)) b.state_text = what;
    }
    b.colour = boat_colour(static_cast<int>(i));
    b.trail_begin = std::min(trail_begin, trail_end);
    b.trail_end = trail_end;
    s.boats.push_back(std::move(b));
  }
  s.location_visitor = location_visitor_;
  for (const Incident& x : incidents_) {
    const std::string name = sim::to_string(x.incident);
    s.incidents.push_back(x.boat.empty() ? name : name + " " + x.boat);
  }
  for (const auto& [boat, what] : out_of_run_) {
    s.incidents.push_back(what + " " + boat_names_[static_cast<std::size_t>(boat)]);
  }
  s.operator_clicks = operator_clicks_;
  s.last_operator_action = last_operator_action_;
  if (help_.any) {
    s.help_queue = "help queue: ";
    s.help_queue += std::to_string(help_.waiting.size());
    s.help_queue += " waiting";
    std::string names;
    for (const auto& w : help_.waiting) {
      if (!names.empty()) names += ", ";
      names += w.second;
    }
    if (!names.empty()) {
      s.help_queue += " (";
      s.help_queue += names;
      s.help_queue += ")";
    }
    const std::pair<int, const char*> counts[] = {
        {help_.served, " served"}, {help_.balked, " balked"}, {help_.failed, " failed"}};
    for (const auto& [n, what] : counts) {
      s.help_queue += ", ";
      s.help_queue += std::to_string(n);
      s.help_queue += what;
    }
  }
  s.plans = plans_;
  s.plan_places = plan_places_;
  s.mission = next_ > 0;
  return s;
}

SceneState make_scene_state(const sim::Trace& trace, double time_s, double trail_s) {
  SceneStateCursor cursor;
  return cursor.at(trace, time_s, trail_s);
}

}  // namespace flotilla::render
