// Scene state from trace records up to t.
#include "render/scene_state.h"

#include <algorithm>
#include <cmath>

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

SceneState make_scene_state(const sim::Trace& trace, double time_s, double trail_s) {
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
  const auto& boats = trace.header.boats;
  for (std::size_t i = 0; i < boats.size() && i < now.boats.size(); ++i) {
    BoatView b;
    b.name = boats[i].name;
    b.state = now.boats[i];
    b.state_text = mode_name(b.state.mode);
    b.colour = boat_colour(static_cast<int>(i));
    b.trail_begin = std::min(trail_begin, trail_end);
    b.trail_end = trail_end;
    s.boats.push_back(std::move(b));
  }
  auto boat_index = [&](const std::string& name) {
    for (std::size_t i = 0; i < boats.size(); ++i) {
      if (boats[i].name == name) return static_cast<int>(i);
    }
    return -1;
  };

  // Mission records up to t, in file order.
  const auto& locations = trace.header.world.locations;
  s.location_visitor.assign(locations.size(), -1);
  struct Incident {
    std::string name, boat;
    double index;
  };
  std::vector<Incident> incidents;
  for (const sim::TraceMissionEvent& m : trace.mission) {
    if (m.time_s > time_s) break;
    s.mission = true;
    if (m.kind == "location_visited") {
      long index = std::lround(m.value);
      if (index < 0 || index >= static_cast<long>(locations.size()) ||
          (!m.detail.empty() && locations[static_cast<std::size_t>(index)].name != m.detail)) {
        index = -1;
        for (std::size_t k = 0; k < locations.size(); ++k) {
          if (locations[k].name == m.detail) index = static_cast<long>(k);
        }
      }
      if (index >= 0) s.location_visitor[static_cast<std::size_t>(index)] = boat_index(m.boat);
    } else if (m.kind == "operator_action") {
      s.operator_clicks += static_cast<int>(std::lround(m.value));
      s.last_operator_action = m.boat.empty() ? m.detail : m.detail + " " + m.boat;
    } else if (m.kind == "incident_begin") {
      incidents.push_back({m.detail, m.boat, m.value});
    } else if (m.kind == "incident_end") {
      std::erase_if(incidents, [&](const Incident& x) {
        return x.name == m.detail && x.boat == m.boat && x.index == m.value;
      });
    } else if (m.kind == "boat_state") {
      const int b = boat_index(m.boat);
      if (b >= 0 && b < static_cast<int>(s.boats.size())) {
        s.boats[static_cast<std::size_t>(b)].state_text = m.detail;
      }
    } else if (m.kind == "plan_marking") {
      s.plan_places = m.places;
    } else if (m.kind == "plan_status") {
      static constexpr std::array<const char*, 3> kStatus = {"running", "completed", "aborted"};
      const long v = std::lround(m.value);
      const std::string status =
          v >= 0 && v < 3 ? kStatus[static_cast<std::size_t>(v)] : "status " + std::to_string(v);
      auto it = std::find_if(s.plans.begin(), s.plans.end(),
                             [&](const auto& p) { return p.first == m.detail; });
      if (it == s.plans.end()) {
        s.plans.emplace_back(m.detail, status);
      } else {
        it->second = status;
      }
    }
  }
  for (const Incident& x : incidents) {
    s.incidents.push_back(x.boat.empty() ? x.name : x.name + " " + x.boat);
  }
  return s;
}

}  // namespace flotilla::render
