// Plan file parsing: YAML -> PlanModel for the root plan and its included sub-missions; name
// resolution, type checks and derived indices. Structural checks live in plan_validator.cc.
#include "engine/spn/plan_loader.h"

#include <limits>
#include <set>

#include "engine/core/file_io.h"
#include "engine/core/yaml_reader.h"

namespace flotilla::spn {
namespace {

using Entry = std::pair<YamlValue, YamlValue>;

std::vector<Entry> map_entries(const YamlValue& v, DiagnosticSink& sink, const std::string& what) {
  std::vector<Entry> out;
  if (v.is_null()) return out;
  if (!v.is_map()) {
    sink.error(v.where(), what + " must be a mapping");
    return out;
  }
  auto path = std::make_shared<const std::string>(v.path());
  for (auto it = v.node().begin(); it != v.node().end(); ++it) {
    out.emplace_back(YamlValue(it->first, path), YamlValue(it->second, path));
  }
  return out;
}

std::string scalar_or_empty(const YamlValue& v) {
  return v.is_scalar() ? v.node().Scalar() : "";
}

class Loader {
 public:
  Loader(std::shared_ptr<const EventCatalogue> catalogue, DiagnosticSink& sink,
         const LoadOptions& options)
      : catalogue_(std::move(catalogue)), sink_(sink), options_(options) {
    library_ = std::make_shared<PlanLibrary>();
    library_->catalogue = catalogue_;
    if (!options_.read_file) options_.read_file = [](const std::string& p) { return read_file(p); };
  }

  std::shared_ptr<const PlanLibrary> run(const std::optional<std::string>& text,
                                         const std::string& path) {
    const std::size_t errors_before = error_count();
    if (text) {
      load_text(*text, path);
    } else {
      load_file(path, SourceLocation{path, 0, 0});
    }
    if (error_count() == errors_before) check_sub_mission_variables();
    if (error_count() == errors_before) {
      for (std::size_t i = 0; i < library_->plans.size(); ++i) {
        validate_plan(*library_, static_cast<int>(i), sink_);
      }
    }
    if (error_count() != errors_before) return nullptr;
    return library_;
  }

 private:
  std::size_t error_count() const {
    std::size_t n = 0;
    for (const Diagnostic& d : sink_.diagnostics()) n += d.severity == Severity::kError;
    return n;
  }

  // Returns the plan index, or -1 when it could not be read.
  int load_file(const std::string& path, const SourceLocation& from) {
    if (std::find(stack_.begin(), stack_.end(), path) != stack_.end()) {
      sink_.error(from,
                  "sub-mission '" + path + "' includes itself (cycle: " + cycle_text(path) + ")");
      return -1;
    }
    if (auto it = loaded_.find(path); it != loaded_.end()) return it->second;
    if (static_cast<int>(stack_.size()) >= options_.max_include_depth) {
      sink_.error(from, "sub-missions nested deeper than " +
                            std::to_string(options_.max_include_depth) + " plans");
      return -1;
    }
    auto text = options_.read_file(path);
    if (!text) {
      sink_.error(from, "cannot read plan file '" + path + "'");
      return -1;
    }
    return load_text(*text, path);
  }

  std::string cycle_text(const std::string& path) const {
    std::string s;
    bool on = false;
    for (const std::string& p : stack_) {
      if (p == path) on = true;
      if (on) s += p + " -> ";
    }
    return s + path;
  }

  int load_text(const std::string& text, const std::string& path) {
    std::optional<YamlValue> root;
    try {
      root.emplace(load_yaml_text(text, path));
    } catch (const LoadError& e) {
      for (const Diagnostic& d : e.diagnostics()) sink_.add(d);
      return -1;
    }
    const int index = static_cast<int>(library_->plans.size());
    library_->plans.emplace_back();
    loaded_[path] = index;
    stack_.push_back(path);
    PlanModel model = parse_plan(*root, path);
    stack_.pop_back();
    library_->plans[static_cast<std::size_t>(index)] = std::move(model);
    return index;
  }

  PlanModel parse_plan(const YamlValue& root, const std::string& path) {
    PlanModel plan;
    plan.path = path;
    MapReader m(root, sink_, "plan");
    if (!m.ok()) return plan;
    YamlValue version = m.required("flotilla_plan");
    if (version.defined()) {
      if (auto v = version.as_int(sink_, "flotilla_plan (format version)")) {
        if (*v != kPlanFormatVersion) {
          sink_.error(version.where(), "unsupported plan format version " + std::to_string(*v) +
                                           " (this build reads version " +
                                           std::to_string(kPlanFormatVersion) + ")");
        }
      }
    }
    plan.name = m.required_string("name").value_or("");
    plan.description = m.optional_string("description", "");
    parse_tasks(m.get("tasks"), plan);
    parse_variables(m.get("variables"), plan);
    YamlValue places = m.required("places");
    if (places.defined()) {
      for (const YamlValue& p : places.elements(sink_, "places")) parse_place(p, plan);
    }
    YamlValue transitions = m.get("transitions");
    if (transitions.defined() && !transitions.is_null()) {
      for (const YamlValue& t : transitions.elements(sink_, "transitions"))
        parse_transition(t, plan);
    }
    YamlValue join = m.get("join_place");
    if (join.defined()) {
      if (auto name = join.as_string(sink_, "join_place")) {
        plan.join_place = resolve_place(plan, *name, join.where());
      }
    }
    m.finish();
    derive_indices(plan);
    return plan;
  }

  void parse_tasks(const YamlValue& v, PlanModel& plan) {
    if (!v.defined() || v.is_null()) return;
    for (const YamlValue& t : v.elements(sink_, "tasks")) {
      auto name = t.as_string(sink_, "task name");
      if (!name) continue;
      if (std::find(plan.tasks.begin(), plan.tasks.end(), *name) != plan.tasks.end()) {
        sink_.error(t.where(), "duplicate task '" + *name + "'");
        continue;
      }
      plan.tasks.push_back(*name);
    }
  }

  void parse_variables(const YamlValue& v, PlanModel& plan) {
    if (!v.defined()) return;
    for (auto& [key, value] : map_entries(v, sink_, "variables")) {
      VariableSpec var;
      var.name = scalar_or_empty(key);
      var.where = key.where();
      if (var.name.empty()) {
        sink_.error(key.where(), "variable names must be plain words");
        continue;
      }
      if (plan.find_variable(var.name) >= 0) {
        sink_.error(key.where(), "duplicate variable '" + var.name + "'");
        continue;
      }
      // (YAML::Node assignment writes into the document, so nodes are only ever constructed.)
      std::optional<MapReader> vm;
      if (value.is_map()) vm.emplace(value, sink_, "variable '" + var.name + "'");
      const YamlValue type_node = vm ? vm->required("type") : value;
      const YamlValue scope_node = vm ? vm->get("scope") : YamlValue();
      const YamlValue initial_node = vm ? vm->get("initial") : YamlValue();
      if (vm) vm->finish();
      if (!type_node.defined()) continue;
      auto type_text = type_node.as_string(sink_, "type of variable '" + var.name + "'");
      if (!type_text) continue;
      auto type = parse_type_name(*type_text);
      if (!type) {
        sink_.error(type_node.where(), "unknown variable type '" + *type_text + "'",
                    did_you_mean(*type_text, all_type_names()));
        continue;
      }
      var.type = *type;
      if (scope_node.defined()) {
        auto scope = read_choice<VariableScope>(
            scope_node, sink_, "scope of variable '" + var.name + "'", "variable scope",
            {{"local", VariableScope::kLocal},
             {"inherited", VariableScope::kInherited},
             {"global", VariableScope::kGlobal}});
        if (!scope) continue;
        var.scope = *scope;
      }
      if (initial_node.defined()) {
        if (var.scope == VariableScope::kInherited) {
          sink_.error(initial_node.where(), "inherited variable '" + var.name +
                                                "' takes its value from the parent plan "
                                                "and cannot have an initial value");
          continue;
        }
        var.initial = parse_constant(initial_node, var.type, sink_,
                                     "initial value of variable '" + var.name + "'");
      }
      if (var.scope == VariableScope::kGlobal) add_global(var);
      plan.variables.push_back(std::move(var));
    }
  }

  void add_global(const VariableSpec& var) {
    for (const VariableSpec& g : library_->globals) {
      if (g.name != var.name) continue;
      if (g.type != var.type) {
        sink_.error(var.where, "global variable '" + var.name + "' has type " +
                                   type_name(var.type) + " here but " + type_name(g.type) + " at " +
                                   g.where.path + ":" + std::to_string(g.where.line));
      }
      return;
    }
    auto& globals = library_->globals;
    auto pos = std::lower_bound(
        globals.begin(), globals.end(), var,
        [](const VariableSpec& a, const VariableSpec& b) { return a.name < b.name; });
    globals.insert(pos, var);
  }

  ClassId resolve_class(const YamlValue& node, EventDirection want) {
    auto name = node.as_string(sink_, "event class");
    if (!name) return -1;
    const ClassId id = catalogue_->find(*name);
    if (id < 0) {
      sink_.error(node.where(), "unknown event class '" + *name + "'",
                  did_you_mean(*name, catalogue_->names(want)));
      return -1;
    }
    if (catalogue_->at(id).direction != want) {
      sink_.error(node.where(),
                  want == EventDirection::kOutput
                      ? "'" + *name + "' is an input event; places send output events"
                      : "'" + *name + "' is an output event; transitions wait for input events");
      return -1;
    }
    return id;
  }

  std::optional<Markup> parse_markup(const YamlValue& v) {
    Markup mk;
    if (!v.defined()) return mk;
    MapReader m(v, sink_, "markup");
    if (!m.ok()) return std::nullopt;
    bool good = true;
    const std::size_t errors_before = error_count();
    mk.relevant_proxy = m.optional_choice<ProxyDisplay>("relevant_proxy", "proxy display",
                                                        {{"none", ProxyDisplay::kNone},
                                                         {"relevant", ProxyDisplay::kRelevant},
                                                         {"all", ProxyDisplay::kAll}})
                            .value_or(mk.relevant_proxy);
    mk.priority = static_cast<int>(m.optional_int(
        "priority", Bounds::in(std::numeric_limits<int>::min(), std::numeric_limits<int>::max()),
        0));
    mk.trigger =
        m.optional_choice<InitiativeTrigger>("trigger", "trigger",
                                             {{"never", InitiativeTrigger::kNever},
                                              {"timeout", InitiativeTrigger::kTimeout},
                                              {"immediately", InitiativeTrigger::kImmediately}})
            .value_or(mk.trigger);
    // A timeout is a time of the run: at most 1e7 s, the longest run (engine/world/sim_limits.h).
    mk.timeout_s = m.optional_double(
        "timeout_s", Bounds::non_negative(1e7).hint_above("runs are at most 1e+07 s long"),
        mk.timeout_s);
    if (error_count() != errors_before) good = false;
    if (mk.trigger == InitiativeTrigger::kTimeout && !(mk.timeout_s > 0.0)) {
      sink_.error(v.where(), "markup trigger 'timeout' needs timeout_s > 0");
      good = false;
    }
    m.finish();
    if (!good) return std::nullopt;
    return mk;
  }

  void parse_output(const YamlValue& v, PlanModel& plan, PlaceSpec& place) {
    OutputEventSpec out;
    out.where = v.where();
    std::optional<MapReader> m;
    if (v.is_map()) m.emplace(v, sink_, "output event");
    const YamlValue class_node = m ? m->required("event") : v;
    const YamlValue fields = m ? m->get("fields") : YamlValue();
    const YamlValue markup = m ? m->get("markup") : YamlValue();
    if (m) m->finish();
    if (!class_node.defined()) return;
    out.class_id = resolve_class(class_node, EventDirection::kOutput);
    if (out.class_id < 0) return;
    const EventClass& ec = catalogue_->at(out.class_id);
    if (auto mk = parse_markup(markup)) out.markup = *mk;
    if (fields.defined()) {
      for (auto& [key, value] : map_entries(fields, sink_, "fields of " + ec.name)) {
        const std::string fname = scalar_or_empty(key);
        const FieldSpec* fs = ec.field(fname);
        if (!fs) {
          std::vector<std::string> names;
          for (const FieldSpec& f : ec.fields) names.push_back(f.name);
          sink_.error(key.where(), ec.name + " has no field '" + fname + "'",
                      did_you_mean(fname, names));
          continue;
        }
        FieldBinding b;
        b.field = fname;
        const std::string text = scalar_or_empty(value);
        if (value.is_map()) {
          MapReader om(value, sink_, "field '" + fname + "'");
          b.kind = FieldBinding::Kind::kOperator;
          b.prompt = om.required_string("operator").value_or("");
          om.finish();
        } else if (value.is_scalar() && !text.empty() && text[0] == '$') {
          b.kind = FieldBinding::Kind::kVariable;
          b.variable = resolve_variable(plan, text.substr(1), value.where());
          if (b.variable < 0) continue;
          const VariableSpec& var = plan.variables[static_cast<std::size_t>(b.variable)];
          if (var.type != fs->type) {
            sink_.error(value.where(), "field '" + fname + "' of " + ec.name + " has type " +
                                           type_name(fs->type) + " but variable '" + var.name +
                                           "' has type " + type_name(var.type));
            continue;
          }
        } else {
          b.constant =
              parse_constant(value, fs->type, sink_, "field '" + fname + "' of " + ec.name);
          if (!b.constant) continue;
        }
        out.fields.push_back(std::move(b));
      }
    }
    place.outputs.push_back(std::move(out));
  }

  int resolve_variable(const PlanModel& plan, const std::string& name, const SourceLocation& at) {
    const int idx = plan.find_variable(name);
    if (idx < 0) {
      std::vector<std::string> names;
      for (const VariableSpec& var : plan.variables) names.push_back(var.name);
      sink_.error(at, "unknown variable '" + name + "'", did_you_mean(name, names));
    }
    return idx;
  }

  void parse_submission(const YamlValue& v, PlaceSpec& place) {
    SubMissionSpec sm;
    sm.where = v.where();
    std::optional<MapReader> m;
    if (v.is_map()) m.emplace(v, sink_, "sub-mission");
    const YamlValue plan_node = m ? m->required("plan") : v;
    const YamlValue mode_node = m ? m->get("mode") : YamlValue();
    if (m) m->finish();
    if (!plan_node.defined()) return;
    auto rel = plan_node.as_string(sink_, "sub-mission plan path");
    if (!rel) return;
    sm.path = *rel;
    if (mode_node.defined()) {
      auto mode = read_choice<SubMissionMode>(
          mode_node, sink_, "sub-mission mode", "mode",
          {{"dynamic", SubMissionMode::kDynamic}, {"static", SubMissionMode::kStatic}});
      if (!mode) return;
      sm.mode = *mode;
    }
    const std::string resolved = resolve_relative(plan_node.path(), *rel);
    sm.plan = load_file(resolved, plan_node.where());
    if (sm.plan < 0) return;
    place.submissions.push_back(sm);
  }

  void parse_place(const YamlValue& v, PlanModel& plan) {
    MapReader m(v, sink_, "place");
    if (!m.ok()) return;
    PlaceSpec place;
    place.where = v.where();
    YamlValue name = m.required("name");
    if (name.defined()) {
      place.name = name.as_string(sink_, "place name").value_or("");
      if (!place.name.empty() && plan.find_place(place.name) >= 0) {
        sink_.error(name.where(), "duplicate place '" + place.name + "'");
      }
    }
    place.is_start = m.optional_bool("start", false);
    place.is_end = m.optional_bool("end", false);
    const YamlValue terminal = m.get("terminal");
    place.is_terminal = m.optional_bool("terminal", false);
    if (place.is_terminal && (place.is_end || place.is_start)) {
      sink_.error(terminal.where(), std::string("a terminal place (a failure end) cannot be ") +
                                        (place.is_end ? "an end place" : "the start place"));
    }
    YamlValue outputs = m.get("outputs");
    if (outputs.defined() && !outputs.is_null()) {
      for (const YamlValue& o : outputs.elements(sink_, "outputs")) parse_output(o, plan, place);
    }
    YamlValue subs = m.get("submissions");
    if (subs.defined() && !subs.is_null()) {
      for (const YamlValue& s : subs.elements(sink_, "submissions")) parse_submission(s, place);
    }
    YamlValue suppress = m.get("suppress");
    if (suppress.defined()) {
      const std::vector<std::string> ids = {kWarnUnreachable, kWarnNoEndPath,
                                            kWarnNoBatteryHandling, kWarnUnrequestedReply};
      for (const YamlValue& s : suppress.elements(sink_, "suppress")) {
        auto id = s.as_string(sink_, "warning id");
        if (!id) continue;
        if (std::find(ids.begin(), ids.end(), *id) == ids.end()) {
          sink_.error(s.where(), "unknown warning id '" + *id + "'", did_you_mean(*id, ids));
          continue;
        }
        place.suppressed.push_back(*id);
      }
    }
    m.finish();
    plan.places.push_back(std::move(place));
  }

  int resolve_place(const PlanModel& plan, const std::string& name, const SourceLocation& at) {
    const int idx = plan.find_place(name);
    if (idx < 0) {
      std::vector<std::string> names;
      for (const PlaceSpec& p : plan.places) names.push_back(p.name);
      sink_.error(at, "unknown place '" + name + "'", did_you_mean(name, names));
    }
    return idx;
  }

  void parse_input(const YamlValue& v, PlanModel& plan, TransitionSpec& t) {
    InputEventSpec in;
    in.where_loc = v.where();
    std::optional<MapReader> m;
    if (v.is_map()) m.emplace(v, sink_, "input event");
    const YamlValue class_node = m ? m->required("event") : v;
    if (m) in.blocking = m->optional_bool("blocking", false);
    const YamlValue writes = m ? m->get("writes") : YamlValue();
    const YamlValue where = m ? m->get("where") : YamlValue();
    const YamlValue markup = m ? m->get("markup") : YamlValue();
    if (m) m->finish();
    if (!class_node.defined()) return;
    in.class_id = resolve_class(class_node, EventDirection::kInput);
    if (in.class_id < 0) return;
    const EventClass& ec = catalogue_->at(in.class_id);
    if (auto mk = parse_markup(markup)) in.markup = *mk;
    std::vector<std::string> field_names;
    for (const FieldSpec& f : ec.fields) field_names.push_back(f.name);
    if (writes.defined()) {
      for (auto& [key, value] : map_entries(writes, sink_, "writes")) {
        const std::string fname = scalar_or_empty(key);
        const FieldSpec* fs = ec.field(fname);
        if (!fs) {
          sink_.error(key.where(), ec.name + " has no field '" + fname + "'",
                      did_you_mean(fname, field_names));
          continue;
        }
        std::string vname = scalar_or_empty(value);
        if (!vname.empty() && vname[0] == '$') vname = vname.substr(1);
        const int var = resolve_variable(plan, vname, value.where());
        if (var < 0) continue;
        const VariableSpec& vs = plan.variables[static_cast<std::size_t>(var)];
        if (vs.type != fs->type) {
          sink_.error(value.where(), "field '" + fname + "' of " + ec.name + " has type " +
                                         type_name(fs->type) + " but variable '" + vs.name +
                                         "' has type " + type_name(vs.type));
          continue;
        }
        in.writes.emplace_back(fname, var);
      }
    }
    if (where.defined()) {
      for (auto& [key, value] : map_entries(where, sink_, "where")) {
        const std::string fname = scalar_or_empty(key);
        const FieldSpec* fs = ec.field(fname);
        if (!fs) {
          sink_.error(key.where(), ec.name + " has no field '" + fname + "'",
                      did_you_mean(fname, field_names));
          continue;
        }
        if (fs->type != ValueType::kBool && fs->type != ValueType::kInt &&
            fs->type != ValueType::kDouble && fs->type != ValueType::kString) {
          sink_.error(key.where(),
                      "field '" + fname + "' has type " + type_name(fs->type) +
                          "; where: compares only bool, int, double and string fields");
          continue;
        }
        auto c = parse_constant(value, fs->type, sink_, "where " + fname);
        if (c) in.where.emplace_back(fname, std::move(*c));
      }
    }
    t.inputs.push_back(std::move(in));
  }

  std::vector<YamlValue> requirement_nodes(const YamlValue& v) {
    if (!v.defined() || v.is_null()) return {};
    if (v.is_sequence()) return v.elements(sink_, "requirements");
    return {v};
  }

  // The `from:` (incoming) or `to:` (outgoing) edges of a transition: place -> requirements.
  // `parse` reads one requirement's text; `keep` says whether a parsed requirement is stored.
  template <typename Edge, typename Parse, typename Keep>
  void parse_edges(const YamlValue& node, const std::string& key_name, const PlanModel& plan,
                   std::vector<Edge>& edges, Parse parse, Keep keep) {
    if (!node.defined()) return;
    for (auto& [key, value] : map_entries(node, sink_, key_name)) {
      Edge e;
      e.where = key.where();
      e.place = resolve_place(plan, scalar_or_empty(key), key.where());
      if (e.place < 0) continue;
      if (std::any_of(edges.begin(), edges.end(),
                      [&](const Edge& o) { return o.place == e.place; })) {
        sink_.error(key.where(),
                    "place '" + scalar_or_empty(key) + "' appears twice in " + key_name + ":");
        continue;
      }
      for (const YamlValue& r : requirement_nodes(value)) {
        auto text = r.as_string(sink_, "requirement");
        if (!text) continue;
        auto p = parse(*text);
        if (!p.req) {
          sink_.error(r.where(), p.error, p.hint);
          continue;
        }
        if (p.req->criterion == Criterion::kSpecificTask) {
          p.req->task_index = resolve_task(plan, p.req->task, r.where());
          if (p.req->task_index < 0) continue;
        }
        if (keep(*p.req)) e.requirements.push_back(*p.req);
      }
      edges.push_back(std::move(e));
    }
  }

  void parse_transition(const YamlValue& v, PlanModel& plan) {
    MapReader m(v, sink_, "transition");
    if (!m.ok()) return;
    TransitionSpec t;
    t.where = v.where();
    YamlValue name = m.required("name");
    if (name.defined()) {
      t.name = name.as_string(sink_, "transition name").value_or("");
      if (!t.name.empty() && plan.find_transition(t.name) >= 0) {
        sink_.error(name.where(), "duplicate transition '" + t.name + "'");
      }
    }
    YamlValue inputs = m.get("inputs");
    if (inputs.defined() && !inputs.is_null()) {
      for (const YamlValue& i : inputs.elements(sink_, "inputs")) parse_input(i, plan, t);
    }
    parse_edges(m.get("from"), "from", plan, t.in_edges, parse_in_requirement,
                [](const InRequirement& r) { return r.op != InOp::kNone; });
    parse_edges(m.get("to"), "to", plan, t.out_edges, parse_out_requirement,
                [](const OutRequirement&) { return true; });
    m.finish();
    plan.transitions.push_back(std::move(t));
  }

  int resolve_task(const PlanModel& plan, const std::string& name, const SourceLocation& at) {
    for (std::size_t i = 0; i < plan.tasks.size(); ++i) {
      if (plan.tasks[i] == name) return static_cast<int>(i);
    }
    sink_.error(at, "unknown task '" + name + "'", did_you_mean(name, plan.tasks));
    return -1;
  }

  static void derive_indices(PlanModel& plan) {
    for (std::size_t ti = 0; ti < plan.transitions.size(); ++ti) {
      TransitionSpec& t = plan.transitions[ti];
      const int tid = static_cast<int>(ti);
      for (const InEdge& e : t.in_edges) {
        t.in_places.push_back(e.place);
        plan.places[static_cast<std::size_t>(e.place)].out_transitions.push_back(tid);
      }
      for (const OutEdge& e : t.out_edges) {
        t.out_places.push_back(e.place);
        auto& in = plan.places[static_cast<std::size_t>(e.place)].in_transitions;
        if (in.empty() || in.back() != tid) in.push_back(tid);
      }
    }
    for (PlaceSpec& p : plan.places) {
      for (int tid : p.out_transitions) {
        const TransitionSpec& t = plan.transitions[static_cast<std::size_t>(tid)];
        for (std::size_t s = 0; s < t.inputs.size(); ++s) {
          p.reply_slots[t.inputs[s].class_id].emplace_back(tid, static_cast<int>(s));
        }
      }
    }
    for (std::size_t i = 0; i < plan.places.size(); ++i) {
      if (plan.places[i].is_start && plan.start_place < 0) plan.start_place = static_cast<int>(i);
      if (plan.places[i].is_end) plan.end_places.push_back(static_cast<int>(i));
    }
  }

  // A sub-mission's inherited variables must exist in every parent that includes it, with the
  // same type.
  void check_sub_mission_variables() {
    for (const PlanModel& parent : library_->plans) {
      for (const PlaceSpec& place : parent.places) {
        for (const SubMissionSpec& sm : place.submissions) {
          const PlanModel& child = library_->plans[static_cast<std::size_t>(sm.plan)];
          for (const VariableSpec& var : child.variables) {
            if (var.scope != VariableScope::kInherited) continue;
            const int pv = parent.find_variable(var.name);
            if (pv < 0) {
              sink_.error(sm.where, "sub-mission '" + sm.path + "' inherits variable '" + var.name +
                                        "' but plan '" + parent.name + "' has no such variable");
            } else if (parent.variables[static_cast<std::size_t>(pv)].type != var.type) {
              sink_.error(sm.where,
                          "sub-mission '" + sm.path + "' inherits variable '" + var.name + "' as " +
                              type_name(var.type) + " but plan '" + parent.name + "' declares it " +
                              type_name(parent.variables[static_cast<std::size_t>(pv)].type));
            }
          }
        }
      }
    }
  }

  std::shared_ptr<const EventCatalogue> catalogue_;
  DiagnosticSink& sink_;
  LoadOptions options_;
  std::shared_ptr<PlanLibrary> library_;
  std::map<std::string, int> loaded_;
  std::vector<std::string> stack_;
};

}  // namespace

std::shared_ptr<const PlanLibrary> load_plan(const std::string& path,
                                             std::shared_ptr<const EventCatalogue> catalogue,
                                             DiagnosticSink& sink, const LoadOptions& options) {
  return Loader(std::move(catalogue), sink, options).run(std::nullopt, path);
}

std::shared_ptr<const PlanLibrary> load_plan_text(const std::string& text, const std::string& path,
                                                  std::shared_ptr<const EventCatalogue> catalogue,
                                                  DiagnosticSink& sink,
                                                  const LoadOptions& options) {
  return Loader(std::move(catalogue), sink, options).run(text, path);
}

std::shared_ptr<const PlanLibrary> load_plan_or_throw(
    const std::string& path, std::shared_ptr<const EventCatalogue> catalogue) {
  DiagnosticSink sink;
  auto lib = load_plan(path, std::move(catalogue), sink);
  sink.throw_if_errors();
  return lib;
}

}  // namespace flotilla::spn
