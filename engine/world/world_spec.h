// A world and a scenario as loaded from YAML (see docs/world-format.md): the water area, shores,
// islands, obstacles, current and wind fields, named points and areas, measurement locations, and
// for a scenario the boats, simulation settings and scripted commands. Plain data, checked on load.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "engine/core/diagnostics.h"
#include "engine/core/geometry.h"

namespace flotilla::world {

struct UniformCurrent {
  Vec2 velocity_mps{0.0, 0.0};
};

// Parabolic channel profile: speed max at the centre line, zero at +-half_width, along a->b.
struct RiverCurrent {
  Vec2 from_m{0.0, 0.0};
  Vec2 to_m{100.0, 0.0};  // flow direction is from -> to
  double half_width_m = 20.0;
  double max_speed_mps = 0.5;
};

// Rankine vortex: solid-body rotation inside core_radius, 1/r outside; positive = anticlockwise.
struct VortexCurrent {
  Vec2 centre_m{0.0, 0.0};
  double core_radius_m = 10.0;
  double max_speed_mps = 0.3;  // tangential speed at the core radius
};

// Gridded field with bilinear interpolation; outside the grid the nearest edge value is used.
struct GridCurrent {
  std::string source_path;  // the CSV it came from (for messages)
  Vec2 origin_m{0.0, 0.0};  // position of sample (0, 0)
  double spacing_m = 1.0;
  int nx = 0, ny = 0;
  std::vector<Vec2> samples;  // row-major: index = iy * nx + ix
};

// Optional time variation: the field is scaled by 1 + amplitude * sin(2 pi t / period + phase).
struct TimeVariation {
  double amplitude = 0.0;
  double period_s = 600.0;
  double phase_rad = 0.0;
};

struct CurrentSpec {
  std::variant<UniformCurrent, RiverCurrent, VortexCurrent, GridCurrent> field = UniformCurrent{};
  std::optional<TimeVariation> variation;
};

struct WindSpec {
  Vec2 mean_velocity_mps{0.0, 0.0};  // the velocity of the air (direction it blows towards)
  double gust_stddev_mps = 0.0;      // stationary std-dev of the Gauss-Markov gust, per axis
  double gust_time_constant_s = 5.0;
};

struct NamedPoint {
  std::string name;
  Vec2 position_m{0.0, 0.0};
  SourceLocation where;
};

struct BaseStation {
  std::string name;
  Vec2 position_m{0.0, 0.0};
  double radio_range_m = 200.0;
  SourceLocation where;
};

struct NamedArea {
  std::string name;
  std::string kind;  // "dangerous", "survey", ... (free text used by missions)
  Polygon polygon;
  SourceLocation where;
};

struct Obstacle {
  std::string name;
  Polygon polygon;
  SourceLocation where;
};

struct WorldSpec {
  std::string name;
  std::string source_path;
  Polygon water;                    // outer shoreline: the water is inside
  std::vector<Obstacle> islands;    // land inside the water area
  std::vector<Obstacle> obstacles;  // other static obstacles (piers, buoys), also solid
  CurrentSpec current;
  WindSpec wind;
  std::vector<NamedPoint> recharge_stations;
  std::vector<NamedPoint> assembly_points;
  std::optional<BaseStation> base_station;
  std::vector<NamedArea> areas;
  std::vector<NamedPoint> locations;  // measurement locations
};

enum class Fidelity { kFull, kPlanar };

struct BoatSpec {
  std::string name;
  std::string model_path;  // resolved path of the URDF
  Vec2 position_m{0.0, 0.0};
  double yaw_rad = 0.0;
  double battery_fraction = 1.0;  // initial charge, fraction of capacity
  SourceLocation where;
};

enum class CommandKind { kGoto, kPath, kStationKeep, kStop };

// A scripted boat command: at time_s, boat starts doing kind.
struct CommandSpec {
  double time_s = 0.0;
  std::string boat;
  CommandKind kind = CommandKind::kStop;
  std::vector<Vec2> points_m;       // goto: 1 point; path: the waypoints; station: 1 point
  std::optional<double> speed_mps;  // overrides the model's cruise speed
  std::optional<double> radius_m;   // acceptance radius (path, goto) or station radius
  bool hold = false;                // path, goto: hold station at the last point on arrival
  SourceLocation where;
};

// The boat models' path followers (model::Guidance), as a scenario may choose them for all boats.
enum class PathGuidance { kVelocityVector, kPivotTurns };

struct SimSettings {
  Fidelity fidelity = Fidelity::kFull;
  double dt_s = 1.0 / 240.0;  // physics step
  std::uint64_t seed = 1;
  double duration_s = 300.0;
  double control_rate_hz = 20.0;  // controllers run every round(1/(rate dt)) ticks
  double record_rate_hz = 10.0;   // recorder samples boat states at this rate
  bool stop_when_idle = false;    // end early once every boat finished its commands
  bool avoidance = true;          // boat-boat avoidance for boats whose model has it on
  // The path follower of every boat, overriding its model's control.guidance (none: the model's).
  std::optional<PathGuidance> guidance;
};

struct ScenarioSpec {
  std::string name;
  std::string description;  // optional free text (`description:`)
  std::string source_path;
  WorldSpec world;
  std::vector<BoatSpec> boats;
  SimSettings sim;
  std::vector<CommandSpec> commands;  // sorted by time (stable: file order within one time)
  std::vector<Diagnostic> warnings;   // non-fatal findings of the loader, for the CLI to print
};

}  // namespace flotilla::world
