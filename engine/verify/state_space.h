// The reachable state space of a plan (with its sub-missions) for a team of K boats, explored
// breadth first by the runtime itself: each state is a spn::RuntimeState, each edge one choice of
// the environment (environment.h) applied with post()/run_pending() or advance_to(), so the firing
// rules are engine/spn's and nothing else (docs/plan-verification.md).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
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

struct Edge {
  int target = -1;
  EnvironmentStep step;
  StepFacts facts;
};

struct StateNode {
  int parent = -1;       // BFS tree: the node it was first reached from (-1: the initial state)
  int parent_edge = -1;  // index into nodes[parent].edges
  int depth = 0;
  std::vector<Edge> edges;
  bool expanded = false;  // false: over the token bound, or max_states reached first
  bool over_bound = false;
  spn::InstanceStatus mission = spn::InstanceStatus::kRunning;
  int max_place_tokens = 0;  // most tokens in one place of one instance
  std::string max_place;     // "plan/place" of that place
  int marking_tokens = 0;    // tokens in all places of all live instances
  // Per boat, the (plan, place) pairs holding its token in some live instance (sorted).
  std::vector<std::vector<std::pair<int, int>>> boat_places;
};

struct StateSpace {
  std::shared_ptr<const spn::PlanLibrary> library;
  VerifyOptions options;
  std::vector<StateNode> nodes;  // nodes[0] = the initial state; BFS order (depth ascending)
  std::uint64_t edge_count = 0;
  StepFacts initial_facts;  // what starting the mission did (firings, outputs)
  bool complete = false;    // every reachable state within the token bound was expanded
};

// A runtime set up as the verifier runs it: K boats joined and the mission started.
spn::Runtime make_runtime(std::shared_ptr<const spn::PlanLibrary> library,
                          const VerifyOptions& options);
std::string boat_name(int index);

StateSpace explore(std::shared_ptr<const spn::PlanLibrary> library, const VerifyOptions& options);

// The steps from the initial state to `node` along the BFS tree (a shortest path).
std::vector<const Edge*> path_to(const StateSpace& space, int node);
// Replays `path` on a fresh runtime (make_runtime) and returns it in the state reached.
spn::Runtime replay_path(const StateSpace& space, const std::vector<const Edge*>& path);

}  // namespace flotilla::verify
