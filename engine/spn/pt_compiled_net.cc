// Builds PtCompiledNet from an imported net (several arcs between one pair add up).
#include "engine/spn/pt_compiled_net.h"

#include <algorithm>
#include <map>

namespace flotilla::spn {

PtCompiledNet compile_pt_net(const PtNet& net) {
  PtCompiledNet c;
  c.places = static_cast<int>(net.places.size());
  c.transitions = static_cast<int>(net.transitions.size());
  c.initial = net.initial;
  const auto np = static_cast<std::size_t>(c.places);
  c.consumers.resize(np);
  c.producers.resize(np);
  std::vector<std::vector<int>> decreasers(np);
  for (std::size_t t = 0; t < net.transitions.size(); ++t) {
    std::map<int, int> pre, delta;
    for (const PtArc& a : net.transitions[t].pre) {
      pre[a.place] += a.weight;
      delta[a.place] -= a.weight;
    }
    for (const PtArc& a : net.transitions[t].post) delta[a.place] += a.weight;
    PtCompiledNet::Arcs pre_arcs(pre.begin(), pre.end());
    PtCompiledNet::Arcs delta_arcs;
    for (auto [p, d] : delta) {
      if (d == 0) continue;
      delta_arcs.emplace_back(p, d);
      if (d > 0) c.producers[static_cast<std::size_t>(p)].push_back(static_cast<int>(t));
      if (d < 0) decreasers[static_cast<std::size_t>(p)].push_back(static_cast<int>(t));
    }
    for (auto [p, w] : pre_arcs) {
      c.consumers[static_cast<std::size_t>(p)].emplace_back(static_cast<int>(t), w);
    }
    c.pre.push_back(std::move(pre_arcs));
    c.delta.push_back(std::move(delta_arcs));
  }
  c.interferes.resize(static_cast<std::size_t>(c.transitions));
  for (int t = 0; t < c.transitions; ++t) {
    std::vector<int>& out = c.interferes[static_cast<std::size_t>(t)];
    for (auto [p, w] : c.pre[static_cast<std::size_t>(t)]) {
      for (int u : decreasers[static_cast<std::size_t>(p)]) out.push_back(u);
    }
    for (auto [p, d] : c.delta[static_cast<std::size_t>(t)]) {
      if (d >= 0) continue;
      for (auto [u, w] : c.consumers[static_cast<std::size_t>(p)]) out.push_back(u);
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    out.erase(std::remove(out.begin(), out.end(), t), out.end());
  }
  return c;
}

}  // namespace flotilla::spn
