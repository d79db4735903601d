// MissionRun: set-up, the control tick (joins, the boats' events, observations, battery swaps, the
// plan runtimes, the operator) and the MissionControl queries the simulated operator uses.
#include "engine/mission/mission_run.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "engine/core/geometry.h"

namespace flotilla::mission {
spn::InputEvent MissionRun::proxy_reply(const char* cls, spn::OutputId cause, spn::ProxyId proxy) {
  spn::InputEvent ev;
  ev.class_name = cls;
  ev.cause = cause;
  if (proxy >= 0) ev.relevant_proxies = {proxy};
  return ev;
}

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
  const ProxyConfig config{spec_.speed_mps, spec_.arrival_radius_m};
  const auto boats = static_cast<std::size_t>(sim.boat_count());
  for (std::size_t b = 0; b < boats; ++b) {
    proxies_.emplace_back(static_cast<int>(b), *planner_, *locations_, config);
  }
  visit_counts_.assign(spec_.locations.size(), 0);
  visits_by_boat_.resize(boats);
  idle_s_.assign(boats, 0.0);
  recharges_.assign(boats, 0);
  inside_.resize(boats);
  out_of_range_.assign(boats, 0);
  boat_state_.assign(boats, "");
  control_period_s_ = sim.dt_s() * sim.control_divisor();
  operator_ = std::make_unique<SimulatedOperator>(
      spec_, *this, schedule_alarms(spec_.alarms, sim.scenario().sim.seed));
  make_run(spec_.plan_path, scenario.plan, {});
  sim.set_control_hook(this);
  sim.add_observer(this);
}

MissionRun::~MissionRun() = default;

const spn::Runtime& MissionRun::main_runtime() const {
  return *runs_.front()->runtime;
}

spn::InstanceId MissionRun::main_mission() const {
  return runs_.front()->mission;
}

void MissionRun::append_state(StateHasher& out) const {
  out.add_word(runs_.size());
  for (const auto& run : runs_) {
    out.add_word(run->mission);
    run->runtime->append_state(out);
  }
}

int MissionRun::make_run(const std::string& label, std::shared_ptr<const spn::PlanLibrary> library,
                         const std::vector<int>& boats) {
  if (!library) throw std::invalid_argument("MissionRun: no plan loaded for '" + label + "'");
  auto run = std::make_unique<PlanRun>();
  run->label = label;
  run->runtime = std::make_unique<spn::Runtime>(library);
  run->library = std::move(library);
  runs_.push_back(std::move(run));
  const int index = static_cast<int>(runs_.size()) - 1;
  register_handlers(index);
  set_globals(*runs_.back());
  for (int b : boats) {  // before the mission starts: no output events yet
    PlanRun& r = *runs_.back();
    const spn::ProxyId p = r.runtime->add_proxy(sim_.boat_name(b));
    r.proxy_boat.resize(static_cast<std::size_t>(p) + 1, -1);
    r.proxy_boat[static_cast<std::size_t>(p)] = b;
  }
  return index;
}

void MissionRun::set_globals(PlanRun& run) {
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
    set("recharge_station",
        spn::Value::point(to_point(world.recharge_stations.front().position_m)));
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
    sim::TraceMissionEvent e;
    e.kind = "locations";
    e.value = static_cast<double>(spec_.locations.size());
    record(std::move(e));
    announced_ = true;
  }
  join_due_boats();
  handle_sim_events();
  observe_positions();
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
  auto join = [&](int boat) {
    joined_.push_back(boat);
    PlanRun& main = *runs_.front();
    // The mapping first: a running mission's join place sends output events at once.
    const auto next = main.runtime->proxy_count();
    main.proxy_boat.resize(next + 1, -1);
    main.proxy_boat[next] = boat;
    const spn::ProxyId p = main.runtime->add_proxy(sim_.boat_name(boat));
    if (static_cast<std::size_t>(p) != next) throw std::logic_error("MissionRun: proxy ids");
  };
  if (spec_.joins.empty()) {
    if (joined_.empty()) {
      for (int b = 0; b < sim_.boat_count(); ++b) join(b);
    }
    return;
  }
  while (next_join_ < spec_.joins.size() && spec_.joins[next_join_].time_s <= now + 1e-9) {
    join(sim_.boat_index(spec_.joins[next_join_].boat));
    ++next_join_;
  }
}

void MissionRun::handle_sim_events() {
  const world::WorldSpec& world = sim_.scenario().world;
  std::vector<sim::SimEvent> events;
  events.swap(pending_events_);
  for (const sim::SimEvent& e : events) {
    if (e.boat < 0) continue;
    const auto b = static_cast<std::size_t>(e.boat);
    switch (e.kind) {
      case sim::SimEventKind::kWaypointReached: {
        const int loc = proxies_[b].on_waypoint_reached(static_cast<int>(e.value));
        if (loc < 0) break;
        ++visit_counts_[static_cast<std::size_t>(loc)];
        visits_by_boat_[b].push_back(loc);
        const int world_index = spec_.locations[static_cast<std::size_t>(loc)];
        sim::TraceMissionEvent r;
        r.kind = "location_visited";
        r.boat = sim_.boat_name(e.boat);
        r.detail = world.locations[static_cast<std::size_t>(world_index)].name;
        r.value = world_index;
        record(std::move(r));
        break;
      }
      case sim::SimEventKind::kPathCompleted:
      case sim::SimEventKind::kGotoReached:
        reply_arrival(proxies_[b].on_arrival(), e.boat);
        break;
      case sim::SimEventKind::kBatteryLow:
        observe(e.boat, "BatteryLow", {{"level", spn::Value::real(e.value)}});
        break;
      case sim::SimEventKind::kBatteryCritical:
        operator_->on_battery_critical(e.boat);
        observe(e.boat, "BatteryCritical", {{"level", spn::Value::real(e.value)}});
        break;
      case sim::SimEventKind::kBatteryEmpty:
        if (const auto failed = proxies_[b].on_failure(); failed && run_active(failed->run)) {
          const spn::ProxyId p = proxy_of(failed->run, e.boat);
          if (p >= 0) {
            spn::InputEvent ev = proxy_reply("ProxyPathFailed", failed->cause, p);
            ev.fields["reason"] = spn::Value::string("battery empty");
            post(failed->run, std::move(ev));
          }
        }
        break;
      case sim::SimEventKind::kBatteryRecharged:
        operator_->on_recharged(e.boat);
        break;
      default:
        break;
    }
  }
}

void MissionRun::reply_arrival(const std::optional<ArrivalReply>& arrival, int boat) {
  if (!arrival || arrival->run < 0 || arrival->run >= static_cast<int>(runs_.size())) return;
  if (!run_active(arrival->run)) return;
  const spn::ProxyId p = proxy_of(arrival->run, boat);
  if (p < 0) return;
  post(arrival->run, proxy_reply("ProxyPathCompleted", arrival->cause, p));
}

void MissionRun::observe(int boat, const std::string& cls,
                         const std::map<std::string, spn::Value>& fields) {
  for (std::size_t r = 0; r < runs_.size(); ++r) {
    if (run_active(static_cast<int>(r))) observe_in(static_cast<int>(r), boat, cls, fields);
  }
}

void MissionRun::observe_in(int run, int boat, const std::string& cls,
                            const std::map<std::string, spn::Value>& fields) {
  const spn::ProxyId p = proxy_of(run, boat);
  if (p < 0) return;
  spn::InputEvent ev;
  ev.class_name = cls;
  ev.plan_instance = runs_[static_cast<std::size_t>(run)]->mission;
  ev.relevant_proxies = {p};
  ev.fields = fields;
  runs_[static_cast<std::size_t>(run)]->runtime->post(std::move(ev));
}

void MissionRun::observe_positions() {
  const world::WorldSpec& world = sim_.scenario().world;
  for (int b : joined_) {
    const auto i = static_cast<std::size_t>(b);
    const Vec2 here = boat_position(b);
    for (const world::NamedArea& area : world.areas) {
      const bool in = contains(area.polygon, here);
      const bool was = inside_[i].contains(area.name);
      if (in == was) continue;
      if (in) {
        inside_[i].insert(area.name);
      } else {
        inside_[i].erase(area.name);
      }
      observe(b, in ? "ProxyEnteredArea" : "ProxyLeftArea",
              {{"area", spn::Value::string(area.name)}});
      if (spec_.dangerous_area && spec_.dangerous_area->area == area.name) {
        operator_->on_area(b, in);
      }
    }
    if (world.base_station) {
      const double d = (here - world.base_station->position_m).norm();
      const bool out = d > world.base_station->radio_range_m;
      if (out && !out_of_range_[i]) observe(b, "SignalLow", {{"distance_m", spn::Value::real(d)}});
      out_of_range_[i] = out ? 1 : 0;
    }
  }
}

void MissionRun::announce_conditions(int run) {
  // A mission that starts hears what already holds: boats beyond the radio range or inside areas.
  const world::WorldSpec& world = sim_.scenario().world;
  for (int b : joined_) {
    const auto i = static_cast<std::size_t>(b);
    for (const world::NamedArea& area : world.areas) {
      if (inside_[i].contains(area.name)) {
        observe_in(run, b, "ProxyEnteredArea", {{"area", spn::Value::string(area.name)}});
      }
    }
    if (out_of_range_[i] && world.base_station) {
      const double d = (boat_position(b) - world.base_station->position_m).norm();
      observe_in(run, b, "SignalLow", {{"distance_m", spn::Value::real(d)}});
    }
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
    sim_.recharge(s.boat);
    ++recharges_[static_cast<std::size_t>(s.boat)];
  }
  swaps_ = std::move(left);
}

void MissionRun::advance_runtimes() {
  const double now = sim_.time_s();
  for (auto& run : runs_) {
    if (run->finished) continue;
    run->runtime->advance_to(std::max(now, run->runtime->now_s()));
    // Every marking change is a runtime record: only then can the marking have changed.
    if (!run->runtime->records().empty()) marking_dirty_ = true;
    for (const spn::Record& r : run->runtime->records()) {
      sim::TraceMissionEvent e;
      e.kind = "spn";
      e.detail = run->runtime->record_json(r);
      record(std::move(e));
    }
    run->runtime->clear_records();
  }
}

void MissionRun::check_finished_runs() {
  for (std::size_t r = 0; r < runs_.size(); ++r) {
    PlanRun& run = *runs_[r];
    if (run.finished || run.mission == 0) continue;
    const spn::InstanceStatus status = run.runtime->status(run.mission);
    if (status == spn::InstanceStatus::kRunning) continue;
    run.finished = true;
    record_plan_status(run, status == spn::InstanceStatus::kCompleted ? 1.0 : 2.0);
    if (r == 0 && status == spn::InstanceStatus::kCompleted && !completed_at_s_) {
      completed_at_s_ = sim_.time_s();
    }
    operator_->on_run_finished(static_cast<int>(r));
  }
}

void MissionRun::account_idle() {
  if (completed_at_s_) return;
  for (int b : joined_) {
    if (!boat_moving(b)) {  // stopped, drifting or holding station: not travelling
      idle_s_[static_cast<std::size_t>(b)] += control_period_s_;
    }
  }
}

// --- MissionControl ---------------------------------------------------------------------------

double MissionRun::now_s() const {
  return sim_.time_s();
}

bool MissionRun::run_active(int run) const {
  if (run < 0 || run >= static_cast<int>(runs_.size())) return false;
  const PlanRun& r = *runs_[static_cast<std::size_t>(run)];
  return r.mission != 0 && r.runtime->status(r.mission) == spn::InstanceStatus::kRunning;
}

bool MissionRun::run_completed(int run) const {
  if (run < 0 || run >= static_cast<int>(runs_.size())) return false;
  const PlanRun& r = *runs_[static_cast<std::size_t>(run)];
  return r.mission != 0 && r.runtime->status(r.mission) == spn::InstanceStatus::kCompleted;
}

std::string MissionRun::run_plan(int run) const {
  return runs_.at(static_cast<std::size_t>(run))->runtime->library().root().name;
}

void MissionRun::post(int run, spn::InputEvent event) {
  PlanRun& r = *runs_.at(static_cast<std::size_t>(run));
  if (event.plan_instance == 0 && event.cause == 0) event.plan_instance = r.mission;
  r.runtime->post(std::move(event));
}

spn::ProxyId MissionRun::proxy_of(int run, int boat) const {
  if (run < 0 || run >= static_cast<int>(runs_.size())) return -1;
  const std::vector<int>& pb = runs_[static_cast<std::size_t>(run)]->proxy_boat;
  for (std::size_t p = 0; p < pb.size(); ++p) {
    if (pb[p] == boat) return static_cast<spn::ProxyId>(p);
  }
  return -1;
}

int MissionRun::boat_of(int run, spn::ProxyId proxy) const {
  if (run < 0 || run >= static_cast<int>(runs_.size()) || proxy < 0) return -1;
  const std::vector<int>& pb = runs_[static_cast<std::size_t>(run)]->proxy_boat;
  return static_cast<std::size_t>(proxy) < pb.size() ? pb[static_cast<std::size_t>(proxy)] : -1;
}

std::vector<int> MissionRun::boats_in_place(int run, const std::string& place) const {
  std::vector<int> out;
  if (!run_active(run)) return out;
  const PlanRun& r = *runs_[static_cast<std::size_t>(run)];
  if (r.runtime->library().root().find_place(place) < 0) return out;
  for (const spn::Token& t : r.runtime->tokens(r.mission, place)) {
    if (t.kind != spn::TokenKind::kProxy) continue;
    if (const int b = boat_of(run, t.proxy); b >= 0) out.push_back(b);
  }
  return out;
}

bool MissionRun::offered(int run, const std::string& input_class, const std::string& name) const {
  if (!run_active(run)) return false;
  const PlanRun& r = *runs_[static_cast<std::size_t>(run)];
  for (const spn::Runtime::Listener& l : r.runtime->listeners(input_class)) {
    if (r.runtime->instance(l.instance).root != r.mission) continue;
    bool match = true;
    for (const auto& [field, value] : l.where) {
      if (field == "name" && !(value == spn::Value::string(name))) match = false;
    }
    if (match) return true;
  }
  return false;
}

void MissionRun::set_global(int run, const std::string& name, spn::Value value) {
  PlanRun& r = *runs_.at(static_cast<std::size_t>(run));
  if (r.library->find_global(name) < 0) return;
  r.runtime->set_global(name, std::move(value));
}

void MissionRun::abort_run(int run) {
  if (!run_active(run)) return;
  PlanRun& r = *runs_[static_cast<std::size_t>(run)];
  r.runtime->abort(r.mission);
  // Boats doing what the aborted plan told them stop where they are.
  for (BoatProxy& p : proxies_) {
    if (p.order().run == run && p.order().kind != OrderKind::kNone) {
      p.stop(sim_, Order{OrderKind::kStopped, -1, 0, "", ""});
    }
  }
  check_finished_runs();
}

void MissionRun::restart_main() {
  PlanRun& r = *runs_.front();
  if (run_active(0)) throw std::logic_error("MissionRun::restart_main: the plan is still running");
  r.mission = r.runtime->start();
  r.finished = false;
  ++plan_starts_;
  announce_conditions(0);
  record_plan_status(r, 0.0);
}

int MissionRun::start_resolution(ResolutionPlan plan, const std::vector<int>& boats) {
  std::shared_ptr<const spn::PlanLibrary> library;
  switch (plan) {
    case ResolutionPlan::kAssemble:
      library = scenario_.assemble_plan;
      break;
    case ResolutionPlan::kRecharge:
      library = scenario_.recharge_plan;
      break;
    case ResolutionPlan::kTraverse:
      library = scenario_.traverse_plan;
      break;
  }
  const int run = make_run(to_string(plan), library, boats);
  PlanRun& r = *runs_.back();
  r.mission = r.runtime->start();
  announce_conditions(run);
  record_plan_status(r, 0.0);
  return run;
}

std::vector<int> MissionRun::joined_boats() const {
  return joined_;
}

std::vector<spn::Point> MissionRun::unvisited_locations() const {
  std::vector<spn::Point> out;
  for (std::size_t i = 0; i < visit_counts_.size(); ++i) {
    if (visit_counts_[i] == 0) out.push_back(to_point(locations_->positions()[i]));
  }
  return out;
}

Vec2 MissionRun::boat_position(int boat) const {
  return sim_.kinematics(boat).position_m.head<2>();
}

bool MissionRun::boat_moving(int boat) const {
  const sim::ControlMode m = sim_.controller(boat).mode();
  return m == sim::ControlMode::kPath || m == sim::ControlMode::kGoto;
}

std::string MissionRun::boat_name(int boat) const {
  return sim_.boat_name(boat);
}

Vec2 MissionRun::nearest_recharge_station(int boat) const {
  const world::WorldSpec& world = sim_.scenario().world;
  const Vec2 here = boat_position(boat);
  std::optional<Vec2> best;
  double best_d = std::numeric_limits<double>::infinity();
  for (const world::NamedPoint& s : world.recharge_stations) {
    if (!spec_.pullout.station.empty() && s.name != spec_.pullout.station) continue;
    const double d = planner_->distance(here, s.position_m);
    if (!best || d < best_d) {
      best = s.position_m;
      best_d = d;
    }
  }
  return best.value_or(here);
}

void MissionRun::record(sim::TraceMissionEvent event) {
  sim_.record_mission_event(std::move(event));
}

}  // namespace flotilla::mission
