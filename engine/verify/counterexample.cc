// Counterexample text and drawings (counterexample.h): the path is replayed on a fresh runtime, so
// what is printed and drawn is what the runtime does, step by step.
#include "engine/verify/counterexample.h"

#include <set>

#include "engine/core/xml_escape.h"
#include "engine/spn/dot_export.h"

namespace flotilla::verify {
namespace {

std::vector<EnvironmentStep> full_path(const StateSpace& space, const PropertyResult& result) {
  return steps_to(space, result.node, result.edge);
}

std::string dot_quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\l";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

}  // namespace

bool has_counterexample(const PropertyResult& result) {
  return result.verdict == Verdict::kFails && result.node >= 0;
}

std::vector<std::string> marking_lines(const spn::Runtime& runtime) {
  std::vector<std::string> out;
  const spn::PlanLibrary& lib = runtime.library();
  const spn::RuntimeState state = runtime.snapshot();
  for (const spn::InstanceState& s : state.instances) {
    if (s.status == spn::InstanceStatus::kRetired) continue;
    const spn::PlanModel& plan = lib.plans[static_cast<std::size_t>(s.plan)];
    const std::string name = plan.name + "#" + std::to_string(s.id);
    if (s.status != spn::InstanceStatus::kRunning) {
      out.push_back(name + ": " + spn::to_string(s.status));
    }
    for (std::size_t p = 0; p < plan.places.size(); ++p) {
      const std::string text = runtime.marking_text(s.id, plan.places[p].name);
      if (text.empty()) continue;
      std::string line = name;
      line += "/";
      line += plan.places[p].name;
      line += ": ";
      line += text;
      out.push_back(std::move(line));
    }
  }
  return out;
}

Counterexample counterexample_of(const StateSpace& space, const PropertyResult& result) {
  Counterexample cx;
  if (!has_counterexample(result)) return cx;
  spn::Runtime rt = make_runtime(space.library, space.options);
  for (const EnvironmentStep& step : full_path(space, result)) {
    cx.step_text.push_back(describe_step(*space.library, rt.state(), step));
    cx.steps.push_back(step);
    apply_step(rt, step);
  }
  cx.marking = marking_lines(rt);
  return cx;
}

std::string counterexample_text(const Counterexample& cx) {
  std::string s = "  counterexample, " + std::to_string(cx.steps.size()) +
                  " steps from the initial marking (boats joined, mission started):\n";
  for (std::size_t i = 0; i < cx.step_text.size(); ++i) {
    s += "    " + std::to_string(i + 1) + ". " + cx.step_text[i] + "\n";
  }
  s += "  marking reached:\n";
  for (const std::string& m : cx.marking) s += "    " + m + "\n";
  return s;
}

std::string counterexample_dot(const StateSpace& space, const PropertyResult& result) {
  const spn::PlanLibrary& lib = *space.library;
  std::set<int> plans;
  for (auto [plan, place] : result.places) plans.insert(plan);
  for (auto [plan, t] : result.transitions) plans.insert(plan);
  const int plan = plans.size() == 1 ? *plans.begin() : 0;
  spn::DotMarking marking;
  bool with_marking = false;
  if (has_counterexample(result)) {
    spn::Runtime rt = make_runtime(space.library, space.options);
    for (const EnvironmentStep& step : full_path(space, result)) apply_step(rt, step);
    // The newest live instance of the drawn plan (the root's instance 1 for the root plan).
    const spn::RuntimeState state = rt.snapshot();
    spn::InstanceId inst = 0;
    for (const spn::InstanceState& s : state.instances) {
      if (s.plan == plan && s.status != spn::InstanceStatus::kRetired) inst = s.id;
    }
    if (plan == 0) inst = 1;
    if (inst != 0) {
      marking = spn::marking_of(rt, inst);
      with_marking = true;
    }
  }
  std::string dot = spn::to_dot(lib, plan, with_marking ? &marking : nullptr);
  std::string extra;
  std::set<int> red;
  for (auto [pl, place] : result.places) {
    if (pl == plan) red.insert(place);
  }
  // Without a named place (a deadlock, a non-effective marking) every marked place is the offence.
  if (red.empty() && result.transitions.empty()) {
    for (const auto& [place, tokens] : marking) {
      if (!tokens.empty()) red.insert(place);
    }
  }
  for (int p : red) {
    extra += "  p" + std::to_string(p) + " [color=red, penwidth=4];\n";
  }
  for (auto [pl, t] : result.transitions) {
    if (pl == plan) {
      extra += "  t" + std::to_string(t) +
               " [color=red, penwidth=4, style=\"filled,dashed\", fillcolor=\"#fde0e0\"];\n";
    }
  }
  extra +=
      "  labelloc=t;\n  label=" +
      dot_quoted(result.name + " " + to_string(result.verdict) + ": " + result.summary + "\n") +
      ";\n";
  const auto end = dot.rfind('}');
  dot.insert(end, extra);
  return dot;
}

}  // namespace flotilla::verify
