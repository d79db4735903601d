// The load-time check of the battery reserve against the way to a recharge station.
#include "engine/mission/battery_reserve.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace flotilla::mission {
namespace {

std::string metres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f m", v);
  return buf;
}

std::string point_text(const Vec2& p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.0f, %.0f)", p.x(), p.y());
  return buf;
}

// The battery setting that gave boat `name` its battery: its own, the mission's, or none.
const BatteryOverride& override_of(const MissionSpec& m, const std::string& name) {
  for (const auto& [boat, o] : m.boat_batteries) {
    if (boat == name) return o;
  }
  return m.battery;
}

bool gives_anything(const BatteryOverride& o) {
  return o.capacity || o.units_per_m || o.interval_s || o.noise || o.low_fraction ||
         o.critical_fraction;
}

}  // namespace

double reserve_range_m(const model::BatteryParams& battery) {
  if (battery.kind != model::BatteryModelKind::kDistance || battery.units_per_m <= 0.0) {
    return std::numeric_limits<double>::infinity();
  }
  return battery.capacity * battery.critical_fraction /
         (battery.units_per_m * (1.0 + battery.noise));
}

FarthestWater farthest_from_stations(const planning::PathPlanner& planner,
                                     const world::WorldSpec& world, const std::vector<Vec2>& extra,
                                     double spacing_m, const std::string& station) {
  FarthestWater out;
  std::vector<const world::NamedPoint*> stations;
  for (const world::NamedPoint& s : world.recharge_stations) {
    if (station.empty() || s.name == station) stations.push_back(&s);
  }
  if (stations.empty() || !(spacing_m > 0.0)) return out;
  auto consider = [&](const Vec2& p) {
    if (!planner.is_free(p)) return;
    double best = std::numeric_limits<double>::infinity();
    const world::NamedPoint* nearest = stations.front();
    for (const world::NamedPoint* s : stations) {
      const double d = planner.distance(p, s->position_m);
      if (d < best) {
        best = d;
        nearest = s;
      }
    }
    if (best > out.path_m) out = FarthestWater{p, best, nearest->name};
  };
  const Vec2 lo = planner.water_lo(), hi = planner.water_hi();
  // Cell centres counted with integers (a float counter would drift and miss or add a row).
  const auto cells = [&](double from, double to) {
    return std::max(0, static_cast<int>(std::ceil((to - from) / spacing_m - 0.5)));
  };
  const int rows = cells(lo.y(), hi.y()), cols = cells(lo.x(), hi.x());
  for (int row = 0; row < rows; ++row) {
    for (int col = 0; col < cols; ++col) {
      consider(Vec2{lo.x() + (col + 0.5) * spacing_m, lo.y() + (row + 0.5) * spacing_m});
    }
  }
  for (const Vec2& p : extra) consider(p);
  return out;
}

std::vector<Diagnostic> check_battery_reserve(
    const MissionSpec& mission, const world::ScenarioSpec& scenario,
    const std::vector<std::shared_ptr<const model::BoatModel>>& models,
    const planning::PathPlanner& planner) {
  std::vector<Diagnostic> out;
  if (!mission.pullout.enabled || mission.pullout.count > 0) return out;
  if (scenario.world.recharge_stations.empty()) return out;  // the loader reports that
  std::vector<Vec2> extra;
  for (const world::BoatSpec& b : scenario.boats) extra.push_back(b.position_m);
  for (int index : mission.locations) {
    extra.push_back(scenario.world.locations.at(static_cast<std::size_t>(index)).position_m);
  }
  constexpr double kGridSpacingM = 10.0;
  const FarthestWater far = farthest_from_stations(planner, scenario.world, extra, kGridSpacingM,
                                                   mission.pullout.station);
  if (far.path_m <= 0.0) return out;
  const double needed_m = kDockTripMargin * far.path_m;
  for (std::size_t i = 0; i < models.size() && i < scenario.boats.size(); ++i) {
    const model::BatteryParams& b = models[i]->battery;
    const double reserve_m = reserve_range_m(b);
    if (reserve_m >= needed_m) continue;
    const BatteryOverride& o = override_of(mission, scenario.boats[i].name);
    Diagnostic d;
    d.severity = Severity::kWarning;
    d.where = gives_anything(o) ? o.where : mission.pullout.where;
    std::string msg = "battery reserve of boat '";  // piece by piece: GCC PR 105651
    msg += scenario.boats[i].name;
    msg += "': at the critical level (";
    msg += format_number(b.critical_fraction * 100.0);
    msg += "% of ";
    msg += format_number(b.capacity);
    msg += " units) it covers at least ";
    msg += metres(reserve_m);
    msg += ", but the farthest free water, ";
    msg += point_text(far.point);
    msg += ", is ";
    msg += metres(far.path_m);
    msg += " by path from its nearest station (";
    msg += far.station;
    msg += ")";
    if (reserve_m < far.path_m) {
      msg += ": a boat going critical there runs flat on the way";
    } else {
      msg += ", and boats travel up to ";
      msg += format_number(kDockTripMargin);
      msg += "x the planned way (";
      msg += metres(needed_m);
      msg += ")";
    }
    d.message = std::move(msg);
    d.hint =
        "raise critical_fraction (and capacity, to keep the usable range) or add a recharge "
        "station nearer that point; a boat that runs flat ends the run `stranded` "
        "(docs/mission-format.md, battery)";
    const bool repeated = std::any_of(out.begin(), out.end(), [&](const Diagnostic& e) {
      return e.where.path == d.where.path && e.where.line == d.where.line &&
             e.where.column == d.where.column &&
             e.message.substr(e.message.find("': ")) == d.message.substr(d.message.find("': "));
    });
    if (!repeated) out.push_back(std::move(d));
  }
  return out;
}

}  // namespace flotilla::mission
