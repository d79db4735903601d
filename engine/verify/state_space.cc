// Breadth-first exploration of a plan's runtime states (state_space.h). States are told apart by
// canonical_key(); a state's full RuntimeState is kept only until it is expanded (counterexamples
// replay the path from the initial state instead), so memory is one key per state.
#include "engine/verify/state_space.h"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <unordered_map>

#include "engine/verify/state_key.h"

namespace flotilla::verify {
namespace {

using spn::Record;
using spn::RecordKind;

StepFacts facts_of(const spn::PlanLibrary& library, const std::vector<UnheardOutput>& unheard,
                   const std::vector<Record>& records, const spn::RuntimeState& after) {
  const spn::EventCatalogue& cat = *library.catalogue;
  StepFacts f;
  for (std::size_t i = 0; i < records.size(); ++i) {
    const Record& r = records[i];
    switch (r.kind) {
      case RecordKind::kFiring:
        f.fired.emplace_back(r.plan, r.element);
        break;
      case RecordKind::kPlanState:
        if ((r.text == "completed" || r.text == "complete") && r.count != 0) {
          StepFacts::Return ret;
          ret.plan = r.plan;
          const spn::InstanceState& child = after.instances[r.instance - 1];
          ret.parent_plan = after.instances[child.parent - 1].plan;
          ret.parent_place = child.parent_place;
          // The tokens that entered its end place: the last marking record of this instance.
          for (std::size_t j = i; j-- > 0;) {
            if (records[j].kind != RecordKind::kMarking || records[j].instance != r.instance)
              continue;
            for (const spn::Token& t : records[j].added) {
              if (t.kind == spn::TokenKind::kProxy) ret.proxies.push_back(t.proxy);
            }
            break;
          }
          f.returns.push_back(std::move(ret));
        }
        break;
      case RecordKind::kReceived:
        if (r.event && r.event->class_name == "CheckReturn" && r.count == 0) {
          std::string d = "CheckReturn";
          auto it = r.event->fields.find("name");
          if (it != r.event->fields.end() && it->second.type() == spn::ValueType::kString) {
            d += " '" + it->second.as_string() + "'";
          }
          d += " (a sub-mission's ReturnValue) is heard by no transition";
          f.dropped.push_back(std::move(d));
        }
        break;
      case RecordKind::kOutput: {
        if (!r.output) break;
        for (const UnheardOutput& u : unheard) {
          if (u.plan != r.plan || u.place != r.element || u.output_class != r.output->class_id) {
            continue;
          }
          const spn::PlanModel& plan = library.plans[static_cast<std::size_t>(r.plan)];
          std::string d = cat.at(u.output_class).name;
          d += " sent by ";
          d += plan.name;
          d += "/";
          d += plan.places[static_cast<std::size_t>(r.element)].name;
          d += " expects a reply that no transition out of the place listens for";
          f.dropped.push_back(std::move(d));
        }
        break;
      }
      case RecordKind::kError:
        f.error = r.text;
        break;
      default:
        break;
    }
  }
  return f;
}

void measure(const spn::PlanLibrary& library, const spn::RuntimeState& state, StateNode& node) {
  node.mission = state.instances.front().status;
  node.boat_places.resize(state.proxies.size());
  for (const spn::InstanceState& s : state.instances) {
    if (s.status == spn::InstanceStatus::kRetired) continue;
    const spn::PlanModel& plan = library.plans[static_cast<std::size_t>(s.plan)];
    for (std::size_t p = 0; p < s.places.size(); ++p) {
      const int n = static_cast<int>(s.places[p].tokens.size());
      for (const spn::PlacedToken& t : s.places[p].tokens) {
        if (t.token.kind != spn::TokenKind::kProxy) continue;
        auto& where = node.boat_places[static_cast<std::size_t>(t.token.proxy)];
        const std::pair<int, int> here{s.plan, static_cast<int>(p)};
        if (std::find(where.begin(), where.end(), here) == where.end()) where.push_back(here);
      }
      node.marking_tokens += n;
      if (n > node.max_place_tokens) {
        node.max_place_tokens = n;
        node.max_place = plan.name + "/" + plan.places[p].name;
      }
    }
  }
}

}  // namespace

std::string boat_name(int index) {
  return "boat" + std::to_string(index);
}

spn::Runtime make_runtime(std::shared_ptr<const spn::PlanLibrary> library,
                          const VerifyOptions& options) {
  spn::RuntimeOptions ro;
  ro.record = true;  // the step facts are read from the records
  ro.max_firings_per_cascade = options.max_firings_per_cascade;
  spn::Runtime rt(std::move(library), ro);
  for (int b = 0; b < options.boats; ++b) rt.add_proxy(boat_name(b));
  rt.start();
  return rt;
}

StateSpace explore(std::shared_ptr<const spn::PlanLibrary> library, const VerifyOptions& options) {
  StateSpace space;
  space.library = library;
  space.options = options;
  spn::Runtime rt = make_runtime(library, options);
  const std::vector<UnheardOutput> unheard = unheard_outputs(*library);
  std::vector<spn::ClassId> without;
  for (const std::string& name : options.without_events) {
    const spn::ClassId c = library->catalogue->find(name);
    if (c < 0 || library->catalogue->at(c).direction != spn::EventDirection::kInput) {
      throw std::invalid_argument("'" + name + "' is not an input event class");
    }
    without.push_back(c);
  }
  space.initial_facts = facts_of(*library, unheard, rt.records(), rt.snapshot());
  rt.clear_records();

  std::unordered_map<std::string, int> index;  // lookup only: never iterated
  std::vector<std::optional<spn::RuntimeState>> pending;
  auto add_node = [&](spn::RuntimeState state, int parent, int parent_edge, int depth) {
    StateNode node;
    node.parent = parent;
    node.parent_edge = parent_edge;
    node.depth = depth;
    measure(*library, state, node);
    node.over_bound = node.max_place_tokens > options.token_bound;
    for (auto& where : node.boat_places) std::sort(where.begin(), where.end());
    space.nodes.push_back(std::move(node));
    pending.emplace_back(std::move(state));
    return static_cast<int>(space.nodes.size()) - 1;
  };
  spn::RuntimeState initial = rt.snapshot();
  index.emplace(canonical_key(initial), 0);
  add_node(std::move(initial), -1, -1, 0);

  bool truncated = false;
  for (std::size_t n = 0; n < space.nodes.size(); ++n) {
    const spn::RuntimeState state = std::move(*pending[n]);
    pending[n].reset();
    if (space.nodes[n].over_bound ||
        state.instances.front().status != spn::InstanceStatus::kRunning) {
      continue;  // over the bound, or the mission is over: nothing more happens
    }
    if (space.nodes.size() > options.max_states) {
      truncated = true;
      continue;
    }
    const std::vector<EnvironmentStep> steps = environment_steps(*library, state, without);
    std::vector<Edge> edges;
    edges.reserve(steps.size());
    for (const EnvironmentStep& step : steps) {
      rt.restore(state);
      rt.clear_records();
      apply_step(rt, step);
      spn::RuntimeState after = rt.snapshot();
      Edge e;
      e.step = step;
      e.facts = facts_of(*library, unheard, rt.records(), after);
      std::string key = canonical_key(after);
      auto found = index.find(key);
      if (found != index.end()) {
        e.target = found->second;
      } else {
        e.target = static_cast<int>(space.nodes.size());
        index.emplace(std::move(key), e.target);
        add_node(std::move(after), static_cast<int>(n), static_cast<int>(edges.size()),
                 space.nodes[n].depth + 1);
      }
      edges.push_back(std::move(e));
    }
    space.edge_count += edges.size();
    space.nodes[n].edges = std::move(edges);
    space.nodes[n].expanded = true;
  }
  bool over = false;
  for (const StateNode& node : space.nodes) over = over || node.over_bound;
  space.complete = !truncated && !over;
  return space;
}

std::vector<const Edge*> path_to(const StateSpace& space, int node) {
  std::vector<const Edge*> path;
  for (int n = node; space.nodes[static_cast<std::size_t>(n)].parent >= 0;) {
    const StateNode& sn = space.nodes[static_cast<std::size_t>(n)];
    path.push_back(&space.nodes[static_cast<std::size_t>(sn.parent)]
                        .edges[static_cast<std::size_t>(sn.parent_edge)]);
    n = sn.parent;
  }
  std::reverse(path.begin(), path.end());
  return path;
}

spn::Runtime replay_path(const StateSpace& space, const std::vector<const Edge*>& path) {
  spn::Runtime rt = make_runtime(space.library, space.options);
  for (const Edge* e : path) apply_step(rt, e->step);
  return rt;
}

}  // namespace flotilla::verify
