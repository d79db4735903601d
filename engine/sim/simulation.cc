// The fixed-step loop: scripted commands, control-rate updates, physics, events.
#include "engine/sim/simulation.h"

#include <cmath>
#include <stdexcept>

namespace flotilla::sim {

struct Simulation::BoatRuntime {
  std::shared_ptr<const model::BoatModel> model;
  BoatController controller;
  Battery battery;
  BoatStats stats;
  Vec2 last_position{0.0, 0.0};
  std::vector<ControlEvent> control_events;
  std::vector<BatteryEvent> battery_events;
};

namespace {

int divisor_for(double rate_hz, double dt_s) {
  if (rate_hz <= 0.0) return 1;
  return std::max(1, static_cast<int>(std::lround(1.0 / (rate_hz * dt_s))));
}

SimEventKind event_kind(ControlEventKind k) {
  switch (k) {
    case ControlEventKind::kWaypointReached:
      return SimEventKind::kWaypointReached;
    case ControlEventKind::kPathCompleted:
      return SimEventKind::kPathCompleted;
    case ControlEventKind::kGotoReached:
      return SimEventKind::kGotoReached;
    case ControlEventKind::kStationEngaged:
      return SimEventKind::kStationEngaged;
    case ControlEventKind::kStationReleased:
      return SimEventKind::kStationReleased;
    case ControlEventKind::kShoreBackOff:
      return SimEventKind::kShoreBackOff;
  }
  return SimEventKind::kCommand;
}

SimEventKind event_kind(BatteryEventKind k) {
  switch (k) {
    case BatteryEventKind::kLow:
      return SimEventKind::kBatteryLow;
    case BatteryEventKind::kCritical:
      return SimEventKind::kBatteryCritical;
    case BatteryEventKind::kEmpty:
      return SimEventKind::kBatteryEmpty;
  }
  return SimEventKind::kBatteryLow;
}

SimEventPayload control_payload(const ControlEvent& e) {
  switch (e.kind) {
    case ControlEventKind::kWaypointReached:
      return WaypointReached{e.index};
    case ControlEventKind::kPathCompleted:
    case ControlEventKind::kGotoReached:
      return PathEnded{e.index};
    case ControlEventKind::kStationEngaged:
    case ControlEventKind::kStationReleased:
    case ControlEventKind::kShoreBackOff:
      break;
  }
  return {};
}

// The water's edge, then the islands and the obstacles, in the world's order.
std::vector<const Polygon*> shore_polygons(const world::WorldSpec& w) {
  std::vector<const Polygon*> out{&w.water};
  for (const world::Obstacle& o : w.islands) out.push_back(&o.polygon);
  for (const world::Obstacle& o : w.obstacles) out.push_back(&o.polygon);
  return out;
}

}  // namespace

Simulation::Simulation(world::ScenarioSpec scenario,
                       std::vector<std::shared_ptr<const model::BoatModel>> boat_models,
                       SimulationOptions options)
    : scenario_(std::move(scenario)), options_(options), dt_s_(scenario_.sim.dt_s) {
  if (!(dt_s_ > 0.0)) throw std::invalid_argument("simulation dt_s must be positive");
  if (boat_models.size() != scenario_.boats.size()) {
    throw std::invalid_argument("one boat model per scenario boat is required");
  }
  control_divisor_ = divisor_for(scenario_.sim.control_rate_hz, dt_s_);
  record_divisor_ = divisor_for(scenario_.sim.record_rate_hz, dt_s_);
  duration_ticks_ = static_cast<Tick>(std::llround(scenario_.sim.duration_s / dt_s_));
  const std::uint64_t seed = scenario_.sim.seed;
  current_ = fields::CurrentField(scenario_.world.current);
  wind_ = fields::WindField(scenario_.world.wind, RngStream(seed, "wind"));

  physics::WaterWorldOptions wo;
  wo.fidelity = scenario_.sim.fidelity;
  wo.dt_s = dt_s_;
  wo.apply_forces = !options_.bare_physics;
  world_ = std::make_unique<physics::WaterWorld>(scenario_.world, wo, &current_, &wind_);

  for (const Polygon* poly : shore_polygons(scenario_.world)) {
    const std::vector<Vec2>& pts = poly->points;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      shores_.push_back(ShoreSegment{pts[i], pts[(i + 1) % pts.size()]});
    }
  }

  const double control_period_s = control_divisor_ * dt_s_;
  boats_.reserve(scenario_.boats.size());
  for (std::size_t i = 0; i < scenario_.boats.size(); ++i) {
    const world::BoatSpec& spec = scenario_.boats[i];
    const auto& m = boat_models[i];
    if (!m) throw std::invalid_argument("missing boat model for boat '" + spec.name + "'");
    physics::BoatPlacement p;
    p.position_m = spec.position_m;
    p.yaw_rad = spec.yaw_rad;
    world_->add_boat(m, spec.name, p);
    boats_.push_back(BoatRuntime{m,
                                 BoatController(*m),
                                 Battery(m->battery, spec.battery_fraction, control_period_s,
                                         RngStream(seed, "battery/" + spec.name)),
                                 {},
                                 spec.position_m,
                                 {},
                                 {}});
    boats_.back().controller.set_shores(shores_);
    if (scenario_.sim.guidance) {
      boats_.back().controller.set_guidance(*scenario_.sim.guidance ==
                                                    world::PathGuidance::kPivotTurns
                                                ? model::Guidance::kPivotTurns
                                                : model::Guidance::kVelocityVector);
    }
  }
}

Simulation::~Simulation() = default;

void Simulation::emit(int boat, SimEventKind kind, SimEventPayload payload) {
  events_.emplace_back(tick_, time_s(), boat, kind, std::move(payload));
}

void Simulation::follow_path(int boat, std::vector<Vec2> waypoints, std::optional<double> speed_mps,
                             std::optional<double> radius_m) {
  if (boats_.at(static_cast<std::size_t>(boat)).stats.out_of_run()) return;
  const std::size_t n = waypoints.size();
  boats_.at(static_cast<std::size_t>(boat))
      .controller.follow_path(std::move(waypoints), speed_mps, radius_m);
  emit(boat, SimEventKind::kCommand, CommandStarted{CommandKind::kPath, static_cast<int>(n)});
}

void Simulation::go_to(int boat, const Vec2& point, std::optional<double> speed_mps,
                       std::optional<double> radius_m) {
  if (boats_.at(static_cast<std::size_t>(boat)).stats.out_of_run()) return;
  boats_.at(static_cast<std::size_t>(boat)).controller.go_to(point, speed_mps, radius_m);
  emit(boat, SimEventKind::kCommand, CommandStarted{CommandKind::kGoto});
}

void Simulation::station_keep(int boat, const Vec2& point, std::optional<double> radius_m) {
  if (boats_.at(static_cast<std::size_t>(boat)).stats.out_of_run()) return;
  boats_.at(static_cast<std::size_t>(boat)).controller.station_keep(point, radius_m);
  emit(boat, SimEventKind::kCommand, CommandStarted{CommandKind::kStationKeep});
}

void Simulation::hold_at_end(int boat) {
  boats_.at(static_cast<std::size_t>(boat)).controller.hold_at_end();
}

void Simulation::stop(int boat) {
  boats_.at(static_cast<std::size_t>(boat)).controller.stop();
  world_->set_command(boat, {});
  emit(boat, SimEventKind::kCommand, CommandStarted{CommandKind::kStop});
}

void Simulation::recharge(int boat, double fraction) {
  BoatRuntime& b = boats_.at(static_cast<std::size_t>(boat));
  b.battery.recharge(fraction);
  world_->set_powered(boat, !b.battery.empty());
  emit(boat, SimEventKind::kBatteryRecharged, BatteryLevel{b.battery.level()});
}

void Simulation::apply_due_commands() {
  const auto& cmds = scenario_.commands;
  while (next_command_ < cmds.size()) {
    const world::CommandSpec& c = cmds[next_command_];
    const Tick due = static_cast<Tick>(std::ceil(c.time_s / dt_s_ - 1e-9));
    if (due > tick_) break;
    ++next_command_;
    const int b = boat_index(c.boat);
    if (b < 0) continue;  // the loader rejects unknown boats; nothing to do here
    switch (c.kind) {
      case world::CommandKind::kPath:
        follow_path(b, c.points_m, c.speed_mps, c.radius_m);
        if (c.hold) hold_at_end(b);
        break;
      case world::CommandKind::kGoto:
        if (!c.points_m.empty()) go_to(b, c.points_m.front(), c.speed_mps, c.radius_m);
        if (c.hold) hold_at_end(b);
        break;
      case world::CommandKind::kStationKeep:
        if (!c.points_m.empty()) station_keep(b, c.points_m.front(), c.radius_m);
        break;
      case world::CommandKind::kStop:
        stop(b);
        break;
    }
  }
}

bool Simulation::avoids(std::size_t boat) const {
  const BoatRuntime& b = boats_[boat];
  return scenario_.sim.avoidance && b.model->control.avoidance && !b.stats.out_of_run() &&
         b.controller.under_control();
}

void Simulation::set_avoidance_inputs(const std::vector<physics::BoatKinematics>& ks) {
  // Every boat as a circle at its collision box's centre, moving at its ground velocity; all of
  // them taken before any controller runs, so each boat of a pair sees the same picture.
  std::vector<AvoidanceBody> bodies;
  bodies.reserve(boats_.size());
  for (std::size_t i = 0; i < boats_.size(); ++i) {
    const model::BoatModel& m = *boats_[i].model;
    const physics::BoatKinematics& k = ks[i];
    const Vec2 c = m.collision_center_m.head<2>();
    const double cy = std::cos(k.yaw_rad);
    const double sy = std::sin(k.yaw_rad);
    AvoidanceBody body;
    body.position_m =
        k.position_m.head<2>() + Vec2(cy * c.x() - sy * c.y(), sy * c.x() + cy * c.y());
    body.velocity_mps = k.velocity_world_mps.head<2>();
    body.hull_radius_m = 0.5 * m.collision_box_m.head<2>().norm();
    body.radius_m = body.hull_radius_m + m.control.avoidance_margin_m;
    bodies.push_back(body);
  }
  for (std::size_t i = 0; i < boats_.size(); ++i) {
    AvoidanceInput in;
    if (avoids(i)) {
      const model::ControlParams& c = boats_[i].model->control;
      in.self = bodies[i];
      in.params.time_horizon_s = c.avoidance_time_horizon_s;
      in.params.control_period_s = control_divisor_ * dt_s_;
      in.params.max_speed_mps = c.cruise_speed_mps;
      in.neighbours.reserve(boats_.size() - 1);
      for (std::size_t j = 0; j < boats_.size(); ++j) {  // boat-index order
        if (j != i) in.neighbours.push_back(AvoidanceNeighbour{bodies[j], avoids(j)});
      }
      in.shores = shores_;
    }
    boats_[i].controller.set_avoidance(std::move(in));
  }
}

void Simulation::control_step() {
  if (hook_) hook_->on_control_tick(*this);
  const double period = control_divisor_ * dt_s_;
  std::vector<physics::BoatKinematics> ks;
  ks.reserve(boats_.size());
  for (std::size_t i = 0; i < boats_.size(); ++i) {
    ks.push_back(world_->kinematics(static_cast<int>(i)));
  }
  set_avoidance_inputs(ks);
  for (std::size_t i = 0; i < boats_.size(); ++i) {
    BoatRuntime& b = boats_[i];
    const int id = static_cast<int>(i);
    const physics::BoatKinematics& k = ks[i];
    const Vec2 pos = k.position_m.head<2>();
    const double moved = (pos - b.last_position).norm();
    b.last_position = pos;
    b.stats.distance_m += moved;

    b.battery_events.clear();
    b.battery.update(moved, world_->actuator_state(id).electrical_power_w, b.battery_events);
    for (const BatteryEvent& e : b.battery_events) {
      emit(id, event_kind(e.kind), BatteryLevel{e.level});
    }
    world_->set_powered(id, !b.battery.empty());

    if (b.stats.out_of_run()) {
      world_->set_powered(id, false);
      continue;
    }
    b.control_events.clear();
    const physics::ActuatorCommand cmd = b.controller.update(k, period, b.control_events);
    for (const ControlEvent& e : b.control_events) {
      if (e.kind == ControlEventKind::kWaypointReached) ++b.stats.waypoints_reached;
      emit(id, event_kind(e.kind), control_payload(e));
    }
    world_->set_command(id, cmd);
  }
}

void Simulation::record_mission(MissionPayload payload) {
  mission_records_.push_back(MissionRecord{tick_, time_s(), std::move(payload)});
}

void Simulation::step() {
  events_.clear();
  mission_records_.clear();
  // 1. Scripted commands due at this tick.
  apply_due_commands();
  // 2. Plan hook, batteries and controllers at the control rate.
  if (!options_.bare_physics && tick_ % control_divisor_ == 0) control_step();
  // 3. Physics: wind gusts, then one Bullet step (forces in its pre-tick callback).
  wind_.advance(dt_s_);
  world_->step(time_s());
  ++tick_;
  // 4. Contacts begun during this step.
  for (const physics::ContactBegin& c : world_->contacts_begun()) {
    if (c.other >= 0) {
      boats_[static_cast<std::size_t>(c.boat)].stats.collisions++;
      boats_[static_cast<std::size_t>(c.other)].stats.collisions++;
      emit(c.boat, SimEventKind::kCollisionBoat, Contact{world_->boat_name(c.other)});
    } else {
      boats_[static_cast<std::size_t>(c.boat)].stats.collisions++;
      emit(c.boat, SimEventKind::kCollisionShore, Contact{world_->static_name(-1 - c.other)});
      check_grounding(c);
    }
  }
  check_capsizes();
  for (StepObserver* o : observers_) o->on_step(*this, events_);
}

void Simulation::check_capsizes() {
  if (scenario_.sim.fidelity != world::Fidelity::kFull) return;
  for (std::size_t i = 0; i < boats_.size(); ++i) {
    BoatRuntime& b = boats_[i];
    if (b.stats.out_of_run()) continue;
    const int id = static_cast<int>(i);
    const physics::BoatKinematics k = world_->kinematics(id);
    // The tilt of the deck: the angle between the body's z axis and the vertical (roll and pitch
    // together, whatever the yaw).
    const double up = std::clamp(std::cos(k.roll_rad) * std::cos(k.pitch_rad), -1.0, 1.0);
    if (std::acos(up) <= b.model->hull.capsize_angle_rad) continue;
    b.stats.capsized = true;
    take_out(id);
    emit(id, SimEventKind::kCapsized);
  }
}

void Simulation::check_grounding(const physics::ContactBegin& c) {
  BoatRuntime& b = boats_[static_cast<std::size_t>(c.boat)];
  const std::optional<double>& limit = b.model->hull.aground_speed_mps;
  if (b.stats.out_of_run() || !limit || c.approach_speed_mps <= *limit) return;
  b.stats.grounded = true;
  take_out(c.boat);
  emit(c.boat, SimEventKind::kGrounded,
       Grounding{world_->static_name(-1 - c.other), c.approach_speed_mps});
}

void Simulation::take_out(int boat) {
  boats_[static_cast<std::size_t>(boat)].controller.stop();
  world_->set_command(boat, {});
  world_->set_powered(boat, false);
}

bool Simulation::all_idle() const {
  if (next_command_ < scenario_.commands.size()) return false;
  for (const BoatRuntime& b : boats_) {
    if (b.stats.out_of_run()) continue;
    const ControlMode m = b.controller.mode();
    if (m == ControlMode::kPath || m == ControlMode::kGoto) return false;
  }
  return true;
}

bool Simulation::finished() const {
  if (tick_ >= duration_ticks_) return true;
  return scenario_.sim.stop_when_idle && tick_ > 0 && all_idle();
}

int Simulation::boat_count() const {
  return static_cast<int>(boats_.size());
}

int Simulation::boat_index(const std::string& name) const {
  for (std::size_t i = 0; i < scenario_.boats.size(); ++i) {
    if (scenario_.boats[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

const std::string& Simulation::boat_name(int boat) const {
  return scenario_.boats.at(static_cast<std::size_t>(boat)).name;
}

const model::BoatModel& Simulation::boat_model(int boat) const {
  return *boats_.at(static_cast<std::size_t>(boat)).model;
}

physics::BoatKinematics Simulation::kinematics(int boat) const {
  return world_->kinematics(boat);
}

const physics::ActuatorState& Simulation::actuators(int boat) const {
  return world_->actuator_state(boat);
}

const Battery& Simulation::battery(int boat) const {
  return boats_.at(static_cast<std::size_t>(boat)).battery;
}

const BoatController& Simulation::controller(int boat) const {
  return boats_.at(static_cast<std::size_t>(boat)).controller;
}

const BoatStats& Simulation::stats(int boat) const {
  return boats_.at(static_cast<std::size_t>(boat)).stats;
}

void Simulation::append_state(StateHasher& out) const {
  out.add_int(tick_);
  out.add_word(next_command_);
  std::vector<double> numbers;
  world_->append_state(numbers);
  out.add_doubles(numbers);
  out.add_double(wind_.gust().x());
  out.add_double(wind_.gust().y());
  for (std::uint64_t w : wind_.rng().state()) out.add_word(w);
  for (const BoatRuntime& b : boats_) {
    b.battery.append_state(out);
    out.add_double(b.stats.distance_m);
    out.add_int(b.stats.collisions);
    out.add_int(b.stats.waypoints_reached);
    // One word: 0 upright, 1 capsized, 2 grounded (the bytes of the former capsized flag).
    out.add_word(b.stats.grounded ? 2U : b.stats.capsized ? 1U : 0U);
    out.add_double(b.last_position.x());
    out.add_double(b.last_position.y());
    numbers.clear();
    b.controller.append_state(numbers);
    out.add_doubles(numbers);
  }
  out.add_bool(hook_ != nullptr);
  if (hook_ != nullptr) hook_->append_state(out);
}

std::uint64_t Simulation::state_hash() const {
  StateHasher h;
  append_state(h);
  return h.value();
}

}  // namespace flotilla::sim
