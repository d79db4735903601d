// The load-time check of the battery reserve (docs/mission-format.md, "battery"): can a boat that
// reaches its critical level anywhere on the water still get to a recharge station on what is
// left? The thesis' operator pulls a boat out at the critical level (723-725) and never reports one
// running flat, so a reserve too small for the way to a dock is a scenario mistake worth a warning.
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/diagnostics.h"
#include "engine/core/geometry.h"
#include "engine/mission/mission_spec.h"
#include "engine/model/boat_model.h"
#include "engine/planning/path_planner.h"
#include "engine/world/world_spec.h"

namespace flotilla::mission {

// The distance the reserve at the critical level covers for sure: capacity x critical fraction /
// (K (1 + noise)), metres, i.e. the thesis' discharge law (703) at its worst draw. +infinity when
// K is 0 or the battery is the energy model (not a distance law).
double reserve_range_m(const model::BatteryParams& battery);

// Boats travel more than the planned way to a dock: a U-turn at cruise speed, the escape leg off a
// shore, the weave of the path controller (notes/tables.md: 1.3-1.5x on the dock trips that ran
// flat with a 100 m reserve). The warning asks for this margin over the planned path.
inline constexpr double kDockTripMargin = 1.5;

struct FarthestWater {
  Vec2 point{0.0, 0.0};
  double path_m = 0.0;  // by path to the nearest station (0 when there is no free water)
  std::string station;  // that station's name
};

// The point of free water farthest by path from its nearest recharge station (only `station` when
// it is not empty): the free points of a `spacing_m` grid over the water, and `extra` (the boats'
// starts, the locations) where they are free. path_m is +infinity when a point reaches no station.
FarthestWater farthest_from_stations(const planning::PathPlanner& planner,
                                     const world::WorldSpec& world, const std::vector<Vec2>& extra,
                                     double spacing_m, const std::string& station = "");

// Warnings, located at the battery setting (or incidents.battery_pullout), for every boat whose
// reserve covers less than kDockTripMargin x the farthest way to a station. Nothing when the
// pull-outs are not battery-driven (no battery_pullout, or a fixed count) or there is no station.
std::vector<Diagnostic> check_battery_reserve(
    const MissionSpec& mission, const world::ScenarioSpec& scenario,
    const std::vector<std::shared_ptr<const model::BoatModel>>& models,
    const planning::PathPlanner& planner);

}  // namespace flotilla::mission
