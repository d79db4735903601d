// Breadth-first exploration of a plan's runtime states (state_space.h). States are told apart by
// canonical_key(), kept in a flat KeyStore; a state's full RuntimeState is kept only until it is
// expanded (counterexamples replay the path from the initial state instead). Per state the space
// keeps a small node, its edges (target + interned facts) and its key bytes.
#include "engine/verify/state_space.h"

#include <algorithm>
#include <deque>
#include <map>
#include <stdexcept>

#include "engine/verify/key_store.h"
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
            if (records[j].kind != RecordKind::kMarking || records[j].instance != r.instance) {
              continue;
            }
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

void measure(const spn::PlanLibrary& library, const spn::RuntimeState& state, StateNode& node,
             BoatPlaces& boat_places) {
  node.mission = state.instances.front().status;
  boat_places.assign(state.proxies.size(), {});
  for (const spn::InstanceState& s : state.instances) {
    if (s.status == spn::InstanceStatus::kRetired) continue;
    const spn::PlanModel& plan = library.plans[static_cast<std::size_t>(s.plan)];
    for (std::size_t p = 0; p < s.places.size(); ++p) {
      const int n = static_cast<int>(s.places[p].tokens.size());
      for (const spn::PlacedToken& t : s.places[p].tokens) {
        if (t.token.kind != spn::TokenKind::kProxy) continue;
        auto& where = boat_places[static_cast<std::size_t>(t.token.proxy)];
        const std::pair<int, int> here{s.plan, static_cast<int>(p)};
        if (std::find(where.begin(), where.end(), here) == where.end()) where.push_back(here);
      }
      if (n > 0 && plan.places[p].is_terminal) node.terminal = true;
      node.marking_tokens += n;
      if (n > node.max_place_tokens) {
        node.max_place_tokens = n;
        node.max_place_plan = s.plan;
        node.max_place_place = static_cast<int>(p);
      }
    }
  }
  for (auto& where : boat_places) std::sort(where.begin(), where.end());
}

// A byte string naming step facts, for interning (equal strings <=> equal facts).
void facts_key(const StepFacts& f, std::string& k) {
  k.clear();
  auto num = [&](long long v) {
    k += std::to_string(v);
    k += ',';
  };
  auto str = [&](const std::string& s) {
    num(static_cast<long long>(s.size()));
    k += s;
  };
  num(static_cast<long long>(f.fired.size()));
  for (auto [p, t] : f.fired) {
    num(p);
    num(t);
  }
  num(static_cast<long long>(f.returns.size()));
  for (const StepFacts::Return& r : f.returns) {
    num(r.plan);
    num(r.parent_plan);
    num(r.parent_place);
    num(static_cast<long long>(r.proxies.size()));
    for (spn::ProxyId q : r.proxies) num(q);
  }
  num(static_cast<long long>(f.dropped.size()));
  for (const std::string& d : f.dropped) str(d);
  str(f.error);
}

// Interns values by a key string: equal keys get the same index into `values`.
template <typename T>
class Interner {
 public:
  explicit Interner(std::vector<T>& values) : values_(values) {}
  std::uint32_t add(const std::string& key, T&& value) {
    auto it = index_.find(key);
    if (it != index_.end()) return it->second;
    const auto number = static_cast<std::uint32_t>(values_.size());
    index_.emplace(key, number);
    values_.push_back(std::move(value));
    return number;
  }

 private:
  std::vector<T>& values_;
  std::map<std::string, std::uint32_t> index_;  // lookup only
};

void boat_places_key(const BoatPlaces& b, std::string& k) {
  k.clear();
  for (const auto& where : b) {
    for (auto [plan, place] : where) {
      k += std::to_string(plan);
      k += '.';
      k += std::to_string(place);
      k += ',';
    }
    k += ';';
  }
}

std::vector<spn::ClassId> without_classes(const spn::PlanLibrary& library,
                                          const std::vector<std::string>& names) {
  std::vector<spn::ClassId> without;
  for (const std::string& name : names) {
    const spn::ClassId c = library.catalogue->find(name);
    if (c < 0 || library.catalogue->at(c).direction != spn::EventDirection::kInput) {
      throw std::invalid_argument("'" + name + "' is not an input event class");
    }
    without.push_back(c);
  }
  return without;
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

std::string StateSpace::max_place_name(const StateNode& n) const {
  if (n.max_place_plan < 0) return "";
  const spn::PlanModel& plan = library->plans[static_cast<std::size_t>(n.max_place_plan)];
  return plan.name + "/" + plan.places[static_cast<std::size_t>(n.max_place_place)].name;
}

std::uint64_t StateSpace::stored_bytes() const {
  std::uint64_t b = nodes.capacity() * sizeof(StateNode) + edges.capacity() * sizeof(Edge);
  for (const StepFacts& f : facts) {
    b += sizeof f + f.fired.capacity() * sizeof(f.fired[0]) + f.returns.size() * 64;
    for (const std::string& d : f.dropped) b += d.capacity();
  }
  using Places = std::vector<std::pair<int, int>>;
  for (const BoatPlaces& bp : boat_place_sets) {
    b += sizeof(BoatPlaces);  // the vectors' own headers, then what they hold
    for (const Places& w : bp) b += sizeof(Places) + w.capacity() * sizeof(std::pair<int, int>);
  }
  return b + key_bytes;
}

StateSpace explore(std::shared_ptr<const spn::PlanLibrary> library, const VerifyOptions& options) {
  StateSpace space;
  space.library = library;
  space.options = options;
  space.without = without_classes(*library, options.without_events);
  spn::Runtime rt = make_runtime(library, options);
  const std::vector<UnheardOutput> unheard = unheard_outputs(*library);
  space.initial_facts = facts_of(*library, unheard, rt.records(), rt.state());
  rt.clear_records();

  KeyStore keys;
  Interner<StepFacts> facts(space.facts);
  Interner<BoatPlaces> boat_places(space.boat_place_sets);
  std::deque<spn::RuntimeState> pending;  // the states of the nodes not yet expanded, in order
  BoatPlaces where;
  std::string key, scratch;  // reused for every edge's keys
  auto add_node = [&](const spn::RuntimeState& state, int parent, int parent_edge, int depth) {
    StateNode node;
    node.parent = parent;
    node.parent_edge = parent_edge;
    node.depth = depth;
    measure(*library, state, node, where);
    node.over_bound = node.max_place_tokens > options.token_bound;
    boat_places_key(where, scratch);
    node.boat_places = boat_places.add(scratch, BoatPlaces(where));
    space.nodes.push_back(node);
    pending.push_back(state);
    return static_cast<int>(space.nodes.size()) - 1;
  };
  keys.insert(canonical_key(rt.state()));
  add_node(rt.state(), -1, -1, 0);

  bool truncated = false;
  for (std::size_t n = 0; n < space.nodes.size(); ++n) {
    const spn::RuntimeState state = std::move(pending.front());
    pending.pop_front();
    space.nodes[n].first_edge = space.edges.size();
    if (space.nodes[n].over_bound || space.nodes[n].terminal ||
        state.instances.front().status != spn::InstanceStatus::kRunning) {
      continue;  // over the bound, or the mission or the run is over: nothing more happens
    }
    if (space.nodes.size() > options.max_states) {
      truncated = true;
      continue;
    }
    const std::vector<EnvironmentStep> steps = environment_steps(*library, state, space.without);
    for (const EnvironmentStep& step : steps) {
      rt.restore(state);
      rt.clear_records();
      apply_step(rt, step);
      const spn::RuntimeState& after = rt.state();
      Edge e;
      StepFacts f = facts_of(*library, unheard, rt.records(), after);
      facts_key(f, scratch);
      e.facts = facts.add(scratch, std::move(f));
      canonical_key(after, key);
      const auto [number, fresh] = keys.insert(key);
      e.target = static_cast<int>(number);
      if (fresh) {
        add_node(after, static_cast<int>(n),
                 static_cast<int>(space.edges.size() - space.nodes[n].first_edge),
                 space.nodes[n].depth + 1);
      }
      space.edges.push_back(e);
    }
    space.nodes[n].edge_count = static_cast<std::uint32_t>(steps.size());
    space.edge_count += steps.size();
    space.nodes[n].expanded = true;
  }
  bool over = false;
  for (const StateNode& node : space.nodes) over = over || node.over_bound;
  space.complete = !truncated && !over;
  space.key_bytes = keys.bytes();
  return space;
}

std::vector<EnvironmentStep> steps_to(const StateSpace& space, int node, int edge) {
  std::vector<std::pair<int, int>> path;  // (node, edge index), from the initial state on
  if (edge >= 0) path.emplace_back(node, edge);
  for (int n = node; space.nodes[static_cast<std::size_t>(n)].parent >= 0;) {
    const StateNode& sn = space.nodes[static_cast<std::size_t>(n)];
    path.emplace_back(sn.parent, sn.parent_edge);
    n = sn.parent;
  }
  std::reverse(path.begin(), path.end());
  spn::Runtime rt = make_runtime(space.library, space.options);
  std::vector<EnvironmentStep> steps;
  for (auto [from, index] : path) {
    (void)from;
    std::vector<EnvironmentStep> choices =
        environment_steps(*space.library, rt.state(), space.without);
    steps.push_back(std::move(choices.at(static_cast<std::size_t>(index))));
    apply_step(rt, steps.back());
  }
  return steps;
}

spn::Runtime replay_steps(const StateSpace& space, const std::vector<EnvironmentStep>& steps) {
  spn::Runtime rt = make_runtime(space.library, space.options);
  for (const EnvironmentStep& step : steps) apply_step(rt, step);
  return rt;
}

}  // namespace flotilla::verify
