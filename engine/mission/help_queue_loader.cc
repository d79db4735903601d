// `mission.help_queue`: strict keys, bounds from engine/world/sim_limits.h, Table 6.1 defaults,
// and the Q-table of a learned policy loaded with load_q_tables against the schema and
// configuration of the method it names.
#include "engine/mission/help_queue_loader.h"

#include <string>

#include "engine/core/file_io.h"
#include "engine/queueing/learners/balking_config.h"
#include "engine/world/sim_limits.h"

namespace flotilla::mission {
namespace {

using world::LayeredMap;
using world::LayeredValue;

// A service rate: one request per the longest run up to the fastest rate a scenario may give.
Bounds service_rate_bounds() {
  return Bounds::at_least(1.0 / world::kMaxDuration_s, world::kMaxRate_hz)
      .hint_below("at least one request per 1e+07 s (the longest run)")
      .hint_above("rates are at most 100 kHz");
}

Bounds probability_bounds() {
  return Bounds::in(0.0, 1.0);
}

void read_service(const LayeredValue& v, DiagnosticSink& sink, const std::string& what,
                  ServiceTimeSpec& s) {
  LayeredMap m(v, sink, what);
  if (!m.ok()) return;
  s.distribution =
      m.choice<ServiceDistribution>("distribution", "service-time distribution",
                                    {{"exponential", ServiceDistribution::kExponential},
                                     {"fixed", ServiceDistribution::kFixed},
                                     {"uniform", ServiceDistribution::kUniform}})
          .value_or(s.distribution);
  switch (s.distribution) {
    case ServiceDistribution::kExponential:
      s.rate_per_s = m.number("rate_per_s", service_rate_bounds(), s.rate_per_s);
      break;
    case ServiceDistribution::kFixed:
      if (auto x = m.required_number("time_s", world::time_bounds())) s.fixed_s = *x;
      break;
    case ServiceDistribution::kUniform: {
      auto lo = m.required_number("min_s", world::time_bounds());
      auto hi = m.required_number("max_s", world::time_bounds());
      if (lo && hi) {
        s.min_s = *lo;
        s.max_s = *hi;
        if (!(*hi > *lo)) sink.error(m.get("max_s").where(), what + ".max_s must exceed min_s");
      }
      break;
    }
  }
  m.finish();
}

void read_types(const LayeredValue& v, DiagnosticSink& sink, HelpQueueSpec& q) {
  LayeredMap m(v, sink, "mission.help_queue.types");
  if (!m.ok()) return;
  for (int t = 0; t < kHelpTypes; ++t) {
    const std::string name = to_string(static_cast<HelpType>(t));
    LayeredValue tv = m.get(name);
    if (!tv.defined()) continue;
    LayeredMap tm(tv, sink, m.child(name));
    if (!tm.ok()) continue;
    HelpTypeSpec& spec = q.types[static_cast<std::size_t>(t)];
    spec.p_fail = tm.number("p_fail", probability_bounds(), spec.p_fail);
    if (LayeredValue s = tm.get("service"); s.defined()) {
      read_service(s, sink, tm.child("service"), spec.service);
    }
    tm.finish();
  }
  m.finish();
}

// The Q-table file of `q_table: {file, method, config}`, checked against what `flotilla learn
// balking --method M [--config F]` writes.
void read_q_table(const LayeredValue& v, int boats, DiagnosticSink& sink, HelpPolicySpec& p) {
  const std::string what = "mission.help_queue.policy.q_table";
  LayeredMap m(v, sink, what);
  if (!m.ok()) return;
  p.kind = HelpPolicyKind::kQTable;
  LayeredValue file = m.required("file");
  const auto method =
      m.choice<queueing::LearnMethod>("method", "learning method",
                                      {{"single", queueing::LearnMethod::kSingle},
                                       {"uq", queueing::LearnMethod::kUq},
                                       {"oq", queueing::LearnMethod::kOq},
                                       {"fullstate", queueing::LearnMethod::kFullState}});
  if (!m.get("method").defined()) {
    sink.error(m.where(), what + " needs method (single, uq or oq)",
               "the method the table was trained with: flotilla learn balking --method M");
  }
  queueing::BalkingSettings settings = queueing::default_balking_settings();
  if (LayeredValue c = m.get("config"); c.defined()) {
    if (auto rel = c.top().as_string(sink, m.child("config"))) {
      try {
        settings = queueing::load_balking_settings(resolve_relative(c.top().path(), *rel));
      } catch (const LoadError& e) {
        for (const Diagnostic& d : e.diagnostics()) sink.add(d);
        m.finish();
        return;
      }
    }
  }
  m.finish();
  if (!file.defined() || !method) return;
  if (*method == queueing::LearnMethod::kFullState) {
    sink.error(m.get("method").where(), what + ": a fullstate table cannot drive a mission",
               "its state is the abstract team's joint state; use single, uq or oq");
    return;
  }
  const auto rel = file.top().as_string(sink, m.child("file"));
  if (!rel) return;
  p.q_table_path = resolve_relative(file.top().path(), *rel);
  p.team = settings.team;
  if (p.team.events_per_episode == 0) {  // as `learn balking` defaults it
    p.team.events_per_episode = *method == queueing::LearnMethod::kSingle ? 30 : 20;
  }
  p.learner = queueing::learner_config(settings, *method);
  const bool per_boat = *method != queueing::LearnMethod::kSingle;
  try {
    p.q_tables = std::make_shared<const learning::QTableFile>(
        learning::load_q_tables(p.q_table_path, queueing::learner_schema(p.learner, p.team),
                                queueing::learner_config_pairs(p.learner, p.team),
                                per_boat ? static_cast<std::size_t>(p.team.boats) : 1));
  } catch (const LoadError& e) {
    for (const Diagnostic& d : e.diagnostics()) {
      sink.error(file.where(), what + ".file: " + d.message,
                 d.hint.empty() ? "train it with flotilla learn balking --method " +
                                      queueing::method_name(*method) + " (and the same --config)"
                                : d.hint);
    }
    return;
  }
  if (boats > p.team.boats) {
    sink.error(file.where(),
               what + ": the table was trained for " + std::to_string(p.team.boats) +
                   " boats, the mission has " + std::to_string(boats),
               "train with balking.team.boats >= the mission's boats (--config)");
  }
}

void read_policy(const LayeredValue& v, int boats, DiagnosticSink& sink, HelpPolicySpec& p) {
  const std::string what = "mission.help_queue.policy";
  if (!v.is_map()) {
    if (auto s = v.top().as_string(sink, what)) {
      if (*s == "always") {
        p.kind = HelpPolicyKind::kAlwaysJoin;
      } else {
        sink.error(v.where(), what + ": unknown policy '" + *s + "'",
                   "always, or a mapping with one of naor, dynamic_threshold, q_table");
      }
    }
    return;
  }
  LayeredMap m(v, sink, what);
  if (!m.ok()) return;
  int given = 0;
  if (LayeredValue n = m.get("naor"); n.defined()) {
    ++given;
    LayeredMap nm(n, sink, m.child("naor"));
    if (nm.ok()) {
      p.kind = HelpPolicyKind::kNaor;
      p.naor_reward = nm.number("reward", Bounds::positive(1e9), p.naor_reward);
      p.naor_cost_per_s = nm.number("cost_per_s", Bounds::positive(1e9), p.naor_cost_per_s);
      nm.finish();
    }
  }
  if (LayeredValue d = m.get("dynamic_threshold"); d.defined()) {
    ++given;
    LayeredMap dm(d, sink, m.child("dynamic_threshold"));
    if (dm.ok()) {
      p.kind = HelpPolicyKind::kDynamicThreshold;
      p.dt_alpha = dm.number("alpha", Bounds::positive(1e9), p.dt_alpha);
      p.dt_beta = dm.number("beta", Bounds::positive(1e9), p.dt_beta);
      p.dt_cost = dm.choice<queueing::ThresholdCost>(
                        "cost", "threshold cost",
                        {{"beta_over_k", queueing::ThresholdCost::kBetaOverK},
                         {"beta_times_k", queueing::ThresholdCost::kBetaTimesK}})
                      .value_or(p.dt_cost);
      dm.finish();
    }
  }
  if (LayeredValue q = m.get("q_table"); q.defined()) {
    ++given;
    read_q_table(q, boats, sink, p);
  }
  if (given != 1) {
    sink.error(m.where(), what + " needs exactly one of naor, dynamic_threshold, q_table",
               "or the word always");
  }
  m.finish();
}

}  // namespace

std::optional<HelpQueueSpec> read_help_queue(const LayeredValue& v, int boats,
                                             DiagnosticSink& sink) {
  if (!v.defined()) return std::nullopt;
  const std::size_t errors_before = sink.diagnostics().size();
  HelpQueueSpec q = default_help_queue_spec();
  q.where = v.where();
  LayeredMap m(v, sink, "mission.help_queue");
  if (!m.ok()) return std::nullopt;
  q.discipline = m.choice<queueing::Discipline>(
                      "discipline", "queue discipline",
                      {{"fifo", queueing::Discipline::kFifo}, {"sjf", queueing::Discipline::kSjf}})
                     .value_or(q.discipline);
  if (LayeredValue t = m.get("types"); t.defined()) read_types(t, sink, q);
  if (LayeredValue p = m.get("policy"); p.defined()) read_policy(p, boats, sink, q.policy);
  m.finish();
  if (sink.diagnostics().size() != errors_before) return std::nullopt;
  return q;
}

}  // namespace flotilla::mission
