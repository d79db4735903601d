// Drives the CLV plans of plans/ the way the operator and services of the thesis would, one event
// at a time, so the walkthrough, interrupt and determinism tests share one scripted mission.
#pragma once

#include "tests/spn/spn_test_util.h"

namespace flotilla::spn::testing {

inline ProxyPaths three_paths() {
  return {{0, {{10, 0}, {20, 0}}}, {1, {{0, 10}, {0, 20}}}, {2, {{-10, 0}, {-20, 0}}}};
}

// Joins b0, b1, b2, starts the plan and answers until every boat is in `execute`.
inline InstanceId run_to_execute(Harness& h) {
  const ProxyId b0 = h.rt.add_proxy("b0");
  const ProxyId b1 = h.rt.add_proxy("b1");
  const ProxyId b2 = h.rt.add_proxy("b2");
  const InstanceId m = h.rt.start();
  h.rt.advance_to(1.0);
  h.reply("OperatorSelectsBoatList", h.last("OperatorSelectBoatList").id, {b0, b1, b2},
          {{"boats", Value::proxies({b0, b1, b2})}});
  h.rt.advance_to(2.0);
  h.reply("OperatorCreatedLocations", h.last("OperatorCreateLocations").id, {},
          {{"locations", Value::points({{10, 0}, {20, 0}, {0, 10}, {0, 20}, {-10, 0}, {-20, 0}})}});
  h.rt.advance_to(2.5);
  h.reply("AllocationResponse", h.last("AllocationRequest").id, {},
          {{"assignment", Value::proxy_paths(three_paths())}});
  h.rt.advance_to(3.0);
  h.reply("PathResponse", h.last("PathRequest").id, {},
          {{"paths", Value::proxy_paths(three_paths())}});
  return m;
}

}  // namespace flotilla::spn::testing
