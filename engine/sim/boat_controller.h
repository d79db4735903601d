// Boat-level control, run at the control rate: path following through waypoints (line-of-sight
// guidance with course-over-ground correction, slowing before sharp corners, pivot turns for
// turns the hull cannot make at speed, heading PD, speed feed-forward + PI), go-to-point,
// station keeping the way the real boats do it (motors off inside the radius, on when drifted out),
// and stop. Produces actuator commands for the vectored or the differential fan layout.
#pragma once

#include <limits>
#include <optional>
#include <vector>

#include "engine/core/geometry.h"
#include "engine/model/boat_model.h"
#include "engine/physics/actuators.h"
#include "engine/physics/water_world.h"
#include "engine/sim/collision_avoidance.h"
#include "engine/sim/path_tracking.h"
#include "engine/sim/shore_back_off.h"

namespace flotilla::sim {

enum class ControlMode { kIdle, kGoto, kPath, kStationKeep };

const char* to_string(ControlMode m);

enum class ControlEventKind {
  kWaypointReached,  // index: the waypoint's
  kPathCompleted,    // index: the number of waypoints of the path
  kGotoReached,      // index: 1
  kStationEngaged,   // station keeping switched the motors on (drifted out)
  kStationReleased,  // ... and off again (back near the point)
  kShoreBackOff,     // pinned against a shore: backing off (then turning towards the point)
};

struct ControlEvent {
  ControlEventKind kind;
  int index = 0;
};

const char* to_string(ControlEventKind k);

class BoatController {
 public:
  explicit BoatController(const model::BoatModel& model);
  // The path follower, in place of the model's control.guidance (a scenario's sim.guidance).
  void set_guidance(model::Guidance g) { model_.control.guidance = g; }
  // The world's shore segments, for backing off a shore that pins the hull (shore_back_off.h);
  // not owned: the caller keeps them alive. Without them the boat never backs off.
  void set_shores(std::span<const ShoreSegment> shores) { shores_ = shores; }

  // Follows `waypoints` in order from the current position. Speed and acceptance radius default to
  // the model's cruise speed and acceptance radius.
  void follow_path(std::vector<Vec2> waypoints, std::optional<double> speed_mps = {},
                   std::optional<double> radius_m = {});
  void go_to(const Vec2& point, std::optional<double> speed_mps = {},
             std::optional<double> radius_m = {});
  // The path or goto in progress ends in station keeping at its last point (the model's station
  // radius) instead of stopping; a later command drops this with the path.
  void hold_at_end() { hold_at_end_ = mode_ == ControlMode::kPath || mode_ == ControlMode::kGoto; }
  // Keeps the boat within `radius_m` (default: the model's station radius) of `point`. Already
  // holding that point, it goes on (what it learnt of the drift, its motors) with the new radius.
  void station_keep(const Vec2& point, std::optional<double> radius_m = {});
  // Motors off; a path in progress is kept (remaining_path()) so a caller can resume it.
  void stop();

  // One control step: the command for the actuators now. Events are appended.
  physics::ActuatorCommand update(const physics::BoatKinematics& k, double dt_s,
                                  std::vector<ControlEvent>& events);

  // Boat-boat avoidance (engine/sim/collision_avoidance.h): the simulation hands the boat itself
  // and the other boats before every update(). An input without neighbours leaves it as it is.
  void set_avoidance(AvoidanceInput input) { avoidance_ = std::move(input); }
  // The wanted ground velocity made safe: the ORCA velocity closest to `v_des` while following a
  // path or going to a point, with `speed_mps` set to its speed; `v_des` itself, and `speed_mps`
  // untouched, otherwise (station keeping and idle boats are obstacles to the others, not
  // avoiders) or when nothing is in the way. steer() calls it on its wanted ground velocity.
  Vec2 avoid(const Vec2& v_des, double& speed_mps) const;

  ControlMode mode() const { return mode_; }
  // Waypoints not yet reached (for path and goto; empty otherwise).
  std::vector<Vec2> remaining_path() const;
  std::size_t next_waypoint() const { return next_; }
  bool station_motors_on() const { return station_on_; }
  // The controller drives the boat: following a path, going to a point, or holding station with
  // the motors on (not coasting to learn the drift, not idle). Such a boat avoids the others.
  bool under_control() const {
    return mode_ == ControlMode::kPath || mode_ == ControlMode::kGoto ||
           (mode_ == ControlMode::kStationKeep && station_on_);
  }
  const Vec2& target() const { return target_; }
  // Distance and turning while following paths, against what the paths require.
  const PathTrackingTotals& tracking() const { return tracking_.totals(); }
  // Backing off a shore that pins the hull (while following a path or going to a point).
  bool backing_off() const { return back_off_.backing_off(); }

  // Every number of the controller's state, for determinism hashes.
  void append_state(std::vector<double>& out) const;

 private:
  // Towards `to` along the leg from `from`, by the model's guidance.
  physics::ActuatorCommand steer(const physics::BoatKinematics& k, const Vec2& from, const Vec2& to,
                                 double speed_mps, double dt_s);
  physics::ActuatorCommand steer_velocity_vector(const physics::BoatKinematics& k, const Vec2& from,
                                                 const Vec2& to, double speed_mps, double dt_s);
  physics::ActuatorCommand steer_pivot_turns(const physics::BoatKinematics& k, const Vec2& from,
                                             const Vec2& to, double speed_mps, double dt_s);
  // Turning nearly on the spot towards `heading_d` (see steer()); `astern`: with the fan reversed
  // (servo the other way) while the hull surges ahead, so the turn makes no way.
  physics::ActuatorCommand pivot(const physics::BoatKinematics& k, double heading_d,
                                 bool astern = false);
  // Within what distance point `i` of the path counts as reached: the command's radius, widened
  // by the two avoidance circles where a boat that does not avoid (holding, drifting) covers it.
  double acceptance_radius(std::size_t i) const;
  // The avoidance's last reflex: a command that brakes when the boat's present ground velocity
  // meets another boat within kBrakeHorizon_s (the hull takes seconds to answer a new velocity),
  // or that stands off a boat it lies too close to without getting away; or nothing.
  std::optional<physics::ActuatorCommand> brake_before_contact(
      const physics::BoatKinematics& k) const;
  // The course `course_d` from `pos` towards `to`, or, where a boat that does not avoid (holding
  // station, drifting) lies across it short of `to`, the course to a point beside that boat.
  double detour_course(const Vec2& pos, const Vec2& to, double course_d) const;
  // Whether the water from `from` to `aim` crosses no shore and leaves `radius_m` round `aim`.
  bool room_beside(const Vec2& from, const Vec2& aim, double radius_m) const;
  // Whether a turn on the spot to `heading_d` gives a full-thrust burst now: the bow turning
  // slower than it can still stop by, and the hull nearly at rest (its surge along the thrust,
  // `thrust_sign` +1 forward, -1 reversed, below the pivot's limit).
  bool pivot_burst(const physics::BoatKinematics& k, double heading_d, double thrust_sign) const;
  // Of a turn on the spot towards pivot_side_: the angle still to turn to `heading_d` (> 0
  // towards the side; an error just past the stern counts as a turn on round), and the command
  // with the servo hard over (or only the outer fan) at `fraction`.
  double turn_to_go(const physics::BoatKinematics& k, double heading_d) const;
  // The side of a turn on the spot, for the heading error `err`: chosen when `start`, kept while
  // the wanted heading passes through the stern, reversed when the bow overshoots, cleared within
  // `exit_rad` (pivot() and the station turn both).
  void update_turn_side(double err, bool start, double exit_rad);
  physics::ActuatorCommand hard_over(double fraction) const;
  // The fan fraction whose thrust balances the hull's surge damping at `speed_mps`.
  double steady_fan_fraction(double speed_mps) const;
  // A fan fraction and a turn demand (heading PD) as the layout's command: the servo angle,
  // limited to `max_vector_rad`, or the split between the two fans.
  physics::ActuatorCommand fan_command(double frac, double turn, double max_vector_rad) const;
  // The speed cap before waypoint `next_`: lower the sharper the turn the next leg needs.
  double corner_speed(const Vec2& pos, double speed_mps) const;
  // Heading PD and speed control for a wanted heading and surge speed; `max_vector_rad` limits the
  // servo command below the actuator's own limit.
  physics::ActuatorCommand actuate(const physics::BoatKinematics& k, double heading_d,
                                   double speed_mps, double dt_s,
                                   double max_vector_rad = std::numeric_limits<double>::infinity());
  physics::ActuatorCommand hold(const physics::BoatKinematics& k);
  // Station keeping's turn on the spot towards `heading_d`, to the side pivot_side_.
  physics::ActuatorCommand turn_on_the_spot(const physics::BoatKinematics& k, double heading_d);
  bool bow_into_drift(const physics::BoatKinematics& k) const;
  // Station keeping with the motors on, at distance `d` from the point: true once the hold, its
  // fan near idle, has brought the boat no nearer for kHoldStall_s (turns on the spot and a
  // working fan restart the count) and it is outside its radius, a radius beyond the nearest it
  // came: the drift it learnt is wrong.
  bool losing_ground(double d, double dt_s);
  // Path and goto: backing off a shore that pins the hull, then turning the bow on the spot
  // towards the point; nothing once clear and turned (the follower steers).
  std::optional<physics::ActuatorCommand> recover_from_shore(const physics::BoatKinematics& k,
                                                             double dt_s,
                                                             std::vector<ControlEvent>& events);
  void begin(ControlMode m);

  // What the laws need of the model (not the whole model: its meshes stay with the model).
  struct Params {
    model::ControlParams control;
    model::Actuators actuators;
    model::Hydrodynamics hydro;
    HullFootprint hull;
  };
  Params model_;
  ControlMode mode_ = ControlMode::kIdle;
  std::vector<Vec2> path_;
  std::size_t next_ = 0;
  Vec2 segment_start_{0.0, 0.0};
  bool have_segment_start_ = false;
  double speed_mps_ = 0.0;
  double radius_m_ = 0.0;
  Vec2 target_{0.0, 0.0};
  bool station_on_ = false;
  double speed_integral_ = 0.0;
  Vec2 velocity_integral_{0.0, 0.0};  // integral of the ground-velocity error (m/s)
  double pivot_side_ = 0.0;           // turning on the spot (steer()): +1 left, -1 right, 0 not
  Vec2 drift_mps_{0.0, 0.0};          // station keeping: drift velocity seen with motors off
  double released_s_ = 0.0;           // station keeping: time since the motors stopped
  double hold_reference_rad_ = 0.0;   // station keeping: the axis of the bow's cone (hold())
  bool drift_learned_ = false;        // station keeping: coasted long enough to know the drift
  double hold_best_m_ = 0.0;          // station keeping: nearest the motors have brought it ...
  double hold_stalled_s_ = 0.0;       // ... and how long since they last brought it nearer
  double hold_fan_ = 0.0;             // station keeping: the fan fraction hold() last gave
  double turn_thrust_sign_ = 1.0;     // station keeping's turn on the spot: +1 forward, -1 reversed
  PathTracking tracking_;
  AvoidanceInput avoidance_;  // this control step's neighbours (set by the simulation)
  std::span<const ShoreSegment> shores_;
  ShoreBackOff back_off_;
  bool shore_turn_ = false;   // turning on the spot after backing off a shore
  bool hold_at_end_ = false;  // the path ends in station keeping (hold_at_end())
};

}  // namespace flotilla::sim
