// Writing, reading and replaying counterexample files (trace_file.h). The file is JSON (read back
// with the strict YAML reader, so every problem has a line and column).
#include "engine/verify/trace_file.h"

#include "engine/core/yaml_reader.h"
#include "engine/spn/value.h"

namespace flotilla::verify {
namespace {

std::string boat_list(const std::vector<spn::ProxyId>& proxies) {
  std::string s = "[";
  for (std::size_t i = 0; i < proxies.size(); ++i) {
    if (i) s += ", ";
    s += spn::json_quote(boat_name(proxies[i]));
  }
  return s + "]";
}

std::optional<EnvironmentStep> read_step(const YamlValue& v, const spn::PlanLibrary& library,
                                         int boats, DiagnosticSink& sink) {
  MapReader m(v, sink, "step");
  if (!m.ok()) return std::nullopt;
  EnvironmentStep step;
  if (m.has("advance_to")) {
    step.kind = EnvironmentStep::Kind::kTimer;
    const auto t = m.get("advance_to").as_double(sink, "step.advance_to", Bounds::non_negative());
    m.finish();
    if (!t) return std::nullopt;
    step.time_s = *t;
    return step;
  }
  const YamlValue cls = m.required("event");
  const auto name = cls.defined() ? cls.as_string(sink, "step.event") : std::nullopt;
  const long long cause = m.optional_int("cause", Bounds::non_negative(), 0);
  const YamlValue proxies = m.get("proxies");
  const YamlValue fields = m.get("fields");
  m.finish();
  if (!name) return std::nullopt;
  const spn::ClassId id = library.catalogue->find(*name);
  if (id < 0 || library.catalogue->at(id).direction != spn::EventDirection::kInput) {
    sink.error(cls.where(), "step.event: '" + *name + "' is not an input event class");
    return std::nullopt;
  }
  step.event.class_name = *name;
  step.event.cause = static_cast<spn::OutputId>(cause);
  if (proxies.defined()) {
    for (const YamlValue& p : proxies.elements(sink, "step.proxies")) {
      const auto b = p.as_string(sink, "step.proxies");
      if (!b) continue;
      int index = -1;
      for (int i = 0; i < boats; ++i) {
        if (*b == boat_name(i)) index = i;
      }
      if (index < 0) {
        sink.error(p.where(), "step.proxies: unknown boat '" + *b + "' (the trace has " +
                                  std::to_string(boats) + " boats, boat0..boat" +
                                  std::to_string(boats - 1) + ")");
        continue;
      }
      step.event.relevant_proxies.push_back(index);
    }
  }
  if (fields.defined()) {
    if (!fields.is_map()) {
      sink.error(fields.where(), "step.fields must be a mapping of field names to values");
      return std::nullopt;
    }
    const spn::EventClass& ec = library.catalogue->at(id);
    for (const auto& kv : fields.node()) {
      const YamlValue key(kv.first, std::make_shared<const std::string>(fields.path()));
      const YamlValue value(kv.second, std::make_shared<const std::string>(fields.path()));
      const std::string field = kv.first.as<std::string>();
      const spn::FieldSpec* f = ec.field(field);
      if (!f) {
        sink.error(key.where(), "step.fields: " + ec.name + " has no field '" + field + "'");
        continue;
      }
      auto parsed = spn::parse_constant(value, f->type, sink, "step.fields." + field);
      if (parsed) step.event.fields[field] = *parsed;
    }
  }
  return step;
}

}  // namespace

std::string write_trace(const spn::PlanLibrary& library, const TraceFile& trace) {
  (void)library;
  std::string s = "{\n  \"flotilla_counterexample\": 1,\n";
  s += "  \"plan\": " + spn::json_quote(trace.plan) + ",\n";
  s += "  \"boats\": " + std::to_string(trace.boats) + ",\n";
  s += "  \"property\": " + spn::json_quote(trace.property) + ",\n";
  s += "  \"summary\": " + spn::json_quote(trace.summary) + ",\n";
  s += "  \"steps\": [";
  for (std::size_t i = 0; i < trace.steps.size(); ++i) {
    const EnvironmentStep& st = trace.steps[i];
    s += i ? ",\n    " : "\n    ";
    if (st.kind == EnvironmentStep::Kind::kTimer) {
      s += "{\"advance_to\": " + spn::format_double(st.time_s) + "}";
      continue;
    }
    s += "{\"event\": " + spn::json_quote(st.event.class_name);
    if (st.event.cause != 0) s += ", \"cause\": " + std::to_string(st.event.cause);
    s += ", \"proxies\": " + boat_list(st.event.relevant_proxies);
    if (!st.event.fields.empty()) {
      s += ", \"fields\": {";
      bool first = true;
      for (const auto& [name, value] : st.event.fields) {
        if (!first) s += ", ";
        first = false;
        s += spn::json_quote(name) + ": " +
             spn::to_json(value, [](spn::ProxyId p) { return boat_name(p); });
      }
      s += "}";
    }
    s += "}";
  }
  s += trace.steps.empty() ? "],\n" : "\n  ],\n";
  s += "  \"marking\": [";
  for (std::size_t i = 0; i < trace.marking.size(); ++i) {
    s += i ? ",\n    " : "\n    ";
    s += spn::json_quote(trace.marking[i]);
  }
  s += trace.marking.empty() ? "]\n}\n" : "\n  ]\n}\n";
  return s;
}

std::optional<TraceFile> read_trace(const std::string& text, const std::string& path,
                                    const spn::PlanLibrary& library, DiagnosticSink& sink) {
  YamlValue root;
  try {
    root = load_yaml_text(text, path);
  } catch (const LoadError& e) {
    for (const Diagnostic& d : e.diagnostics()) sink.add(d);
    return std::nullopt;
  }
  MapReader m(root, sink, "counterexample");
  if (!m.ok()) return std::nullopt;
  TraceFile t;
  const auto version = m.required_int("flotilla_counterexample");
  if (version && *version != 1) {
    sink.error(m.get("flotilla_counterexample").where(),
               "flotilla_counterexample: version " + std::to_string(*version) +
                   " is not supported (this flotilla reads version 1)");
  }
  t.plan = m.optional_string("plan", "");
  t.boats = static_cast<int>(m.optional_int("boats", Bounds::in(1, 16), 1));
  t.property = m.optional_string("property", "");
  t.summary = m.optional_string("summary", "");
  const YamlValue steps = m.required("steps");
  const YamlValue marking = m.get("marking");
  m.finish();
  if (steps.defined()) {
    for (const YamlValue& s : steps.elements(sink, "steps")) {
      auto step = read_step(s, library, t.boats, sink);
      if (step) t.steps.push_back(std::move(*step));
    }
  }
  if (marking.defined()) {
    for (const YamlValue& line : marking.elements(sink, "marking")) {
      auto l = line.as_string(sink, "marking");
      if (l) t.marking.push_back(*l);
    }
  }
  if (sink.has_errors()) return std::nullopt;
  return t;
}

ReplayResult replay_trace(std::shared_ptr<const spn::PlanLibrary> library, const TraceFile& trace) {
  VerifyOptions options;
  options.boats = trace.boats;
  spn::Runtime rt = make_runtime(library, options);
  ReplayResult out;
  for (const EnvironmentStep& st : trace.steps) {
    out.step_text.push_back(describe_step(*library, rt.snapshot(), st));
    apply_step(rt, st);
  }
  out.marking = marking_lines(rt);
  out.matches = out.marking == trace.marking;
  out.records_jsonl = rt.records_jsonl();
  return out;
}

}  // namespace flotilla::verify
