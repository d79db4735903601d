// Plan -> P/T net -> PNML (pnml_export.h). A guard `>= n G` needs n tokens and gives back those the
// firing does not move (a read arc); `take n G` / `consume n G` remove n from the first input place
// (R11 takes in `from:` order, so the plan must guard at least that many there); `take` and `add`
// put n tokens into the output place. Input events are dropped: the P/T net fires whenever a
// transition has its tokens, as if the environment always sent the event.
#include "engine/verify/pnml_export.h"

#include <map>

#include "engine/core/xml_escape.h"

namespace flotilla::verify {
namespace {

using spn::Criterion;

void not_fit(DiagnosticSink& sink, const SourceLocation& where, const std::string& what) {
  sink.error(where, what + "; the plan does not fit a P/T net (plan export --pnml)",
             "only plans without sub-missions, tasks and mission commands, whose requirements "
             "are `>= n G`, `take n G`, `consume n G` and `add n G`, export to PNML");
}

}  // namespace

std::optional<spn::PtNet> plan_as_pt_net(const spn::PlanLibrary& library, DiagnosticSink& sink) {
  const spn::PlanModel& plan = library.root();
  const spn::EventCatalogue& cat = *library.catalogue;
  const std::size_t errors_before = sink.diagnostics().size();
  if (!plan.tasks.empty()) {
    SourceLocation w{plan.path, 1, 1};
    not_fit(sink, w, "plan '" + plan.name + "' has tasks");
  }
  spn::PtNet net;
  net.name = plan.name;
  for (const spn::PlaceSpec& p : plan.places) {
    net.places.push_back("p_" + p.name);
    net.initial.push_back(p.is_start ? 1 : 0);  // the start place's one generic token (R1)
    if (!p.submissions.empty())
      not_fit(sink, p.submissions.front().where, "place '" + p.name + "' starts a sub-mission");
    for (const spn::OutputEventSpec& o : p.outputs) {
      const spn::Builtin b = cat.at(o.class_id).builtin;
      if (b == spn::Builtin::kAbortMission || b == spn::Builtin::kCompleteMission) {
        not_fit(sink, o.where, "place '" + p.name + "' sends " + cat.at(o.class_id).name);
      }
    }
  }
  for (const spn::TransitionSpec& t : plan.transitions) {
    std::map<int, int> need;  // per input place: tokens the guards ask for
    for (const spn::InEdge& e : t.in_edges) {
      for (const spn::InRequirement& r : e.requirements) {
        if (r.op == spn::InOp::kNone) continue;
        if (r.op != spn::InOp::kAtLeast || r.criterion != Criterion::kGeneric) {
          not_fit(sink, e.where,
                  "requirement '" + spn::to_string(r) + "' of transition '" + t.name +
                      "' is not `>= n G`");
          continue;
        }
        need[e.place] = std::max(need[e.place], r.count);
      }
    }
    int removed = 0;
    std::map<int, int> produce;
    for (const spn::OutEdge& e : t.out_edges) {
      for (const spn::OutRequirement& r : e.requirements) {
        if (r.all || r.criterion != Criterion::kGeneric) {
          not_fit(sink, e.where,
                  "requirement '" + spn::to_string(r) + "' of transition '" + t.name +
                      "' is not a fixed count of G");
          continue;
        }
        if (r.action != spn::OutAction::kAdd) removed += r.count;
        if (r.action != spn::OutAction::kConsume) produce[e.place] += r.count;
      }
    }
    spn::PtTransition pt;
    pt.id = "t_" + t.name;
    const int first = t.in_places.empty() ? -1 : t.in_places.front();
    if (removed > 0 && (first < 0 || need[first] < removed)) {
      not_fit(sink, t.where,
              "transition '" + t.name + "' takes " + std::to_string(removed) +
                  " G but its first input place guards fewer (`>= " + std::to_string(removed) +
                  " G` there makes the count fixed)");
    }
    for (int q : t.in_places) {
      const int in = need[q];
      if (in > 0) pt.pre.push_back({q, in});
      const int back = in - (q == first ? removed : 0);
      if (back > 0) produce[q] += back;
    }
    for (const auto& [q, n] : produce) pt.post.push_back({q, n});
    net.transitions.push_back(std::move(pt));
  }
  if (sink.diagnostics().size() != errors_before) return std::nullopt;
  return net;
}

std::string to_pnml(const spn::PtNet& net) {
  std::string s =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<pnml xmlns=\"http://www.pnml.org/version-2009/grammar/pnml\">\n";
  s += "  <net id=\"" + xml_escape(net.name) +
       "\" type=\"http://www.pnml.org/version-2009/grammar/ptnet\">\n";
  s += "    <name><text>" + xml_escape(net.name) + "</text></name>\n";
  s += "    <page id=\"page0\">\n";
  for (std::size_t p = 0; p < net.places.size(); ++p) {
    s += "      <place id=\"" + xml_escape(net.places[p]) + "\"><name><text>" +
         xml_escape(net.places[p].substr(2)) + "</text></name>";
    if (net.initial[p] > 0) {
      s += "<initialMarking><text>" + std::to_string(net.initial[p]) + "</text></initialMarking>";
    }
    s += "</place>\n";
  }
  int arc = 0;
  auto arc_text = [&](const std::string& from, const std::string& to, int weight) {
    std::string a = "      <arc id=\"a" + std::to_string(++arc) + "\" source=\"" +
                    xml_escape(from) + "\" target=\"" + xml_escape(to) + "\">";
    if (weight != 1) a += "<inscription><text>" + std::to_string(weight) + "</text></inscription>";
    return a + "</arc>\n";
  };
  std::string arcs;
  for (const spn::PtTransition& t : net.transitions) {
    s += "      <transition id=\"" + xml_escape(t.id) + "\"><name><text>" +
         xml_escape(t.id.substr(2)) + "</text></name></transition>\n";
    for (const spn::PtArc& a : t.pre) {
      arcs += arc_text(net.places[static_cast<std::size_t>(a.place)], t.id, a.weight);
    }
    for (const spn::PtArc& a : t.post) {
      arcs += arc_text(t.id, net.places[static_cast<std::size_t>(a.place)], a.weight);
    }
  }
  s += arcs;
  s += "    </page>\n  </net>\n</pnml>\n";
  return s;
}

}  // namespace flotilla::verify
