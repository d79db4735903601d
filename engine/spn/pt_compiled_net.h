// A P/T net as the state-space search uses it: arcs merged per (transition, place), net changes,
// the transitions that consume from and produce into each place, and which transitions can disable
// one another (for stubborn sets).
#pragma once

#include <utility>
#include <vector>

#include "engine/spn/pt_net.h"

namespace flotilla::spn {

struct PtCompiledNet {
  using Arcs = std::vector<std::pair<int, int>>;  // (place or transition, weight or change)

  int places = 0;
  int transitions = 0;
  std::vector<int> initial;
  std::vector<Arcs> pre;        // per transition: (place, tokens needed), merged, sorted
  std::vector<Arcs> delta;      // per transition: (place, post - pre), non-zero only
  std::vector<Arcs> consumers;  // per place: (transition, tokens needed) of its pre arcs
  std::vector<std::vector<int>> producers;   // per place: transitions that add tokens to it
  std::vector<std::vector<int>> interferes;  // per transition t: t' (not t) that can disable t
                                             // (takes from a place t needs) or that t can
                                             // disable (t takes from a place t' needs)

  bool enabled(int t, const int* m) const {
    for (auto [p, w] : pre[static_cast<std::size_t>(t)]) {
      if (m[p] < w) return false;
    }
    return true;
  }
};

PtCompiledNet compile_pt_net(const PtNet& net);

}  // namespace flotilla::spn
