// What a frame shows at simulated time t, computed from a trace (or the trace so far of a live
// run) without GL: interpolated boat poses, trails, the mission overlays (locations visited,
// incidents, operator clicks, plan marking) and the HUD's numbers. Only records at or before t
// count, so a live run and its recorded trace give the same state.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/sim/trace_format.h"

namespace flotilla::render {

using Rgba = std::array<float, 4>;

// A distinct colour for boat i (a fixed palette of 10, then golden-ratio hues).
Rgba boat_colour(int index);

struct BoatView {
  std::string name;
  sim::TraceBoatState state;  // interpolated at t
  // "capsized" or "aground" once its Capsized or Grounded event has happened, else the mission
  // state when the mission records one, else the mode.
  std::string state_text;
  Rgba colour{};
  // Trail: samples [trail_begin, trail_end) of the trace (times in [t - trail, t]), then `state`.
  std::size_t trail_begin = 0, trail_end = 0;
};

struct SceneState {
  double time_s = 0.0;
  std::vector<BoatView> boats;
  std::vector<int> location_visitor;  // per world location: the boat that visited it, -1 pending
  // Active incidents, oldest first ("battery_pullout alpha"), then the boats out of the run
  // ("capsized alpha", "aground bravo"), in the order it happened.
  std::vector<std::string> incidents;
  int operator_clicks = 0;           // clicks of every operator action so far
  std::string last_operator_action;  // "" when none
  // The operator's help queue ("help queue: 2 waiting (bravo battery_recharge, ...), 3 served,
  // 1 balked, 0 failed"); "" when the trace has no help records.
  std::string help_queue;
  std::vector<std::pair<std::string, std::string>> plans;  // plan name -> running/completed/...
  std::vector<std::pair<std::string, int>> plan_places;    // "plan/place" -> tokens (latest)
  bool mission = false;  // the trace has mission records (up to t)
};

// Follows a trace forward, frame after frame: each call applies only the mission records since the
// previous call, so a frame costs the same late in an hour-long trace as early in a short one. A
// call for an earlier time, for another trace, or after the records seen so far changed, starts
// again from the first record. A trace that grows (a live run) is followed as it grows.
class SceneStateCursor {
 public:
  // Requires at least one sample. trail_s: how far back trails reach.
  SceneState at(const sim::Trace& trace, double time_s, double trail_s);
  // How many mission records have been applied (for tests).
  std::size_t records_applied() const { return next_; }

 private:
  struct Incident {
    sim::IncidentKind incident;
    std::string boat;
    int number;
  };
  bool follows(const sim::Trace& trace, double time_s) const;
  void restart(const sim::Trace& trace);
  void apply(const sim::MissionRecord& m);
  int boat_index(const std::string& name) const;

  const sim::Trace* trace_ = nullptr;
  std::size_t next_ = 0;                    // first mission record not applied yet
  std::size_t next_event_ = 0;              // first simulation event not looked at yet
  double time_s_ = 0.0;                     // of the last call
  std::optional<sim::MissionRecord> last_;  // the last record applied (to notice another trace)
  // What the records so far say.
  std::vector<std::string> boat_names_;
  std::vector<std::optional<std::string>> boat_state_;   // per boat, when a record gave one
  std::vector<std::pair<int, std::string>> out_of_run_;  // boat -> "capsized"/"aground", in order
  std::vector<int> location_visitor_;
  std::vector<Incident> incidents_;
  int operator_clicks_ = 0;
  std::string last_operator_action_;
  struct HelpCounts {
    bool any = false;
    std::vector<std::pair<int, std::string>> waiting;  // request -> "boat type", in join order
    int served = 0, balked = 0, failed = 0;
  } help_;
  std::vector<std::pair<std::string, std::string>> plans_;
  std::vector<std::pair<std::string, int>> plan_places_;
};

// The state at t from the start of the trace (a fresh cursor). Requires at least one sample.
SceneState make_scene_state(const sim::Trace& trace, double time_s, double trail_s);

// "idle", "goto", "path", "station" for the trace's mode numbers.
std::string mode_name(int mode);

}  // namespace flotilla::render
