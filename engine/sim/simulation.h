// The fixed-step loop of one run. Integer ticks of dt; physics every tick; batteries and boat
// controllers every `control_divisor` ticks; a hook for the plan runtime at the control rate.
// Nothing reads a wall clock. One master seed; each subsystem draws from its own derived stream
// ("wind", "battery/<boat>").
//
// Model/state split: the scenario and boat models never change during a run; everything that does
// (poses, fans, batteries, controllers, RNG states, the control hook's plan runtimes) is reachable
// through state_hash() and append_state().
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/state_hasher.h"
#include "engine/fields/current_field.h"
#include "engine/fields/wind_field.h"
#include "engine/model/boat_model.h"
#include "engine/physics/water_world.h"
#include "engine/sim/battery.h"
#include "engine/sim/boat_controller.h"
#include "engine/sim/sim_event.h"
#include "engine/sim/trace_format.h"
#include "engine/world/world_spec.h"

namespace flotilla::sim {

class Simulation;

// Called at the control rate before the controllers run (the plan runtime's hook), and observers
// called after every tick. Observers are attached from outside: the loop itself prints nothing.
class ControlHook {
 public:
  virtual ~ControlHook() = default;
  virtual void on_control_tick(Simulation& sim) = 0;
  // The hook's own dynamic state (e.g. its plan runtimes), part of Simulation::state_hash().
  virtual void append_state(StateHasher& /*out*/) const {}
};

class StepObserver {
 public:
  virtual ~StepObserver() = default;
  // After each tick, with the events of that tick.
  virtual void on_step(const Simulation& sim, const std::vector<SimEvent>& events) = 0;
};

// Per-boat run statistics.
struct BoatStats {
  double distance_m = 0.0;  // horizontal path length, sampled at the control rate
  int collisions = 0;       // contacts begun (boats and shores)
  int waypoints_reached = 0;
  bool capsized = false;  // rolled or pitched beyond the model's capsize angle (full fidelity)
  bool grounded = false;  // ran onto a shore faster than the model's aground speed
  // Capsized or grounded: thrust cut for good, no more control, no more commands.
  bool out_of_run() const { return capsized || grounded; }
};

struct SimulationOptions {
  bool bare_physics = false;  // benchmark baseline: no forces, no controllers, no batteries
};

class Simulation {
 public:
  // One model per boat of the scenario, in order (boats may share a model).
  Simulation(world::ScenarioSpec scenario,
             std::vector<std::shared_ptr<const model::BoatModel>> boat_models,
             SimulationOptions options = {});
  ~Simulation();

  // --- The command API (scripted commands, and later the plan runtime, call these) ---
  void follow_path(int boat, std::vector<Vec2> waypoints, std::optional<double> speed_mps = {},
                   std::optional<double> radius_m = {});
  void go_to(int boat, const Vec2& point, std::optional<double> speed_mps = {},
             std::optional<double> radius_m = {});
  void station_keep(int boat, const Vec2& point, std::optional<double> radius_m = {});
  // The boat's path or goto in progress ends in station keeping at its last point.
  void hold_at_end(int boat);
  void stop(int boat);
  void recharge(int boat, double fraction = 1.0);

  // --- Stepping ---
  void step();  // one tick; throws physics::PhysicsError on divergence
  void set_control_hook(ControlHook* hook) { hook_ = hook; }
  void add_observer(StepObserver* observer) { observers_.push_back(observer); }

  // --- Time ---
  Tick tick() const { return tick_; }
  double time_s() const { return static_cast<double>(tick_) * dt_s_; }
  double dt_s() const { return dt_s_; }
  int control_divisor() const { return control_divisor_; }
  // Recorders sample boat states every record_divisor() ticks (the scenario's record rate).
  int record_divisor() const { return record_divisor_; }
  Tick duration_ticks() const { return duration_ticks_; }
  bool finished() const;  // duration reached, or idle when the scenario asks to stop when idle
  bool all_idle() const;  // every boat idle and no scripted command pending

  // --- State ---
  const world::ScenarioSpec& scenario() const { return scenario_; }
  int boat_count() const;
  int boat_index(const std::string& name) const;  // -1 when unknown
  const std::string& boat_name(int boat) const;
  const model::BoatModel& boat_model(int boat) const;
  physics::BoatKinematics kinematics(int boat) const;
  const physics::ActuatorState& actuators(int boat) const;
  const Battery& battery(int boat) const;
  const BoatController& controller(int boat) const;
  const BoatStats& stats(int boat) const;
  const fields::CurrentField& current() const { return current_; }
  const fields::WindField& wind() const { return wind_; }
  const std::vector<SimEvent>& last_events() const { return events_; }

  // Records of the mission layer for this tick (stamped with the current tick and time); observers
  // read them after the tick with last_mission_records(), like last_events().
  void record_mission(MissionPayload payload);
  const std::vector<MissionRecord>& last_mission_records() const { return mission_records_; }

  // The whole dynamic state (tick, bodies, wind gusts and RNG, batteries with their RNGs,
  // controllers, statistics, the control hook's state), and its hash (determinism checks and the
  // golden tests in tests/golden).
  void append_state(StateHasher& out) const;
  std::uint64_t state_hash() const;

 private:
  struct BoatRuntime;
  void apply_due_commands();
  void control_step();
  // Boat-boat avoidance: whether boat `boat` avoids now (scenario and model keys on, following a
  // path or going to a point, not capsized), and each boat's neighbours for this control step.
  bool avoids(std::size_t boat) const;
  void set_avoidance_inputs(const std::vector<physics::BoatKinematics>& ks);
  // Full fidelity: a boat tilted beyond its model's capsize angle is out (thrust cut, no control).
  void check_capsizes();
  // A shore contact begun faster than the model's aground speed grounds the boat (out, the same).
  void check_grounding(const physics::ContactBegin& contact);
  // Cuts the thrust of a capsized or grounded boat for good and stops its controller.
  void take_out(int boat);
  void emit(int boat, SimEventKind kind, SimEventPayload payload = {});

  world::ScenarioSpec scenario_;
  SimulationOptions options_;
  double dt_s_;
  int control_divisor_;
  int record_divisor_;
  Tick duration_ticks_;
  Tick tick_ = 0;
  fields::CurrentField current_;
  fields::WindField wind_;
  std::unique_ptr<physics::WaterWorld> world_;
  std::vector<BoatRuntime> boats_;
  std::vector<ShoreSegment> shores_;  // every edge of the water, the islands and the obstacles
  std::size_t next_command_ = 0;
  std::vector<SimEvent> events_;
  std::vector<MissionRecord> mission_records_;
  ControlHook* hook_ = nullptr;
  std::vector<StepObserver*> observers_;
};

}  // namespace flotilla::sim
