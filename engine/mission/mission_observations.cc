// MissionRun: what the boats did and where they are, as the plans' input events — waypoints become
// visits, arrivals and failures become proxy replies, battery thresholds, areas entered or left
// and the base station's radio range become observations; the operator hears of the incidents.
#include <algorithm>

#include "engine/mission/mission_run.h"

namespace flotilla::mission {

spn::InputEvent MissionRun::proxy_reply(const char* cls, spn::OutputId cause, spn::ProxyId proxy) {
  spn::InputEvent ev;
  ev.class_name = cls;
  ev.cause = cause;
  if (proxy >= 0) ev.relevant_proxies = {proxy};
  return ev;
}

void MissionRun::handle_sim_events() {
  const world::WorldSpec& world = sim_.scenario().world;
  std::vector<sim::SimEvent> events;
  events.swap(pending_events_);
  for (const sim::SimEvent& e : events) {
    if (e.boat < 0) continue;
    const BoatIndex boat{e.boat};
    BoatMission& m = mission_of(boat);
    if (!m.lost.empty()) continue;  // out of the mission: what it does no longer matters
    switch (e.kind) {
      case sim::SimEventKind::kWaypointReached: {
        const int loc = m.proxy.on_waypoint_reached(e.as<sim::WaypointReached>().index);
        if (loc < 0) break;
        ++visit_counts_[static_cast<std::size_t>(loc)];
        m.visits.push_back(loc);
        const int world_index = spec_.locations[static_cast<std::size_t>(loc)];
        record(sim::LocationVisited{boat_name(boat),
                                    world.locations[static_cast<std::size_t>(world_index)].name,
                                    world_index});
        break;
      }
      case sim::SimEventKind::kPathCompleted:
      case sim::SimEventKind::kGotoReached: {
        // Arrived: it holds station there until its next order (the plan's reply may give one
        // at once), instead of drifting onto a shore with its motors off.
        const std::optional<ArrivalReply> reply = m.proxy.on_arrival();
        if (reply) m.proxy.hold_at_arrival(sim_);
        reply_arrival(reply, boat);
        break;
      }
      case sim::SimEventKind::kBatteryLow:
        observe(boat, "BatteryLow", {{"level", spn::Value::real(e.as<sim::BatteryLevel>().level)}});
        break;
      case sim::SimEventKind::kBatteryCritical:
        // With the help queue the boat asks (a pull-out once served); scheduled pull-outs
        // (battery_pullout.count) stay the operator's own.
        if (help_desk_ && spec_.pullout.enabled && spec_.pullout.count == 0) {
          if (!operator_->pullout_pending(boat)) request_help(boat, HelpType::kBatteryRecharge);
        } else {
          operator_->on_battery_critical(boat);
        }
        observe(boat, "BatteryCritical",
                {{"level", spn::Value::real(e.as<sim::BatteryLevel>().level)}});
        break;
      case sim::SimEventKind::kBatteryEmpty:
        if (help_desk_) help_desk_->on_battery_empty(boat);
        // Flat before the dock (not waiting for a swap there): the plan cannot complete.
        if (!m.stranded && std::none_of(swaps_.begin(), swaps_.end(),
                                        [&](const PendingSwap& s) { return s.boat == boat; })) {
          m.stranded = true;
          stranded_.push_back(boat);
        }
        reply_failure(m.proxy.on_failure(), boat, "battery empty");
        break;
      case sim::SimEventKind::kCapsized:
        lose_boat(boat, "capsized");
        break;
      case sim::SimEventKind::kGrounded:
        lose_boat(boat, "grounded");
        break;
      case sim::SimEventKind::kBatteryRecharged:
        operator_->on_recharged(boat);
        break;
      default:
        break;
    }
  }
}

void MissionRun::reply_failure(const std::optional<ArrivalReply>& failed, BoatIndex boat,
                               const std::string& reason) {
  if (!failed || !runs_.contains(failed->run) || !run_active(failed->run)) return;
  const spn::ProxyId p = proxy_of(failed->run, boat);
  if (p < 0) return;
  spn::InputEvent ev = proxy_reply("ProxyPathFailed", failed->cause, p);
  ev.fields["reason"] = spn::Value::string(reason);
  post(failed->run, std::move(ev));
}

void MissionRun::lose_boat(BoatIndex boat, const std::string& reason) {
  BoatMission& m = mission_of(boat);
  if (!m.lost.empty()) return;
  m.lost = reason;
  lost_.push_back(boat);
  // Nothing waits for it any more: no order after a battery swap, no swap, no help.
  m.deferred_order = nullptr;
  m.help_hold = false;
  std::erase_if(swaps_, [&](const PendingSwap& s) { return s.boat == boat; });
  reply_failure(m.proxy.on_lost(), boat, reason);
}

void MissionRun::reply_arrival(const std::optional<ArrivalReply>& arrival, BoatIndex boat) {
  if (!arrival || !runs_.contains(arrival->run) || !run_active(arrival->run)) return;
  const spn::ProxyId p = proxy_of(arrival->run, boat);
  if (p < 0) return;
  post(arrival->run, proxy_reply("ProxyPathCompleted", arrival->cause, p));
}

void MissionRun::observe(BoatIndex boat, const std::string& cls,
                         const std::map<std::string, spn::Value>& fields) {
  for (int r = 0; r < runs_.size(); ++r) {
    if (run_active(RunIndex{r})) observe_in(RunIndex{r}, boat, cls, fields);
  }
}

void MissionRun::observe_in(RunIndex run, BoatIndex boat, const std::string& cls,
                            const std::map<std::string, spn::Value>& fields) {
  const spn::ProxyId p = proxy_of(run, boat);
  if (p < 0) return;
  spn::InputEvent ev;
  ev.class_name = cls;
  ev.plan_instance = runs_.at(run).mission;
  ev.relevant_proxies = {p};
  ev.fields = fields;
  runs_.at(run).runtime->post(std::move(ev));
}

void MissionRun::observe_positions() {
  const world::WorldSpec& world = sim_.scenario().world;
  for (BoatIndex b : joined_) {
    BoatMission& m = mission_of(b);
    if (!m.lost.empty()) continue;  // out of the mission: nothing it observes matters
    const Vec2 here = boat_position(b);
    for (const world::NamedArea& area : world.areas) {
      const bool in = contains(area.polygon, here);
      const bool was = m.inside.contains(area.name);
      if (in == was) continue;
      if (in) {
        m.inside.insert(area.name);
      } else {
        m.inside.erase(area.name);
      }
      observe(b, in ? "ProxyEnteredArea" : "ProxyLeftArea",
              {{"area", spn::Value::string(area.name)}});
      if (spec_.dangerous_area && spec_.dangerous_area->area == area.name) {
        operator_->on_area(b, in);
        if (in && help_desk_) request_help(b, HelpType::kDangerousArea);
      }
    }
    if (world.base_station) {
      const double d = (here - world.base_station->position_m).norm();
      const bool out = d > world.base_station->radio_range_m;
      const bool left_range = out && !m.out_of_range;
      m.out_of_range = out;
      if (left_range) {
        observe(b, "SignalLow", {{"distance_m", spn::Value::real(d)}});
        if (help_desk_) request_help(b, HelpType::kLosingConnection);
      }
    }
  }
}

void MissionRun::announce_conditions(RunIndex run) {
  // A mission that starts hears what already holds: boats beyond the radio range or inside areas.
  const world::WorldSpec& world = sim_.scenario().world;
  for (BoatIndex b : joined_) {
    const BoatMission& m = mission_of(b);
    for (const world::NamedArea& area : world.areas) {
      if (m.inside.contains(area.name)) {
        observe_in(run, b, "ProxyEnteredArea", {{"area", spn::Value::string(area.name)}});
      }
    }
    if (m.out_of_range && world.base_station) {
      const double d = (boat_position(b) - world.base_station->position_m).norm();
      observe_in(run, b, "SignalLow", {{"distance_m", spn::Value::real(d)}});
    }
  }
}

}  // namespace flotilla::mission
