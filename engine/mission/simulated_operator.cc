// The simulated operator's policy for each execution model, and its click accounting.
#include "engine/mission/simulated_operator.h"

#include <algorithm>

#include "engine/core/rng.h"

namespace flotilla::mission {
namespace {

spn::InputEvent named(const std::string& cls, const std::string& name) {
  spn::InputEvent ev;
  ev.class_name = cls;
  ev.fields["name"] = spn::Value::string(name);
  return ev;
}

}  // namespace

std::vector<AlarmWindow> schedule_alarms(const GeneralAlarmSpec& spec, std::uint64_t seed) {
  RngStream rng(derive_seed(seed, "mission/alarms"));
  std::vector<double> starts;
  for (int i = 0; i < spec.count; ++i) {
    starts.push_back(rng.uniform(spec.window_start_s, spec.window_end_s));
  }
  std::sort(starts.begin(), starts.end());
  std::vector<AlarmWindow> out;
  double free_from = 0.0;
  for (double s : starts) {
    const double start = std::max(s, free_from);
    out.push_back({start, start + spec.duration_s});
    free_from = start + spec.duration_s + spec.gap_s;
  }
  return out;
}

SimulatedOperator::SimulatedOperator(const MissionSpec& spec, MissionControl& control,
                                     std::vector<AlarmWindow> alarms)
    : spec_(spec), control_(control), alarms_(std::move(alarms)) {
  for (const AlarmWindow& w : alarms_) alarms_state_.push_back(Alarm{w});
}

bool SimulatedOperator::due(double seen_s) const {
  return control_.now_s() >= seen_s + spec_.op.reaction_delay_s - 1e-9;
}

void SimulatedOperator::act(const std::string& action, int clicks, int boat) {
  clicks_ += clicks;
  by_action_[action.substr(0, action.find(':'))] += clicks;
  sim::TraceMissionEvent e;
  e.kind = "operator_action";
  e.boat = boat >= 0 ? control_.boat_name(boat) : std::string();
  e.detail = action;
  e.value = clicks;
  control_.record(std::move(e));
}

void SimulatedOperator::incident(const char* kind, const char* name, int boat, double index) {
  sim::TraceMissionEvent e;
  e.kind = kind;
  e.boat = boat >= 0 ? control_.boat_name(boat) : std::string();
  e.detail = name;
  e.value = index;
  control_.record(std::move(e));
}

void SimulatedOperator::on_offer(int run, const spn::OutputEvent& event) {
  const double now = control_.now_s();
  if (event.class_name == "OperatorSelectBoatList") {
    offers_.push_back({run, event.id, "select_boats", now});
  } else if (event.class_name == "OperatorCreateLocations") {
    offers_.push_back({run, event.id, "create_locations", now});
  } else if (event.class_name == "ProxyInterrupt") {
    if (const spn::OutputField* f = event.field("name"); f && f->value) {
      proxy_offers_[{run, f->value->as_string()}] = event.id;
    }
  }
}

void SimulatedOperator::on_battery_critical(int boat) {
  if (!spec_.pullout.enabled) return;
  for (const Pullout& p : pullouts_) {
    if (p.boat == boat && !p.handled) return;  // already waiting to be handled
  }
  pullouts_.push_back({boat, control_.now_s()});
  incident("incident_begin", "battery_pullout", boat, static_cast<double>(pullouts_.size()));
}

void SimulatedOperator::on_recharged(int boat) {
  for (std::size_t i = 0; i < pullouts_.size(); ++i) {
    Pullout& p = pullouts_[i];
    if (p.boat == boat && p.handled && p.recharge_run != -2) {
      p.recharge_run = -2;  // over
      incident("incident_end", "battery_pullout", boat, static_cast<double>(i + 1));
    }
  }
}

void SimulatedOperator::on_area(int boat, bool inside) {
  if (inside) {
    inside_.insert(boat);
  } else {
    inside_.erase(boat);
  }
}

void SimulatedOperator::on_run_finished(int run) {
  if (run == traverse_run_) {
    traverse_run_ = -1;
    danger_active_ = false;
    incident("incident_end", "dangerous_area", -1, danger_count_);
  }
  for (Pullout& p : pullouts_) {
    if (p.recharge_run != run || run <= 0) continue;
    away_.erase(p.boat);
    if (spec_.execution == ExecutionModel::kStandardReassign && control_.run_active(0)) {
      // The boat is back: everything left is reassigned to the whole team.
      control_.abort_run(0);
      act("abort_plan", spec_.op.clicks_per_button);
    }
  }
}

std::vector<int> SimulatedOperator::available_boats() const {
  std::vector<int> out;
  for (int b : control_.joined_boats()) {
    if (!away_.contains(b)) out.push_back(b);
  }
  return out;
}

bool SimulatedOperator::answer_offers() {
  bool acted = false;
  std::vector<Offer> keep;
  for (const Offer& o : offers_) {
    if (!control_.run_active(o.run)) continue;  // the plan is over: the dialog closed
    if (!due(o.seen_s)) {
      keep.push_back(o);
      continue;
    }
    if (o.kind == "select_boats") {
      std::vector<int> boats;
      if (o.run == 0) {
        boats = available_boats();
      } else {
        for (int b : control_.joined_boats()) {
          if (control_.proxy_of(o.run, b) >= 0) boats.push_back(b);
        }
      }
      std::vector<spn::ProxyId> proxies;
      for (int b : boats) {
        if (spn::ProxyId p = control_.proxy_of(o.run, b); p >= 0) proxies.push_back(p);
      }
      if (proxies.empty()) {
        keep.push_back(o);  // nobody to select yet
        continue;
      }
      spn::InputEvent ev;
      ev.class_name = "OperatorSelectsBoatList";
      ev.cause = o.cause;
      ev.relevant_proxies = proxies;
      ev.fields["boats"] = spn::Value::proxies(proxies);
      control_.post(o.run, std::move(ev));
      act("select_boats",
          static_cast<int>(proxies.size()) * spec_.op.clicks_per_boat + spec_.op.clicks_per_button);
    } else {
      std::vector<spn::Point> locations = control_.unvisited_locations();
      const int n = static_cast<int>(locations.size());
      spn::InputEvent ev;
      ev.class_name = "OperatorCreatedLocations";
      ev.cause = o.cause;
      ev.fields["locations"] = spn::Value::points(std::move(locations));
      control_.post(o.run, std::move(ev));
      act("create_locations", n * spec_.op.clicks_per_point + spec_.op.clicks_per_button);
    }
    acted = true;
  }
  offers_ = std::move(keep);
  return acted;
}

bool SimulatedOperator::handle_alarms() {
  bool acted = false;
  const double now = control_.now_s();
  const int button = spec_.op.clicks_per_button;
  for (std::size_t i = 0; i < alarms_state_.size(); ++i) {
    Alarm& a = alarms_state_[i];
    const double index = static_cast<double>(i + 1);
    if (!a.begun && now >= a.window.start_s) {
      a.begun = true;
      ++alarms_raised_;
      incident("incident_begin", "general_alarm", -1, index);
    }
    if (!a.begun || a.ended) continue;
    const bool over = now >= a.window.end_s;
    if (!a.triggered && !over && due(a.window.start_s)) {
      if (!is_standard(spec_.execution)) {
        if (control_.run_active(0) &&
            control_.offered(0, "OperatorInterruptReceived", kAlarmInterrupt)) {
          control_.post(0, named("OperatorInterruptReceived", kAlarmInterrupt));
          act(std::string("trigger_interrupt:") + kAlarmInterrupt, button);
          a.triggered = true;
          acted = true;
        }
      } else if (const std::vector<int> boats = available_boats(); !boats.empty()) {
        if (control_.run_active(0)) {
          control_.abort_run(0);
          act("abort_plan", button);
        }
        a.assemble_run = control_.start_resolution(ResolutionPlan::kAssemble, boats);
        act("start_plan:assemble",
            button + static_cast<int>(boats.size()) * spec_.op.clicks_per_boat);
        a.triggered = true;
        acted = true;
      }
    }
    if (over && due(a.window.end_s)) {
      if (!a.triggered) {  // it passed before the operator could act on it
        a.ended = true;
        incident("incident_end", "general_alarm", -1, index);
        continue;
      }
      const int run = is_standard(spec_.execution) ? a.assemble_run : 0;
      if (!control_.run_active(run)) {
        a.ended = true;  // the plan ended meanwhile
        incident("incident_end", "general_alarm", -1, index);
      } else if (control_.offered(run, "EndInterruptReceived", kAlarmInterrupt)) {
        control_.post(run, named("EndInterruptReceived", kAlarmInterrupt));
        act(std::string("end_interrupt:") + kAlarmInterrupt, button);
        a.ended = true;
        incident("incident_end", "general_alarm", -1, index);
        acted = true;
      }
    }
  }
  return acted;
}

bool SimulatedOperator::handle_pullouts() {
  bool acted = false;
  const int button = spec_.op.clicks_per_button;
  for (Pullout& p : pullouts_) {
    if (p.handled || !due(p.seen_s)) continue;
    if (!is_standard(spec_.execution)) {
      const auto offer = proxy_offers_.find({0, kRechargeInterrupt});
      const std::vector<int> executing = control_.boats_in_place(0, kExecutePlace);
      if (offer == proxy_offers_.end() || !control_.run_active(0) ||
          std::find(executing.begin(), executing.end(), p.boat) == executing.end()) {
        continue;  // the boat is busy elsewhere in the plan: wait until it is back
      }
      const Vec2 station = control_.nearest_recharge_station(p.boat);
      control_.set_global(0, "recharge_station",
                          spn::Value::point(spn::Point{station.x(), station.y()}));
      spn::InputEvent ev = named("ProxyInterruptReceived", kRechargeInterrupt);
      ev.cause = offer->second;
      ev.relevant_proxies = {control_.proxy_of(0, p.boat)};
      control_.post(0, std::move(ev));
      act(std::string("trigger_interrupt:") + kRechargeInterrupt, button + spec_.op.clicks_per_boat,
          p.boat);
    } else {
      if (control_.run_active(0)) {
        control_.abort_run(0);
        act("abort_plan", button);
      }
      p.recharge_run = control_.start_resolution(ResolutionPlan::kRecharge, {p.boat});
      act("start_plan:recharge", button + spec_.op.clicks_per_boat, p.boat);
      away_.insert(p.boat);
    }
    p.handled = true;
    acted = true;
  }
  return acted;
}

bool SimulatedOperator::handle_danger() {
  if (!spec_.dangerous_area) return false;
  const int button = spec_.op.clicks_per_button;
  std::vector<int> moving_inside;
  for (int b : inside_) {
    if (control_.boat_moving(b)) moving_inside.push_back(b);
  }
  const bool crowded = static_cast<int>(inside_.size()) >= spec_.dangerous_area->boats_inside &&
                       moving_inside.size() >= 2;
  if (is_standard(spec_.execution)) {
    if (traverse_run_ >= 0 || !crowded || !control_.run_active(0)) return false;
    std::vector<int> boats(inside_.begin(), inside_.end());
    control_.abort_run(0);
    act("abort_plan", button);
    traverse_run_ = control_.start_resolution(ResolutionPlan::kTraverse, boats);
    act("start_plan:traverse", button + static_cast<int>(boats.size()) * spec_.op.clicks_per_boat);
    danger_active_ = true;
    incident("incident_begin", "dangerous_area", -1, ++danger_count_);
    return true;
  }
  if (danger_active_) {  // over when every boat sent through is back on its path
    const std::vector<int> executing = control_.boats_in_place(0, kExecutePlace);
    bool all_back = true;
    for (int b : traversing_) {
      all_back = all_back && std::find(executing.begin(), executing.end(), b) != executing.end();
    }
    if (all_back || !control_.run_active(0)) {
      traversing_.clear();
      danger_active_ = false;
      incident("incident_end", "dangerous_area", -1, danger_count_);
    }
  }
  if (!crowded && !danger_active_) return false;
  const std::vector<int> executing = control_.boats_in_place(0, kExecutePlace);
  std::vector<spn::ProxyId> proxies;
  std::vector<int> sent;
  for (int b : moving_inside) {
    if (traversing_.contains(b)) continue;
    if (std::find(executing.begin(), executing.end(), b) == executing.end()) continue;
    sent.push_back(b);
    proxies.push_back(control_.proxy_of(0, b));
  }
  // Step in when the area is crowded, and for every boat entering while a traversal goes on.
  if (proxies.empty()) return false;
  const auto offer = proxy_offers_.find({0, kDangerInterrupt});
  if (offer == proxy_offers_.end()) return false;
  if (!danger_active_) {
    danger_active_ = true;
    incident("incident_begin", "dangerous_area", -1, ++danger_count_);
  }
  spn::InputEvent ev = named("ProxyInterruptReceived", kDangerInterrupt);
  ev.cause = offer->second;
  ev.relevant_proxies = proxies;
  control_.post(0, std::move(ev));
  act(std::string("trigger_interrupt:") + kDangerInterrupt,
      button + static_cast<int>(proxies.size()) * spec_.op.clicks_per_boat);
  traversing_.insert(sent.begin(), sent.end());
  return true;
}

bool SimulatedOperator::handle_station() {
  if (!spec_.station || !spec_.station->move_to_m || station_moved_) return false;
  if (!due(spec_.station->move_at_s) || !control_.run_active(0)) return false;
  if (!control_.offered(0, "OperatorInterruptReceived", kStationInterrupt)) return false;
  const Vec2& to = *spec_.station->move_to_m;
  control_.set_global(0, "station_point", spn::Value::point(spn::Point{to.x(), to.y()}));
  control_.post(0, named("OperatorInterruptReceived", kStationInterrupt));
  act(std::string("trigger_interrupt:") + kStationInterrupt,
      spec_.op.clicks_per_point + spec_.op.clicks_per_button);
  station_moved_ = true;
  return true;
}

bool SimulatedOperator::main_blocked() const {
  for (const Alarm& a : alarms_state_) {
    if (a.begun && !a.ended) return true;
  }
  if (traverse_run_ >= 0) return true;
  if (spec_.execution == ExecutionModel::kStandard && !away_.empty()) return true;
  return false;
}

bool SimulatedOperator::maybe_restart() {
  if (!is_standard(spec_.execution) || control_.run_active(0) || control_.run_completed(0)) {
    return false;
  }
  if (main_blocked() || available_boats().empty()) return false;
  control_.restart_main();
  act("start_plan:" + control_.run_plan(0), spec_.op.clicks_per_button);
  return true;
}

bool SimulatedOperator::update() {
  bool acted = false;
  if (!started_) {
    if (control_.joined_boats().empty()) return false;
    control_.restart_main();
    act("start_plan:" + control_.run_plan(0), spec_.op.clicks_per_button);
    started_ = true;
    return true;
  }
  acted = answer_offers() || acted;
  acted = handle_alarms() || acted;
  acted = handle_pullouts() || acted;
  acted = handle_danger() || acted;
  acted = handle_station() || acted;
  acted = maybe_restart() || acted;
  return acted;
}

}  // namespace flotilla::mission
