// The runtime and the verifier agree on every reachable step of the shipped plans: each state the
// verifier reports is the state a fresh runtime reaches by replaying its path (by post() and
// run_pending() alone, no snapshot/restore), distinct states are distinct runtime states, every
// edge fires the transitions the runtime fires for that event and leads where the runtime goes,
// and in every state the cascade has run to quiescence (no transition without input events is
// enabled, by Runtime::is_enabled).
#include <gtest/gtest.h>

#include <set>
#include <span>

#include "engine/verify/state_key.h"
#include "tests/verify/verify_test_util.h"

namespace flotilla::verify::testing {
namespace {

std::vector<std::pair<int, int>> firings(const spn::Runtime& rt) {
  std::vector<std::pair<int, int>> out;
  for (const spn::Record& r : rt.records()) {
    if (r.kind == spn::RecordKind::kFiring) out.emplace_back(r.plan, r.element);
  }
  return out;
}

// `max_states` > 0 checks the first states only (for a space too large for a test).
void check_agreement(const std::string& plan, int boats, std::uint64_t max_states = 0) {
  SCOPED_TRACE(plan + ", " + std::to_string(boats) + " boats");
  VerifyOptions o;
  o.boats = boats;
  if (max_states > 0) o.max_states = max_states;
  const StateSpace space = explore(load(plan), o);
  ASSERT_TRUE(space.complete || max_states > 0);
  const spn::PlanLibrary& lib = *space.library;

  // The runtime in every state, reached by replaying the BFS path step by step.
  std::vector<std::string> keys(space.nodes.size());
  std::vector<spn::Runtime> at;
  at.reserve(space.nodes.size());
  at.push_back(make_runtime(space.library, o));
  for (std::size_t n = 1; n < space.nodes.size(); ++n) {
    const StateNode& sn = space.nodes[n];
    spn::Runtime rt = at[static_cast<std::size_t>(sn.parent)];
    apply_step(rt, environment_steps(lib, rt.state(), space.without)
                       .at(static_cast<std::size_t>(sn.parent_edge)));
    at.push_back(std::move(rt));
  }
  std::set<std::string> distinct;
  for (std::size_t n = 0; n < space.nodes.size(); ++n) {
    const spn::RuntimeState state = at[n].snapshot();
    keys[n] = canonical_key(state);
    distinct.insert(keys[n]);
    for (const spn::InstanceState& s : state.instances) {
      if (s.status != spn::InstanceStatus::kRunning) continue;
      const spn::PlanModel& pm = lib.plans[static_cast<std::size_t>(s.plan)];
      for (std::size_t t = 0; t < pm.transitions.size(); ++t) {
        if (!pm.transitions[t].inputs.empty()) continue;
        EXPECT_FALSE(at[n].is_enabled(s.id, static_cast<int>(t)))
            << "state " << n << ": urgent transition " << pm.name << "/" << pm.transitions[t].name
            << " enabled after the cascade";
      }
    }
  }
  EXPECT_EQ(distinct.size(), space.nodes.size()) << "two verifier states are one runtime state";

  std::size_t edges = 0;
  for (std::size_t n = 0; n < space.nodes.size(); ++n) {
    const std::span<const Edge> out = space.edges_of(n);
    if (!space.nodes[n].expanded) {  // an end: nothing is explored from it
      ASSERT_TRUE(out.empty()) << "state " << n;
      continue;
    }
    // The edges are the environment's steps in this state, in order (state_space.h).
    const std::vector<EnvironmentStep> steps = environment_steps(lib, at[n].state(), space.without);
    ASSERT_EQ(steps.size(), out.size()) << "state " << n;
    for (std::size_t i = 0; i < out.size(); ++i) {
      const Edge& e = out[i];
      spn::Runtime rt = at[n];
      rt.clear_records();
      apply_step(rt, steps[i]);
      ASSERT_EQ(firings(rt), space.facts_of(e).fired)
          << "state " << n << ": " << describe_step(lib, at[n].state(), steps[i]);
      ASSERT_EQ(canonical_key(rt.snapshot()), keys[static_cast<std::size_t>(e.target)])
          << "state " << n << ": " << describe_step(lib, at[n].state(), steps[i]);
      ++edges;
    }
  }
  EXPECT_EQ(edges, space.edge_count);
}

TEST(RuntimeVerifierAgreement, ClvStandard) {
  check_agreement("plans/clv_standard.yaml", 2);
}
TEST(RuntimeVerifierAgreement, ClvInterrupts) {
  check_agreement("plans/clv_interrupts.yaml", 1);
}
TEST(RuntimeVerifierAgreement, ClvInterruptsReassign) {
  check_agreement("plans/clv_interrupts_reassign.yaml", 1);
}
TEST(RuntimeVerifierAgreement, ClvDangerousArea) {
  check_agreement("plans/clv_dangerous_area.yaml", 2);
}
TEST(RuntimeVerifierAgreement, ConnectStationKeep) {
  check_agreement("plans/connect_station_keep.yaml", 2);
}
TEST(RuntimeVerifierAgreement, SubMissionPlans) {
  for (const char* p :
       {"plans/assemble.yaml", "plans/recharge.yaml", "plans/station_relocate.yaml",
        "plans/traverse_area_standalone.yaml", "plans/traverse_dangerous_area.yaml"}) {
    check_agreement(p, 2);
  }
}

}  // namespace
}  // namespace flotilla::verify::testing
