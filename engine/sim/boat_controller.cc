// Guidance and control laws of one boat.
#include "engine/sim/boat_controller.h"

#include <algorithm>
#include <cmath>

namespace flotilla::sim {
namespace {

// Path guidance, both followers: the bow along the wanted ground velocity corrected by the
// velocity error and its bounded integral. pivot_turns: the course by line of sight along the leg.
// pivot_turns: the course is towards the leg's end within this fraction of the lookahead.
constexpr double kAimAtPointFraction = 0.5;
constexpr double kVelocityKp = 0.7;               // ground-velocity error gain of the guidance
constexpr double kMaxCorrection_rad = 0.9;        // largest bow offset from the wanted course
constexpr double kFullCorrectionSpeed_mps = 1.2;  // below this the offset limit shrinks
constexpr double kVelocityKi = 0.1;               // per s
constexpr double kVelocityIntegralLimit_mps = 0.6;
// Corners: the speed before a waypoint is capped, the lower the sharper the turn to the next leg.
constexpr double kCornerFreeTurn_rad = 0.26;  // turns below this (15 deg) are taken at speed
constexpr double kCornerFullTurn_rad = 1.57;  // ... from this (90 deg) on at kCornerSpeed_mps
constexpr double kCornerSpeed_mps = 0.5;
constexpr double kCornerDecel_ps =
    0.35;  // the cap rises by this per m before the acceptance circle
// Pivot turns: entered at a heading error above kPivotEnter_rad or with the point inside the
// turning circle, left below kPivotExit_rad. Servo hard over, the fan in full-thrust bursts while
// the surge and the whole speed are low and the yaw rate below what brings the bow to rest on the
// heading.
constexpr double kTurnRadius_m = 4.0;  // the default hull's steady turn (docs/physics.md)
constexpr double kPivotEnter_rad = 1.0;
constexpr double kPivotExit_rad = 0.25;
constexpr double kPivotMaxSurge_mps = 0.7;
constexpr double kPivotMaxSpeed_mps = 0.9;  // surge and sway together
constexpr double kPivotMaxRate_radps = 0.8;
constexpr double kPivotSwitchSurge_mps = 0.3;
constexpr double kPivotAsternFrom_m = 8.0;
constexpr double kPivotDecel_radps2 = 0.5;   // the yaw deceleration assumed with the fan off
constexpr double kMinBearing_rad = 0.2;      // a point this close to the course is no pivot
constexpr double kMinAvoidSpeed_mps = 1e-3;  // slowest velocity avoidance hands to the guidance
// Braking before a contact: at the present ground velocities the hulls' circles, widened by
// kBrakeMargin_m each, touch within kBrakeHorizon_s; or the boat lies within the two avoidance
// circles and kEscapeBeyond_m of the other and does not get away from it at kEscapeOpening_mps.
// The fan pushes at kBrakeFan along the bow, away from the other boat, when the bow's cosine to
// it is at least kBrakeMinCos either way.
constexpr double kBrakeHorizon_s = 2.0;
constexpr double kBrakeMargin_m = 0.25;
constexpr double kBrakeFan = 0.6;
constexpr double kBrakeMinCos = 0.3;
constexpr double kEscapeOpening_mps = 0.2;
constexpr double kEscapeBeyond_m = 1.0;
// A boat that does not avoid lying on the course is passed this far outside the two avoidance
// circles (pivot_turns).
constexpr double kDetourMargin_m = 1.5;
// Speed and turning.
constexpr double kSpeedIntegralLimit = 0.3;  // fraction of full fan speed
constexpr double kSpeedKi = 0.15;            // per (m/s s)
constexpr double kTurnFanFraction = 0.6;     // fan fraction kept for turning on the spot
constexpr double kTurnFullError_rad = 1.0;   // ... reached at this heading error
constexpr double kMinTurnSpeedFactor = 0.15;
constexpr double kArriveGain_ps = 0.35;  // speed per m of distance when arriving at a point
constexpr double kArriveMinSpeed_mps = 0.4;
constexpr double kArriveTurn_rad = 1.0;  // a last point this far off the course: turn slowly
// Station keeping: engage at radius - hysteresis; release within kStationOffFraction of the
// radius with the bow into the current. Motors on, the bow points along the wanted velocity
// through the water (towards the point, less the drift), kept within a cone round upstream near
// the point; a bow far off it is first turned on the spot.
constexpr double kStationOffFraction = 0.4;
constexpr double kDriftFilter_s = 3.0;        // low-pass of the drift velocity, motors off
constexpr double kDriftSettle_s = 5.0;        // wait this long after the motors stop
constexpr double kDriftLearn_s = 15.0;        // coast this long first to learn the drift
constexpr double kMinDrift_mps = 0.05;        // below this there is no current to hold against
constexpr double kHoldPositionGain_ps = 0.3;  // wanted ground speed towards the point per m
constexpr double kHoldMaxSpeed_mps = 0.8;     // ... at most
constexpr double kHoldVelocityKp = 0.5;       // share of the ground-velocity error in the thrust
constexpr double kHoldNearCone_rad = 0.35;    // bow offset from upstream allowed at the point
constexpr double kHoldFarCone_rad = 1.2;      // ... and from kHoldFarRadii radii out
constexpr double kHoldFarRadii = 3.0;
constexpr double kHoldTransitRadii = 5.0;
constexpr double kHoldNewLine_rad = 1.9;    // still water: point this far off the line, a new line
constexpr double kHoldMaxVector_rad = 0.7;  // servo limit while holding
constexpr double kHoldTurnFan = 0.3;        // fan fraction kept for turning the bow
constexpr double kHoldTurnFullError_rad = 0.5;  // ... reached at this heading error
constexpr double kHoldTurnEnter_rad = 0.9;      // bow this far off the wanted heading: turn first
constexpr double kHoldTurnExit_rad = 0.25;
constexpr double kHoldTurnBurst = 0.35;       // fan fraction of a turn on the spot
constexpr double kHoldTurnCoast_s = 1.6;      // yaw rate x this: what the bow turns on by itself
constexpr double kHoldTurnSurge_mps = 0.1;    // surge that switches the turn's thrust direction
constexpr double kReleaseHeading_rad = 0.15;  // release only with the bow this close to upstream
constexpr double kReleaseSlide_mps = 0.03;    // ... and sliding across the current slower than this
// Outside its radius with the motors on but the fan near idle (the point outside the bow's
// cone), carried a radius beyond the nearest it came and no nearer for kHoldStall_s (by
// kHoldProgress_m): the drift learnt is wrong, coast and learn it again.
constexpr double kHoldStall_s = 20.0;
constexpr double kHoldProgress_m = 0.5;
constexpr double kHoldIdleFan = 0.25;  // ... while the hold's fan fraction stays below this

double sgn(double v) {
  return v < 0.0 ? -1.0 : 1.0;
}

// Speed for coming to a final point: eased in with the distance so it is not overshot, and low
// while the point is well off the course, so a point inside the turning circle is turned towards
// instead of orbited. (An air-boat skids: what counts is the direction it moves in over the
// ground.)
double arrival_speed(const physics::BoatKinematics& k, const Vec2& point, double speed_mps) {
  const Vec2 to_point = point - k.position_m.head<2>();
  double cap = std::max(kArriveMinSpeed_mps, kArriveGain_ps * to_point.norm());
  const Vec2 v = k.velocity_world_mps.head<2>();
  const double course = v.norm() > kArriveMinSpeed_mps ? std::atan2(v.y(), v.x()) : k.yaw_rad;
  const double off_course = wrap_angle(std::atan2(to_point.y(), to_point.x()) - course);
  if (std::abs(off_course) > kArriveTurn_rad) cap = kArriveMinSpeed_mps;
  return std::min(speed_mps, cap);
}

}  // namespace

const char* to_string(ControlMode m) {
  switch (m) {
    case ControlMode::kIdle:
      return "idle";
    case ControlMode::kGoto:
      return "goto";
    case ControlMode::kPath:
      return "path";
    case ControlMode::kStationKeep:
      return "station_keep";
  }
  return "idle";
}

const char* to_string(ControlEventKind k) {
  switch (k) {
    case ControlEventKind::kWaypointReached:
      return "WaypointReached";
    case ControlEventKind::kPathCompleted:
      return "PathCompleted";
    case ControlEventKind::kGotoReached:
      return "GotoReached";
    case ControlEventKind::kStationEngaged:
      return "StationKeepEngaged";
    case ControlEventKind::kStationReleased:
      return "StationKeepReleased";
    case ControlEventKind::kShoreBackOff:
      return "ShoreBackOff";
  }
  return "Control";
}

BoatController::BoatController(const model::BoatModel& model)
    : model_{model.control, model.actuators, model.hydro, footprint_of(model)} {}

void BoatController::begin(ControlMode m) {
  tracking_.end_path();
  if (m == ControlMode::kPath || m == ControlMode::kGoto) tracking_.begin_path();
  mode_ = m;
  next_ = 0;
  have_segment_start_ = false;
  station_on_ = false;
  speed_integral_ = 0.0;
  velocity_integral_ = Vec2::Zero();
  pivot_side_ = 0.0;
  drift_mps_ = Vec2::Zero();
  released_s_ = 0.0;
  hold_reference_rad_ = 0.0;
  drift_learned_ = false;
  hold_fan_ = 0.0;
  turn_thrust_sign_ = 1.0;
  back_off_.reset();
  shore_turn_ = false;
  hold_at_end_ = false;
}

void BoatController::follow_path(std::vector<Vec2> waypoints, std::optional<double> speed_mps,
                                 std::optional<double> radius_m) {
  begin(waypoints.empty() ? ControlMode::kIdle : ControlMode::kPath);
  path_ = std::move(waypoints);
  speed_mps_ = speed_mps.value_or(model_.control.cruise_speed_mps);
  radius_m_ = radius_m.value_or(model_.control.acceptance_radius_m);
}

void BoatController::go_to(const Vec2& point, std::optional<double> speed_mps,
                           std::optional<double> radius_m) {
  begin(ControlMode::kGoto);
  path_ = {point};
  speed_mps_ = speed_mps.value_or(model_.control.cruise_speed_mps);
  radius_m_ = radius_m.value_or(model_.control.acceptance_radius_m);
}

void BoatController::station_keep(const Vec2& point, std::optional<double> radius_m) {
  if (mode_ == ControlMode::kStationKeep && target_ == point) {
    radius_m_ = radius_m.value_or(model_.control.station_radius_m);
    return;
  }
  begin(ControlMode::kStationKeep);
  path_.clear();
  target_ = point;
  radius_m_ = radius_m.value_or(model_.control.station_radius_m);
  speed_mps_ = model_.control.cruise_speed_mps;
}

void BoatController::stop() {
  // Keep the rest of the path: the path is dropped only by a new command.
  if (mode_ == ControlMode::kPath || mode_ == ControlMode::kGoto) {
    path_.erase(path_.begin(), path_.begin() + static_cast<std::ptrdiff_t>(next_));
  } else {
    path_.clear();
  }
  tracking_.end_path();
  mode_ = ControlMode::kIdle;
  next_ = 0;
  station_on_ = false;
  speed_integral_ = 0.0;
  back_off_.reset();
  shore_turn_ = false;
}

std::vector<Vec2> BoatController::remaining_path() const {
  if (mode_ == ControlMode::kStationKeep) return {};
  const std::size_t from = (mode_ == ControlMode::kIdle) ? 0 : next_;
  return {path_.begin() + static_cast<std::ptrdiff_t>(std::min(from, path_.size())), path_.end()};
}

physics::ActuatorCommand BoatController::steer(const physics::BoatKinematics& k, const Vec2& from,
                                               const Vec2& to, double speed_mps, double dt_s) {
  return model_.control.guidance == model::Guidance::kPivotTurns
             ? steer_pivot_turns(k, from, to, speed_mps, dt_s)
             : steer_velocity_vector(k, from, to, speed_mps, dt_s);
}

physics::ActuatorCommand BoatController::steer_velocity_vector(const physics::BoatKinematics& k,
                                                               const Vec2& from, const Vec2& to,
                                                               double speed_mps, double dt_s) {
  const model::ControlParams& c = model_.control;
  const Vec2 pos = k.position_m.head<2>();
  // Line-of-sight guidance: aim at the point `lookahead` ahead of our projection on the segment.
  const Vec2 seg = to - from;
  const double len = seg.norm();
  Vec2 aim = to;
  if (len > 1e-6) {
    const Vec2 dir = seg / len;
    const double along = std::clamp((pos - from).dot(dir), 0.0, len);
    const double ahead = along + c.lookahead_m;
    aim = ahead >= len ? to : Vec2(from + dir * ahead);
  }
  const Vec2 to_aim = aim - pos;
  const double dist = to_aim.norm();
  const Vec2 dir =
      dist > 1e-9 ? Vec2(to_aim / dist) : Vec2(std::cos(k.yaw_rad), std::sin(k.yaw_rad));

  // Velocity-vector guidance: an air-boat skids (no keel), so steering the bow at the aim point
  // leaves the track far off in turns and in cross-currents. Point the bow (the thrust) along the
  // desired ground velocity plus a correction of the ground-velocity error, with a bounded integral
  // that learns a steady cross-current; the correction turns the bow at most kMaxCorrection_rad off
  // the track, less at low speed where it would only make the hull skid.
  const Vec2 v_ground = k.velocity_world_mps.head<2>();
  const Vec2 v_des = avoid(dir * speed_mps, speed_mps);
  const double track = std::atan2(v_des.y(), v_des.x());
  const Vec2 v_err = v_des - v_ground;
  velocity_integral_ += v_err * (kVelocityKi * dt_s);
  if (velocity_integral_.norm() > kVelocityIntegralLimit_mps) {
    velocity_integral_ *= kVelocityIntegralLimit_mps / velocity_integral_.norm();
  }
  const Vec2 push = v_des + kVelocityKp * v_err + velocity_integral_;
  const double cap = kMaxCorrection_rad * std::min(1.0, speed_mps / kFullCorrectionSpeed_mps);
  const double heading_d =
      track + std::clamp(wrap_angle(std::atan2(push.y(), push.x()) - track), -cap, cap);
  return actuate(k, heading_d, speed_mps, dt_s);
}

physics::ActuatorCommand BoatController::steer_pivot_turns(const physics::BoatKinematics& k,
                                                           const Vec2& from, const Vec2& to,
                                                           double speed_mps, double dt_s) {
  const model::ControlParams& c = model_.control;
  const Vec2 pos = k.position_m.head<2>();
  const Vec2 seg = to - from;
  const double len = seg.norm();
  const Vec2 to_point = to - pos;
  // Line-of-sight guidance (Fossen 2021, sec. 12.4): the course towards the point `lookahead`
  // ahead of the boat's projection on the leg. Within half a lookahead of the leg's end, and on a
  // leg too short to have a direction, towards the point itself, so it is hit, not passed beside.
  double course_d = std::atan2(to_point.y(), to_point.x());
  if (len > 1e-6) {
    const Vec2 dir = seg / len;
    const Vec2 rel = pos - from;
    const double along = rel.dot(dir);
    const double cross = dir.x() * rel.y() - dir.y() * rel.x();  // left of the leg > 0
    if (len - along > kAimAtPointFraction * c.los_lookahead_m) {
      course_d = std::atan2(dir.y(), dir.x()) - std::atan(cross / c.los_lookahead_m);
    }
  }
  // Velocity-vector guidance: an air-boat has no keel and skids -- its velocity lags its bow by
  // seconds (the sway decays with m_y / Y_v) -- so the bow, i.e. the thrust, points along the
  // wanted ground velocity plus a correction of the ground-velocity error, with a bounded
  // integral that learns a steady cross-current. The fan then also takes off the skid. The
  // correction turns the bow at most kMaxCorrection_rad off the course, less at low speed.
  course_d = detour_course(pos, to, course_d);
  const Vec2 v_ground = k.velocity_world_mps.head<2>();
  // The reactive avoidance layer may change the wanted velocity (collision_avoidance.h).
  const Vec2 v_des = avoid(Vec2(std::cos(course_d), std::sin(course_d)) * speed_mps, speed_mps);
  if (speed_mps > 0.0) course_d = std::atan2(v_des.y(), v_des.x());
  const Vec2 v_err = v_des - v_ground;
  // (Not while pivoting: the error then is the turn itself, not a current, and would wind up.)
  if (pivot_side_ == 0.0) velocity_integral_ += v_err * (kVelocityKi * dt_s);
  if (velocity_integral_.norm() > kVelocityIntegralLimit_mps) {
    velocity_integral_ *= kVelocityIntegralLimit_mps / velocity_integral_.norm();
  }
  const Vec2 push = v_des + kVelocityKp * v_err + velocity_integral_;
  const double cap = kMaxCorrection_rad * std::min(1.0, speed_mps / kFullCorrectionSpeed_mps);
  double heading_d = course_d;
  if (push.norm() > 1e-9) {
    heading_d += std::clamp(wrap_angle(std::atan2(push.y(), push.x()) - course_d), -cap, cap);
  }
  // A turn the hull cannot make at speed is made as a pivot: a large heading error, or the point
  // inside the turning circle -- at bearing theta off the course the circle through a point d
  // away has radius d / (2 sin theta); the bearing is taken off the track, not the bow, as the
  // hull skids. Without it the boat orbits a point it passes close by.
  const double err = wrap_angle(heading_d - k.yaw_rad);
  const double track =
      v_ground.norm() > kPivotMaxSurge_mps ? std::atan2(v_ground.y(), v_ground.x()) : k.yaw_rad;
  const double bearing = std::abs(wrap_angle(std::atan2(to_point.y(), to_point.x()) - track));
  const bool inside_circle =
      bearing > kMinBearing_rad &&
      to_point.norm() < 2.0 * kTurnRadius_m * std::sin(std::min(bearing, 0.5 * M_PI));
  update_turn_side(err, std::abs(err) > kPivotEnter_rad || inside_circle, kPivotExit_rad);
  if (pivot_side_ == 0.0) turn_thrust_sign_ = 1.0;
  if (pivot_side_ != 0.0) return pivot(k, heading_d, to_point.norm() > kPivotAsternFrom_m);
  return actuate(k, heading_d, speed_mps, dt_s);
}

physics::ActuatorCommand BoatController::pivot(const physics::BoatKinematics& k, double heading_d,
                                               bool astern) {
  // The side is kept for the whole turn: a wanted heading that moves through the stern would
  // otherwise turn the bow back and forth.
  const double surge = k.velocity_body_mps.x();
  if (astern && surge > kPivotSwitchSurge_mps) turn_thrust_sign_ = -1.0;
  if (!astern || surge < -kPivotSwitchSurge_mps) turn_thrust_sign_ = 1.0;
  const double fraction = pivot_burst(k, heading_d, turn_thrust_sign_) ? 1.0 : 0.0;
  return turn_thrust_sign_ > 0.0 ? hard_over(fraction)
                                 : astern_turn_command(model_.actuators, pivot_side_, fraction);
}

double BoatController::detour_course(const Vec2& pos, const Vec2& to, double course_d) const {
  // A boat holding station on the way is an obstacle the velocity avoidance steers round only at
  // the last moment, when the hull (which turns by pivots and skids) can no longer follow; so the
  // course is laid beside it from afar.
  if (mode_ != ControlMode::kPath && mode_ != ControlMode::kGoto) return course_d;
  // Which boat is in the way, and on which side, by the straight line to the point (the line of
  // sight's course swings with the cross-track error, and the side with it).
  const double reach = (to - pos).norm();
  if (reach < 1e-9) return course_d;
  const Vec2 dir = (to - pos) / reach;
  const AvoidanceNeighbour* in_way = nullptr;
  double nearest = reach;
  double cross = 0.0;
  for (const AvoidanceNeighbour& n : avoidance_.neighbours) {
    if (n.reciprocal) continue;
    const Vec2 rel = n.body.position_m - pos;
    const double along = rel.dot(dir);
    const double off = dir.x() * rel.y() - dir.y() * rel.x();  // left of the course > 0
    if (along <= 0.0 || along >= nearest ||
        std::abs(off) >= n.body.radius_m + avoidance_.self.radius_m) {
      continue;
    }
    in_way = &n;
    nearest = along;
    cross = off;
  }
  if (in_way == nullptr) return course_d;
  // Pass it on the right (with it on the port side, as the avoidance's passing rule does), unless
  // it lies clearly to the right already (by half the two circles); the other side where a shore
  // leaves no room on that one, and no detour where neither has room.
  const double clear = in_way->body.radius_m + avoidance_.self.radius_m;
  const double first = cross < -0.5 * clear ? 1.0 : -1.0;
  const Vec2 left(-dir.y(), dir.x());
  for (const double side : {first, -first}) {
    const Vec2 aim = in_way->body.position_m + left * (side * (clear + kDetourMargin_m));
    if (room_beside(in_way->body.position_m, aim, avoidance_.self.radius_m)) {
      return std::atan2(aim.y() - pos.y(), aim.x() - pos.x());
    }
  }
  return course_d;
}

bool BoatController::room_beside(const Vec2& from, const Vec2& aim, double radius_m) const {
  for (const ShoreSegment& shore : shores_) {
    if (segments_intersect(from, aim, shore.a, shore.b) ||
        distance_to_segment(aim, shore.a, shore.b) < radius_m) {
      return false;
    }
  }
  return true;
}

double BoatController::acceptance_radius(std::size_t i) const {
  // A point that a boat which does not avoid (holding station, drifting) covers -- a dock where
  // boats wait after their swap, a corner round an island where paths meet -- cannot be reached
  // without touching it: it counts once this boat is as near as that boat lets it come.
  double r = radius_m_;
  for (const AvoidanceNeighbour& n : avoidance_.neighbours) {
    const double clear = n.body.radius_m + avoidance_.self.radius_m;
    if (!n.reciprocal && (n.body.position_m - path_[i]).norm() < clear) {
      r = std::max(r, radius_m_ + clear);
    }
  }
  return r;
}

std::optional<physics::ActuatorCommand> BoatController::brake_before_contact(
    const physics::BoatKinematics& k) const {
  // The velocity avoidance asks for is one the hull reaches only over seconds: it skids, and a
  // boat that turns away from another still slides on towards it. So where the velocities the
  // boats have now meet soon, the fan takes way off instead of driving the turn.
  if (!model_.control.contact_brake) return std::nullopt;
  AvoidanceBody self = avoidance_.self;
  self.radius_m = self.hull_radius_m + kBrakeMargin_m;
  const Vec2 bow(std::cos(k.yaw_rad), std::sin(k.yaw_rad));
  double fraction = 0.0;
  double aligned = 0.0;  // |cosine| between the bow and the boat braked for; 0: none
  for (const AvoidanceNeighbour& n : avoidance_.neighbours) {
    AvoidanceBody other = n.body;
    other.radius_m = other.hull_radius_m + kBrakeMargin_m;
    const Vec2 to_other = n.body.position_m - self.position_m;
    const Vec2 closing = self.velocity_mps - n.body.velocity_mps;
    const double dist = to_other.norm();
    // Closing on it soon, or (a boat that does not avoid) already inside the two avoidance
    // circles and not getting away from it: a current that carries both keeps them together.
    const bool soon =
        to_other.dot(closing) > 0.0 && time_to_contact(self, other, kBrakeHorizon_s) >= 0.0;
    const bool stuck = (!n.reciprocal || mode_ == ControlMode::kStationKeep) &&
                       dist < n.body.radius_m + avoidance_.self.radius_m + kEscapeBeyond_m &&
                       -to_other.dot(closing) < kEscapeOpening_mps * dist;
    if (dist < 1e-9 || (!soon && !stuck)) continue;
    // The fan along the bow, away from the other boat. With the bow across the line to it the fan
    // can do little either way: the steering's command stays. Of several, the best aligned one.
    const double cos_bow = bow.dot(to_other / dist);
    if (std::abs(cos_bow) < kBrakeMinCos || std::abs(cos_bow) <= aligned) continue;
    aligned = std::abs(cos_bow);
    fraction = cos_bow > 0.0 ? -kBrakeFan : kBrakeFan;
  }
  if (aligned == 0.0) return std::nullopt;
  physics::ActuatorCommand cmd;  // servo centred: the thrust along the bow
  cmd.fan_fraction[0] = fraction;
  if (model_.actuators.layout == model::ActuatorLayout::kDifferential) {
    cmd.fan_fraction[1] = fraction;
  }
  return cmd;
}

bool BoatController::pivot_burst(const physics::BoatKinematics& k, double heading_d,
                                 double thrust_sign) const {
  const double err = turn_to_go(k, heading_d);
  const double rate = k.angular_body_radps.z() * pivot_side_;  // towards the wanted heading > 0
  const double wanted =
      std::min(kPivotMaxRate_radps, std::sqrt(2.0 * kPivotDecel_radps2 * std::max(0.0, err)));
  // Thrust only once the hull has nearly stopped, sideways too: a fan turning a boat that still
  // has way on -- or that its own side force has set sliding -- slews it round a wide arc.
  return rate < wanted && thrust_sign * k.velocity_body_mps.x() < kPivotMaxSurge_mps &&
         k.velocity_body_mps.head<2>().norm() < kPivotMaxSpeed_mps;
}

void BoatController::update_turn_side(double err, bool start, double exit_rad) {
  if (pivot_side_ == 0.0) {
    if (start) pivot_side_ = sgn(err);
    return;
  }
  const double towards_side = err * pivot_side_;
  if (std::abs(err) <= exit_rad) {
    pivot_side_ = 0.0;
  } else if (towards_side < 0.0 && towards_side > -0.5 * M_PI) {
    // Overshot, or the wanted heading moved to the other side (not through the stern): turn
    // back. Kept, the side would leave the boat at rest with no wish to turn.
    pivot_side_ = -pivot_side_;
  }
}

double BoatController::turn_to_go(const physics::BoatKinematics& k, double heading_d) const {
  double err = wrap_angle(heading_d - k.yaw_rad) * pivot_side_;
  if (err < -0.5 * M_PI) err += 2.0 * M_PI;
  return err;
}

physics::ActuatorCommand BoatController::hard_over(double fraction) const {
  physics::ActuatorCommand cmd;
  if (model_.actuators.layout == model::ActuatorLayout::kVectored) {
    const model::Fan& fan = model_.actuators.fans.front();
    cmd.fan_fraction[0] = fraction;
    cmd.vector_angle_rad =
        sgn(fan.position_m.x()) * pivot_side_ * model_.actuators.max_vector_angle_rad;
  } else {
    // Only the fan on the outside of the turn: the right fan (negative y) turns the boat left.
    const bool first_is_left = model_.actuators.fans[0].position_m.y() > 0.0;
    const bool left_turn = pivot_side_ > 0.0;
    cmd.fan_fraction[0] = (first_is_left != left_turn) ? fraction : 0.0;
    cmd.fan_fraction[1] = (first_is_left != left_turn) ? 0.0 : fraction;
  }
  return cmd;
}

double BoatController::steady_fan_fraction(double speed_mps) const {
  const model::Fan& fan = model_.actuators.fans.front();
  const double n_fans = model_.actuators.layout == model::ActuatorLayout::kDifferential ? 2.0 : 1.0;
  const double thrust = model_.hydro.x_u * speed_mps + model_.hydro.x_uu * speed_mps * speed_mps;
  return physics::fan_speed_for_thrust(fan, thrust / n_fans) / fan.max_speed_rps;
}

physics::ActuatorCommand BoatController::fan_command(double frac, double turn,
                                                     double max_vector_rad) const {
  physics::ActuatorCommand cmd;
  if (model_.actuators.layout == model::ActuatorLayout::kVectored) {
    // Yaw moment of a fan at x_f: x_f T sin(delta): the servo angle's sign follows the fan's side.
    const model::Fan& fan = model_.actuators.fans.front();
    cmd.fan_fraction[0] = frac;
    cmd.vector_angle_rad =
        sgn(fan.position_m.x()) * std::clamp(turn, -max_vector_rad, max_vector_rad);
  } else {
    // Right fan (negative y) stronger turns left.
    const bool first_is_left = model_.actuators.fans[0].position_m.y() > 0.0;
    const double diff = std::clamp(0.5 * turn, -1.0, 1.0) * std::max(frac, 0.3);
    const double left = std::clamp(frac - diff, 0.0, 1.0);
    const double right = std::clamp(frac + diff, 0.0, 1.0);
    cmd.fan_fraction[0] = first_is_left ? left : right;
    cmd.fan_fraction[1] = first_is_left ? right : left;
  }
  return cmd;
}

Vec2 BoatController::avoid(const Vec2& v_des, double& speed_mps) const {
  if (!under_control() || avoidance_.neighbours.empty()) return v_des;
  Vec2 v = safe_velocity(avoidance_, v_des);
  if (v == v_des) return v_des;  // nothing in the way: speed_mps stays as it was, bit for bit
  // Told to stop: keep the bow along the wanted track (a heading from a zero vector is arbitrary).
  const double n = v_des.norm();
  if (v.norm() < kMinAvoidSpeed_mps && n > 0.0) v = v_des * (kMinAvoidSpeed_mps / n);
  speed_mps = v.norm();
  return v;
}

physics::ActuatorCommand BoatController::actuate(const physics::BoatKinematics& k, double heading_d,
                                                 double speed_mps, double dt_s,
                                                 double max_vector_rad) {
  const model::ControlParams& c = model_.control;
  const double err = wrap_angle(heading_d - k.yaw_rad);
  const double yaw_rate = k.angular_body_radps.z();
  const double turn = c.heading_kp * err - c.heading_kd * yaw_rate;

  // Speed: slow down for large heading errors and near the end of a goto.
  // Turn first, then go: the hull skids wide in fast turns.
  double u_d = speed_mps * std::max(kMinTurnSpeedFactor, std::cos(std::clamp(err, -1.5, 1.5)));
  const double frac_ff = steady_fan_fraction(u_d);
  const double speed_err = u_d - k.velocity_body_mps.x();
  speed_integral_ = std::clamp(speed_integral_ + kSpeedKi * speed_err * dt_s, -kSpeedIntegralLimit,
                               kSpeedIntegralLimit);
  double frac = std::clamp(frac_ff + c.speed_kp * speed_err + speed_integral_, 0.0, 1.0);
  // An air-boat turns with its fan: keep enough thrust to turn when the heading is far off.
  frac = std::max(frac, kTurnFanFraction * std::min(1.0, std::abs(err) / kTurnFullError_rad));
  return fan_command(frac, turn, max_vector_rad);
}

physics::ActuatorCommand BoatController::update(const physics::BoatKinematics& k, double dt_s,
                                                std::vector<ControlEvent>& events) {
  const Vec2 pos = k.position_m.head<2>();
  if (!have_segment_start_) {
    segment_start_ = pos;
    have_segment_start_ = true;
  }
  tracking_.observe(pos, k.yaw_rad);
  switch (mode_) {
    case ControlMode::kIdle:
      return {};
    case ControlMode::kPath:
    case ControlMode::kGoto: {
      while (next_ < path_.size() && (path_[next_] - pos).norm() <= acceptance_radius(next_)) {
        if (mode_ == ControlMode::kPath) {
          events.push_back({ControlEventKind::kWaypointReached, static_cast<int>(next_)});
        }
        tracking_.leg_completed(segment_start_, path_[next_],
                                next_ + 1 < path_.size() ? &path_[next_ + 1] : nullptr);
        segment_start_ = path_[next_];
        ++next_;
      }
      if (next_ >= path_.size()) {
        events.push_back({mode_ == ControlMode::kPath ? ControlEventKind::kPathCompleted
                                                      : ControlEventKind::kGotoReached,
                          static_cast<int>(path_.size())});
        if (hold_at_end_) {
          const Vec2 last = path_.back();
          station_keep(last);
          return {};
        }
        path_.clear();
        tracking_.end_path();
        mode_ = ControlMode::kIdle;
        next_ = 0;
        return {};
      }
      tracking_.following(pos, k.yaw_rad, segment_start_, path_[next_]);
      if (model_.control.shore_back_off) {
        if (auto cmd = recover_from_shore(k, dt_s, events)) return *cmd;
      }
      double speed = speed_mps_;
      if (mode_ == ControlMode::kGoto || next_ + 1 == path_.size()) {
        speed = arrival_speed(k, path_[next_], speed);
      } else if (model_.control.guidance == model::Guidance::kPivotTurns) {
        speed = corner_speed(pos, speed);
      }
      const physics::ActuatorCommand cmd = steer(k, segment_start_, path_[next_], speed, dt_s);
      return brake_before_contact(k).value_or(cmd);
    }
    case ControlMode::kStationKeep: {
      const double d = (target_ - pos).norm();
      // Motors on at radius - hysteresis, and at most half-way out: the correction's first turn
      // carries the hull a few metres further, which a wide radius must still hold.
      const double on_at =
          std::max(0.0, std::min(radius_m_ - model_.control.station_hysteresis_m, 0.5 * radius_m_));
      if (!station_on_) {
        // Once the boat's own way has died down, its ground velocity is the current: remember it.
        released_s_ += dt_s;
        if (released_s_ >= kDriftSettle_s) {
          const Vec2 v = k.velocity_world_mps.head<2>();
          drift_mps_ += std::min(1.0, dt_s / kDriftFilter_s) * (v - drift_mps_);
        }
        drift_learned_ = drift_learned_ || released_s_ >= kDriftLearn_s;
      }
      // First coast and learn the current, wherever the boat is: which way the bow must face to
      // hold depends on it. A boat inside the radius, drifting out with its bow into the current,
      // goes on with what it has learnt so far; lying across the current it waits: its sway
      // takes some 12 s to pick up the current, so a young estimate points the wrong way.
      const bool known = drift_learned_ ||
                         (d <= radius_m_ && drift_mps_.norm() > kMinDrift_mps && bow_into_drift(k));
      if (!station_on_ && d > on_at && known) {
        station_on_ = true;
        speed_integral_ = 0.0;
        velocity_integral_ = Vec2::Zero();
        pivot_side_ = 0.0;
        hold_reference_rad_ = std::atan2(target_.y() - pos.y(), target_.x() - pos.x());
        hold_best_m_ = d;
        hold_stalled_s_ = 0.0;
        events.push_back({ControlEventKind::kStationEngaged, 0});
      } else if (station_on_ && losing_ground(d, dt_s)) {
        // Carried off with the motors on: the drift learnt while coasting was not the one acting
        // now (learnt while the boat's own way was still dying out, or a wind that changed).
        station_on_ = false;
        released_s_ = 0.0;
        drift_learned_ = false;
        events.push_back({ControlEventKind::kStationReleased, 0});
      } else if (station_on_ && ((d < kStationOffFraction * radius_m_ && bow_into_drift(k)) ||
                                 (d < on_at && drift_mps_.norm() <= kMinDrift_mps))) {
        // Back near the point (with no current known yet: inside the engage distance, so the
        // drift can be learned while coasting).
        station_on_ = false;
        released_s_ = 0.0;
        events.push_back({ControlEventKind::kStationReleased, 0});
      }
      if (!station_on_) return {};
      const physics::ActuatorCommand cmd = hold(k);
      return brake_before_contact(k).value_or(cmd);
    }
  }
  return {};
}

std::optional<physics::ActuatorCommand> BoatController::recover_from_shore(
    const physics::BoatKinematics& k, double dt_s, std::vector<ControlEvent>& events) {
  const bool was_backing = back_off_.backing_off();
  if (auto cmd = back_off_.update(k, model_.hull, shores_, model_.actuators, dt_s)) {
    if (!was_backing) {
      events.push_back({ControlEventKind::kShoreBackOff, 0});
      shore_turn_ = false;  // pinned again while turning: back off first
    }
    return cmd;
  }
  if (was_backing) {
    // Clear of the shore: the follower starts afresh, once the bow is turned on the spot towards
    // the point (the backing off leaves it facing the shore; a turn at way would meet it again).
    speed_integral_ = 0.0;
    velocity_integral_ = Vec2::Zero();
    pivot_side_ = 0.0;
    shore_turn_ = true;
  }
  if (!shore_turn_) return std::nullopt;
  const Vec2 pos = k.position_m.head<2>();
  const Vec2 to = path_[next_] - pos;
  const double heading_d = std::atan2(to.y(), to.x());
  const double err = wrap_angle(heading_d - k.yaw_rad);
  update_turn_side(err, std::abs(err) > kPivotExit_rad, kPivotExit_rad);
  if (pivot_side_ == 0.0) {
    shore_turn_ = false;
    return std::nullopt;
  }
  // While the bow faces the shore the turn is made astern: forward thrust would drive it back on.
  const std::optional<ShoreProximity> near =
      nearest_shore(model_.hull, pos, k.yaw_rad, shores_, ShoreBackOff::kClear_m);
  const Vec2 bow(std::cos(k.yaw_rad), std::sin(k.yaw_rad));
  if (!near || bow.dot(near->away) >= 0.0) return pivot(k, heading_d);
  return astern_turn_command(model_.actuators, pivot_side_,
                             pivot_burst(k, heading_d, -1.0) ? 1.0 : 0.0);
}

double BoatController::corner_speed(const Vec2& pos, double speed_mps) const {
  const Vec2& w = path_[next_];
  const Vec2 in = w - segment_start_;
  const Vec2 out = path_[next_ + 1] - w;
  if (in.norm() < 1e-6 || out.norm() < 1e-6) return speed_mps;
  const double turn =
      std::abs(wrap_angle(std::atan2(out.y(), out.x()) - std::atan2(in.y(), in.x())));
  const double share = std::clamp(
      (turn - kCornerFreeTurn_rad) / (kCornerFullTurn_rad - kCornerFreeTurn_rad), 0.0, 1.0);
  const double at_corner = speed_mps + share * (std::min(kCornerSpeed_mps, speed_mps) - speed_mps);
  const double before = std::max(0.0, (w - pos).norm() - radius_m_);
  return std::min(speed_mps, at_corner + kCornerDecel_ps * before);
}

bool BoatController::losing_ground(double d, double dt_s) {
  // A turn on the spot is no hold yet (the current carries the boat on while it turns), and a
  // boat that fights the drift with its fan would only lose more by coasting.
  if (d < hold_best_m_ - kHoldProgress_m || pivot_side_ != 0.0 || hold_fan_ > kHoldIdleFan) {
    hold_best_m_ = d;
    hold_stalled_s_ = 0.0;
    return false;
  }
  hold_stalled_s_ += dt_s;
  return hold_stalled_s_ >= kHoldStall_s && d > radius_m_ && d > hold_best_m_ + radius_m_;
}

bool BoatController::bow_into_drift(const physics::BoatKinematics& k) const {
  // Released only with the bow into the current, so the next correction starts straight ahead.
  if (drift_mps_.norm() <= kMinDrift_mps) return true;
  const double up = std::atan2(-drift_mps_.y(), -drift_mps_.x());
  // ... and not sliding across it: the hull's sway dies away over some 12 s with the fan off, so a
  // boat released while sliding sideways coasts on across the current.
  const Vec2 across(-std::sin(up), std::cos(up));
  const Vec2 v_water = k.velocity_world_mps.head<2>() - drift_mps_;
  return std::abs(wrap_angle(k.yaw_rad - up)) < kReleaseHeading_rad &&
         std::abs(v_water.dot(across)) < kReleaseSlide_mps;
}

physics::ActuatorCommand BoatController::hold(const physics::BoatKinematics& k) {
  // Velocity-vector station keeping. The wanted ground velocity is towards the point; the thrust
  // -- the bow -- points along the water velocity that gives it: v_des - drift, plus a share of
  // the ground-velocity error (which also takes out what the drift estimate misses). Near the
  // point the bow is kept within a cone round upstream (a ferry glide across the current, a surge
  // against it); a point downstream is left to the current with the bow upstream. Farther out
  // the cone widens. A bow far off the wanted heading is turned on the spot first
  // (turn_on_the_spot()): turned under way the hull skids round a loop wider than the radius.
  const Vec2 pos = k.position_m.head<2>();
  const Vec2 to_target = target_ - pos;
  const double d = to_target.norm();
  Vec2 v_des = kHoldPositionGain_ps * to_target;
  if (v_des.norm() > kHoldMaxSpeed_mps) v_des *= kHoldMaxSpeed_mps / v_des.norm();
  // With the motors on the hold avoids the other boats as the path follower does (a transit to a
  // far point would otherwise cross their tracks blind).
  double hold_speed = v_des.norm();
  v_des = avoid(v_des, hold_speed);
  const bool current = drift_mps_.norm() > kMinDrift_mps;
  const Vec2 drift = current ? drift_mps_ : Vec2::Zero();
  const Vec2 v_ground = k.velocity_world_mps.head<2>();
  const Vec2 push = v_des - drift + kHoldVelocityKp * (v_des - v_ground);
  if (push.norm() < 1e-6) return {};
  const double along = std::atan2(push.y(), push.x());
  // The cone's axis: upstream; in still water the bearing of the point when the motors came on.
  double& axis = hold_reference_rad_;
  if (current) axis = std::atan2(-drift.y(), -drift.x());
  double off = wrap_angle(along - axis);
  // From kHoldTransitRadii out any heading: a point far downstream is driven to, not drifted to
  // (in a weak current that would take minutes).
  const double radii = d / radius_m_;
  const double near = std::clamp((radii - 1.0) / (kHoldFarRadii - 1.0), 0.0, 1.0);
  const double far =
      std::clamp((radii - kHoldFarRadii) / (kHoldTransitRadii - kHoldFarRadii), 0.0, 1.0);
  const double cone = kHoldNearCone_rad + near * (kHoldFarCone_rad - kHoldNearCone_rad) +
                      far * (M_PI - kHoldFarCone_rad);
  if (!current && std::abs(off) > kHoldNewLine_rad) {
    axis = along;  // still water, the point passed: come back along a new line
    off = 0.0;
  }
  // Nothing of the wanted water velocity along the cone (the point is downstream): drift with the
  // bow upstream, ready for the next correction.
  const double edge = std::clamp(off, -cone, cone);
  const double heading_d = std::cos(off - edge) > 0.0 ? axis + edge : axis;
  const double err = wrap_angle(heading_d - k.yaw_rad);
  update_turn_side(err, std::abs(err) > kHoldTurnEnter_rad, kHoldTurnExit_rad);
  if (pivot_side_ != 0.0) return turn_on_the_spot(k, heading_d);
  // Thrust for the wanted water speed along the bow (the damping law), no more: surging upstream
  // when the point is abeam would just carry the boat past it.
  const Vec2 bow(std::cos(heading_d), std::sin(heading_d));
  const double s = std::clamp(push.dot(bow), 0.0, speed_mps_);
  double frac = std::clamp(steady_fan_fraction(s), 0.0, 1.0);
  // An air-boat turns with its fan: enough thrust to turn the bow when it is off.
  frac = std::max(frac, kHoldTurnFan * std::min(1.0, std::abs(err) / kHoldTurnFullError_rad));
  hold_fan_ = frac;
  const double turn =
      model_.control.heading_kp * err - model_.control.heading_kd * k.angular_body_radps.z();
  return fan_command(frac, turn, kHoldMaxVector_rad);
}

physics::ActuatorCommand BoatController::turn_on_the_spot(const physics::BoatKinematics& k,
                                                          double heading_d) {
  // As pivot(), servo hard over, but at a low fan speed and only while the bow would not coast
  // to the wanted heading by itself: every newton-second of side thrust slides the hull about
  // 1/Y_v metres, so the turn that moves the boat least is a slow one. The thrust turns the bow
  // the same way forward (servo one side) and reversed (servo the other): it is reversed once the
  // hull surges ahead, forward once it backs, so the turn does not carry the boat off.
  const double surge = k.velocity_body_mps.x();
  if (surge > kHoldTurnSurge_mps) turn_thrust_sign_ = -1.0;
  if (surge < -kHoldTurnSurge_mps) turn_thrust_sign_ = 1.0;
  const double rate = k.angular_body_radps.z() * pivot_side_;
  const double fraction = turn_to_go(k, heading_d) > rate * kHoldTurnCoast_s ? kHoldTurnBurst : 0.0;
  return turn_thrust_sign_ > 0.0 ? hard_over(fraction)
                                 : astern_turn_command(model_.actuators, pivot_side_, fraction);
}

void BoatController::append_state(std::vector<double>& out) const {
  out.insert(out.end(), {static_cast<double>(mode_), static_cast<double>(next_),
                         static_cast<double>(path_.size()), segment_start_.x(), segment_start_.y(),
                         speed_integral_, velocity_integral_.x(), velocity_integral_.y(),
                         station_on_ ? 1.0 : 0.0});
  if (model_.control.guidance == model::Guidance::kPivotTurns) out.push_back(pivot_side_);
  tracking_.append_state(out);
  back_off_.append_state(out);
  if (shore_turn_) out.insert(out.end(), {1.0, pivot_side_});
  if (hold_at_end_) out.push_back(2.0);
}

}  // namespace flotilla::sim
