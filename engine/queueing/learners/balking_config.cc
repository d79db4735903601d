// The strict reader of the balking settings file.
#include "engine/queueing/learners/balking_config.h"

#include <cmath>

#include "engine/core/yaml_reader.h"

namespace flotilla::queueing {
namespace {

void read_types(const YamlValue& v, DiagnosticSink& sink, TeamConfig& team) {
  if (!v.is_sequence()) {
    sink.error(v.where(), "balking.types: expected a list of request types");
    return;
  }
  const std::vector<YamlValue> items = v.elements(sink, "balking.types");
  if (items.empty()) {
    sink.error(v.where(), "balking.types: at least one request type is needed");
    return;
  }
  team.types.clear();
  double sum = 0.0;
  for (const YamlValue& item : items) {
    MapReader m(item, sink, "balking.types[]");
    if (!m.ok()) continue;
    RequestType t;
    t.name = m.optional_string("name", "type" + std::to_string(team.types.size() + 1));
    t.severity = m.optional_string("severity", "");
    if (!m.has("p_fail")) sink.error(item.where(), "balking.types[]: missing key 'p_fail'");
    t.p_fail = m.optional_double("p_fail", Bounds::in(0.0, 1.0), 0.0);
    t.share =
        m.optional_double("share", Bounds::in(0.0, 1.0), 1.0 / static_cast<double>(items.size()));
    t.service_rate_per_s = m.optional_double("service_rate_per_s", Bounds::positive(1e6), 0.0);
    m.finish();
    sum += t.share;
    team.types.push_back(t);
  }
  if (std::abs(sum - 1.0) > 1e-3) {
    sink.error(v.where(), "balking.types: the shares sum to " + format_number(sum) + ", not 1");
  }
}

BalkingSettings read_settings(const YamlValue& root, DiagnosticSink& sink) {
  BalkingSettings s = default_balking_settings();
  MapReader top(root, sink, "file");
  if (!top.ok()) return s;
  const YamlValue section = top.required("balking");
  top.finish();
  if (!section.defined()) return s;
  MapReader b(section, sink, "balking");
  if (!b.ok()) return s;
  TeamConfig& t = s.team;
  if (const YamlValue v = b.get("team"); v.defined()) {
    MapReader m(v, sink, "balking.team");
    if (m.ok()) {
      t.boats = static_cast<int>(m.optional_int("boats", Bounds::in(1, 64), t.boats));
      t.tasks = static_cast<int>(m.optional_int("tasks", Bounds::in(1, 100000), t.tasks));
      m.finish();
    }
    if (t.tasks < t.boats) {
      sink.error(v.where(), "balking.team: tasks must be at least one per boat");
    }
  }
  if (const YamlValue v = b.get("arrivals"); v.defined()) {
    MapReader m(v, sink, "balking.arrivals");
    if (m.ok()) {
      if (auto p = m.optional_choice<ArrivalProcess>(
              "process", "arrival process",
              {{"open", ArrivalProcess::kOpen}, {"autonomous", ArrivalProcess::kAutonomous}})) {
        t.arrivals = *p;
      }
      t.arrival_rate_per_s =
          m.optional_double("rate_per_s", Bounds::positive(1e6), t.arrival_rate_per_s);
      m.finish();
    }
  }
  if (const YamlValue v = b.get("service"); v.defined()) {
    MapReader m(v, sink, "balking.service");
    if (m.ok()) {
      t.service_rate_per_s =
          m.optional_double("rate_per_s", Bounds::positive(1e6), t.service_rate_per_s);
      m.finish();
    }
  }
  t.repair_mean_s = (1.0 / t.service_rate_per_s) / t.arrival_rate_per_s;
  if (auto d = b.optional_choice<Discipline>(
          "discipline", "discipline", {{"fifo", Discipline::kFifo}, {"sjf", Discipline::kSjf}})) {
    t.discipline = *d;
  }
  t.events_per_episode =
      static_cast<int>(b.optional_int("events_per_episode", Bounds::in(1, 1000000), 0));
  if (const YamlValue v = b.get("types"); v.defined()) read_types(v, sink, t);
  if (auto f = b.optional_choice<FailureMode>("failure", "failure mode",
                                              {{"counted", FailureMode::kCounted},
                                               {"repair", FailureMode::kRepair},
                                               {"absorbing", FailureMode::kAbsorbing}})) {
    t.failure = *f;
  }
  t.repair_mean_s = b.optional_double("repair_mean_s", Bounds::positive(1e7), t.repair_mean_s);
  if (const YamlValue v = b.get("policy"); v.defined()) {
    MapReader m(v, sink, "balking.policy");
    if (m.ok()) {
      if (const YamlValue d = m.get("dynamic_threshold"); d.defined()) {
        MapReader dt(d, sink, "balking.policy.dynamic_threshold");
        if (dt.ok()) {
          s.dt_alpha = dt.optional_double("alpha", Bounds::positive(1e9), s.dt_alpha);
          s.dt_beta = dt.optional_double("beta", Bounds::positive(1e9), s.dt_beta);
          if (auto c = dt.optional_choice<ThresholdCost>(
                  "cost", "cost function",
                  {{"beta_over_k", ThresholdCost::kBetaOverK},
                   {"beta_times_k", ThresholdCost::kBetaTimesK}})) {
            s.dt_cost = *c;
          }
          dt.finish();
        }
      }
      m.finish();
    }
  }
  if (const YamlValue v = b.get("learning"); v.defined()) {
    MapReader m(v, sink, "balking.learning");
    if (m.ok()) {
      s.alpha = m.optional_double("alpha", Bounds::in(0.0, 1.0), s.alpha);
      s.gamma = m.optional_double("gamma", Bounds::in(0.0, 1.0), s.gamma);
      s.epsilon = m.optional_double("epsilon", Bounds::in(0.0, 1.0), s.epsilon);
      s.episodes = static_cast<int>(m.optional_int("episodes", Bounds::in(1, 10'000'000), 0));
      s.queue_cap = static_cast<int>(m.optional_int("queue_cap", Bounds::in(1, 1000), s.queue_cap));
      s.reward = m.optional_choice<RewardKind>("reward", "reward",
                                               {{"thesis62", RewardKind::kThesis62},
                                                {"time_cost", RewardKind::kTimeCost},
                                                {"literal", RewardKind::kLiteral}});
      if (auto g = m.optional_choice<UpdateTarget>("target", "update target",
                                                   {{"next_decision", UpdateTarget::kNextDecision},
                                                    {"post_action", UpdateTarget::kPostAction}})) {
        s.target = *g;
      }
      m.finish();
    }
  }
  b.finish();
  return s;
}

}  // namespace

BalkingSettings default_balking_settings() {
  BalkingSettings s;
  s.team.events_per_episode = 0;
  return s;
}

BalkingSettings load_balking_settings(const std::string& path) {
  const YamlValue root = load_yaml_file(path);
  DiagnosticSink sink;
  BalkingSettings s = read_settings(root, sink);
  sink.throw_if_errors();
  return s;
}

BalkingSettings load_balking_settings_text(const std::string& text, const std::string& path) {
  const YamlValue root = load_yaml_text(text, path);
  DiagnosticSink sink;
  BalkingSettings s = read_settings(root, sink);
  sink.throw_if_errors();
  return s;
}

LearnerConfig learner_config(const BalkingSettings& s, LearnMethod method) {
  LearnerConfig c = default_learner_config(method);
  if (s.reward) c.reward = *s.reward;
  c.target = s.target;
  c.rates = {s.alpha, s.gamma};
  c.epsilon = s.epsilon;
  c.queue_cap = s.queue_cap;
  c.dt_alpha = s.dt_alpha;
  c.dt_beta = s.dt_beta;
  c.dt_cost = s.dt_cost;
  return c;
}

}  // namespace flotilla::queueing
