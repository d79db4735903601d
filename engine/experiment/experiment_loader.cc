// The experiment file reader: strict mappings (core/yaml_reader.h), overrides that keep the
// experiment file's lines and columns (world/scenario_overrides.h), and cross-reference checks.
#include "engine/experiment/experiment_loader.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>

#include "engine/core/file_io.h"
#include "engine/core/yaml_reader.h"
#include "engine/experiment/run_record.h"

namespace flotilla::experiment {
namespace {

// 64-bit FNV-1a, printed as 16 hex digits.
class Fingerprint {
 public:
  void add(const std::string& text) {
    for (unsigned char c : text) {
      hash_ ^= c;
      hash_ *= 1099511628211ULL;
    }
    hash_ ^= 0xff;  // separates consecutive texts
    hash_ *= 1099511628211ULL;
  }
  std::string hex() const {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(hash_));
    return buf;
  }

 private:
  std::uint64_t hash_ = 14695981039346656037ULL;
};

class Loader {
 public:
  Loader(const std::string& path, DiagnosticSink& sink) : path_(path), sink_(sink) {}

  world::ScenarioOverrides read_set(const YamlValue& v, const std::string& what) {
    world::ScenarioOverrides out;
    if (!v.defined() || v.is_null()) return out;
    if (!v.is_map()) {
      sink_.error(v.where(), what + " must be a mapping of key.path: value",
                  "e.g. set: {mission.execution: standard, mission.locations.random: 20}");
      return out;
    }
    for (auto it = v.node().begin(); it != v.node().end(); ++it) {
      const YamlValue key(it->first, std::make_shared<const std::string>(v.path()));
      const YamlValue value(it->second, std::make_shared<const std::string>(v.path()));
      out.add(key, value, sink_);
    }
    return out;
  }

  std::string read_scenario(MapReader& m) {
    const YamlValue v = m.get("scenario");
    if (!v.defined()) return {};
    auto s = v.as_string(sink_, m.what() + ".scenario");
    if (!s) return {};
    std::string resolved = resolve_relative(v.path(), *s);
    const auto text = read_file(resolved);
    if (!text) {
      sink_.error(v.where(), "cannot read scenario '" + *s + "'",
                  "resolved to '" + resolved + "'; paths are relative to the experiment file");
      return {};
    }
    fingerprint_.add(*text);
    return resolved;
  }

  std::string name_of(MapReader& m, std::set<std::string>& seen, const std::string& noun) {
    const YamlValue v = m.required("name");
    if (!v.defined()) return {};
    auto s = v.as_string(sink_, m.what() + ".name");
    if (!s) return {};
    if (s->empty()) {
      sink_.error(v.where(), noun + " name must not be empty");
    } else if (!seen.insert(*s).second) {
      sink_.error(v.where(), "duplicate " + noun + " name '" + *s + "'",
                  "each " + noun + " needs its own name");
    }
    return *s;
  }

  std::vector<YamlValue> list(const YamlValue& v, const std::string& what, bool required_nonempty) {
    if (!v.defined()) return {};
    std::vector<YamlValue> items = v.elements(sink_, what);
    if (required_nonempty && v.is_sequence() && items.empty()) {
      sink_.error(v.where(), what + " must not be empty");
    }
    return items;
  }

  void read_factors(const YamlValue& v, ExperimentSpec& e) {
    std::set<std::string> names;
    for (const YamlValue& item : list(v, "factors", true)) {
      MapReader m(item, sink_, "factor");
      if (!m.ok()) continue;
      Factor f;
      f.name = name_of(m, names, "factor");
      std::set<std::string> level_names;
      const YamlValue levels = m.required("levels");
      for (const YamlValue& li : list(levels, "factor '" + f.name + "' levels", true)) {
        MapReader lm(li, sink_, "level");
        if (!lm.ok()) continue;
        Level l;
        l.name = name_of(lm, level_names, "level");
        if (l.name.find('-') != std::string::npos) {
          sink_.error(lm.get("name").where(), "level name '" + l.name + "' contains '-'",
                      "configuration ids join level names with '-' (3-20-10)");
        }
        l.scenario = read_scenario(lm);
        l.set = read_set(lm.get("set"), "level '" + l.name + "' set");
        lm.finish();
        f.levels.push_back(std::move(l));
      }
      m.finish();
      e.factors.push_back(std::move(f));
    }
  }

  void product(const ExperimentSpec& e, std::size_t factor, std::vector<std::size_t>& levels,
               std::vector<Configuration>& out) {
    if (factor == e.factors.size()) {
      Configuration c;
      c.levels = levels;
      for (std::size_t i = 0; i < levels.size(); ++i) {
        if (i > 0) c.id += '-';
        c.id += e.factors[i].levels[levels[i]].name;
      }
      out.push_back(std::move(c));
      return;
    }
    for (std::size_t l = 0; l < e.factors[factor].levels.size(); ++l) {
      levels.push_back(l);
      product(e, factor + 1, levels, out);
      levels.pop_back();
    }
  }

  void read_configurations(const YamlValue& v, ExperimentSpec& e) {
    std::vector<Configuration> all;
    std::vector<std::size_t> levels;
    product(e, 0, levels, all);
    if (!v.defined()) {
      e.configurations = all;
      return;
    }
    std::map<std::string, Configuration> by_id;
    std::vector<std::string> ids;
    for (const Configuration& c : all) {
      by_id[c.id] = c;
      ids.push_back(c.id);
    }
    std::set<std::string> seen;
    for (const YamlValue& item : list(v, "configurations", true)) {
      auto id = item.as_string(sink_, "configuration");
      if (!id) continue;
      auto it = by_id.find(*id);
      if (it == by_id.end()) {
        sink_.error(item.where(), "unknown configuration '" + *id + "'",
                    did_you_mean(*id, ids, "configurations (level names joined with '-')"));
      } else if (!seen.insert(*id).second) {
        sink_.error(item.where(), "configuration '" + *id + "' is listed twice");
      } else {
        e.configurations.push_back(it->second);
      }
    }
  }

  std::optional<std::size_t> condition_index(const ExperimentSpec& e, const YamlValue& v,
                                             const std::string& what) {
    if (!v.defined()) return std::nullopt;
    auto s = v.as_string(sink_, what);
    if (!s) return std::nullopt;
    std::vector<std::string> names;
    for (std::size_t i = 0; i < e.conditions.size(); ++i) {
      if (e.conditions[i].name == *s) return i;
      names.push_back(e.conditions[i].name);
    }
    sink_.error(v.where(), "unknown condition '" + *s + "' in " + what,
                did_you_mean(*s, names, "conditions"));
    return std::nullopt;
  }

  void read_keep(const YamlValue& v, ExperimentSpec& e) {
    if (!v.defined()) return;
    MapReader m(v, sink_, "keep");
    if (!m.ok()) return;
    e.keep_metric = m.required_string("metric").value_or("");
    metrics_.push_back({e.keep_metric, m.get("metric")});
    const YamlValue fv = m.required("equals_level_of");
    if (auto f = fv.defined() ? fv.as_string(sink_, "keep.equals_level_of") : std::nullopt) {
      std::vector<std::string> names;
      for (std::size_t i = 0; i < e.factors.size(); ++i) {
        if (e.factors[i].name == *f) e.keep_factor = i;
        names.push_back(e.factors[i].name);
      }
      if (!e.keep_factor) {
        sink_.error(fv.where(), "unknown factor '" + *f + "' in keep.equals_level_of",
                    did_you_mean(*f, names, "factors"));
      } else {
        for (const Level& l : e.factors[*e.keep_factor].levels) {
          char* end = nullptr;
          std::strtod(l.name.c_str(), &end);
          if (l.name.empty() || *end != '\0') {
            sink_.error(fv.where(),
                        "keep.equals_level_of: level '" + l.name + "' of factor '" + *f +
                            "' is not a number",
                        "the kept runs' metric must equal the level's number");
            break;
          }
        }
      }
    }
    m.finish();
  }

  void read_gains_and_means(MapReader& root, ExperimentSpec& e, std::set<std::string>& quantities) {
    for (const YamlValue& item : list(root.get("gains"), "gains", false)) {
      MapReader m(item, sink_, "gain");
      if (!m.ok()) continue;
      GainSpec g;
      g.name = name_of(m, quantities, "gain or mean");
      g.metric = m.required_string("metric").value_or("");
      const YamlValue sv = m.required("standard");
      const YamlValue iv = m.required("interrupt");
      const auto s = condition_index(e, sv, "gain '" + g.name + "' standard");
      const auto i = condition_index(e, iv, "gain '" + g.name + "' interrupt");
      if (s) g.standard_index = *s;
      if (i) g.interrupt_index = *i;
      if (s && i && *s == *i) {
        sink_.error(iv.where(), "gain '" + g.name + "' compares condition '" +
                                    e.conditions[*s].name + "' with itself");
      }
      if (s) g.standard = e.conditions[*s].name;
      if (i) g.interrupt = e.conditions[*i].name;
      metrics_.push_back({g.metric, m.get("metric")});
      m.finish();
      e.gains.push_back(std::move(g));
    }
    for (const YamlValue& item : list(root.get("means"), "means", false)) {
      MapReader m(item, sink_, "mean");
      if (!m.ok()) continue;
      MeanSpec ms;
      ms.name = name_of(m, quantities, "gain or mean");
      ms.metric = m.required_string("metric").value_or("");
      const auto c = condition_index(e, m.required("condition"), "mean '" + ms.name + "'");
      if (c) {
        ms.condition_index = *c;
        ms.condition = e.conditions[*c].name;
      }
      metrics_.push_back({ms.metric, m.get("metric")});
      m.finish();
      e.means.push_back(std::move(ms));
    }
  }

  void read_checks(const YamlValue& v, ExperimentSpec& e, const std::set<std::string>& quantities) {
    const Choices<CheckKind> kinds{{"within", CheckKind::kWithin},
                                   {"rises_with", CheckKind::kRisesWith},
                                   {"not_less", CheckKind::kNotLess},
                                   {"not_significant", CheckKind::kNotSignificant},
                                   {"greater", CheckKind::kGreater}};
    const std::vector<std::string> qnames(quantities.begin(), quantities.end());
    auto quantity = [&](MapReader& m, const std::string& key) -> std::string {
      const YamlValue qv = m.required(key);
      if (!qv.defined()) return {};
      auto s = qv.as_string(sink_, "check." + key);
      if (s && !quantities.contains(*s)) {
        sink_.error(qv.where(), "unknown gain or mean '" + *s + "' in check." + key,
                    did_you_mean(*s, qnames, "gains and means"));
      }
      return s.value_or("");
    };
    for (const YamlValue& item : list(v, "checks", false)) {
      MapReader m(item, sink_, "check");
      if (!m.ok()) continue;
      const YamlValue kv = m.required("kind");
      if (!kv.defined()) continue;
      const auto kind = read_choice(kv, sink_, "check.kind", "check kind", kinds);
      if (!kind) continue;
      CheckSpec c;
      c.kind = *kind;
      c.quantity = quantity(m, "quantity");
      if (c.kind == CheckKind::kNotLess || c.kind == CheckKind::kGreater) {
        c.other = quantity(m, "than");
      }
      if (c.kind == CheckKind::kWithin) {
        c.points = m.optional_double("points", Bounds::positive(100.0), 10.0);
      }
      if (c.kind == CheckKind::kRisesWith) {
        const YamlValue fv = m.required("factor");
        auto f = fv.defined() ? fv.as_string(sink_, "check.factor") : std::nullopt;
        if (f) {
          std::vector<std::string> names;
          bool found = false;
          for (const Factor& fa : e.factors) {
            names.push_back(fa.name);
            found = found || fa.name == *f;
          }
          if (!found) {
            sink_.error(fv.where(), "unknown factor '" + *f + "' in check.factor",
                        did_you_mean(*f, names, "factors"));
          }
          c.factor = f.value_or("");
        }
      }
      c.at_least = static_cast<int>(m.optional_int("at_least", Bounds::at_least(0, 1e6), -1));
      c.text = m.optional_string("text", "");
      m.finish();
      e.checks.push_back(std::move(c));
    }
  }

  void check_metrics(const std::vector<std::string>& known) {
    for (const auto& [name, v] : metrics_) {
      bool found = false;
      for (const std::string& k : known) found = found || k == name;
      if (!found && !name.empty()) {
        sink_.error(v.where(), "unknown metric '" + name + "'",
                    did_you_mean(name, known, "runs.csv columns"));
      }
    }
  }

  Fingerprint& fingerprint() { return fingerprint_; }

 private:
  std::string path_;
  DiagnosticSink& sink_;
  Fingerprint fingerprint_;
  std::vector<std::pair<std::string, YamlValue>> metrics_;
};

}  // namespace

ExperimentSpec load_experiment_text(const std::string& text, const std::string& path,
                                    int repetitions) {
  DiagnosticSink sink;
  ExperimentSpec e;
  e.path = path;
  const YamlValue doc = load_yaml_text(text, path);
  Loader loader(path, sink);
  loader.fingerprint().add(text);
  MapReader m(doc, sink, "experiment");
  if (!m.ok()) {
    sink.error(doc.where(), "an experiment file must be a mapping (format:, scenario:, ...)");
    sink.throw_if_errors();
  }
  const YamlValue format = m.required("format");
  if (format.defined()) {
    auto f = format.as_string(sink, "format");
    if (f && *f != kExperimentFormat) {
      sink.error(format.where(), "unsupported format '" + *f + "'",
                 std::string("this version of Flotilla reads '") + kExperimentFormat + "'");
    }
  }
  e.name = m.optional_string("name", "");
  if (e.name.empty()) {
    std::string stem = path.substr(path.find_last_of('/') + 1);
    e.name = stem.substr(0, stem.find('.'));
  }
  e.description = m.optional_string("description", "");
  e.scenario = loader.read_scenario(m);
  e.set = loader.read_set(m.get("set"), "set");
  loader.read_factors(m.required("factors"), e);
  loader.read_configurations(m.get("configurations"), e);
  std::set<std::string> condition_names;
  for (const YamlValue& item : [&] {
         const YamlValue v = m.required("conditions");
         return v.defined() ? v.elements(sink, "conditions") : std::vector<YamlValue>{};
       }()) {
    MapReader cm(item, sink, "condition");
    if (!cm.ok()) continue;
    Condition c;
    c.name = loader.name_of(cm, condition_names, "condition");
    c.set = loader.read_set(cm.get("set"), "condition '" + c.name + "' set");
    cm.finish();
    e.conditions.push_back(std::move(c));
  }
  if (e.conditions.empty()) sink.error(doc.where(), "an experiment needs at least one condition");
  e.repetitions = static_cast<int>(m.optional_int("repetitions", Bounds::in(1, 100000), 10));
  if (repetitions > 0) e.repetitions = repetitions;
  e.first_seed = m.optional_int("first_seed", Bounds::at_least(0, 1e15), 1);
  e.spare_seeds = static_cast<int>(m.optional_int("spare_seeds", Bounds::in(0, 100000), 0));
  loader.read_keep(m.get("keep"), e);
  std::set<std::string> quantities;
  loader.read_gains_and_means(m, e, quantities);
  loader.check_metrics(numeric_metric_names());
  const YamlValue thesis = m.get("thesis");
  if (thesis.defined()) {
    MapReader tm(thesis, sink, "thesis");
    if (tm.ok()) {
      e.thesis_table = tm.required_string("table").value_or("");
      const YamlValue values = tm.required("values");
      if (values.defined()) {
        auto s = values.as_string(sink, "thesis.values");
        if (s) {
          e.thesis_values = resolve_relative(values.path(), *s);
          if (!file_exists(e.thesis_values)) {
            sink.error(values.where(), "cannot read the thesis values '" + *s + "'",
                       "resolved to '" + e.thesis_values + "'");
          }
        }
      }
      tm.finish();
    }
  }
  loader.read_checks(m.get("checks"), e, quantities);
  m.finish();
  // Every configuration needs a scenario from the top or from one of its levels.
  for (const Configuration& c : e.configurations) {
    bool has = !e.scenario.empty();
    for (std::size_t f = 0; f < c.levels.size() && f < e.factors.size(); ++f) {
      has = has || !e.factors[f].levels[c.levels[f]].scenario.empty();
    }
    if (!has) {
      sink.error(doc.where(), "configuration '" + c.id + "' has no scenario",
                 "give 'scenario:' at the top or in one of its levels");
      break;
    }
  }
  sink.throw_if_errors();
  loader.fingerprint().add(std::to_string(e.repetitions));
  loader.fingerprint().add(std::to_string(e.spare_seeds));
  e.fingerprint = loader.fingerprint().hex();
  return e;
}

ExperimentSpec load_experiment(const std::string& path, int repetitions) {
  const auto text = read_file(path);
  if (!text) {
    throw LoadError(SourceLocation{path, 0, 0}, "cannot read experiment file",
                    "check the path (experiments/table5_1.yaml, ...)");
  }
  return load_experiment_text(*text, path, repetitions);
}

}  // namespace flotilla::experiment
