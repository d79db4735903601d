// The reachable state space of a plan (with its sub-missions) for a team of K boats, explored
// breadth first by the runtime itself: each state is a spn::RuntimeState, each edge one choice of
// the environment (environment.h) applied with post()/run_pending() or advance_to(), so the firing
// rules are engine/spn's and nothing else (docs/plan-verification.md).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "engine/spn/net.h"
#include "engine/spn/runtime.h"
#include "engine/verify/environment.h"

namespace flotilla::verify {

struct VerifyOptions {
  int boats = 2;                      // proxies boat0..boatK-1 join before the mission starts
  int locations = 3;                  // points in the OperatorCreatedLocations the operator sends
  std::uint64_t max_states = 200000;  // exploration stops there (the verdicts are then incomplete)
  int token_bound = 32;               // a place holding more tokens counts as unbounded
  int max_firings_per_cascade = 10000;  // the runtime's livelock net (RuntimeOptions)
  // Input classes the environment never sends (an assumption, e.g. "no boat runs flat":
  // ProxyPathFailed); printed with the verdicts.
  std::vector<std::string> without_events;
};

// What happened inside one step, read from the runtime's records.
struct StepFacts {
  std::vector<std::pair<int, int>> fired;  // (plan, transition), in firing order
  // A sub-mission instance reached its end place and returned these boats to its parent's place.
  struct Return {
    int plan = -1;  // the sub-mission's plan
    int parent_plan = -1;
    int parent_place = -1;
    std::vector<spn::ProxyId> proxies;
  };
  std::vector<Return> returns;
  std::vector<std::string> dropped;  // events nobody consumes (docs: "no dropped events")
  std::string error;                 // the runtime's kError record (a livelocking cascade)
};

// One step of the environment from a state. Its EnvironmentStep is not stored: it is
// environment_steps(state)[i] for the edge's index i within its node (the list is a function of
// the state), so counterexamples recompute it while replaying (steps_to).
struct Edge {
  int target = -1;
  std::uint32_t facts = 0;  // into StateSpace::facts (interned: most steps share their facts)
};

struct StateNode {
  int parent = -1;       // BFS tree: the node it was first reached from (-1: the initial state)
  int parent_edge = -1;  // index among nodes[parent]'s edges
  int depth = 0;
  std::uint64_t first_edge = 0;  // its edges are StateSpace::edges[first_edge, +edge_count)
  std::uint32_t edge_count = 0;
  std::uint32_t boat_places = 0;  // into StateSpace::boat_place_sets (interned)
  bool expanded = false;  // false: an end, over the token bound, or max_states reached first
  bool over_bound = false;
  // A token entered a place the plan declares `terminal: true` (a failure end such as `stranded`):
  // the run stops there (docs/plan-verification.md), so the state is an accepted end, not expanded.
  bool terminal = false;
  spn::InstanceStatus mission = spn::InstanceStatus::kRunning;
  int max_place_tokens = 0;  // most tokens in one place of one instance
  int max_place_plan = -1;   // (plan, place) of that place (-1: no token anywhere)
  int max_place_place = -1;
  int marking_tokens = 0;  // tokens in all places of all live instances
};

// Per boat, the (plan, place) pairs holding its token in some live instance (sorted).
using BoatPlaces = std::vector<std::vector<std::pair<int, int>>>;

struct StateSpace {
  std::shared_ptr<const spn::PlanLibrary> library;
  VerifyOptions options;
  std::vector<spn::ClassId> without;  // options.without_events as class ids
  std::vector<StateNode> nodes;       // nodes[0] = the initial state; BFS order (depth ascending)
  std::vector<Edge> edges;            // every node's edges, node after node (StateNode::first_edge)
  std::vector<StepFacts> facts;       // distinct step facts (Edge::facts)
  std::vector<BoatPlaces> boat_place_sets;  // distinct boat places (StateNode::boat_places)
  std::uint64_t edge_count = 0;
  std::uint64_t key_bytes = 0;  // canonical state keys as stored (KeyStore::bytes)
  StepFacts initial_facts;      // what starting the mission did (firings, outputs)
  bool complete = false;        // every reachable state within the token bound was expanded

  std::span<const Edge> edges_of(std::size_t node) const {
    const StateNode& n = nodes[node];
    return {edges.data() + n.first_edge, n.edge_count};
  }
  const StepFacts& facts_of(const Edge& e) const { return facts[e.facts]; }
  const BoatPlaces& boat_places_of(const StateNode& n) const {
    return boat_place_sets[n.boat_places];
  }
  std::string max_place_name(const StateNode& n) const;
  // Bytes held per stored state once explored: nodes, edges, interned facts and keys (the
  // frontier's full runtime states, freed as they are expanded, are not counted).
  std::uint64_t stored_bytes() const;
};

// A runtime set up as the verifier runs it: K boats joined and the mission started.
spn::Runtime make_runtime(std::shared_ptr<const spn::PlanLibrary> library,
                          const VerifyOptions& options);
std::string boat_name(int index);

StateSpace explore(std::shared_ptr<const spn::PlanLibrary> library, const VerifyOptions& options);

// The steps from the initial state to `node` along the BFS tree (a shortest path), then, when
// `edge` >= 0, that edge of `node`; found by replaying the path on a fresh runtime (make_runtime).
std::vector<EnvironmentStep> steps_to(const StateSpace& space, int node, int edge = -1);
// Replays `steps` on a fresh runtime (make_runtime) and returns it in the state reached.
spn::Runtime replay_steps(const StateSpace& space, const std::vector<EnvironmentStep>& steps);

}  // namespace flotilla::verify
