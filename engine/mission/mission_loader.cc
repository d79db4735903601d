// Reads the `mission:` section of a scenario (through the same include chain as the world) and
// checks every name against the world and the team: plan files, boats, locations, areas, points.
#include "engine/mission/mission_loader.h"

#include <algorithm>
#include <set>
#include <stdexcept>

#include "engine/core/file_io.h"
#include "engine/core/rng.h"
#include "engine/mission/help_queue_loader.h"
#include "engine/planning/location_generator.h"
#include "engine/planning/path_planner.h"
#include "engine/spn/catalogue.h"
#include "engine/spn/plan_loader.h"
#include "engine/world/battery_limits.h"
#include "engine/world/include_loader.h"
#include "engine/world/read_helpers.h"
#include "engine/world/scenario_loader.h"
#include "engine/world/sim_limits.h"

namespace flotilla::mission {
namespace {

using world::Bound;
using world::LayeredMap;
using world::LayeredValue;

std::vector<std::string> names_of(const std::vector<world::NamedPoint>& points) {
  std::vector<std::string> out;
  for (const auto& p : points) out.push_back(p.name);
  return out;
}

// A point written as [x, y] or as the name of a named point of the world (any kind).
std::optional<Vec2> read_point(const YamlValue& v, const world::WorldSpec& w, DiagnosticSink& sink,
                               const std::string& what) {
  if (v.is_scalar()) {
    auto name = v.as_string(sink, what);
    if (!name) return std::nullopt;
    std::vector<std::string> known;
    for (const auto* list : {&w.locations, &w.assembly_points, &w.recharge_stations}) {
      for (const auto& p : *list) {
        if (p.name == *name) return p.position_m;
        known.push_back(p.name);
      }
    }
    sink.error(v.where(), what + ": unknown point '" + *name + "'", did_you_mean(*name, known));
    return std::nullopt;
  }
  return world::read_vec2(v, sink, what);
}

std::string plan_path(LayeredMap& m, const std::string& key, const std::string& fallback_rel,
                      const std::string& base_file) {
  LayeredValue v = m.get(key);
  std::string rel = fallback_rel;
  std::string base = base_file;
  if (v.defined()) {
    auto s = v.top().as_string(m.sink(), m.child(key));
    if (!s) return {};
    rel = *s;
    base = v.top().path();
  }
  const std::string path = resolve_relative(base, rel);
  if (!file_exists(path)) {
    m.sink().error(v.defined() ? v.where() : m.where(),
                   m.child(key) + ": plan file '" + rel + "' not found",
                   "resolved to '" + path + "'; paths are relative to the file that names them");
    return {};
  }
  return path;
}

void read_joins(const LayeredValue& v, const world::ScenarioSpec& s, DiagnosticSink& sink,
                MissionSpec& m) {
  std::vector<std::string> boats;
  for (const auto& b : s.boats) boats.push_back(b.name);
  if (!v.defined()) {
    for (const auto& b : s.boats) m.joins.push_back({b.name, 0.0});
    return;
  }
  std::set<std::string> seen;
  for (const YamlValue& e : v.top().elements(sink, "mission.join")) {
    LayeredMap jm(LayeredValue(e), sink, "mission.join entry");
    if (!jm.ok()) continue;
    JoinSpec j;
    auto name = jm.required_string("boat");
    j.time_s = jm.number("time_s", world::time_bounds(), 0.0);
    jm.finish();
    if (!name) continue;
    j.boat = *name;
    if (std::find(boats.begin(), boats.end(), j.boat) == boats.end()) {
      sink.error(jm.get("boat").where(), "mission.join: unknown boat '" + j.boat + "'",
                 did_you_mean(j.boat, boats));
      continue;
    }
    if (!seen.insert(j.boat).second) {
      sink.error(jm.get("boat").where(), "mission.join: boat '" + j.boat + "' joins twice");
      continue;
    }
    m.joins.push_back(j);
  }
  std::stable_sort(m.joins.begin(), m.joins.end(),
                   [](const JoinSpec& a, const JoinSpec& b) { return a.time_s < b.time_s; });
}

void read_locations(const LayeredValue& v, world::ScenarioSpec& s, DiagnosticSink& sink,
                    MissionSpec& m, double clearance_m) {
  world::WorldSpec& w = s.world;
  auto all = [&] {
    for (std::size_t i = 0; i < w.locations.size(); ++i) m.locations.push_back(static_cast<int>(i));
  };
  if (!v.defined()) {
    all();
    return;
  }
  const YamlValue& top = v.top();
  if (top.is_scalar()) {
    auto word = top.as_string(sink, "mission.locations");
    if (word && *word == "all") {
      all();
    } else if (word) {
      sink.error(top.where(),
                 "mission.locations must be 'all', a list of location names or "
                 "{random: N}, got '" +
                     *word + "'");
    }
    return;
  }
  if (top.is_sequence()) {
    const std::vector<std::string> known = names_of(w.locations);
    std::set<int> seen;
    for (const YamlValue& e : top.elements(sink, "mission.locations")) {
      auto name = e.as_string(sink, "mission.locations entry");
      if (!name) continue;
      auto it = std::find(known.begin(), known.end(), *name);
      if (it == known.end()) {
        sink.error(e.where(), "mission.locations: unknown location '" + *name + "'",
                   did_you_mean(*name, known));
        continue;
      }
      const int index = static_cast<int>(it - known.begin());
      if (!seen.insert(index).second) {
        sink.error(e.where(), "mission.locations: location '" + *name + "' is listed twice");
        continue;
      }
      m.locations.push_back(index);
    }
    return;
  }
  LayeredMap rm(v, sink, "mission.locations");
  if (!rm.ok()) return;
  auto count = rm.required_integer("random", world::count_bounds(1));
  const double spacing = world::read_bounded(rm, "min_spacing_m", Bound::kPositive, 10.0);
  const std::string region_name = rm.optional_string("area", "");
  std::vector<std::string> areas;
  for (const auto& a : w.areas) areas.push_back(a.name);
  auto find_area = [&](const std::string& name, const SourceLocation& where,
                       const std::string& what) -> const Polygon* {
    for (const auto& a : w.areas) {
      if (a.name == name) return &a.polygon;
    }
    sink.error(where, what + ": unknown area '" + name + "'", did_you_mean(name, areas));
    return nullptr;
  };
  // regions: [{area, count}]: that many of the locations inside each area, the rest anywhere.
  std::vector<std::pair<const Polygon*, int>> regions;
  long long in_regions = 0;
  if (LayeredValue rv = rm.get("regions"); rv.defined()) {
    for (const YamlValue& e : rv.top().elements(sink, "mission.locations.regions")) {
      LayeredMap em(LayeredValue(e), sink, "mission.locations.regions entry");
      if (!em.ok()) continue;
      auto name = em.required_string("area");
      auto n = em.required_integer("count", world::count_bounds(1));
      em.finish();
      if (!name || !n) continue;
      const Polygon* poly =
          find_area(*name, em.get("area").where(), "mission.locations.regions entry.area");
      if (!poly) continue;
      regions.emplace_back(poly, static_cast<int>(*n));
      in_regions += *n;
    }
    if (count && in_regions > *count) {
      std::string message = "mission.locations.regions ask for ";  // piece by piece: PR 105651
      message += std::to_string(in_regions);
      message += " locations, more than random: ";
      message += std::to_string(*count);
      sink.error(rv.where(), message);
    }
    if (!region_name.empty()) {
      sink.error(rv.where(), "mission.locations: give area or regions, not both");
    }
  }
  rm.finish();
  if (!count) return;
  const Polygon* region = nullptr;
  if (!region_name.empty()) {
    region = find_area(region_name, rm.get("area").where(), "mission.locations.area");
    if (!region) return;
  }
  if (sink.has_errors()) return;  // the world may be broken: do not place points in it
  RngStream rng(derive_seed(s.sim.seed, "mission/locations"));
  const planning::PathPlanner planner(w, planning::PlannerOptions{clearance_m});
  std::vector<Vec2> points;
  try {
    planning::LocationRequest request;
    request.count = static_cast<int>(*count);
    request.min_spacing_m = spacing;
    if (region) request.region = *region;
    if (!s.boats.empty()) request.reachable_from = s.boats.front().position_m;
    if (regions.empty()) {
      points = planning::generate_locations(planner, request, rng);
    } else {
      // One location at a time from the same stream, each kept when it is min_spacing_m from
      // those kept before (across regions).
      regions.emplace_back(nullptr, static_cast<int>(*count - in_regions));
      for (const auto& [poly, n] : regions) {
        planning::LocationRequest one = request;
        one.count = 1;
        one.region = poly ? std::optional<Polygon>(*poly) : std::nullopt;
        for (int k = 0; k < n; ++k) {
          bool placed = false;
          for (int attempt = 0; attempt < request.max_tries_per_location && !placed; ++attempt) {
            const Vec2 p = planning::generate_locations(planner, one, rng).front();
            placed = std::all_of(points.begin(), points.end(),
                                 [&](const Vec2& q) { return (p - q).norm() >= spacing; });
            if (placed) points.push_back(p);
          }
          if (!placed) {
            std::string message = "cannot place ";  // piece by piece: GCC PR 105651
            message += std::to_string(*count);
            message += " locations at least ";
            message += format_number(spacing);
            message += " m apart with the regions asked: placed ";
            message += std::to_string(points.size());
            throw std::invalid_argument(message);
          }
        }
      }
    }
  } catch (const std::invalid_argument& e) {
    sink.error(rm.get("random").where(), std::string("mission.locations: ") + e.what(),
               "lower the count or min_spacing_m");
    return;
  }
  for (const Vec2& p : points) {
    world::NamedPoint np;
    // Appended, not `"R" + std::to_string(...)`: that trips GCC 12's bogus -Wrestrict (PR 105651).
    np.name = "R";
    np.name += std::to_string(w.locations.size() + 1);
    np.position_m = p;
    np.where = rm.get("random").where();
    m.locations.push_back(static_cast<int>(w.locations.size()));
    w.locations.push_back(np);
  }
}

void read_allocation(const LayeredValue& v, DiagnosticSink& sink, MissionSpec& ms) {
  if (!v.defined()) return;
  LayeredMap m(v, sink, "mission.allocation");
  if (!m.ok()) return;
  ms.allocation_bid =
      m.choice<planning::AuctionBid>("bid", "bid",
                                     {{"cost_increase", planning::AuctionBid::kCostIncrease},
                                      {"total_cost", planning::AuctionBid::kTotalCost}})
          .value_or(ms.allocation_bid);
  ms.allocation_order =
      m.choice<planning::AuctionOrder>("order", "order",
                                       {{"input", planning::AuctionOrder::kInputOrder},
                                        {"cheapest_first", planning::AuctionOrder::kCheapestFirst}})
          .value_or(ms.allocation_order);
  m.finish();
}

void read_operator(const LayeredValue& v, DiagnosticSink& sink, OperatorSpec& op) {
  if (!v.defined()) return;
  LayeredMap m(v, sink, "mission.operator");
  if (!m.ok()) return;
  op.reaction_delay_s = m.number("reaction_delay_s", world::time_bounds(), 0.0);
  const Bounds clicks = world::count_bounds(0);
  op.clicks_per_point = m.int_value("clicks_per_point", clicks, op.clicks_per_point);
  op.clicks_per_boat = m.int_value("clicks_per_boat", clicks, op.clicks_per_boat);
  op.clicks_per_button = m.int_value("clicks_per_button", clicks, op.clicks_per_button);
  m.finish();
}

// `[start, end]` with lo <= start < end <= hi, or nullopt after an error at the value.
std::optional<std::pair<double, double>> read_window(const LayeredValue& v, DiagnosticSink& sink,
                                                     const std::string& what, double hi,
                                                     const char* hi_text) {
  auto w = v.top().as_vector(sink, what, 2);
  if (!w) return std::nullopt;
  if (!((*w)[0] >= 0.0 && (*w)[1] > (*w)[0] && (*w)[1] <= hi)) {
    std::string message = what;
    message += " must be [start, end] with 0 <= start < end <= ";
    message += hi_text;
    sink.error(v.where(), message);
    return std::nullopt;
  }
  return std::pair{(*w)[0], (*w)[1]};
}

// The seconds window `window_s` or the progress window `at_progress` (one of the two) of an
// incident: sets start, end and at_progress; false when neither is given.
bool read_incident_window(LayeredMap& m, double& start, double& end, bool& at_progress) {
  LayeredValue seconds = m.get("window_s");
  LayeredValue progress = m.get("at_progress");
  if (seconds.defined() && progress.defined()) {
    m.sink().error(progress.where(), m.what() + ": give window_s or at_progress, not both",
                   "window_s is in seconds of the run, at_progress in fractions of the "
                   "locations visited");
    return true;
  }
  if (seconds.defined()) {
    if (auto w =
            read_window(seconds, m.sink(), m.child("window_s"), world::kMaxDuration_s, "1e+07")) {
      start = w->first;
      end = w->second;
    }
    return true;
  }
  if (progress.defined()) {
    if (auto w =
            read_window(progress, m.sink(), m.child("at_progress"), kMaxProgressWindow, "0.95")) {
      start = w->first;
      end = w->second;
      at_progress = true;
    }
    return true;
  }
  return false;
}

void read_battery_keys(LayeredMap& m, BatteryOverride& b) {
  auto opt = [&](const char* key, const Bounds& bounds, std::optional<double>& out) {
    if (auto x = m.number(key, bounds)) out = *x;
  };
  opt("capacity", world::battery_capacity_bounds(), b.capacity);
  opt("units_per_m", world::battery_units_per_m_bounds(), b.units_per_m);
  opt("interval_s", world::period_bounds(), b.interval_s);
  opt("noise", world::battery_noise_bounds(), b.noise);
  opt("low_fraction", world::fraction_bounds(), b.low_fraction);
  opt("critical_fraction", world::fraction_bounds(), b.critical_fraction);
  b.where = m.get("critical_fraction").defined() ? m.get("critical_fraction").where() : m.where();
  if (b.low_fraction && b.critical_fraction && *b.critical_fraction > *b.low_fraction) {
    m.sink().error(m.get("critical_fraction").where(),
                   m.child("critical_fraction") + " (" + format_number(*b.critical_fraction) +
                       ") must not exceed " + m.child("low_fraction") + " (" +
                       format_number(*b.low_fraction) + ")");
  }
}

void read_battery(const LayeredValue& v, const world::ScenarioSpec& s, DiagnosticSink& sink,
                  MissionSpec& ms) {
  if (!v.defined()) return;
  LayeredMap m(v, sink, "mission.battery");
  if (!m.ok()) return;
  read_battery_keys(m, ms.battery);
  if (LayeredValue boats = m.get("boats"); boats.defined()) {
    LayeredMap bm(boats, sink, "mission.battery.boats");
    if (bm.ok()) {
      std::vector<std::string> names;
      for (const auto& b : s.boats) names.push_back(b.name);
      for (const std::string& name : names) {
        LayeredValue one = bm.get(name);
        if (!one.defined()) continue;
        LayeredMap om(one, sink, "mission.battery.boats." + name);
        if (!om.ok()) continue;
        BatteryOverride b = ms.battery;
        read_battery_keys(om, b);
        om.finish();
        ms.boat_batteries.emplace_back(name, b);
      }
      bm.finish();  // an unknown key here is a boat the scenario does not have
    }
  }
  m.finish();
}

void read_incidents(const LayeredValue& v, const world::ScenarioSpec& s, DiagnosticSink& sink,
                    MissionSpec& ms) {
  if (!v.defined()) return;
  LayeredMap m(v, sink, "mission.incidents");
  if (!m.ok()) return;
  if (LayeredValue a = m.get("general_alarm"); a.defined()) {
    LayeredMap am(a, sink, "mission.incidents.general_alarm");
    if (am.ok()) {
      GeneralAlarmSpec& g = ms.alarms;
      g.count = am.int_value("count", world::count_bounds(0), 1);
      g.duration_s = am.number("duration_s", world::period_bounds(), g.duration_s);
      g.gap_s = am.number("gap_s", world::time_bounds(), g.gap_s);
      read_incident_window(am, g.window_start_s, g.window_end_s, g.at_progress);
      am.finish();
    }
  }
  if (LayeredValue p = m.get("battery_pullout"); p.defined()) {
    LayeredMap pm(p, sink, "mission.incidents.battery_pullout");
    if (pm.ok()) {
      ms.pullout.enabled = true;
      ms.pullout.where = pm.where();
      ms.pullout.swap_time_s =
          pm.number("swap_time_s", world::time_bounds(), ms.pullout.swap_time_s);
      ms.pullout.station = pm.optional_string("station", "");
      ms.pullout.count = pm.int_value("count", world::count_bounds(0), 0);
      const bool window = read_incident_window(pm, ms.pullout.window_start, ms.pullout.window_end,
                                               ms.pullout.at_progress);
      if (ms.pullout.count > 0 && !window) {
        sink.error(pm.get("count").where(),
                   "mission.incidents.battery_pullout.count needs window_s or at_progress",
                   "the pull-outs happen at seeded times (or progress) in that window");
      } else if (ms.pullout.count == 0 && window) {
        sink.error(pm.where(), "mission.incidents.battery_pullout: a window needs count",
                   "without count the battery's critical level pulls boats out");
      }
      if (!ms.pullout.station.empty()) {
        const auto known = names_of(s.world.recharge_stations);
        if (std::find(known.begin(), known.end(), ms.pullout.station) == known.end()) {
          sink.error(pm.get("station").where(),
                     "mission.incidents.battery_pullout: unknown recharge station '" +
                         ms.pullout.station + "'",
                     did_you_mean(ms.pullout.station, known));
        }
      }
      if (s.world.recharge_stations.empty()) {
        sink.error(pm.where(), "mission.incidents.battery_pullout needs a recharge station",
                   "add world.recharge_stations");
      }
      pm.finish();
    }
  }
  if (LayeredValue d = m.get("dangerous_area"); d.defined()) {
    LayeredMap dm(d, sink, "mission.incidents.dangerous_area");
    if (dm.ok()) {
      DangerousAreaSpec da;
      auto area = dm.required_string("area");
      da.boats_inside =
          dm.int_value("boats_inside",
                       Bounds::at_least(2, world::kMaxCount)
                           .hint_below("one boat alone inside needs no interrupt (thesis 5.4.2)"),
                       da.boats_inside);
      da.count = dm.int_value("count", world::count_bounds(0), 0);
      if (area) {
        da.area = *area;
        std::vector<std::string> known;
        bool found = false;
        for (const auto& a : s.world.areas) {
          known.push_back(a.name);
          found = found || a.name == *area;
        }
        if (!found) {
          sink.error(dm.get("area").where(),
                     "mission.incidents.dangerous_area: unknown area '" + *area + "'",
                     did_you_mean(*area, known));
        }
        ms.dangerous_area = da;
      }
      dm.finish();
    }
  }
  m.finish();
}

void read_station(const LayeredValue& v, const world::WorldSpec& w, DiagnosticSink& sink,
                  MissionSpec& ms) {
  if (!v.defined()) return;
  LayeredMap m(v, sink, "mission.station");
  if (!m.ok()) return;
  StationSpec st;
  LayeredValue point = m.required("point");
  std::optional<Vec2> p;
  if (point.defined()) p = read_point(point.top(), w, sink, "mission.station.point");
  st.radius_m = world::read_bounded(m, "radius_m", Bound::kPositive, st.radius_m);
  if (LayeredValue to = m.get("move_to"); to.defined()) {
    st.move_to_m = read_point(to.top(), w, sink, "mission.station.move_to");
    st.move_at_s = m.number("move_at_s", world::time_bounds(), 0.0);
  } else if (m.get("move_at_s").defined()) {
    sink.error(m.get("move_at_s").where(), "mission.station.move_at_s needs move_to");
  }
  m.finish();
  if (!p) return;
  st.point_m = *p;
  auto check_water = [&](const Vec2& q) {
    if (!contains(w.water, q)) {
      sink.error(m.where(),
                 "mission.station: point " + world::format_point(q) + " is not on the water");
    }
  };
  check_water(st.point_m);
  if (st.move_to_m) check_water(*st.move_to_m);
  ms.station = st;
}

MissionSpec read_mission(const LayeredValue& v, world::ScenarioSpec& s, DiagnosticSink& sink) {
  MissionSpec ms;
  ms.where = v.where();
  LayeredMap m(v, sink, "mission");
  if (!m.ok()) return ms;
  LayeredValue plan = m.required("plan");
  if (plan.defined()) {
    if (auto rel = plan.top().as_string(sink, "mission.plan")) {
      ms.plan_path = resolve_relative(plan.top().path(), *rel);
      if (!file_exists(ms.plan_path)) {
        sink.error(plan.where(), "mission.plan: plan file '" + *rel + "' not found",
                   "resolved to '" + ms.plan_path +
                       "'; paths are relative to the file that "
                       "names them");
        ms.plan_path.clear();
      }
    }
  }
  ms.execution =
      m.choice<ExecutionModel>("execution", "execution model",
                               {{"interrupt", ExecutionModel::kInterrupt},
                                {"standard", ExecutionModel::kStandard},
                                {"interrupt_reassign", ExecutionModel::kInterruptReassign},
                                {"standard_reassign", ExecutionModel::kStandardReassign}})
          .value_or(ms.execution);
  const std::string base = ms.plan_path.empty() ? s.source_path : ms.plan_path;
  if (is_standard(ms.execution) && !ms.plan_path.empty()) {
    ms.assemble_plan_path = plan_path(m, "assemble_plan", "assemble.yaml", base);
    ms.recharge_plan_path = plan_path(m, "recharge_plan", "recharge.yaml", base);
    ms.traverse_plan_path = plan_path(m, "traverse_plan", "traverse_area_standalone.yaml", base);
  } else {
    m.allow({"assemble_plan", "recharge_plan", "traverse_plan"});
  }
  ms.speed_mps = world::read_bounded(m, "speed_mps", Bound::kPositive, 0.0);
  ms.arrival_radius_m = world::read_bounded(m, "arrival_radius_m", Bound::kPositive, 3.0);
  ms.path_clearance_m = world::read_bounded(m, "path_clearance_m", Bound::kPositive, 12.0);
  ms.assembly_spacing_m = world::read_bounded(m, "assembly_spacing_m", Bound::kPositive, 12.0);
  ms.end_when_complete = m.optional_bool("end_when_complete", true);
  ms.hold_radius_m = world::read_bounded(m, "hold_radius_m", Bound::kPositive, ms.hold_radius_m);
  ms.assembly_point = m.optional_string("assembly_point", "");
  if (!ms.assembly_point.empty()) {
    const auto known = names_of(s.world.assembly_points);
    if (std::find(known.begin(), known.end(), ms.assembly_point) == known.end()) {
      sink.error(m.get("assembly_point").where(),
                 "mission.assembly_point: unknown assembly point '" + ms.assembly_point + "'",
                 did_you_mean(ms.assembly_point, known));
    }
  }
  read_allocation(m.get("allocation"), sink, ms);
  read_joins(m.get("join"), s, sink, ms);
  read_locations(m.get("locations"), s, sink, ms, ms.path_clearance_m);
  read_operator(m.get("operator"), sink, ms.op);
  read_incidents(m.get("incidents"), s, sink, ms);
  read_battery(m.get("battery"), s, sink, ms);
  if (!is_standard(ms.execution) && ms.pullout.enabled && !ms.plan_path.empty()) {
    // A pull-out nested in another interrupt runs the recharge plan (docs/mission-format.md).
    ms.recharge_plan_path = plan_path(m, "recharge_plan", "recharge.yaml", base);
  }
  read_station(m.get("station"), s.world, sink, ms);
  ms.help_queue = read_help_queue(m.get("help_queue"), static_cast<int>(s.boats.size()), sink);
  if (m.get("help_queue").defined() && is_standard(ms.execution)) {
    sink.error(m.get("help_queue").where(),
               "mission.help_queue needs an interrupt execution model (interrupt or "
               "interrupt_reassign)",
               "the standard models abort the whole plan for an incident: there is no one boat "
               "to serve");
  }
  if (ms.alarms.count > 0 && s.world.assembly_points.empty()) {
    sink.error(m.where(), "mission: a general alarm needs an assembly point",
               "add world.assembly_points");
  }
  m.finish();
  return ms;
}

std::shared_ptr<const spn::PlanLibrary> load_plan_into(const std::string& path,
                                                       DiagnosticSink& sink) {
  if (path.empty()) return nullptr;
  static const auto catalogue =
      std::make_shared<const spn::EventCatalogue>(spn::EventCatalogue::standard());
  DiagnosticSink plan_sink;
  auto library = spn::load_plan(path, catalogue, plan_sink);
  for (const Diagnostic& d : plan_sink.diagnostics()) {
    if (d.severity == Severity::kError) sink.add(d);
  }
  return library;
}

}  // namespace

const char* to_string(ExecutionModel m) {
  switch (m) {
    case ExecutionModel::kInterrupt:
      return "interrupt";
    case ExecutionModel::kStandard:
      return "standard";
    case ExecutionModel::kInterruptReassign:
      return "interrupt_reassign";
    case ExecutionModel::kStandardReassign:
      return "standard_reassign";
  }
  return "?";
}

bool is_standard(ExecutionModel m) {
  return m == ExecutionModel::kStandard || m == ExecutionModel::kStandardReassign;
}

bool is_reassign(ExecutionModel m) {
  return m == ExecutionModel::kInterruptReassign || m == ExecutionModel::kStandardReassign;
}

MissionScenario load_mission_scenario_text(const std::string& text, const std::string& path,
                                           std::optional<std::uint64_t> seed,
                                           const world::ScenarioOverrides& overrides) {
  MissionScenario out;
  out.scenario = world::load_scenario_text(text, path, overrides);  // throws on its errors
  if (seed) out.scenario.sim.seed = *seed;  // before the random locations are drawn from it
  DiagnosticSink sink;
  const LayeredValue root = world::load_include_chain(text, path, sink, overrides);
  if (root.is_map()) {
    LayeredMap m(root, sink, "scenario");
    LayeredValue mission = m.get("mission");
    if (mission.defined()) {
      out.mission = read_mission(mission, out.scenario, sink);
      const MissionSpec& ms = *out.mission;
      out.plan = load_plan_into(ms.plan_path, sink);
      out.assemble_plan = load_plan_into(ms.assemble_plan_path, sink);
      out.recharge_plan = load_plan_into(ms.recharge_plan_path, sink);
      out.traverse_plan = load_plan_into(ms.traverse_plan_path, sink);
    }
  }
  sink.throw_if_errors();
  for (const Diagnostic& d : sink.diagnostics()) out.scenario.warnings.push_back(d);
  return out;
}

MissionScenario load_mission_scenario(const std::string& path, std::optional<std::uint64_t> seed,
                                      const world::ScenarioOverrides& overrides) {
  auto text = read_file(path);
  if (!text) {
    throw LoadError(SourceLocation{path, 0, 0}, "cannot read scenario file",
                    "check the path; built-in scenarios are named builtin:worlds/<name>.yaml");
  }
  return load_mission_scenario_text(*text, path, seed, overrides);
}

}  // namespace flotilla::mission
