// MissionRun as the simulated operator's MissionControl: what it asks about the plan runs and the
// team, and what it does to them (post, abort, restart, start a resolution plan).
#include <algorithm>
#include <limits>
#include <stdexcept>

#include "engine/mission/mission_run.h"

namespace flotilla::mission {

double MissionRun::now_s() const {
  return sim_.time_s();
}

bool MissionRun::run_active(RunIndex run) const {
  return runs_.active(run);
}

bool MissionRun::run_completed(RunIndex run) const {
  return runs_.completed(run);
}

std::string MissionRun::run_plan(RunIndex run) const {
  return runs_.at(run).runtime->library().root().name;
}

void MissionRun::post(RunIndex run, spn::InputEvent event) {
  PlanRun& r = runs_.at(run);
  if (event.plan_instance == 0 && event.cause == 0) event.plan_instance = r.mission;
  r.runtime->post(std::move(event));
}

spn::ProxyId MissionRun::proxy_of(RunIndex run, BoatIndex boat) const {
  return runs_.proxy_of(run, boat);
}

std::optional<BoatIndex> MissionRun::boat_of(RunIndex run, spn::ProxyId proxy) const {
  return runs_.boat_of(run, proxy);
}

std::vector<BoatIndex> MissionRun::boats_in_place(RunIndex run, const std::string& place) const {
  return runs_.boats_in_place(run, place);
}

std::string MissionRun::submission_place_of(RunIndex run, BoatIndex boat) const {
  if (!run_active(run)) return "";
  for (const spn::PlaceSpec& place : runs_.at(run).library->root().places) {
    if (place.submissions.empty()) continue;
    const std::vector<BoatIndex> in = runs_.boats_in_place(run, place.name);
    if (std::find(in.begin(), in.end(), boat) != in.end()) return place.name;
  }
  return "";
}

bool MissionRun::offered(RunIndex run, const std::string& input_class,
                         const std::string& name) const {
  return runs_.offered(run, input_class, name);
}

void MissionRun::set_global(RunIndex run, const std::string& name, spn::Value value) {
  PlanRun& r = runs_.at(run);
  if (r.library->find_global(name) < 0) return;
  r.runtime->set_global(name, std::move(value));
}

void MissionRun::abort_run(RunIndex run) {
  if (!run_active(run)) return;
  PlanRun& r = runs_.at(run);
  r.runtime->abort(r.mission);
  // Boats doing what the aborted plan told them stop where they are.
  for (BoatMission& b : boats_) {
    if (b.proxy.order().run == run && b.proxy.order().kind != OrderKind::kNone) {
      b.proxy.stop(sim_, Order{OrderKind::kStopped, RunIndex{}, 0, "", ""});
    }
  }
  check_finished_runs();
}

void MissionRun::restart_main() {
  PlanRun& r = runs_.at(kMainRun);
  if (run_active(kMainRun)) {
    throw std::logic_error("MissionRun::restart_main: the plan is still running");
  }
  r.start_mission();
  r.finished = false;
  ++plan_starts_;
  announce_conditions(kMainRun);
  record_plan_status(r, sim::PlanRunStatus::kRunning);
}

RunIndex MissionRun::start_resolution(ResolutionPlan plan, const std::vector<BoatIndex>& boats) {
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
  const RunIndex run = make_run(to_string(plan), library, boats);
  if (plan == ResolutionPlan::kRecharge) {
    for (BoatIndex b : boats) mission_of(b).recharge_run = run;
  }
  PlanRun& r = runs_.at(run);
  r.start_mission();
  announce_conditions(run);
  record_plan_status(r, sim::PlanRunStatus::kRunning);
  return run;
}

std::vector<BoatIndex> MissionRun::joined_boats() const {
  std::vector<BoatIndex> out = joined_;
  std::erase_if(out, [&](BoatIndex b) { return lost(b); });  // out of the mission for good
  return out;
}

std::vector<spn::Point> MissionRun::unvisited_locations() const {
  std::vector<spn::Point> out;
  for (std::size_t i = 0; i < visit_counts_.size(); ++i) {
    if (visit_counts_[i] == 0) out.push_back(to_point(locations_->positions()[i]));
  }
  return out;
}

double MissionRun::progress() const {
  if (visit_counts_.empty()) return 1.0;
  int visited = 0;
  for (int c : visit_counts_) visited += c > 0 ? 1 : 0;
  return static_cast<double>(visited) / static_cast<double>(visit_counts_.size());
}

int MissionRun::locations_left(BoatIndex boat) const {
  return boats_.at(boat.slot()).proxy.locations_left(visit_counts_);
}

Vec2 MissionRun::boat_position(BoatIndex boat) const {
  return sim_.kinematics(boat.value).position_m.head<2>();
}

bool MissionRun::boat_moving(BoatIndex boat) const {
  const sim::ControlMode m = sim_.controller(boat.value).mode();
  return m == sim::ControlMode::kPath || m == sim::ControlMode::kGoto;
}

std::string MissionRun::boat_name(BoatIndex boat) const {
  return sim_.boat_name(boat.value);
}

Vec2 MissionRun::nearest_recharge_station(BoatIndex boat) const {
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

void MissionRun::record(sim::MissionPayload record) {
  sim_.record_mission(std::move(record));
}

}  // namespace flotilla::mission
