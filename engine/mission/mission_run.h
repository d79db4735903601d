// The mission layer of one run: SPN plan runs drive the simulated boats through their proxies, the
// agent services answer requests, the simulated operator supervises, incidents happen. Attached to
// a Simulation as its control hook (plan runtimes advance at the control rate, in simulated time)
// and as an observer (the boats' events become the plans' input events at the next control tick).
// Everything it does is recorded into the simulation's mission records (the trace).
//
// Its parts: plan_runs.h (the runtimes and their proxies), boat_mission.h (per-boat state),
// mission_run.cc (set-up, the control tick), mission_control_impl.cc (the MissionControl the
// operator uses), mission_observations.cc (the boats' events and positions as the plans' input
// events), mission_handlers.cc (the plans' output events), mission_records.cc (trace records and
// the stats).
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/mission/agent_services.h"
#include "engine/mission/boat_mission.h"
#include "engine/mission/help_queue.h"
#include "engine/mission/mission_control.h"
#include "engine/mission/mission_ids.h"
#include "engine/mission/mission_loader.h"
#include "engine/mission/mission_stats.h"
#include "engine/mission/plan_runs.h"
#include "engine/mission/simulated_operator.h"
#include "engine/planning/path_planner.h"
#include "engine/sim/simulation.h"
#include "engine/spn/runtime.h"

namespace flotilla::mission {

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
  // A boat ran flat away from a station: the plan cannot complete (the run ends, end_reason()).
  bool stranded() const { return !stranded_.empty(); }
  // "<boat> at (x, y), <d> m from the nearest station" for the first stranded boat.
  std::string stranded_text() const;
  // A boat capsized or ran aground: it is out of the mission for good, its proxy answered
  // ProxyPathFailed for the path it was on, and the run ends (end_reason()) unless the plan
  // already completed.
  bool boat_lost() const { return !lost_.empty(); }
  // "<boat> capsized at (x, y)" (or "ran aground") for the first boat lost.
  std::string lost_text() const;
  MissionStats stats() const;
  // Visits per location (index into the mission's location list), for tests.
  const std::vector<int>& visit_counts() const { return visit_counts_; }
  // One boat's mission state (visits in order, idle time, ...).
  const BoatMission& boat(BoatIndex boat) const { return boats_.at(boat.slot()); }
  const BoatMission& boat_mission(BoatIndex boat) const { return boats_.at(boat.slot()); }
  int boat_count() const { return static_cast<int>(boats_.size()); }
  const SimulatedOperator& simulated_operator() const { return *operator_; }
  // The operator's help queue (null without mission.help_queue).
  const HelpDesk* help_desk() const { return help_desk_.get(); }
  const LocationIndex& locations() const { return *locations_; }
  const BoatProxy& proxy(BoatIndex b) const { return boat(b).proxy; }
  const planning::PathPlanner& planner() const { return *planner_; }
  const spn::Runtime& main_runtime() const;
  spn::InstanceId main_mission() const;

  // --- MissionControl
  double now_s() const override;
  bool run_active(RunIndex run) const override;
  bool run_completed(RunIndex run) const override;
  std::string run_plan(RunIndex run) const override;
  void post(RunIndex run, spn::InputEvent event) override;
  spn::ProxyId proxy_of(RunIndex run, BoatIndex boat) const override;
  std::optional<BoatIndex> boat_of(RunIndex run, spn::ProxyId proxy) const override;
  std::vector<BoatIndex> boats_in_place(RunIndex run, const std::string& place) const override;
  std::string submission_place_of(RunIndex run, BoatIndex boat) const override;
  bool offered(RunIndex run, const std::string& input_class,
               const std::string& name) const override;
  void set_global(RunIndex run, const std::string& name, spn::Value value) override;
  void abort_run(RunIndex run) override;
  void restart_main() override;
  RunIndex start_resolution(ResolutionPlan plan, const std::vector<BoatIndex>& boats) override;
  std::vector<BoatIndex> joined_boats() const override;
  std::vector<spn::Point> unvisited_locations() const override;
  double progress() const override;
  int locations_left(BoatIndex boat) const override;
  Vec2 boat_position(BoatIndex boat) const override;
  bool boat_moving(BoatIndex boat) const override;
  std::string boat_name(BoatIndex boat) const override;
  Vec2 nearest_recharge_station(BoatIndex boat) const override;
  void record(sim::MissionPayload record) override;

 private:
  struct PendingSwap {
    BoatIndex boat;
    double due_s = 0.0;
  };

  BoatMission& mission_of(BoatIndex b) { return boats_.at(b.slot()); }

  // mission_run.cc: set-up and the control tick (MissionControl: mission_control_impl.cc).
  RunIndex make_run(const std::string& label, std::shared_ptr<const spn::PlanLibrary> library,
                    const std::vector<BoatIndex>& boats);
  void set_globals(PlanRun& run, const std::vector<BoatIndex>& boats);
  void join_due_boats();
  void run_recharges();
  void advance_runtimes();
  void check_finished_runs();
  void account_idle();
  // mission_observations.cc: the boats' events and positions become the plans' input events.
  void handle_sim_events();
  void observe_positions();
  // Posts an observation about `boat` to every running plan it is in (observe) or to one
  // (observe_in).
  void observe(BoatIndex boat, const std::string& cls,
               const std::map<std::string, spn::Value>& fields);
  void observe_in(RunIndex run, BoatIndex boat, const std::string& cls,
                  const std::map<std::string, spn::Value>& fields);
  void announce_conditions(RunIndex run);
  void reply_arrival(const std::optional<ArrivalReply>& reply, BoatIndex boat);
  // Answers the path or goto `failed` (if any, and its run still runs) with ProxyPathFailed
  // {reason}.
  void reply_failure(const std::optional<ArrivalReply>& failed, BoatIndex boat,
                     const std::string& reason);
  // The boat capsized or ran aground (`reason`: "capsized", "grounded"): out of the mission.
  void lose_boat(BoatIndex boat, const std::string& reason);
  bool lost(BoatIndex boat) const { return !boats_.at(boat.slot()).lost.empty(); }
  static spn::InputEvent proxy_reply(const char* cls, spn::OutputId cause, spn::ProxyId proxy);
  // mission_help.cc: the help queue. The boat raises a request and decides; a joined boat holds
  // station (its orders wait) until every request of it is served, then goes on.
  void request_help(BoatIndex boat, HelpType type);
  void serve_help_requests();
  void hold_for_help(BoatIndex boat);
  void release_help_hold(BoatIndex boat);
  // mission_handlers.cc: the output events of a plan run.
  void register_handlers(RunIndex run);
  // Carries out `order` from `run` for `boat` now, or (order_waits) once its battery is swapped
  // and its recharge run is over: then release_deferred carries out the latest order that waited.
  void command(RunIndex run, BoatIndex boat, std::function<void()> order);
  bool order_waits(BoatIndex boat, RunIndex run) const;
  void release_deferred(BoatIndex boat);
  std::vector<std::pair<spn::ProxyId, Vec2>> token_positions(RunIndex run,
                                                             const spn::OutputEvent& ev) const;
  // token_positions without the boats out of the mission: what the agent services plan for.
  std::vector<std::pair<spn::ProxyId, Vec2>> usable_positions(RunIndex run,
                                                              const spn::OutputEvent& ev) const;
  Order order_from(RunIndex run, const spn::OutputEvent& ev) const;
  // mission_records.cc: trace records of plans and boats.
  void record_plan_status(const PlanRun& run, sim::PlanRunStatus status);
  void record_plan_state();
  void record_boat_states();
  sim::BoatMissionState mission_state(BoatIndex b) const;

  sim::Simulation& sim_;
  const MissionScenario& scenario_;
  const MissionSpec& spec_;
  std::unique_ptr<planning::PathPlanner> planner_;
  std::unique_ptr<LocationIndex> locations_;
  std::unique_ptr<AgentServices> services_;
  std::unique_ptr<SimulatedOperator> operator_;
  std::unique_ptr<HelpDesk> help_desk_;
  std::vector<BoatMission> boats_;  // by boat
  PlanRuns runs_;
  std::vector<BoatIndex> joined_;  // in join order
  std::size_t next_join_ = 0;
  std::vector<sim::SimEvent> pending_events_;
  std::vector<PendingSwap> swaps_;
  std::vector<int> visit_counts_;  // by mission location
  std::vector<std::pair<std::string, int>> last_marking_;
  bool marking_dirty_ = true;  // a runtime wrote records since the marking was last recorded
  bool announced_ = false;     // the `locations` record was written
  std::optional<double> completed_at_s_;
  std::vector<BoatIndex> stranded_;  // in the order they ran flat
  std::vector<BoatIndex> lost_;      // capsized or aground, in the order it happened
  int plan_starts_ = 0;
  double control_period_s_ = 0.0;
};

}  // namespace flotilla::mission
