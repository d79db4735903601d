// Deadlock-preserving stubborn sets of P/T nets (Valmari): at a marking that is not a deadlock, a
// set of enabled transitions such that firing only them keeps every reachable deadlock reachable.
// Closure rules: an enabled member brings every transition it can disable or that can disable it;
// a disabled member brings every producer of one place that keeps it disabled (its scapegoat).
#pragma once

#include <cstdint>
#include <vector>

#include "engine/spn/pt_compiled_net.h"

namespace flotilla::spn {

class PtStubbornSets {
 public:
  explicit PtStubbornSets(const PtCompiledNet& net);

  // The enabled transitions of the smallest closure found (one closure per enabled seed), in
  // transition order. `m` is the marking, `enabled` its enabled transitions (not empty).
  const std::vector<int>& choose(const int* m, const std::vector<int>& enabled);

 private:
  const PtCompiledNet& net_;
  std::vector<std::uint32_t> stamp_;  // stamp_[t] == generation_: t is in the current closure
  std::uint32_t generation_ = 0;
  std::vector<int> work_, members_, best_;
};

}  // namespace flotilla::spn
