// Property checks over an explored state space (properties.h). Nodes are in BFS order, so the first
// violating node found by a scan in index order has a shortest path from the initial state.
// Properties that need the whole graph (effective, resumable, minimal) are kUnknown when the
// exploration was incomplete and no violation was proved.
#include "engine/verify/properties.h"

#include <algorithm>
#include <deque>
#include <map>
#include <set>
#include <span>

namespace flotilla::verify {
namespace {

std::string place_name(const spn::PlanLibrary& lib, int plan, int place) {
  const spn::PlanModel& pm = lib.plans[static_cast<std::size_t>(plan)];
  return pm.name + "/" + pm.places[static_cast<std::size_t>(place)].name;
}

std::string location(const SourceLocation& w) {
  return w.path + ":" + std::to_string(w.line) + ":" + std::to_string(w.column);
}

// Nodes from which some node of `targets` is reachable (targets included).
std::vector<char> can_reach(const StateSpace& space, const std::vector<std::vector<int>>& reverse,
                            const std::vector<char>& targets) {
  std::vector<char> seen = targets;
  std::deque<int> work;
  for (std::size_t n = 0; n < targets.size(); ++n) {
    if (targets[n]) work.push_back(static_cast<int>(n));
  }
  while (!work.empty()) {
    const int n = work.front();
    work.pop_front();
    for (int from : reverse[static_cast<std::size_t>(n)]) {
      if (!seen[static_cast<std::size_t>(from)]) {
        seen[static_cast<std::size_t>(from)] = 1;
        work.push_back(from);
      }
    }
  }
  (void)space;
  return seen;
}

bool running(const StateNode& n) {
  return n.mission == spn::InstanceStatus::kRunning && !n.terminal;
}

// The accepted ends: the mission completed, or the run stopped in a declared terminal place.
bool accepted_end(const StateNode& n) {
  return n.mission == spn::InstanceStatus::kCompleted || n.terminal;
}

PropertyResult check_minimal(const StateSpace& space) {
  const spn::PlanLibrary& lib = *space.library;
  std::set<std::pair<int, int>> fired(space.initial_facts.fired.begin(),
                                      space.initial_facts.fired.end());
  for (const StepFacts& f : space.facts) fired.insert(f.fired.begin(), f.fired.end());
  PropertyResult r;
  r.name = "minimal";
  std::size_t total = 0;
  for (std::size_t p = 0; p < lib.plans.size(); ++p) {
    for (std::size_t t = 0; t < lib.plans[p].transitions.size(); ++t) {
      ++total;
      const std::pair<int, int> key{static_cast<int>(p), static_cast<int>(t)};
      if (fired.count(key)) continue;
      const spn::TransitionSpec& ts = lib.plans[p].transitions[t];
      r.details.push_back(location(ts.where) + ": transition '" + lib.plans[p].name + "/" +
                          ts.name + "' never fires");
      r.transitions.push_back(key);
    }
  }
  if (r.details.empty()) {
    r.verdict = Verdict::kHolds;
    r.summary = "every transition fires (" + std::to_string(total) + " transitions)";
  } else if (space.complete) {
    r.verdict = Verdict::kFails;
    r.summary = std::to_string(r.details.size()) + " of " + std::to_string(total) +
                " transitions never fire";
  } else {
    r.verdict = Verdict::kUnknown;
    r.summary = std::to_string(r.details.size()) +
                " transitions did not fire in the part explored (incomplete)";
  }
  return r;
}

PropertyResult check_effective(const StateSpace& space,
                               const std::vector<std::vector<int>>& reverse) {
  PropertyResult r;
  r.name = "effective";
  std::vector<char> goal(space.nodes.size(), 0);
  for (std::size_t n = 0; n < space.nodes.size(); ++n) {
    goal[n] = accepted_end(space.nodes[n]);
  }
  const std::vector<char> ok = can_reach(space, reverse, goal);
  for (std::size_t n = 0; n < space.nodes.size(); ++n) {
    if (ok[n] || !space.nodes[n].expanded) continue;
    if (!space.complete) break;  // the goal may lie beyond what was explored
    r.verdict = Verdict::kFails;
    r.node = static_cast<int>(n);
    r.summary =
        "from a reachable marking the goal (mission completed, or a terminal place) is unreachable";
    return r;
  }
  if (space.nodes[0].mission != spn::InstanceStatus::kRunning && !goal[0]) {
    r.verdict = Verdict::kFails;
    r.node = 0;
    r.summary = "the mission stops at its start without reaching the goal";
    return r;
  }
  r.verdict = space.complete ? Verdict::kHolds : Verdict::kUnknown;
  r.summary = space.complete ? "the goal is reachable from every reachable marking (home state)"
                             : "not decided: the exploration is incomplete";
  std::size_t terminal = 0;
  for (const StateNode& n : space.nodes) terminal += n.terminal ? 1 : 0;
  if (terminal > 0) {
    r.details.push_back(std::to_string(terminal) +
                        " reachable markings end the run in a terminal place (accepted ends)");
  }
  return r;
}

PropertyResult check_bounded(const StateSpace& space) {
  PropertyResult r;
  r.name = "bounded";
  int max_place = 0, max_marking = 0;
  std::string where;
  for (std::size_t n = 0; n < space.nodes.size(); ++n) {
    const StateNode& node = space.nodes[n];
    if (node.max_place_tokens > max_place) {
      max_place = node.max_place_tokens;
      where = space.max_place_name(node);
    }
    max_marking = std::max(max_marking, node.marking_tokens);
    if (r.node < 0 && node.over_bound) {
      r.node = static_cast<int>(n);
      r.summary = "place " + space.max_place_name(node) + " holds " +
                  std::to_string(node.max_place_tokens) + " tokens, over the bound of " +
                  std::to_string(space.options.token_bound) + " (--token-bound)";
    }
    const std::span<const Edge> edges = space.edges_of(n);
    for (std::size_t e = 0; e < edges.size() && r.node < 0; ++e) {
      const StepFacts& f = space.facts_of(edges[e]);
      if (f.error.empty()) continue;
      r.node = static_cast<int>(n);
      r.edge = static_cast<int>(e);
      r.summary = "a step fires without end: " + f.error;
    }
  }
  r.details.push_back("max tokens in a place: " + std::to_string(max_place) +
                      (where.empty() ? "" : " (" + where + ")"));
  r.details.push_back("max tokens in a marking: " + std::to_string(max_marking));
  if (r.node >= 0) {
    r.verdict = Verdict::kFails;
  } else if (space.complete) {
    r.verdict = Verdict::kHolds;
    r.summary = "at most " + std::to_string(max_place) + " tokens in a place, " +
                std::to_string(max_marking) + " in a marking";
  } else {
    r.verdict = Verdict::kUnknown;
    r.summary = "not decided: the exploration stopped at --max-states";
  }
  return r;
}

PropertyResult check_deadlock(const StateSpace& space) {
  PropertyResult r;
  r.name = "deadlock_free";
  for (std::size_t n = 0; n < space.nodes.size(); ++n) {
    const StateNode& node = space.nodes[n];
    if (!node.expanded || !running(node)) continue;
    bool moves = false;
    for (const Edge& e : space.edges_of(n)) moves = moves || e.target != static_cast<int>(n);
    if (moves) continue;
    r.verdict = Verdict::kFails;
    r.node = static_cast<int>(n);
    r.summary = "a marking that is not an end marking where no event changes anything";
    return r;
  }
  r.verdict = space.complete ? Verdict::kHolds : Verdict::kUnknown;
  r.summary = space.complete ? "every marking but the end markings has a way on"
                             : "no deadlock in the part explored (incomplete)";
  return r;
}

PropertyResult check_resumable(const StateSpace& space,
                               const std::vector<std::vector<int>>& reverse) {
  const spn::PlanLibrary& lib = *space.library;
  PropertyResult r;
  r.name = "interrupts_resumable";
  const std::vector<InterruptPlace> interrupts = interrupt_places(lib);
  std::map<std::pair<int, int>, const InterruptPlace*> by_place;
  for (const InterruptPlace& ip : interrupts) by_place[{ip.plan, ip.place}] = &ip;
  const spn::PlanModel& root = lib.root();
  // Per (interrupt place, boat): the nodes from which the boat can get back to a source place of
  // the interrupt, or end the mission in an end place of the root plan.
  std::map<std::pair<const InterruptPlace*, spn::ProxyId>, std::vector<char>> back;
  auto resumes = [&](const InterruptPlace* ip, spn::ProxyId b) -> const std::vector<char>& {
    auto key = std::make_pair(ip, b);
    auto it = back.find(key);
    if (it != back.end()) return it->second;
    std::vector<char> target(space.nodes.size(), 0);
    for (std::size_t n = 0; n < space.nodes.size(); ++n) {
      target[n] = space.nodes[n].terminal ? 1 : 0;  // the run ended there: nothing to resume
      const auto& where = space.boat_places_of(space.nodes[n])[static_cast<std::size_t>(b)];
      for (auto [plan, place] : where) {
        const bool source = plan == ip->plan && std::find(ip->sources.begin(), ip->sources.end(),
                                                          place) != ip->sources.end();
        const bool ended = plan == 0 && space.nodes[n].mission == spn::InstanceStatus::kCompleted &&
                           root.places[static_cast<std::size_t>(place)].is_end;
        if (source || ended) target[n] = 1;
      }
    }
    return back.emplace(key, can_reach(space, reverse, target)).first->second;
  };
  std::set<std::string> checked;
  for (std::size_t n = 0; n < space.nodes.size() && r.node < 0; ++n) {
    const std::span<const Edge> edges = space.edges_of(n);
    for (std::size_t e = 0; e < edges.size() && r.node < 0; ++e) {
      const Edge& edge = edges[e];
      for (const StepFacts::Return& ret : space.facts_of(edge).returns) {
        auto ip = by_place.find({ret.parent_plan, ret.parent_place});
        if (ip == by_place.end() || ip->second->sources.empty()) continue;
        checked.insert(place_name(lib, ret.parent_plan, ret.parent_place));
        for (spn::ProxyId b : ret.proxies) {
          if (resumes(ip->second, b)[static_cast<std::size_t>(edge.target)]) continue;
          if (!space.complete) continue;
          r.verdict = Verdict::kFails;
          r.node = static_cast<int>(n);
          r.edge = static_cast<int>(e);
          r.places.emplace_back(ret.parent_plan, ret.parent_place);
          std::string sources;
          for (int s : ip->second->sources) {
            sources += sources.empty() ? "" : ", ";
            sources += place_name(lib, ret.parent_plan, s);
          }
          r.summary = boat_name(b) + " returned by " +
                      lib.plans[static_cast<std::size_t>(ret.plan)].name + " into " +
                      place_name(lib, ret.parent_plan, ret.parent_place) + " never gets back to " +
                      sources + " (nor to the end of the mission)";
          break;
        }
        if (r.node >= 0) break;
      }
    }
  }
  for (const InterruptPlace& ip : interrupts) {
    std::string d = "interrupt place " + place_name(lib, ip.plan, ip.place) + " (boats from:";
    for (int s : ip.sources) {
      d += " ";
      d += lib.plans[static_cast<std::size_t>(ip.plan)].places[static_cast<std::size_t>(s)].name;
    }
    d += checked.count(place_name(lib, ip.plan, ip.place)) ? "; returns checked)"
                                                           : "; no return reached)";
    r.details.push_back(std::move(d));
  }
  if (r.node >= 0) return r;
  r.verdict = space.complete ? Verdict::kHolds : Verdict::kUnknown;
  r.summary = interrupts.empty() ? "the plan has no sub-mission places"
              : space.complete ? "every boat a sub-mission returns gets back to where it came from"
                               : "not decided: the exploration is incomplete";
  return r;
}

PropertyResult check_dropped(const StateSpace& space) {
  PropertyResult r;
  r.name = "no_dropped_events";
  if (!space.initial_facts.dropped.empty()) {
    r.verdict = Verdict::kFails;
    r.node = 0;
    r.summary = space.initial_facts.dropped.front();
    return r;
  }
  for (std::size_t n = 0; n < space.nodes.size(); ++n) {
    const std::span<const Edge> edges = space.edges_of(n);
    for (std::size_t e = 0; e < edges.size(); ++e) {
      const StepFacts& f = space.facts_of(edges[e]);
      if (f.dropped.empty()) continue;
      r.verdict = Verdict::kFails;
      r.node = static_cast<int>(n);
      r.edge = static_cast<int>(e);
      r.summary = f.dropped.front();
      return r;
    }
  }
  r.verdict = space.complete ? Verdict::kHolds : Verdict::kUnknown;
  r.summary = space.complete ? "every output event that expects a reply is listened for, every "
                               "ReturnValue is heard"
                             : "none in the part explored (incomplete)";
  return r;
}

}  // namespace

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::kHolds:
      return "holds";
    case Verdict::kFails:
      return "FAILS";
    case Verdict::kUnknown:
      return "unknown";
  }
  return "?";
}

bool VerifyReport::all_hold() const {
  for (const PropertyResult& p : properties) {
    if (p.verdict != Verdict::kHolds) return false;
  }
  return true;
}

const PropertyResult* VerifyReport::find(const std::string& name) const {
  for (const PropertyResult& p : properties) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

std::vector<InterruptPlace> interrupt_places(const spn::PlanLibrary& library) {
  std::vector<InterruptPlace> out;
  for (std::size_t pl = 0; pl < library.plans.size(); ++pl) {
    const spn::PlanModel& plan = library.plans[pl];
    for (std::size_t p = 0; p < plan.places.size(); ++p) {
      if (plan.places[p].submissions.empty()) continue;
      InterruptPlace ip{static_cast<int>(pl), static_cast<int>(p), {}};
      for (int t : plan.places[p].in_transitions) {
        for (int q : plan.transitions[static_cast<std::size_t>(t)].in_places) {
          if (q != static_cast<int>(p) &&
              std::find(ip.sources.begin(), ip.sources.end(), q) == ip.sources.end()) {
            ip.sources.push_back(q);
          }
        }
      }
      std::sort(ip.sources.begin(), ip.sources.end());
      out.push_back(std::move(ip));
    }
  }
  return out;
}

VerifyReport check_properties(const StateSpace& space) {
  std::vector<std::vector<int>> reverse(space.nodes.size());
  for (std::size_t n = 0; n < space.nodes.size(); ++n) {
    for (const Edge& e : space.edges_of(n)) {
      auto& from = reverse[static_cast<std::size_t>(e.target)];
      if (from.empty() || from.back() != static_cast<int>(n)) from.push_back(static_cast<int>(n));
    }
  }
  VerifyReport report;
  report.properties.push_back(check_minimal(space));
  report.properties.push_back(check_effective(space, reverse));
  report.properties.push_back(check_bounded(space));
  report.properties.push_back(check_deadlock(space));
  report.properties.push_back(check_resumable(space, reverse));
  report.properties.push_back(check_dropped(space));
  return report;
}

}  // namespace flotilla::verify
