// The mission layer of one run: SPN plan runs drive the simulated boats through their proxies, the
// agent services answer requests, the simulated operator supervises, incidents happen. Attached to
// a Simulation as its control hook (plan runtimes advance at the control rate, in simulated time)
// and as an observer (the boats' events become the plans' input events at the next control tick).
// Everything it does is recorded into the simulation's mission records (the trace).
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "engine/mission/agent_services.h"
#include "engine/mission/boat_proxy.h"
#include "engine/mission/mission_control.h"
#include "engine/mission/mission_loader.h"
#include "engine/mission/simulated_operator.h"
#include "engine/planning/path_planner.h"
#include "engine/sim/simulation.h"
#include "engine/spn/runtime.h"

namespace flotilla::mission {

// Per-boat mission figures.
struct BoatMissionStats {
  std::string name;
  int locations_visited = 0;
  double idle_s = 0.0;  // not travelling (stopped, drifting, holding) before the plan finished
  int recharges = 0;
};

struct MissionStats {
  std::string plan;
  std::string execution;
  bool plan_completed = false;
  double completion_time_s = 0.0;  // when it completed (0 when it did not)
  int locations = 0;
  int locations_visited = 0;  // distinct locations visited
  int operator_clicks = 0;
  std::map<std::string, int> clicks_by_action;
  int recharges = 0;
  int alarms = 0;
  int plan_starts = 0;  // missions of the root plan started (1 with interrupts)
  std::vector<BoatMissionStats> boats;
  std::vector<std::pair<std::string, std::string>> final_marking;  // "plan/place" -> tokens
};

class MissionRun : public sim::ControlHook, public sim::StepObserver, public MissionControl {
 public:
  // Attaches itself to `sim` (control hook and observer); `sim` must outlive it.
  MissionRun(sim::Simulation& sim, const MissionScenario& scenario);
  ~MissionRun() override;

  void on_control_tick(sim::Simulation& sim) override;
  // The state of every plan runtime (root plan and resolution plans), in run order.
  void append_state(StateHasher& out) const override;
  void on_step(const sim::Simulation& sim, const std::vector<sim::SimEvent>& events) override;

  bool plan_completed() const { return completed_at_s_.has_value(); }
  MissionStats stats() const;
  // Visits per location (index into the mission's location list), for tests.
  const std::vector<int>& visit_counts() const { return visit_counts_; }
  // Locations visited by each boat, in order (indices into the mission's location list).
  const std::vector<std::vector<int>>& visits_by_boat() const { return visits_by_boat_; }
  const SimulatedOperator& simulated_operator() const { return *operator_; }
  const LocationIndex& locations() const { return *locations_; }
  const BoatProxy& proxy(int boat) const { return proxies_.at(static_cast<std::size_t>(boat)); }
  const planning::PathPlanner& planner() const { return *planner_; }
  const spn::Runtime& main_runtime() const;
  spn::InstanceId main_mission() const;

  // --- MissionControl
  double now_s() const override;
  bool run_active(int run) const override;
  bool run_completed(int run) const override;
  std::string run_plan(int run) const override;
  void post(int run, spn::InputEvent event) override;
  spn::ProxyId proxy_of(int run, int boat) const override;
  int boat_of(int run, spn::ProxyId proxy) const override;
  std::vector<int> boats_in_place(int run, const std::string& place) const override;
  bool offered(int run, const std::string& input_class, const std::string& name) const override;
  void set_global(int run, const std::string& name, spn::Value value) override;
  void abort_run(int run) override;
  void restart_main() override;
  int start_resolution(ResolutionPlan plan, const std::vector<int>& boats) override;
  std::vector<int> joined_boats() const override;
  std::vector<spn::Point> unvisited_locations() const override;
  Vec2 boat_position(int boat) const override;
  bool boat_moving(int boat) const override;
  std::string boat_name(int boat) const override;
  Vec2 nearest_recharge_station(int boat) const override;
  void record(sim::TraceMissionEvent event) override;

 private:
  struct PlanRun {
    std::string label;
    std::shared_ptr<const spn::PlanLibrary> library;
    std::unique_ptr<spn::Runtime> runtime;
    spn::InstanceId mission = 0;
    std::vector<int> proxy_boat;  // by ProxyId
    bool finished = false;        // its current mission is over and was reported
  };
  struct PendingSwap {
    int boat = -1;
    double due_s = 0.0;
  };

  // mission_run.cc: set-up, the control tick, observations.
  int make_run(const std::string& label, std::shared_ptr<const spn::PlanLibrary> library,
               const std::vector<int>& boats);
  void set_globals(PlanRun& run);
  void join_due_boats();
  void handle_sim_events();
  void observe_positions();
  // Posts an observation about `boat` to every running plan it is in (observe) or to one
  // (observe_in).
  void observe(int boat, const std::string& cls, const std::map<std::string, spn::Value>& fields);
  void observe_in(int run, int boat, const std::string& cls,
                  const std::map<std::string, spn::Value>& fields);
  void announce_conditions(int run);
  void run_recharges();
  void advance_runtimes();
  void check_finished_runs();
  void account_idle();
  // mission_handlers.cc: the output events of a plan run.
  void register_handlers(int run);
  std::vector<std::pair<spn::ProxyId, Vec2>> token_positions(int run,
                                                             const spn::OutputEvent& ev) const;
  Order order_from(int run, const spn::OutputEvent& ev) const;
  void reply_arrival(const std::optional<ArrivalReply>& reply, int boat);
  static spn::InputEvent proxy_reply(const char* cls, spn::OutputId cause, spn::ProxyId proxy);
  // mission_records.cc: trace records of plans and boats (status: 0 running, 1 completed, 2
  // aborted).
  void record_plan_status(const PlanRun& run, double status);
  void record_plan_state();
  void record_boat_states();
  std::vector<std::pair<std::string, int>> marking(const PlanRun& run) const;

  sim::Simulation& sim_;
  const MissionScenario& scenario_;
  const MissionSpec& spec_;
  std::unique_ptr<planning::PathPlanner> planner_;
  std::unique_ptr<LocationIndex> locations_;
  std::unique_ptr<AgentServices> services_;
  std::unique_ptr<SimulatedOperator> operator_;
  std::vector<BoatProxy> proxies_;  // by boat
  std::vector<std::unique_ptr<PlanRun>> runs_;
  std::vector<int> joined_;  // boats, in join order
  std::size_t next_join_ = 0;
  std::vector<sim::SimEvent> pending_events_;
  std::vector<PendingSwap> swaps_;
  std::vector<int> visit_counts_;                 // by mission location
  std::vector<std::vector<int>> visits_by_boat_;  // by boat
  std::vector<double> idle_s_;
  std::vector<int> recharges_;
  std::vector<std::set<std::string>> inside_;  // by boat: watched areas it is in
  std::vector<char> out_of_range_;             // by boat: beyond the base station's radio
  std::vector<std::string> boat_state_;        // last recorded mission state, by boat
  std::vector<std::pair<std::string, int>> last_marking_;
  bool marking_dirty_ = true;  // a runtime wrote records since the marking was last recorded
  bool announced_ = false;     // the `locations` record was written
  std::optional<double> completed_at_s_;
  int plan_starts_ = 0;
  double control_period_s_ = 0.0;
};

}  // namespace flotilla::mission
