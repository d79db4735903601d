// Explicit-state reachability of P/T nets: breadth-first over markings (hashed), then Tarjan's SCCs
// for liveness. Markings are dense vectors of token counts.
#include <algorithm>
#include <map>
#include <unordered_map>

#include "engine/spn/pt_net.h"

namespace flotilla::spn {
namespace {

struct MarkingHash {
  std::size_t operator()(const std::vector<int>& m) const {
    std::uint64_t h = 1469598103934665603ULL;
    for (int v : m) {
      h ^= static_cast<std::uint64_t>(static_cast<std::uint32_t>(v));
      h *= 1099511628211ULL;
    }
    return static_cast<std::size_t>(h);
  }
};

// Pre and post of a transition merged per place (several arcs between one pair add up).
struct DenseTransition {
  std::vector<std::pair<int, int>> pre;    // (place, weight)
  std::vector<std::pair<int, int>> delta;  // (place, post - pre), non-zero only
};

std::vector<DenseTransition> densify(const PtNet& net) {
  std::vector<DenseTransition> out;
  for (const PtTransition& t : net.transitions) {
    std::map<int, int> pre, delta;
    for (const PtArc& a : t.pre) {
      pre[a.place] += a.weight;
      delta[a.place] -= a.weight;
    }
    for (const PtArc& a : t.post) delta[a.place] += a.weight;
    DenseTransition d;
    d.pre.assign(pre.begin(), pre.end());
    for (auto [p, v] : delta) {
      if (v != 0) d.delta.emplace_back(p, v);
    }
    out.push_back(std::move(d));
  }
  return out;
}

bool enabled(const DenseTransition& t, const std::vector<int>& m) {
  for (auto [p, w] : t.pre) {
    if (m[static_cast<std::size_t>(p)] < w) return false;
  }
  return true;
}

}  // namespace

PtAnalysis analyse(const PtNet& net, std::uint64_t max_states) {
  PtAnalysis r;
  const auto dense = densify(net);
  const std::size_t nt = dense.size();
  std::vector<std::vector<int>> markings{net.initial};
  std::unordered_map<std::vector<int>, std::uint32_t, MarkingHash> index{{net.initial, 0}};
  std::vector<std::vector<std::uint32_t>> succ;  // successor states per state
  std::vector<std::vector<char>> fires_here;     // transitions enabled per state (for liveness)
  std::vector<char> fired(nt, 0);
  std::vector<char> stable(net.places.size(), 1);
  bool complete = true;
  for (std::size_t s = 0; s < markings.size(); ++s) {
    const std::vector<int> m = markings[s];
    int total = 0;
    for (std::size_t p = 0; p < m.size(); ++p) {
      r.max_tokens_in_place = std::max(r.max_tokens_in_place, m[p]);
      total += m[p];
      if (m[p] != net.initial[p]) stable[p] = 0;
    }
    r.max_tokens_per_marking = std::max(r.max_tokens_per_marking, total);
    succ.emplace_back();
    fires_here.emplace_back(nt, 0);
    bool any = false;
    for (std::size_t t = 0; t < nt; ++t) {
      if (!enabled(dense[t], m)) continue;
      any = true;
      fired[t] = 1;
      fires_here[s][t] = 1;
      ++r.edges;
      std::vector<int> next = m;
      for (auto [p, d] : dense[t].delta) next[static_cast<std::size_t>(p)] += d;
      auto [it, fresh] = index.emplace(next, static_cast<std::uint32_t>(markings.size()));
      if (fresh) {
        if (markings.size() >= max_states) {
          complete = false;
          index.erase(it);
          continue;
        }
        markings.push_back(std::move(next));
      }
      succ[s].push_back(it->second);
    }
    if (!any) r.deadlock = true;
  }
  r.complete = complete;
  r.states = markings.size();
  r.one_safe = r.max_tokens_in_place <= 1;
  r.quasi_live = std::all_of(fired.begin(), fired.end(), [](char f) { return f != 0; });
  r.stable_marking = std::any_of(stable.begin(), stable.end(), [](char f) { return f != 0; });

  // Liveness: every bottom strongly connected component enables every transition (iterative
  // Tarjan over the reachability graph).
  const std::size_t n = markings.size();
  std::vector<std::int64_t> low(n, -1), num(n, -1);
  std::vector<std::uint32_t> comp(n, 0), stack;
  std::vector<char> on_stack(n, 0);
  std::uint32_t n_comp = 0;
  std::int64_t counter = 0;
  std::vector<std::pair<std::uint32_t, std::size_t>> call;
  for (std::uint32_t root = 0; root < n; ++root) {
    if (num[root] >= 0) continue;
    call.emplace_back(root, 0);
    while (!call.empty()) {
      auto& [v, i] = call.back();
      if (i == 0 && num[v] < 0) {
        num[v] = low[v] = counter++;
        stack.push_back(v);
        on_stack[v] = 1;
      }
      if (i < succ[v].size()) {
        const std::uint32_t w = succ[v][i++];
        if (num[w] < 0) {
          call.emplace_back(w, 0);
        } else if (on_stack[w]) {
          low[v] = std::min(low[v], num[w]);
        }
        continue;
      }
      if (low[v] == num[v]) {
        for (;;) {
          const std::uint32_t w = stack.back();
          stack.pop_back();
          on_stack[w] = 0;
          comp[w] = n_comp;
          if (w == v) break;
        }
        ++n_comp;
      }
      const std::uint32_t done = v;
      call.pop_back();
      if (!call.empty()) low[call.back().first] = std::min(low[call.back().first], low[done]);
    }
  }
  std::vector<char> bottom(n_comp, 1);
  std::vector<std::vector<char>> covers(n_comp, std::vector<char>(nt, 0));
  for (std::uint32_t v = 0; v < n; ++v) {
    for (std::uint32_t w : succ[v]) {
      if (comp[w] != comp[v]) bottom[comp[v]] = 0;
    }
    for (std::size_t t = 0; t < nt; ++t) covers[comp[v]][t] |= fires_here[v][t];
  }
  r.live = complete;
  for (std::uint32_t c = 0; c < n_comp; ++c) {
    if (!bottom[c]) continue;
    for (std::size_t t = 0; t < nt; ++t) r.live = r.live && covers[c][t];
  }
  return r;
}

}  // namespace flotilla::spn
