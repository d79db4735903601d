// The `mission:` section of a scenario as loaded (docs/mission-format.md): the team plan, the
// execution model, which boats join when, the locations, the simulated operator and the incidents.
// Plain data, checked on load.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/diagnostics.h"
#include "engine/core/geometry.h"
#include "engine/mission/help_queue_spec.h"
#include "engine/planning/allocation.h"

namespace flotilla::mission {

// How the operator responds to incidents (thesis 5.4.1, Table 5.4).
enum class ExecutionModel {
  kInterrupt,          // the plan has interrupts; the operator triggers them
  kStandard,           // abort, run the resolving plan, start the plan again
  kInterruptReassign,  // interrupts; a recharging boat's locations go to the others
  kStandardReassign,   // abort and restart with the others, and again when it returns
};
const char* to_string(ExecutionModel m);
bool is_standard(ExecutionModel m);
bool is_reassign(ExecutionModel m);

// One boat of the team joining the mission (its Proxy token appears) at a time.
struct JoinSpec {
  std::string boat;
  double time_s = 0.0;
};

struct OperatorSpec {
  double reaction_delay_s = 0.0;  // between noticing and acting (the thesis uses 0)
  // Click model (docs/mission-format.md): clicks per map point, per boat selected, per button.
  int clicks_per_point = 1;
  int clicks_per_boat = 1;
  int clicks_per_button = 1;
};

struct GeneralAlarmSpec {
  int count = 0;                 // alarms during the run
  double duration_s = 60.0;      // each alarm's length (e.g. a manned boat crossing)
  double window_start_s = 30.0;  // alarms start at seeded uniform times in this window
  double window_end_s = 300.0;
  // at_progress: the window is of the plan's progress (fraction of the locations visited, in
  // [0, kMaxProgressWindow]) instead of seconds, so every alarm happens in every condition.
  bool at_progress = false;
  double gap_s = 10.0;  // at least this between the end of one alarm and the next
};

// The largest progress an alarm or scheduled pull-out may wait for: later, the plan is all but
// over.
inline constexpr double kMaxProgressWindow = 0.95;

struct PulloutSpec {
  bool enabled = false;
  double swap_time_s = 20.0;  // battery swap at the recharge station (thesis: 10 or 20 s)
  std::string station;        // recharge station name ("" = the nearest to the boat)
  // count > 0: that many pull-outs at seeded times (or progress) in the window, each of a seeded
  // boat executing its path; the battery's own critical level then pulls nobody out (Table 5.4).
  int count = 0;
  double window_start = 0.0, window_end = 0.0;
  bool at_progress = false;
  SourceLocation where;  // of incidents.battery_pullout
};

// Battery settings a scenario gives over the boat model's (docs/mission-format.md, `battery`).
struct BatteryOverride {
  std::optional<double> capacity, units_per_m, interval_s, noise, low_fraction, critical_fraction;
  SourceLocation where;  // of critical_fraction when given, else of the battery mapping
};

struct DangerousAreaSpec {
  std::string area;      // a world area (kind dangerous)
  int boats_inside = 2;  // the operator steps in when this many boats are inside at once
  // At most this many interventions per run (0: every time the area is crowded). The thesis'
  // incident happens once a run (Table 5.3's factor is how many boats are inside then, 806); with
  // count 1 the area is not watched once that incident is over, in both execution models.
  int count = 0;
};

struct StationSpec {
  Vec2 point_m{0.0, 0.0};  // where the boats hold station
  double radius_m = 5.0;
  std::optional<Vec2> move_to_m;  // general interrupt: the operator moves the station point here
  double move_at_s = 0.0;         // at this time
};

struct MissionSpec {
  std::string plan_path;  // resolved path of the root plan file
  // Plans the operator runs in the standard execution models (default: beside the root plan).
  std::string assemble_plan_path, recharge_plan_path, traverse_plan_path;
  ExecutionModel execution = ExecutionModel::kInterrupt;
  std::vector<JoinSpec> joins;       // in join order (default: every boat at t = 0)
  std::vector<int> locations;        // indices into world.locations the operator enters
  double speed_mps = 0.0;            // 0: the model's cruise speed
  double arrival_radius_m = 3.0;     // a location counts as visited within this distance
  double path_clearance_m = 12.0;    // paths keep this far from shores and islands
  double assembly_spacing_m = 12.0;  // distance between the boats' safe points
  std::string assembly_point;        // world assembly point ("" = the first)
  // AllocationRequest: the auction's bids and order (default: the thesis' cost-increase auction
  // over the locations in the order given).
  planning::AuctionBid allocation_bid = planning::AuctionBid::kCostIncrease;
  planning::AuctionOrder allocation_order = planning::AuctionOrder::kInputOrder;
  bool end_when_complete = true;  // stop the run once the plan has completed
  double hold_radius_m = 5.0;     // waiting boats hold station within this radius where they are
  BatteryOverride battery;        // every boat
  std::vector<std::pair<std::string, BatteryOverride>> boat_batteries;  // per boat, over that
  OperatorSpec op;
  GeneralAlarmSpec alarms;
  PulloutSpec pullout;
  std::optional<DangerousAreaSpec> dangerous_area;
  std::optional<StationSpec> station;
  // The operator as chapter 6's single server (absent: the instant, unlimited responder).
  std::optional<HelpQueueSpec> help_queue;
  SourceLocation where;  // of the mission section
};

}  // namespace flotilla::mission
