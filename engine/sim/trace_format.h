// The trace file, format "flotilla-trace" version 1: JSON Lines, one record per line, so a run
// that is interrupted (even killed) leaves a valid trace up to its last complete line. The full
// layout is in docs/trace-format.md. The renderer replays a run from it without simulating again:
// the header carries the whole world (geometry, current, wind) and the boats' model paths.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/world/world_spec.h"

namespace flotilla::sim {

inline constexpr const char* kTraceFormatName = "flotilla-trace";
inline constexpr int kTraceFormatVersion = 1;

// Column names of one boat's entry in a sample, in order (the header repeats them).
const std::vector<std::string>& trace_sample_fields();

struct TraceBoat {
  std::string name;
  std::string model_name;
  std::string model_path;
};

struct TraceHeader {
  int version = kTraceFormatVersion;
  std::string scenario_name;
  std::string scenario_path;
  std::uint64_t seed = 0;
  world::Fidelity fidelity = world::Fidelity::kFull;
  double dt_s = 0.0;
  double record_rate_hz = 0.0;
  double duration_s = 0.0;
  std::vector<TraceBoat> boats;
  world::WorldSpec world;
};

// One boat's recorded state (the fields of trace_sample_fields()).
struct TraceBoatState {
  double x_m = 0, y_m = 0, z_m = 0;
  double roll_rad = 0, pitch_rad = 0, yaw_rad = 0;
  double vx_mps = 0, vy_mps = 0, vz_mps = 0;
  double p_radps = 0, q_radps = 0, r_radps = 0;
  double speed_mps = 0;
  double thrust0_n = 0, thrust1_n = 0;
  double fan0_rps = 0, fan1_rps = 0;
  double vector_angle_rad = 0;
  double battery_level = 0, battery_fraction = 0;
  int mode = 0;  // 0 idle, 1 goto, 2 path, 3 station_keep
};

struct TraceSample {
  std::int64_t tick = 0;
  double time_s = 0.0;
  std::vector<TraceBoatState> boats;
};

struct TraceEvent {
  std::int64_t tick = 0;
  double time_s = 0.0;
  std::string boat;  // "" for events of no boat
  std::string kind;
  std::string detail;
  double value = 0.0;
};

// A record of the mission layer (engine/mission): locations visited, operator actions, incidents,
// boats' mission states, plan markings and plan records. Kinds and fields: docs/trace-format.md.
struct TraceMissionEvent {
  std::int64_t tick = 0;
  double time_s = 0.0;
  std::string kind;    // location_visited, operator_action, incident_begin, ... (see the doc)
  std::string boat;    // "" when the record is about no single boat
  std::string detail;  // text, meaning by kind
  double value = 0.0;  // number, meaning by kind
  std::vector<std::pair<std::string, int>> places;  // plan_marking: "plan/place" -> tokens

  friend bool operator==(const TraceMissionEvent&, const TraceMissionEvent&) = default;
};

struct TraceEnd {
  std::int64_t tick = 0;
  double time_s = 0.0;
  std::string reason;  // "duration", "idle", "interrupted", "error: ..."
};

struct Trace {
  TraceHeader header;
  std::vector<TraceSample> samples;
  std::vector<TraceEvent> events;
  std::vector<TraceMissionEvent> mission;  // in file order
  std::optional<TraceEnd> end;             // absent when the run was killed before it could finish
  bool truncated = false;                  // the last line was incomplete and was ignored
};

// Boat states at time t, linearly interpolated between the two samples around t (angles along the
// short way); clamped to the first/last sample. Requires at least one sample.
TraceSample sample_at(const Trace& trace, double time_s);

}  // namespace flotilla::sim
