// The plan runs of a mission and the operator's questions about them.
#include "engine/mission/plan_runs.h"

#include <functional>
#include <map>
#include <stdexcept>

namespace flotilla::mission {

RunIndex PlanRuns::add(const std::string& label, std::shared_ptr<const spn::PlanLibrary> library) {
  if (!library) throw std::invalid_argument("MissionRun: no plan loaded for '" + label + "'");
  auto run = std::make_unique<PlanRun>();
  run->label = label;
  run->runtime = std::make_unique<spn::Runtime>(library);
  run->library = std::move(library);
  runs_.push_back(std::move(run));
  return RunIndex{size() - 1};
}

spn::ProxyId PlanRuns::add_proxy(RunIndex run, BoatIndex boat, const std::string& name) {
  PlanRun& r = at(run);
  const std::size_t next = r.runtime->proxy_count();
  r.proxy_boat.resize(next + 1);
  r.proxy_boat[next] = boat;
  const spn::ProxyId p = r.runtime->add_proxy(name);
  if (static_cast<std::size_t>(p) != next) throw std::logic_error("MissionRun: proxy ids");
  return p;
}

bool PlanRuns::active(RunIndex run) const {
  if (!contains(run)) return false;
  const PlanRun& r = at(run);
  return r.starting ||
         (r.mission != 0 && r.runtime->status(r.mission) == spn::InstanceStatus::kRunning);
}

bool PlanRuns::completed(RunIndex run) const {
  if (!contains(run)) return false;
  const PlanRun& r = at(run);
  return r.mission != 0 && r.runtime->status(r.mission) == spn::InstanceStatus::kCompleted;
}

spn::ProxyId PlanRuns::proxy_of(RunIndex run, BoatIndex boat) const {
  if (!contains(run)) return spn::kNoProxy;
  const std::vector<BoatIndex>& pb = at(run).proxy_boat;
  for (std::size_t p = 0; p < pb.size(); ++p) {
    if (pb[p] == boat) return static_cast<spn::ProxyId>(p);
  }
  return spn::kNoProxy;
}

std::optional<BoatIndex> PlanRuns::boat_of(RunIndex run, spn::ProxyId proxy) const {
  if (!contains(run) || proxy < 0) return std::nullopt;
  const std::vector<BoatIndex>& pb = at(run).proxy_boat;
  if (static_cast<std::size_t>(proxy) >= pb.size()) return std::nullopt;
  return pb[static_cast<std::size_t>(proxy)];
}

std::vector<BoatIndex> PlanRuns::boats_in_place(RunIndex run, const std::string& place) const {
  std::vector<BoatIndex> out;
  if (!active(run)) return out;
  const PlanRun& r = at(run);
  if (r.runtime->library().root().find_place(place) < 0) return out;
  for (const spn::Token& t : r.runtime->tokens(r.mission, place)) {
    if (t.kind != spn::TokenKind::kProxy) continue;
    if (const std::optional<BoatIndex> b = boat_of(run, t.proxy)) out.push_back(*b);
  }
  return out;
}

bool PlanRuns::offered(RunIndex run, const std::string& input_class,
                       const std::string& name) const {
  if (!active(run)) return false;
  const PlanRun& r = at(run);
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

std::vector<std::pair<std::string, int>> PlanRuns::marking(RunIndex run) const {
  const PlanRun& r = at(run);
  if (r.mission == 0) return {};
  std::map<std::string, int> counts;
  const spn::Runtime& rt = *r.runtime;
  std::function<void(spn::InstanceId)> visit = [&](spn::InstanceId id) {
    const spn::InstanceState& s = rt.instance(id);
    if (s.status != spn::InstanceStatus::kRunning) return;
    const spn::PlanModel& plan = rt.library().plans[static_cast<std::size_t>(s.plan)];
    for (std::size_t p = 0; p < s.places.size(); ++p) {
      if (s.places[p].tokens.empty()) continue;
      counts[plan.name + "/" + plan.places[p].name] += static_cast<int>(s.places[p].tokens.size());
    }
    for (spn::InstanceId child : rt.children(id)) visit(child);
  };
  visit(r.mission);
  return {counts.begin(), counts.end()};
}

}  // namespace flotilla::mission
