// Events of a run (battery thresholds, control milestones, contacts, commands), stamped with the
// tick and simulated time at which they happened. Read after each step, recorded in the trace.
#pragma once

#include <cstdint>
#include <string>

namespace flotilla::sim {

using Tick = std::int64_t;

enum class SimEventKind {
  kCommand,          // a command started (detail: goto/path/station_keep/stop)
  kWaypointReached,  // value: waypoint index
  kPathCompleted,
  kGotoReached,
  kStationEngaged,
  kStationReleased,
  kBatteryLow,  // value: level
  kBatteryCritical,
  kBatteryEmpty,
  kBatteryRecharged,
  kCollisionBoat,   // detail: the other boat
  kCollisionShore,  // detail: the static shape ("shore", "island:<name>", ...)
};

const char* to_string(SimEventKind k);

struct SimEvent {
  Tick tick = 0;
  double time_s = 0.0;
  int boat = -1;
  SimEventKind kind = SimEventKind::kCommand;
  std::string detail;
  double value = 0.0;
};

}  // namespace flotilla::sim
