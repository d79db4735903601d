// MissionRun: what a plan run's output events do. Proxy orders go to the boats' proxies, requests
// to the agent services, operator dialogs and interrupt offers to the simulated operator, battery
// swap timers to the recharge station.
#include <algorithm>

#include "engine/mission/mission_run.h"

namespace flotilla::mission {
namespace {

const spn::Value* field_value(const spn::OutputEvent& ev, const std::string& name) {
  const spn::OutputField* f = ev.field(name);
  return f && f->value ? &*f->value : nullptr;
}

std::vector<Vec2> to_path(const std::vector<spn::Point>& points) {
  std::vector<Vec2> out;
  out.reserve(points.size());
  for (const spn::Point& p : points) out.push_back(to_vec2(p));
  return out;
}

}  // namespace

std::vector<std::pair<spn::ProxyId, Vec2>> MissionRun::token_positions(
    RunIndex run, const spn::OutputEvent& ev) const {
  std::vector<std::pair<spn::ProxyId, Vec2>> out;
  for (const spn::Token& t : ev.tokens) {
    if (t.kind != spn::TokenKind::kProxy) continue;
    const std::optional<BoatIndex> boat = boat_of(run, t.proxy);
    if (!boat) continue;
    const bool seen =
        std::any_of(out.begin(), out.end(), [&](const auto& e) { return e.first == t.proxy; });
    if (!seen) out.emplace_back(t.proxy, boat_position(*boat));
  }
  return out;
}

std::vector<std::pair<spn::ProxyId, Vec2>> MissionRun::usable_positions(
    RunIndex run, const spn::OutputEvent& ev) const {
  std::vector<std::pair<spn::ProxyId, Vec2>> out = token_positions(run, ev);
  std::erase_if(out, [&](const auto& e) { return lost(boat_of(run, e.first).value()); });
  return out;
}

Order MissionRun::order_from(RunIndex run, const spn::OutputEvent& ev) const {
  Order o;
  o.run = run;
  o.cause = ev.id;
  o.plan = ev.plan;
  o.place = ev.place;
  return o;
}

void MissionRun::register_handlers(RunIndex run) {
  spn::Runtime& rt = *runs_.at(run).runtime;

  // --- Orders to the boats: every proxy token that entered the place carries them out. A boat out
  // of the mission (capsized, aground) takes none; for a path or goto (`owes_reply`) its proxy
  // answers ProxyPathFailed at once, so the plan is never left waiting for it.
  auto for_each_boat = [this, run](const spn::OutputEvent& ev, bool owes_reply, const auto& fn) {
    for (const auto& [proxy, position] : token_positions(run, ev)) {
      const BoatIndex boat = boat_of(run, proxy).value();
      if (lost(boat)) {
        if (owes_reply) reply_failure(ArrivalReply{run, ev.id}, boat, mission_of(boat).lost);
        continue;
      }
      fn(proxy, boat);
    }
  };
  rt.on_output("ProxyExecutePath", [this, run, for_each_boat](const spn::OutputEvent& ev) {
    const spn::Value* paths = field_value(ev, "paths");
    for_each_boat(ev, /*owes_reply=*/true, [&](spn::ProxyId proxy, BoatIndex boat) {
      std::vector<Vec2> path;
      if (paths) {
        const auto it = paths->as_proxy_paths().find(proxy);
        if (it != paths->as_proxy_paths().end()) path = to_path(it->second);
      }
      if (path.empty()) {  // nothing to do for this boat: done at once
        post(run, proxy_reply("ProxyPathCompleted", ev.id, proxy));
        return;
      }
      const Order order = order_from(run, ev);
      command(run, boat, [this, boat, order, path] {
        reply_arrival(mission_of(boat).proxy.execute_path(sim_, order, path), boat);
      });
    });
  });
  rt.on_output("ProxyGotoPoint", [this, run, for_each_boat](const spn::OutputEvent& ev) {
    const spn::Value* point = field_value(ev, "point");
    for_each_boat(ev, /*owes_reply=*/true, [&](spn::ProxyId /*proxy*/, BoatIndex boat) {
      const std::optional<Vec2> target =
          point ? std::optional<Vec2>(to_vec2(point->as_point())) : std::nullopt;
      const Order order = order_from(run, ev);
      command(run, boat, [this, boat, order, target] {
        mission_of(boat).proxy.go_to(sim_, order, target.value_or(boat_position(boat)));
      });
    });
  });
  rt.on_output("ProxyResumePath", [this, run, for_each_boat](const spn::OutputEvent& ev) {
    for_each_boat(ev, /*owes_reply=*/true, [&](spn::ProxyId /*proxy*/, BoatIndex boat) {
      const Order order = order_from(run, ev);
      command(run, boat, [this, boat, order] {
        reply_arrival(mission_of(boat).proxy.resume(sim_, order), boat);
      });
    });
  });
  rt.on_output("ProxyStationKeep", [this, run, for_each_boat](const spn::OutputEvent& ev) {
    const spn::Value* point = field_value(ev, "point");
    const spn::Value* radius = field_value(ev, "radius_m");
    std::optional<Vec2> given;
    if (point) given = to_vec2(point->as_point());
    std::optional<double> r;
    if (radius && radius->as_double() > 0.0) r = radius->as_double();
    for_each_boat(ev, /*owes_reply=*/false, [&](spn::ProxyId /*proxy*/, BoatIndex boat) {
      const Order order = order_from(run, ev);
      command(run, boat, [this, boat, order, given, r] {
        // No point: hold where the boat's last path ended (its own point), else where it is.
        BoatProxy& proxy = mission_of(boat).proxy;
        const Vec2 target = given ? *given : proxy.last_path_end().value_or(boat_position(boat));
        proxy.station_keep(sim_, order, target, r);
      });
    });
  });
  rt.on_output("ProxyEmergencyAbort", [this, run, for_each_boat](const spn::OutputEvent& ev) {
    for_each_boat(ev, /*owes_reply=*/false, [&](spn::ProxyId /*proxy*/, BoatIndex boat) {
      const Order order = order_from(run, ev);
      command(run, boat, [this, boat, order] { mission_of(boat).proxy.stop(sim_, order); });
    });
  });

  // --- Agent services: answered at once, computed from where the boats are now.
  rt.on_output("AllocationRequest", [this, run](const spn::OutputEvent& ev) {
    std::vector<spn::Point> open;  // locations already visited are not given out again
    if (const spn::Value* v = field_value(ev, "locations")) {
      for (const spn::Point& p : v->as_points()) {
        const int loc = locations_->find(to_vec2(p));
        if (loc < 0 || visit_counts_[static_cast<std::size_t>(loc)] == 0) open.push_back(p);
      }
    }
    spn::InputEvent r;
    r.class_name = "AllocationResponse";
    r.cause = ev.id;
    r.fields["assignment"] =
        spn::Value::proxy_paths(services_->allocate(usable_positions(run, ev), open));
    post(run, std::move(r));
  });
  rt.on_output("PathRequest", [this, run](const spn::OutputEvent& ev) {
    const spn::Value* assignment = field_value(ev, "assignment");
    spn::InputEvent r;
    r.class_name = "PathResponse";
    r.cause = ev.id;
    r.fields["paths"] = spn::Value::proxy_paths(
        assignment ? services_->plan_paths(usable_positions(run, ev), assignment->as_proxy_paths())
                   : spn::ProxyPaths{});
    post(run, std::move(r));
  });
  rt.on_output("AssembleLocationRequest", [this, run](const spn::OutputEvent& ev) {
    const spn::Value* center = field_value(ev, "center");
    const spn::Value* spacing = field_value(ev, "spacing_m");
    const Vec2 c = center ? to_vec2(center->as_point()) : Vec2(0.0, 0.0);
    const double s =
        spacing && spacing->as_double() > 0.0 ? spacing->as_double() : spec_.assembly_spacing_m;
    spn::InputEvent r;
    r.class_name = "AssembleLocationResponse";
    r.cause = ev.id;
    r.fields["paths"] =
        spn::Value::proxy_paths(services_->assemble(usable_positions(run, ev), c, s));
    post(run, std::move(r));
  });

  // --- The operator: dialogs and interrupt offers (it acts on them in update()).
  for (const char* cls : {"OperatorSelectBoatList", "OperatorCreateLocations", "ProxyInterrupt",
                          "GeneralInterrupt"}) {
    rt.on_output(cls, [this, run](const spn::OutputEvent& ev) { operator_->on_offer(run, ev); });
  }

  // --- The recharge station: a battery swap is a timer; the battery is full when it expires.
  rt.on_output("StartTimer", [this, run](const spn::OutputEvent& ev) {
    const spn::Value* name = field_value(ev, "name");
    if (!name || name->as_string() != "battery_swap") return;
    const spn::Value* duration = field_value(ev, "duration_s");
    const double due = sim_.time_s() + (duration ? std::max(0.0, duration->as_double()) : 0.0);
    for (const auto& [proxy, position] : usable_positions(run, ev)) {
      swaps_.push_back(PendingSwap{boat_of(run, proxy).value(), due});
    }
  });
}

bool MissionRun::order_waits(BoatIndex boat, RunIndex run) const {
  const BoatMission& m = boat_mission(boat);
  if (m.help_hold) return true;  // waiting for the operator (mission.help_queue)
  // At the dock until its battery is swapped, whichever plan sends it away.
  if (std::any_of(swaps_.begin(), swaps_.end(),
                  [&](const PendingSwap& s) { return s.boat == boat; })) {
    return true;
  }
  // On its way to (or at) the dock for another run: the order waits for that run to end.
  return m.recharge_run && *m.recharge_run != run && run_active(*m.recharge_run);
}

void MissionRun::command(RunIndex run, BoatIndex boat, std::function<void()> order) {
  if (order_waits(boat, run)) {
    mission_of(boat).deferred_order = [this, run, order = std::move(order)] {
      if (run_active(run)) order();
    };
    return;
  }
  order();
}

void MissionRun::release_deferred(BoatIndex boat) {
  BoatMission& m = mission_of(boat);
  if (m.recharge_run && !run_active(*m.recharge_run)) m.recharge_run.reset();
  if (!m.deferred_order || order_waits(boat, RunIndex{})) return;
  std::function<void()> order;
  order.swap(m.deferred_order);
  order();
}

}  // namespace flotilla::mission
