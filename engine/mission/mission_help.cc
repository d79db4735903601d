// MissionRun and the help queue (mission.help_queue): a boat's event becomes a request to the
// operator's help desk; a boat that joined holds station where it is, and its plan's orders wait,
// until the desk has served every request of it; then it goes on (its deferred order, or the path
// it was on) and the operator acts on what was served (simulated_operator.cc).
#include "engine/mission/mission_run.h"

namespace flotilla::mission {

void MissionRun::request_help(BoatIndex boat, HelpType type) {
  const HelpDecision d = help_desk_->raise(boat, type, locations_left(boat));
  if (!d.joined) return;  // it carries on (a battery request's boat may run flat)
  operator_->on_help_joined(boat, type, d.request);
  hold_for_help(boat);
}

void MissionRun::serve_help_requests() {
  for (const ServedHelp& s : help_desk_->advance()) {
    if (help_desk_->pending_of(s.boat) == 0) release_help_hold(s.boat);
  }
}

void MissionRun::hold_for_help(BoatIndex boat) {
  BoatMission& m = mission_of(boat);
  if (m.help_hold) return;
  m.help_hold = true;
  // A boat on its path holds; one stopped, holding or on a goto stays as it is (its next order
  // waits all the same).
  if (boat_moving(boat) && m.proxy.order().kind == OrderKind::kPath &&
      !sim_.battery(boat.value).empty()) {
    sim_.station_keep(boat.value, boat_position(boat), spec_.hold_radius_m);
  }
}

void MissionRun::release_help_hold(BoatIndex boat) {
  BoatMission& m = mission_of(boat);
  if (!m.help_hold) return;
  m.help_hold = false;
  if (m.deferred_order) {  // an order came while it waited: that is what it does now
    release_deferred(boat);
    return;
  }
  const Order order = m.proxy.order();
  if (order.kind == OrderKind::kPath && run_active(order.run)) {
    reply_arrival(m.proxy.resume(sim_, order), boat);  // back on the path it was on
  }
}

}  // namespace flotilla::mission
