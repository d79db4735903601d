// The dining-philosophers family and the PNML writer (see pt_generators.h).
#include "engine/spn/pt_generators.h"

#include <map>
#include <sstream>
#include <stdexcept>

#include "engine/core/xml_escape.h"

namespace flotilla::spn {

PtNet dining_philosophers(int n) {
  if (n < 2 || n > 100'000) throw std::invalid_argument("dining_philosophers: n must be 2..100000");
  PtNet net;
  net.name = "Philosophers-PT-" +
             std::string(6 - std::min<std::size_t>(6, std::to_string(n).size()), '0') +
             std::to_string(n);
  auto place = [&](const std::string& id, int tokens) {
    net.places.push_back(id);
    net.initial.push_back(tokens);
    return static_cast<int>(net.places.size()) - 1;
  };
  std::vector<int> think, fork, catch1, catch2, eat;
  for (int i = 1; i <= n; ++i) think.push_back(place("Think_" + std::to_string(i), 1));
  for (int i = 1; i <= n; ++i) fork.push_back(place("Fork_" + std::to_string(i), 1));
  for (int i = 1; i <= n; ++i) catch1.push_back(place("Catch1_" + std::to_string(i), 0));
  for (int i = 1; i <= n; ++i) catch2.push_back(place("Catch2_" + std::to_string(i), 0));
  for (int i = 1; i <= n; ++i) eat.push_back(place("Eat_" + std::to_string(i), 0));
  auto transition = [&](const std::string& id, const std::vector<int>& pre,
                        const std::vector<int>& post) {
    PtTransition t;
    t.id = id;
    for (int p : pre) t.pre.push_back({p, 1});
    for (int p : post) t.post.push_back({p, 1});
    net.transitions.push_back(std::move(t));
  };
  for (int k = 0; k < n; ++k) {
    const std::string i = std::to_string(k + 1);
    const int left = fork[static_cast<std::size_t>((k + n - 1) % n)];
    const int right = fork[static_cast<std::size_t>(k)];
    const auto ki = static_cast<std::size_t>(k);
    transition("FF1a_" + i, {think[ki], left}, {catch1[ki]});
    transition("FF1b_" + i, {think[ki], right}, {catch2[ki]});
    transition("FF2a_" + i, {catch1[ki], right}, {eat[ki]});
    transition("FF2b_" + i, {catch2[ki], left}, {eat[ki]});
    transition("End_" + i, {eat[ki]}, {think[ki], right, left});
  }
  return net;
}

std::string write_pnml(const PtNet& net) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n"
      << "<pnml xmlns=\"http://www.pnml.org/version-2009/grammar/pnml\">\n"
      << "  <net id=\"" << xml_escape(net.name)
      << "\" type=\"http://www.pnml.org/version-2009/grammar/ptnet\">\n"
      << "    <page id=\"page0\">\n";
  for (std::size_t p = 0; p < net.places.size(); ++p) {
    out << "      <place id=\"" << xml_escape(net.places[p]) << "\">";
    if (net.initial[p] != 0) {
      out << "<initialMarking><text>" << net.initial[p] << "</text></initialMarking>";
    }
    out << "</place>\n";
  }
  for (const PtTransition& t : net.transitions) {
    out << "      <transition id=\"" << xml_escape(t.id) << "\"/>\n";
  }
  int arc = 0;
  auto write_arcs = [&](const std::string& from_prefix, const std::vector<PtArc>& arcs,
                        const std::string& transition, bool into_transition) {
    std::map<int, int> weight;  // one arc per pair, weights added
    for (const PtArc& a : arcs) weight[a.place] += a.weight;
    for (auto [p, w] : weight) {
      const std::string& place = net.places[static_cast<std::size_t>(p)];
      out << "      <arc id=\"" << from_prefix << ++arc << "\" source=\""
          << xml_escape(into_transition ? place : transition) << "\" target=\""
          << xml_escape(into_transition ? transition : place) << "\"";
      if (w == 1) {
        out << "/>\n";
      } else {
        out << "><inscription><text>" << w << "</text></inscription></arc>\n";
      }
    }
  };
  for (const PtTransition& t : net.transitions) {
    write_arcs("a", t.pre, t.id, true);
    write_arcs("a", t.post, t.id, false);
  }
  out << "    </page>\n  </net>\n</pnml>\n";
  return out.str();
}

}  // namespace flotilla::spn
