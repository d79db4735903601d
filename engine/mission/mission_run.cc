// MissionRun: set-up and the control tick (joins, the boats' events, observations, battery swaps,
// the plan runtimes, the operator, the records).
#include "engine/mission/mission_run.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "engine/core/geometry.h"

namespace flotilla::mission {

const char* to_string(ResolutionPlan p) {
  switch (p) {
    case ResolutionPlan::kAssemble:
      return "assemble";
    case ResolutionPlan::kRecharge:
      return "recharge";
    case ResolutionPlan::kTraverse:
      return "traverse";
  }
  return "?";
}

MissionRun::MissionRun(sim::Simulation& sim, const MissionScenario& scenario)
    : sim_(sim), scenario_(scenario), spec_(scenario.mission.value()) {
  if (!scenario.plan) throw std::invalid_argument("MissionRun: the scenario's plan is not loaded");
  const world::WorldSpec& world = sim.scenario().world;
  planner_ = std::make_unique<planning::PathPlanner>(
      world, planning::PlannerOptions{spec_.path_clearance_m});
  std::vector<Vec2> positions;
  for (int index : spec_.locations) {
    positions.push_back(world.locations.at(static_cast<std::size_t>(index)).position_m);
  }
  locations_ = std::make_unique<LocationIndex>(std::move(positions));
  planning::AuctionOptions auction;
  auction.bid = spec_.allocation_bid;
  auction.order = spec_.allocation_order;
  services_ = std::make_unique<AgentServices>(*planner_, auction);
  const ProxyConfig config{spec_.speed_mps, spec_.arrival_radius_m, spec_.hold_radius_m};
  for (int b = 0; b < sim.boat_count(); ++b) {
    boats_.emplace_back(BoatProxy(BoatIndex{b}, *planner_, *locations_, config));
  }
  visit_counts_.assign(spec_.locations.size(), 0);
  control_period_s_ = sim.dt_s() * sim.control_divisor();
  const std::uint64_t seed = sim.scenario().sim.seed;
  operator_ = std::make_unique<SimulatedOperator>(spec_, *this, schedule_alarms(spec_.alarms, seed),
                                                  schedule_pullouts(spec_.pullout, seed));
  if (spec_.help_queue) {
    help_desk_ = std::make_unique<HelpDesk>(*spec_.help_queue, *this, seed);
    operator_->set_help_desk(help_desk_.get());
  }
  make_run(spec_.plan_path, scenario.plan, {});
  sim.set_control_hook(this);
  sim.add_observer(this);
}

MissionRun::~MissionRun() = default;

const spn::Runtime& MissionRun::main_runtime() const {
  return *runs_.at(kMainRun).runtime;
}

spn::InstanceId MissionRun::main_mission() const {
  return runs_.at(kMainRun).mission;
}

void MissionRun::append_state(StateHasher& out) const {
  out.add_word(static_cast<std::uint64_t>(runs_.size()));
  for (int r = 0; r < runs_.size(); ++r) {
    const PlanRun& run = runs_.at(RunIndex{r});
    out.add_word(run.mission);
    run.runtime->append_state(out);
  }
}

RunIndex MissionRun::make_run(const std::string& label,
                              std::shared_ptr<const spn::PlanLibrary> library,
                              const std::vector<BoatIndex>& boats) {
  const RunIndex run = runs_.add(label, std::move(library));
  register_handlers(run);
  set_globals(runs_.at(run), boats);
  for (BoatIndex b : boats) {  // before the mission starts: no output events yet
    runs_.add_proxy(run, b, boat_name(b));
  }
  return run;
}

void MissionRun::set_globals(PlanRun& run, const std::vector<BoatIndex>& boats) {
  const world::WorldSpec& world = sim_.scenario().world;
  auto set = [&](const char* name, spn::Value v) {
    if (run.library->find_global(name) < 0) return;
    try {
      run.runtime->set_global(name, std::move(v));
    } catch (const std::invalid_argument&) {
      // A plan declaring the global with another type keeps its own initial value.
    }
  };
  Vec2 safe =
      world.assembly_points.empty() ? Vec2(0.0, 0.0) : world.assembly_points.front().position_m;
  for (const world::NamedPoint& p : world.assembly_points) {
    if (p.name == spec_.assembly_point) safe = p.position_m;
  }
  set("safe_point", spn::Value::point(to_point(safe)));
  set("assembly_spacing_m", spn::Value::real(spec_.assembly_spacing_m));
  if (!world.recharge_stations.empty()) {
    // A resolving recharge plan (standard models) goes where the interrupt model's operator would
    // send the boat: `battery_pullout.station`, else the station nearest to it by path (G5).
    const Vec2 station = boats.empty() ? world.recharge_stations.front().position_m
                                       : nearest_recharge_station(boats.front());
    set("recharge_station", spn::Value::point(to_point(station)));
  }
  set("battery_swap_s", spn::Value::real(spec_.pullout.swap_time_s));
  if (spec_.station) {
    set("station_point", spn::Value::point(to_point(spec_.station->point_m)));
    set("station_radius_m", spn::Value::real(spec_.station->radius_m));
  }
}

// --- The control tick -------------------------------------------------------------------------

void MissionRun::on_step(const sim::Simulation& /*sim*/, const std::vector<sim::SimEvent>& events) {
  pending_events_.insert(pending_events_.end(), events.begin(), events.end());
}

void MissionRun::on_control_tick(sim::Simulation& /*sim*/) {
  if (!announced_) {
    record(sim::LocationsAnnounced{static_cast<int>(spec_.locations.size())});
    announced_ = true;
  }
  join_due_boats();
  handle_sim_events();
  observe_positions();
  if (help_desk_) serve_help_requests();
  run_recharges();
  advance_runtimes();
  check_finished_runs();
  // The operator acts on what it saw; each action is processed before it looks again.
  for (int round = 0; round < 64 && operator_->update(); ++round) {
    advance_runtimes();
    check_finished_runs();
  }
  account_idle();
  record_plan_state();
  record_boat_states();
}

void MissionRun::join_due_boats() {
  const double now = sim_.time_s();
  auto join = [&](BoatIndex boat) {
    joined_.push_back(boat);
    runs_.add_proxy(kMainRun, boat, boat_name(boat));
  };
  if (spec_.joins.empty()) {
    if (joined_.empty()) {
      for (int b = 0; b < sim_.boat_count(); ++b) join(BoatIndex{b});
    }
    return;
  }
  while (next_join_ < spec_.joins.size() && spec_.joins[next_join_].time_s <= now + 1e-9) {
    join(BoatIndex{sim_.boat_index(spec_.joins[next_join_].boat)});
    ++next_join_;
  }
}

void MissionRun::run_recharges() {
  const double now = sim_.time_s();
  std::vector<PendingSwap> left;
  for (const PendingSwap& s : swaps_) {
    if (now + 1e-9 < s.due_s) {
      left.push_back(s);
      continue;
    }
    sim_.recharge(s.boat.value);
    ++mission_of(s.boat).recharges;
  }
  std::vector<BoatIndex> done;
  for (const PendingSwap& s : swaps_) {
    if (now + 1e-9 >= s.due_s) done.push_back(s.boat);
  }
  swaps_ = std::move(left);
  for (BoatIndex b : done) release_deferred(b);  // the orders that waited for the swap
}

void MissionRun::advance_runtimes() {
  const double now = sim_.time_s();
  for (int r = 0; r < runs_.size(); ++r) {
    PlanRun& run = runs_.at(RunIndex{r});
    if (run.finished) continue;
    run.runtime->advance_to(std::max(now, run.runtime->now_s()));
    // Every marking change is a runtime record: only then can the marking have changed.
    if (!run.runtime->records().empty()) marking_dirty_ = true;
    for (const spn::Record& rec : run.runtime->records()) {
      record(sim::SpnRuntimeRecord{run.runtime->record_json(rec)});
    }
    run.runtime->clear_records();
  }
}

void MissionRun::check_finished_runs() {
  for (int r = 0; r < runs_.size(); ++r) {
    const RunIndex index{r};
    PlanRun& run = runs_.at(index);
    if (run.finished || run.mission == 0) continue;
    const spn::InstanceStatus status = run.runtime->status(run.mission);
    if (status == spn::InstanceStatus::kRunning) continue;
    run.finished = true;
    const bool completed = status == spn::InstanceStatus::kCompleted;
    record_plan_status(run,
                       completed ? sim::PlanRunStatus::kCompleted : sim::PlanRunStatus::kAborted);
    // A plan that ends after a boat ran flat with locations left (clv_standard's `all_paths_done`
    // fires once the stranded token has left `execute`) did not do its job: the run ends
    // `stranded`, not completed.
    const bool did_its_job = stranded_.empty() || progress() >= 1.0;
    if (index == kMainRun && completed && did_its_job && !completed_at_s_) {
      completed_at_s_ = sim_.time_s();
    }
    for (int b = 0; b < boat_count(); ++b) {
      if (boat_mission(BoatIndex{b}).recharge_run == index) release_deferred(BoatIndex{b});
    }
    operator_->on_run_finished(index);
  }
}

std::string MissionRun::stranded_text() const {
  if (stranded_.empty()) return "";
  const BoatIndex b = stranded_.front();
  const Vec2 here = boat_position(b);
  char buf[160];
  std::snprintf(buf, sizeof buf, " at (%.1f, %.1f), %.0f m from the nearest station", here.x(),
                here.y(), planner_->distance(here, nearest_recharge_station(b)));
  std::string out = boat_name(b);
  out += buf;
  return out;
}

std::string MissionRun::lost_text() const {
  if (lost_.empty()) return "";
  const BoatIndex b = lost_.front();
  const Vec2 here = boat_position(b);
  char buf[96];
  std::snprintf(buf, sizeof buf, " at (%.1f, %.1f)", here.x(), here.y());
  std::string out = boat_name(b);
  out += boat(b).lost == "grounded" ? " ran aground" : " capsized";
  out += buf;
  return out;
}

void MissionRun::account_idle() {
  if (completed_at_s_) return;
  for (BoatIndex b : joined_) {
    if (!boat_moving(b) && !lost(b)) {  // stopped, drifting or holding station: not travelling
      mission_of(b).idle_s += control_period_s_;
    }
  }
}

}  // namespace flotilla::mission
