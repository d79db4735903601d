// The simulated operator's policy for each execution model, and its click accounting.
#include "engine/mission/simulated_operator.h"

#include <algorithm>
#include <cmath>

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
  starts.reserve(static_cast<std::size_t>(std::max(0, spec.count)));
  for (int i = 0; i < spec.count; ++i) {
    starts.push_back(rng.uniform(spec.window_start_s, spec.window_end_s));
  }
  std::sort(starts.begin(), starts.end());
  std::vector<AlarmWindow> out;
  if (spec.at_progress) {  // thresholds only: the times follow from the run
    for (double s : starts) out.push_back({s, s});
    return out;
  }
  double free_from = 0.0;
  for (double s : starts) {
    const double start = std::max(s, free_from);
    out.push_back({start, start + spec.duration_s});
    free_from = start + spec.duration_s + spec.gap_s;
  }
  return out;
}

std::vector<ScheduledPullout> schedule_pullouts(const PulloutSpec& spec, std::uint64_t seed) {
  RngStream rng(derive_seed(seed, "mission/pullouts"));
  std::vector<ScheduledPullout> out;
  for (int i = 0; i < spec.count; ++i) {
    ScheduledPullout p;
    p.at = rng.uniform(spec.window_start, spec.window_end);
    p.pick = rng.uniform(0.0, 1.0);
    out.push_back(p);
  }
  std::stable_sort(
      out.begin(), out.end(),
      [](const ScheduledPullout& a, const ScheduledPullout& b) { return a.at < b.at; });
  return out;
}

SimulatedOperator::SimulatedOperator(const MissionSpec& spec, MissionControl& control,
                                     std::vector<AlarmWindow> alarms,
                                     std::vector<ScheduledPullout> scheduled_pullouts)
    : spec_(spec),
      control_(control),
      alarms_(std::move(alarms)),
      scheduled_(std::move(scheduled_pullouts)) {
  for (const AlarmWindow& w : alarms_) {
    Alarm a;
    a.window = w;
    alarms_state_.push_back(a);
  }
}

bool SimulatedOperator::due(double seen_s) const {
  return control_.now_s() >= seen_s + spec_.op.reaction_delay_s - 1e-9;
}

bool SimulatedOperator::ready(const Pullout& p) const {
  if (p.help_request) return help_desk_ && help_desk_->served(*p.help_request);
  return due(p.seen_s);
}

void SimulatedOperator::on_help_joined(BoatIndex boat, HelpType type, int request) {
  if (type == HelpType::kBatteryRecharge) {
    Pullout p;
    p.boat = boat;
    p.seen_s = control_.now_s();
    p.help_request = request;
    pullouts_.push_back(p);
  } else if (type == HelpType::kDangerousArea) {
    danger_requests_.push_back({boat, request, false});
  }
}

bool SimulatedOperator::pullout_pending(BoatIndex boat) const {
  return std::any_of(pullouts_.begin(), pullouts_.end(),
                     [&](const Pullout& p) { return p.boat == boat && !p.over; });
}

void SimulatedOperator::act(sim::OperatorActionKind action, int clicks,
                            std::optional<BoatIndex> boat, const std::string& argument) {
  clicks_ += clicks;
  by_action_[sim::to_string(action)] += clicks;
  control_.record(sim::OperatorAction{action, argument,
                                      boat ? control_.boat_name(*boat) : std::string(), clicks});
}

void SimulatedOperator::incident(bool begins, sim::IncidentKind kind, std::optional<BoatIndex> boat,
                                 int number) {
  const sim::Incident i{kind, boat ? control_.boat_name(*boat) : std::string(), number};
  if (begins) {
    control_.record(sim::IncidentBegin{i});
  } else {
    control_.record(sim::IncidentEnd{i});
  }
}

void SimulatedOperator::on_offer(RunIndex run, const spn::OutputEvent& event) {
  const double now = control_.now_s();
  if (event.class_name == "OperatorSelectBoatList") {
    offers_.push_back({run, event.id, sim::OperatorActionKind::kSelectBoats, now});
  } else if (event.class_name == "OperatorCreateLocations") {
    offers_.push_back({run, event.id, sim::OperatorActionKind::kCreateLocations, now});
  } else if (event.class_name == "ProxyInterrupt") {
    if (const spn::OutputField* f = event.field("name"); f && f->value) {
      proxy_offers_[{run, f->value->as_string()}] = event.id;
    }
  }
}

void SimulatedOperator::on_battery_critical(BoatIndex boat) {
  // With a fixed number of pull-outs (battery_pullout.count) only the schedule pulls boats out.
  if (!spec_.pullout.enabled || spec_.pullout.count > 0) return;
  for (const Pullout& p : pullouts_) {
    if (p.boat == boat && !p.over) return;  // already waiting, or on its way
  }
  Pullout p;
  p.boat = boat;
  p.seen_s = control_.now_s();
  pullouts_.push_back(p);
}

void SimulatedOperator::on_recharged(BoatIndex boat) {
  for (Pullout& p : pullouts_) {
    if (p.boat == boat && p.handled && !p.over) {
      p.over = true;
      incident(false, sim::IncidentKind::kBatteryPullout, boat, p.number);
    }
  }
}

void SimulatedOperator::on_area(BoatIndex boat, bool inside) {
  if (inside) {
    inside_.insert(boat);
  } else {
    inside_.erase(boat);
  }
  max_inside_ = std::max(max_inside_, static_cast<int>(inside_.size()));
}

void SimulatedOperator::on_run_finished(RunIndex run) {
  if (run == traverse_run_) {
    traverse_run_.reset();
    danger_active_ = false;
    incident(false, sim::IncidentKind::kDangerousArea, {}, danger_count_);
  }
  for (Pullout& p : pullouts_) {
    // (As before the typed rewrite: a pullout already over no longer answers to its run.)
    if (p.over || p.recharge_run != run || run == kMainRun) continue;
    away_.erase(p.boat);
    if (spec_.execution == ExecutionModel::kStandardReassign && control_.run_active(kMainRun)) {
      // The boat is back: everything left is reassigned to the whole team.
      control_.abort_run(kMainRun);
      act(sim::OperatorActionKind::kAbortPlan, spec_.op.clicks_per_button);
    }
  }
}

std::vector<BoatIndex> SimulatedOperator::available_boats() const {
  std::vector<BoatIndex> out;
  for (BoatIndex b : control_.joined_boats()) {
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
    if (o.answer == sim::OperatorActionKind::kSelectBoats) {
      std::vector<BoatIndex> boats;
      if (o.run == kMainRun) {
        boats = available_boats();
      } else {
        for (BoatIndex b : control_.joined_boats()) {
          if (control_.proxy_of(o.run, b) >= 0) boats.push_back(b);
        }
      }
      std::vector<spn::ProxyId> proxies;
      for (BoatIndex b : boats) {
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
      act(sim::OperatorActionKind::kSelectBoats,
          static_cast<int>(proxies.size()) * spec_.op.clicks_per_boat + spec_.op.clicks_per_button);
    } else {
      std::vector<spn::Point> locations = control_.unvisited_locations();
      const int n = static_cast<int>(locations.size());
      spn::InputEvent ev;
      ev.class_name = "OperatorCreatedLocations";
      ev.cause = o.cause;
      ev.fields["locations"] = spn::Value::points(std::move(locations));
      control_.post(o.run, std::move(ev));
      act(sim::OperatorActionKind::kCreateLocations,
          n * spec_.op.clicks_per_point + spec_.op.clicks_per_button);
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
    const int index = static_cast<int>(i + 1);
    if (!a.begun) {
      bool begins = now >= a.window.start_s;
      if (spec_.alarms.at_progress) {
        // In order, once the plan's progress reaches the threshold, gap_s after the last alarm.
        const bool previous_begun = i == 0 || alarms_state_[i - 1].begun;
        begins = previous_begun && progress_reached(a.window.start_s) &&
                 now >= alarm_free_from_s_ - 1e-9 && control_.run_active(kMainRun);
        if (begins) a.window = {now, now + spec_.alarms.duration_s};
      }
      if (begins) {
        a.begun = true;
        ++alarms_raised_;
        alarm_free_from_s_ = a.window.end_s + spec_.alarms.gap_s;
        incident(true, sim::IncidentKind::kGeneralAlarm, {}, index);
      }
    }
    if (!a.begun || a.ended) continue;
    const bool over = now >= a.window.end_s;
    if (!a.triggered && !over && due(a.window.start_s)) {
      if (!is_standard(spec_.execution)) {
        if (control_.run_active(kMainRun) &&
            control_.offered(kMainRun, "OperatorInterruptReceived", kAlarmInterrupt)) {
          control_.post(kMainRun, named("OperatorInterruptReceived", kAlarmInterrupt));
          act(sim::OperatorActionKind::kTriggerInterrupt, button, {}, kAlarmInterrupt);
          a.triggered = true;
          acted = true;
        }
      } else if (const std::vector<BoatIndex> boats = available_boats(); !boats.empty()) {
        if (control_.run_active(kMainRun)) {
          control_.abort_run(kMainRun);
          act(sim::OperatorActionKind::kAbortPlan, button);
        }
        a.assemble_run = control_.start_resolution(ResolutionPlan::kAssemble, boats);
        act(sim::OperatorActionKind::kStartPlan,
            button + static_cast<int>(boats.size()) * spec_.op.clicks_per_boat, {},
            to_string(ResolutionPlan::kAssemble));
        a.triggered = true;
        acted = true;
      }
    }
    if (over && due(a.window.end_s)) {
      if (!a.triggered) {  // it passed before the operator could act on it
        a.ended = true;
        incident(false, sim::IncidentKind::kGeneralAlarm, {}, index);
        continue;
      }
      const RunIndex run = is_standard(spec_.execution) ? a.assemble_run.value() : kMainRun;
      if (!control_.run_active(run)) {
        a.ended = true;  // the plan ended meanwhile
        incident(false, sim::IncidentKind::kGeneralAlarm, {}, index);
      } else if (control_.offered(run, "EndInterruptReceived", kAlarmInterrupt)) {
        control_.post(run, named("EndInterruptReceived", kAlarmInterrupt));
        act(sim::OperatorActionKind::kEndInterrupt, button, {}, kAlarmInterrupt);
        a.ended = true;
        incident(false, sim::IncidentKind::kGeneralAlarm, {}, index);
        acted = true;
      }
    }
  }
  return acted;
}

bool SimulatedOperator::progress_reached(double fraction) const {
  // Never waits for the last location: the plan ends with it.
  const double n = static_cast<double>(spec_.locations.size());
  const double needed = std::min(std::ceil(fraction * n - 1e-9), std::max(0.0, n - 1.0));
  return control_.progress() * n >= needed - 1e-9;
}

bool SimulatedOperator::alarm_active() const {
  return std::any_of(alarms_state_.begin(), alarms_state_.end(),
                     [](const Alarm& a) { return a.begun && !a.ended; });
}

void SimulatedOperator::schedule_due_pullouts() {
  while (next_scheduled_ < scheduled_.size()) {
    const ScheduledPullout& due_pullout = scheduled_[next_scheduled_];
    const bool reached = spec_.pullout.at_progress ? progress_reached(due_pullout.at)
                                                   : control_.now_s() >= due_pullout.at - 1e-9;
    if (!reached || !control_.run_active(kMainRun)) return;
    // A seeded boat among those executing their paths with locations left.
    const std::vector<BoatIndex> executing = control_.boats_in_place(kMainRun, kExecutePlace);
    std::vector<BoatIndex> eligible;
    for (BoatIndex b : executing) {
      if (away_.contains(b) || !control_.boat_moving(b) || control_.locations_left(b) == 0) {
        continue;
      }
      const bool pending = std::any_of(pullouts_.begin(), pullouts_.end(),
                                       [&](const Pullout& p) { return p.boat == b && !p.over; });
      if (!pending) eligible.push_back(b);
    }
    if (eligible.empty()) return;  // nobody executing now: the next tick
    std::sort(eligible.begin(), eligible.end());
    const auto k =
        std::min(eligible.size() - 1,
                 static_cast<std::size_t>(due_pullout.pick * static_cast<double>(eligible.size())));
    Pullout p;
    p.boat = eligible[k];
    p.seen_s = control_.now_s();
    pullouts_.push_back(p);
    ++next_scheduled_;
  }
}

void SimulatedOperator::begin_pullout(Pullout& p) {
  p.handled = true;
  p.number = ++pullouts_begun_;
  incident(true, sim::IncidentKind::kBatteryPullout, p.boat, p.number);
}

bool SimulatedOperator::pull_out(Pullout& p) {
  const int button = spec_.op.clicks_per_button;
  if (!is_standard(spec_.execution)) {
    if (!control_.run_active(kMainRun)) return false;
    const std::vector<BoatIndex> executing = control_.boats_in_place(kMainRun, kExecutePlace);
    const auto offer = proxy_offers_.find({kMainRun, kRechargeInterrupt});
    if (offer != proxy_offers_.end() &&
        std::find(executing.begin(), executing.end(), p.boat) != executing.end()) {
      begin_pullout(p);
      const Vec2 station = control_.nearest_recharge_station(p.boat);
      control_.set_global(kMainRun, "recharge_station",
                          spn::Value::point(spn::Point{station.x(), station.y()}));
      spn::InputEvent ev = named("ProxyInterruptReceived", kRechargeInterrupt);
      ev.cause = offer->second;
      ev.relevant_proxies = {control_.proxy_of(kMainRun, p.boat)};
      control_.post(kMainRun, std::move(ev));
      act(sim::OperatorActionKind::kTriggerInterrupt, button + spec_.op.clicks_per_boat, p.boat,
          kRechargeInterrupt);
      return true;
    }
    // Nested interrupt (thesis 5.2): the boat's token is in another interrupt's sub-mission (the
    // assembly of a general alarm, a traversal). The recharge runs as a sub-mission of that one:
    // the boat goes to the dock now, and what the interrupted plan asks of it waits for the swap.
    const std::string place = control_.submission_place_of(kMainRun, p.boat);
    if (place.empty() || place == kRechargeInterrupt) return false;  // busy: wait until back
    begin_pullout(p);
    p.recharge_run = control_.start_resolution(ResolutionPlan::kRecharge, {p.boat});
    act(sim::OperatorActionKind::kTriggerInterrupt, button + spec_.op.clicks_per_boat, p.boat,
        kRechargeInterrupt);
    away_.insert(p.boat);
    return true;
  }
  begin_pullout(p);
  if (control_.run_active(kMainRun)) {
    control_.abort_run(kMainRun);
    act(sim::OperatorActionKind::kAbortPlan, button);
  }
  p.recharge_run = control_.start_resolution(ResolutionPlan::kRecharge, {p.boat});
  act(sim::OperatorActionKind::kStartPlan, button + spec_.op.clicks_per_boat, p.boat,
      to_string(ResolutionPlan::kRecharge));
  away_.insert(p.boat);
  return true;
}

bool SimulatedOperator::handle_pullouts() {
  schedule_due_pullouts();
  for (Pullout& p : pullouts_) {
    if (p.handled || !ready(p)) continue;
    // A boat whose tour is done is not pulled out: it waits, holding station (docs).
    if (control_.locations_left(p.boat) == 0) continue;
    // One pull-out per round: the interrupt models pass the station through the run's one global
    // `recharge_station`, which the recharge sub-mission reads when the boat's token arrives.
    // Several boats going critical at the same tick (identical batteries) would otherwise all go
    // to the station of the last one set (the caller lets the runtime process this one first).
    if (pull_out(p)) return true;
  }
  return false;
}

void SimulatedOperator::send_through_danger(const std::vector<BoatIndex>& sent,
                                            std::vector<spn::ProxyId> proxies,
                                            spn::OutputId cause) {
  if (!danger_active_) {
    danger_active_ = true;
    inside_at_intervention_.push_back(static_cast<int>(inside_.size()));
    incident(true, sim::IncidentKind::kDangerousArea, {}, ++danger_count_);
  }
  const int clicks =
      spec_.op.clicks_per_button + static_cast<int>(proxies.size()) * spec_.op.clicks_per_boat;
  spn::InputEvent ev = named("ProxyInterruptReceived", kDangerInterrupt);
  ev.cause = cause;
  ev.relevant_proxies = std::move(proxies);
  control_.post(kMainRun, std::move(ev));
  act(sim::OperatorActionKind::kTriggerInterrupt, clicks, {}, kDangerInterrupt);
  traversing_.insert(sent.begin(), sent.end());
}

bool SimulatedOperator::danger_over() {
  if (!danger_active_) return false;
  const std::vector<BoatIndex> executing = control_.boats_in_place(kMainRun, kExecutePlace);
  bool all_back = true;
  for (BoatIndex b : traversing_) {
    all_back = all_back && std::find(executing.begin(), executing.end(), b) != executing.end();
  }
  if (!all_back && control_.run_active(kMainRun)) return false;
  traversing_.clear();
  danger_active_ = false;
  incident(false, sim::IncidentKind::kDangerousArea, {}, danger_count_);
  return true;
}

bool SimulatedOperator::handle_danger_requests() {
  danger_over();
  const auto offer = proxy_offers_.find({kMainRun, kDangerInterrupt});
  const std::vector<BoatIndex> executing = control_.boats_in_place(kMainRun, kExecutePlace);
  std::vector<spn::ProxyId> proxies;
  std::vector<BoatIndex> sent;
  for (DangerRequest& r : danger_requests_) {
    if (r.acted || !help_desk_->served(r.request)) continue;
    r.acted = true;
    // Served after it left the area, or while the plan has it elsewhere: nothing to traverse.
    if (!control_.run_active(kMainRun) || !inside_.contains(r.boat) ||
        std::find(executing.begin(), executing.end(), r.boat) == executing.end() ||
        traversing_.contains(r.boat) || offer == proxy_offers_.end()) {
      continue;
    }
    const bool more_allowed =
        spec_.dangerous_area->count == 0 || danger_count_ < spec_.dangerous_area->count;
    if (!danger_active_ && !more_allowed) continue;
    sent.push_back(r.boat);
    proxies.push_back(control_.proxy_of(kMainRun, r.boat));
  }
  if (proxies.empty()) return false;
  send_through_danger(sent, std::move(proxies), offer->second);
  return true;
}

bool SimulatedOperator::handle_danger() {
  if (!spec_.dangerous_area) return false;
  if (help_desk_) return handle_danger_requests();
  const int button = spec_.op.clicks_per_button;
  std::vector<BoatIndex> moving_inside;
  for (BoatIndex b : inside_) {
    if (control_.boat_moving(b)) moving_inside.push_back(b);
  }
  // With dangerous_area.count, a new incident only while fewer have been handled (an ongoing
  // interrupt-model traversal still takes the boats that enter it).
  const bool more_allowed =
      spec_.dangerous_area->count == 0 || danger_count_ < spec_.dangerous_area->count;
  const bool crowded = static_cast<int>(inside_.size()) >= spec_.dangerous_area->boats_inside &&
                       moving_inside.size() >= 2 && more_allowed;
  if (is_standard(spec_.execution)) {
    if (traverse_run_ || !crowded || !control_.run_active(kMainRun)) return false;
    std::vector<BoatIndex> boats(inside_.begin(), inside_.end());
    control_.abort_run(kMainRun);
    act(sim::OperatorActionKind::kAbortPlan, button);
    traverse_run_ = control_.start_resolution(ResolutionPlan::kTraverse, boats);
    act(sim::OperatorActionKind::kStartPlan,
        button + static_cast<int>(boats.size()) * spec_.op.clicks_per_boat, {},
        to_string(ResolutionPlan::kTraverse));
    danger_active_ = true;
    inside_at_intervention_.push_back(static_cast<int>(inside_.size()));
    incident(true, sim::IncidentKind::kDangerousArea, {}, ++danger_count_);
    return true;
  }
  danger_over();  // over when every boat sent through is back on its path
  if (!crowded && !danger_active_) return false;
  const std::vector<BoatIndex> executing = control_.boats_in_place(kMainRun, kExecutePlace);
  std::vector<spn::ProxyId> proxies;
  std::vector<BoatIndex> sent;
  for (BoatIndex b : moving_inside) {
    if (traversing_.contains(b)) continue;
    if (std::find(executing.begin(), executing.end(), b) == executing.end()) continue;
    sent.push_back(b);
    proxies.push_back(control_.proxy_of(kMainRun, b));
  }
  // Step in when the area is crowded, and for every boat entering while a traversal goes on.
  if (proxies.empty()) return false;
  const auto offer = proxy_offers_.find({kMainRun, kDangerInterrupt});
  if (offer == proxy_offers_.end()) return false;
  send_through_danger(sent, std::move(proxies), offer->second);
  return true;
}

bool SimulatedOperator::handle_station() {
  if (!spec_.station || !spec_.station->move_to_m || station_moved_) return false;
  if (!due(spec_.station->move_at_s) || !control_.run_active(kMainRun)) return false;
  if (!control_.offered(kMainRun, "OperatorInterruptReceived", kStationInterrupt)) return false;
  const Vec2& to = *spec_.station->move_to_m;
  control_.set_global(kMainRun, "station_point", spn::Value::point(spn::Point{to.x(), to.y()}));
  control_.post(kMainRun, named("OperatorInterruptReceived", kStationInterrupt));
  act(sim::OperatorActionKind::kTriggerInterrupt,
      spec_.op.clicks_per_point + spec_.op.clicks_per_button, {}, kStationInterrupt);
  station_moved_ = true;
  return true;
}

bool SimulatedOperator::main_blocked() const {
  if (alarm_active()) return true;
  if (traverse_run_) return true;
  if (spec_.execution == ExecutionModel::kStandard && !away_.empty()) return true;
  return false;
}

bool SimulatedOperator::maybe_restart() {
  if (!is_standard(spec_.execution) || control_.run_active(kMainRun) ||
      control_.run_completed(kMainRun)) {
    return false;
  }
  if (main_blocked() || available_boats().empty()) return false;
  control_.restart_main();
  act(sim::OperatorActionKind::kStartPlan, spec_.op.clicks_per_button, {},
      control_.run_plan(kMainRun));
  return true;
}

bool SimulatedOperator::update() {
  bool acted = false;
  if (!started_) {
    if (control_.joined_boats().empty()) return false;
    control_.restart_main();
    act(sim::OperatorActionKind::kStartPlan, spec_.op.clicks_per_button, {},
        control_.run_plan(kMainRun));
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
