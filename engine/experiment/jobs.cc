// Job expansion, per-job scenario and overrides, shards, and the up-front scenario check.
#include "engine/experiment/jobs.h"

#include <stdexcept>

#include "engine/mission/mission_loader.h"

namespace flotilla::experiment {

std::vector<Job> all_jobs(const ExperimentSpec& e) {
  std::vector<Job> jobs;
  for (std::size_t c = 0; c < e.configurations.size(); ++c) {
    for (std::size_t k = 0; k < e.conditions.size(); ++k) {
      for (int r = 0; r < e.repetitions + e.spare_seeds; ++r) {
        Job j;
        j.index = jobs.size();
        j.configuration = c;
        j.condition = k;
        j.seed = e.first_seed + r;
        j.id = e.configurations[c].id + "/" + e.conditions[k].name + "/" + std::to_string(j.seed);
        jobs.push_back(std::move(j));
      }
    }
  }
  return jobs;
}

JobScenario job_scenario(const ExperimentSpec& e, const Job& job) {
  JobScenario s;
  s.path = e.scenario;
  world::ScenarioOverrides set = e.set;
  const Configuration& c = e.configurations[job.configuration];
  for (std::size_t f = 0; f < c.levels.size(); ++f) {
    const Level& l = e.factors[f].levels[c.levels[f]];
    if (!l.scenario.empty()) s.path = l.scenario;
    set.append(l.set);
  }
  set.append(e.conditions[job.condition].set);
  s.overrides.seed = static_cast<std::uint64_t>(job.seed);
  s.overrides.set = std::move(set);
  return s;
}

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used = 0;
    s.k = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("junk");
    const std::string rest = text.substr(slash + 1);
    s.n = std::stoi(rest, &used);
    if (used != rest.size()) throw std::invalid_argument("junk");
  } catch (const std::exception&) {
    throw std::invalid_argument("--shard must be K/N with whole numbers, e.g. 2/8, got '" + text +
                                "'");
  }
  if (s.n < 1 || s.k < 1 || s.k > s.n) {
    throw std::invalid_argument("--shard K/N needs 1 <= K <= N, got '" + text + "'");
  }
  return s;
}

void check_scenarios(const ExperimentSpec& e) {
  std::vector<Diagnostic> problems;
  std::vector<std::string> seen;
  for (const Job& j : all_jobs(e)) {
    if (j.seed != e.first_seed) continue;
    const JobScenario s = job_scenario(e, j);
    try {
      (void)mission::load_mission_scenario(s.path, s.overrides.seed, s.overrides.set);
    } catch (const LoadError& err) {
      for (const Diagnostic& d : err.diagnostics()) {
        if (d.severity != Severity::kError) continue;
        const std::string text = d.format();
        bool dup = false;
        for (const std::string& t : seen) dup = dup || t == text;
        if (dup) continue;  // the same bad override, shared by several configurations
        seen.push_back(text);
        Diagnostic note = d;
        note.hint = note.hint.empty() ? "in job " + j.id : note.hint + " (in job " + j.id + ")";
        problems.push_back(std::move(note));
      }
    }
  }
  if (!problems.empty()) throw LoadError(std::move(problems));
}

}  // namespace flotilla::experiment
