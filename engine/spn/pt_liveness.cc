// Iterative Tarjan over the packed state store (see pt_liveness.h).
#include "engine/spn/pt_liveness.h"

#include <algorithm>
#include <vector>

namespace flotilla::spn {
namespace {

struct Bits {
  explicit Bits(std::uint64_t n) : w((n + 63) / 64, 0) {}
  bool get(std::uint64_t i) const { return ((w[i >> 6] >> (i & 63)) & 1) != 0; }
  void set(std::uint64_t i) { w[i >> 6] |= std::uint64_t{1} << (i & 63); }
  void clear(std::uint64_t i) { w[i >> 6] &= ~(std::uint64_t{1} << (i & 63)); }
  std::vector<std::uint64_t> w;
};

}  // namespace

std::optional<bool> live_by_bottom_sccs(const PtCompiledNet& net, const PtMarkingLayout& layout,
                                        const PtStateStore& store, const StopFlag* stop,
                                        std::uint64_t* bytes_used) {
  const std::uint64_t n = store.size();
  const auto nt = static_cast<std::size_t>(net.transitions);
  std::vector<std::uint32_t> number(n, 0);  // dfs number + 1; 0 = not visited yet
  std::vector<std::uint32_t> low(n, 0);
  Bits on_stack(n), exits(n);  // exits: an edge to a finished component leaves this state
  std::vector<std::uint32_t> stack;
  struct Frame {
    std::uint32_t v = 0;
    std::uint32_t next_t = 0;
  };
  std::vector<Frame> call;
  std::vector<std::uint64_t> words(static_cast<std::size_t>(layout.words()));
  std::vector<std::uint64_t> next(words.size());
  std::vector<int> m(static_cast<std::size_t>(net.places));
  std::vector<char> covered(nt);
  std::uint32_t counter = 0;
  std::uint64_t steps = 0;
  std::uint64_t peak_frames = 0;
  auto bytes = [&] {
    return n * 8 + on_stack.w.size() * 16 + stack.capacity() * 4 + peak_frames * sizeof(Frame);
  };
  auto visit = [&](std::uint32_t v) {
    number[v] = low[v] = ++counter;
    stack.push_back(v);
    on_stack.set(v);
    call.push_back({v, 0});
    peak_frames = std::max<std::uint64_t>(peak_frames, call.size());
  };
  for (std::uint64_t root = 0; root < n; ++root) {
    if (number[root] != 0) continue;
    visit(static_cast<std::uint32_t>(root));
    while (!call.empty()) {
      if ((++steps & 1023) == 0 && stop && stop->requested()) {
        *bytes_used = bytes();
        return std::nullopt;
      }
      const std::uint32_t v = call.back().v;
      store.load(v, words.data());
      layout.unpack(words.data(), m.data());
      bool descended = false;
      for (auto t = static_cast<int>(call.back().next_t); t < net.transitions; ++t) {
        if (!net.enabled(t, m.data())) continue;
        next = words;
        for (auto [p, d] : net.delta[static_cast<std::size_t>(t)]) {
          layout.set(next.data(), p, m[static_cast<std::size_t>(p)] + d);
        }
        const auto w = static_cast<std::uint32_t>(store.find(next.data()));
        call.back().next_t = static_cast<std::uint32_t>(t) + 1;
        if (number[w] == 0) {
          visit(w);
          descended = true;
          break;
        }
        if (on_stack.get(w)) {
          low[v] = std::min(low[v], number[w]);
        } else {
          exits.set(v);
        }
      }
      if (descended) continue;
      if (low[v] == number[v]) {  // v roots a component: pop it, check it if it is bottom
        const auto first = std::find(stack.rbegin(), stack.rend(), v).base() - 1;
        bool bottom = true;
        for (auto it = first; it != stack.end(); ++it) bottom = bottom && !exits.get(*it);
        if (bottom) {
          std::fill(covered.begin(), covered.end(), 0);
          for (auto it = first; it != stack.end(); ++it) {
            store.load(*it, words.data());
            layout.unpack(words.data(), m.data());
            for (int t = 0; t < net.transitions; ++t) {
              if (net.enabled(t, m.data())) covered[static_cast<std::size_t>(t)] = 1;
            }
          }
          if (std::find(covered.begin(), covered.end(), 0) != covered.end()) {
            *bytes_used = bytes();
            return false;
          }
        }
        for (auto it = first; it != stack.end(); ++it) on_stack.clear(*it);
        stack.erase(first, stack.end());
      }
      call.pop_back();
      if (!call.empty()) {
        const std::uint32_t u = call.back().v;
        low[u] = std::min(low[u], low[v]);
        if (!on_stack.get(v)) exits.set(u);
      }
    }
  }
  *bytes_used = bytes();
  return true;
}

}  // namespace flotilla::spn
