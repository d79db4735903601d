// One boat's part in a mission: its proxy (the orders it carries out) and what the mission layer
// tracks about it (visits, idle time, recharges, the areas it is in, radio range, the mission state
// last recorded). MissionRun keeps one per boat of the simulation.
#pragma once

#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "engine/mission/boat_proxy.h"
#include "engine/sim/mission_record.h"

namespace flotilla::mission {

struct BoatMission {
  explicit BoatMission(BoatProxy p) : proxy(std::move(p)) {}

  BoatProxy proxy;
  std::vector<int> visits;       // mission locations visited (indices into its list), in order
  double idle_s = 0.0;           // not travelling before the plan completed
  int recharges = 0;             // battery swaps done
  std::set<std::string> inside;  // watched world areas it is in
  bool out_of_range = false;     // beyond the base station's radio range
  std::optional<sim::BoatMissionState> recorded_state;  // of its last boat_state record
  // A recharge plan run the operator started for it (standard models, or a pull-out nested in
  // another interrupt): until it is over, orders from other runs wait in `deferred_order`.
  std::optional<RunIndex> recharge_run;
  std::function<void()> deferred_order;  // the latest order that waits (empty: none)
  bool stranded = false;                 // its battery emptied away from a station
  std::string lost;        // "capsized" or "grounded": out of the mission for good ("" while in it)
  bool help_hold = false;  // holding station while its help requests wait (mission.help_queue)
};

}  // namespace flotilla::mission
