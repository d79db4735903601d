// Per-configuration statistics from runs.csv rows.
#include "engine/experiment/analysis.h"

#include <cstdlib>

#include "engine/experiment/run_record.h"
#include "engine/stats/descriptive.h"

namespace flotilla::experiment {

const GainResult* ConfigResult::gain(const std::string& name) const {
  for (const GainResult& g : gains) {
    if (g.name == name) return &g;
  }
  return nullptr;
}

std::optional<double> ConfigResult::value(const std::string& quantity) const {
  if (const GainResult* g = gain(quantity)) {
    if (g->pairs == 0) return std::nullopt;
    return g->gain;
  }
  for (const MeanResult& m : means) {
    if (m.name == quantity) return m.n == 0 ? std::nullopt : std::optional<double>(m.mean);
  }
  return std::nullopt;
}

namespace {

// Why a seed is not usable ("" when it is): a condition's run missing or not completed, or the
// `keep` metric differing from the configuration's level.
std::string unusable(const ExperimentSpec& e, std::size_t config,
                     const std::vector<const RunRow*>& by_condition,
                     const std::vector<std::string>& end_reasons) {
  for (std::size_t k = 0; k < e.conditions.size(); ++k) {
    if (!by_condition[k]) {
      std::string why = e.conditions[k].name;  // piece by piece: GCC PR 105651
      why += " ";
      why += end_reasons[k].empty() ? std::string("not run") : end_reasons[k];
      return why;
    }
  }
  if (!e.keep_factor) return "";
  const Level& level =
      e.factors[*e.keep_factor].levels[e.configurations[config].levels[*e.keep_factor]];
  const double wanted = std::strtod(level.name.c_str(), nullptr);
  for (std::size_t k = 0; k < e.conditions.size(); ++k) {
    const auto v = by_condition[k]->number(e.keep_metric);
    if (!v || *v != wanted) {
      std::string why = e.conditions[k].name;  // piece by piece: GCC PR 105651
      why += " ";
      why += e.keep_metric;
      why += " ";
      why += v ? format_double(*v) : std::string("empty");
      why += ", not ";
      why += level.name;
      return why;
    }
  }
  return "";
}

}  // namespace

Analysis analyze(const ExperimentSpec& e, const std::vector<Job>& jobs, const RunsByJob& runs) {
  Analysis a;
  a.jobs = jobs.size();
  // rows[config][seed][condition]: the completed run or null; why[...]: the end reason otherwise.
  const auto seeds =
      static_cast<std::size_t>(e.repetitions) + static_cast<std::size_t>(e.spare_seeds);
  const auto reps = static_cast<std::size_t>(e.repetitions);
  std::vector<std::vector<std::vector<const RunRow*>>> rows(
      e.configurations.size(),
      std::vector<std::vector<const RunRow*>>(
          seeds, std::vector<const RunRow*>(e.conditions.size(), nullptr)));
  std::vector<std::vector<std::vector<std::string>>> why(
      e.configurations.size(),
      std::vector<std::vector<std::string>>(seeds, std::vector<std::string>(e.conditions.size())));
  for (const auto& [index, row] : runs) {
    if (index >= jobs.size()) continue;
    const Job& j = jobs[index];
    ++a.runs;
    const auto s = static_cast<std::size_t>(j.seed - e.first_seed);
    if (row.completed()) {
      ++a.completed;
      rows[j.configuration][s][j.condition] = &row;
    } else {
      why[j.configuration][s][j.condition] = row.figure("end_reason");
      a.not_completed.push_back(j.id + ": " + row.figure("end_reason"));
    }
  }
  for (std::size_t c = 0; c < e.configurations.size(); ++c) {
    ConfigResult cr;
    cr.id = e.configurations[c].id;
    std::vector<std::size_t> kept;  // seed offsets
    std::vector<std::string> rejected;
    for (std::size_t s = 0; s < seeds && kept.size() < reps; ++s) {
      const std::string reason = unusable(e, c, rows[c][s], why[c][s]);
      if (reason.empty()) {
        kept.push_back(s);
        cr.redrawn.insert(cr.redrawn.end(), rejected.begin(), rejected.end());
        rejected.clear();
      } else {
        std::string entry = std::to_string(e.first_seed + static_cast<long long>(s));
        entry += ": ";
        entry += reason;
        rejected.push_back(std::move(entry));
      }
    }
    // Seeds tried after the last usable one count as re-drawn too when they were needed.
    if (kept.size() < reps) cr.redrawn.insert(cr.redrawn.end(), rejected.begin(), rejected.end());
    for (std::size_t s : kept) cr.seeds.push_back(e.first_seed + static_cast<long long>(s));
    for (const GainSpec& g : e.gains) {
      std::vector<double> vs, vi;
      for (std::size_t s : kept) {
        const RunRow* st = rows[c][s][g.standard_index];
        const RunRow* in = rows[c][s][g.interrupt_index];
        const auto a_v = st->number(g.metric);
        const auto b_v = in->number(g.metric);
        if (!a_v || !b_v) continue;
        vs.push_back(*a_v);
        vi.push_back(*b_v);
      }
      GainResult gr;
      gr.name = g.name;
      gr.pairs = vs.size();
      gr.mean_standard = stats::mean(vs);
      gr.mean_interrupt = stats::mean(vi);
      const auto gains = stats::relative_gains_percent(vs, vi);
      gr.gain = stats::mean(gains);
      gr.gain_sem = stats::standard_error(gains);
      gr.welch = stats::welch_t_test(vs, vi);
      gr.paired = stats::paired_t_test(vs, vi);
      gr.significant = stats::significant(gr.welch);
      cr.gains.push_back(std::move(gr));
    }
    for (const MeanSpec& m : e.means) {
      std::vector<double> v;
      for (std::size_t s : kept) {
        if (const auto x = rows[c][s][m.condition_index]->number(m.metric)) v.push_back(*x);
      }
      const stats::SampleSummary s = stats::summarize(v);
      cr.means.push_back({m.name, s.n, s.mean, s.sd});
    }
    a.configs.push_back(std::move(cr));
  }
  return a;
}

}  // namespace flotilla::experiment
