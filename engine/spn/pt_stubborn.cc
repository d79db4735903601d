// Stubborn-set closures, one per enabled seed; the one with the fewest enabled members wins.
#include "engine/spn/pt_stubborn.h"

#include <algorithm>
#include <limits>

namespace flotilla::spn {

PtStubbornSets::PtStubbornSets(const PtCompiledNet& net)
    : net_(net), stamp_(static_cast<std::size_t>(net.transitions), 0) {}

const std::vector<int>& PtStubbornSets::choose(const int* m, const std::vector<int>& enabled) {
  best_.clear();
  std::size_t best_size = std::numeric_limits<std::size_t>::max();
  for (int seed : enabled) {
    if (++generation_ == 0) {  // wrapped: forget every old stamp
      std::fill(stamp_.begin(), stamp_.end(), 0);
      generation_ = 1;
    }
    work_.assign(1, seed);
    stamp_[static_cast<std::size_t>(seed)] = generation_;
    members_.clear();
    bool pruned = false;
    auto add = [&](int u) {
      if (stamp_[static_cast<std::size_t>(u)] == generation_) return;
      stamp_[static_cast<std::size_t>(u)] = generation_;
      work_.push_back(u);
    };
    while (!work_.empty()) {
      const int t = work_.back();
      work_.pop_back();
      const auto ti = static_cast<std::size_t>(t);
      if (net_.enabled(t, m)) {
        members_.push_back(t);
        if (members_.size() >= best_size) {
          pruned = true;
          break;
        }
        for (int u : net_.interferes[ti]) add(u);
        continue;
      }
      // The scapegoat: an unmarked-enough input place with the fewest producers.
      int scapegoat = -1;
      std::size_t fewest = std::numeric_limits<std::size_t>::max();
      for (auto [p, w] : net_.pre[ti]) {
        if (m[p] >= w) continue;
        const std::size_t n = net_.producers[static_cast<std::size_t>(p)].size();
        if (n < fewest) {
          fewest = n;
          scapegoat = p;
        }
      }
      for (int u : net_.producers[static_cast<std::size_t>(scapegoat)]) add(u);
    }
    if (pruned) continue;
    best_size = members_.size();
    best_.swap(members_);
    if (best_size == 1) break;
  }
  std::sort(best_.begin(), best_.end());
  return best_;
}

}  // namespace flotilla::spn
