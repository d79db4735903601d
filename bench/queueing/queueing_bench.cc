// Throughput of the balking model: team-model events per second (always join and eq. 6.1, and
// with the Leave action offered at every event), Table 6.2's 60 runs, one OQ training run of 5000
// episodes, Fig. 6.8 at the spec's lengths (training included), and the plain queue's arrivals
// per second. Timings are reported, never asserted.
#include <benchmark/benchmark.h>

#include "engine/core/rng.h"
#include "engine/queueing/balking_policy.h"
#include "engine/queueing/learners/balking_figures.h"
#include "engine/queueing/learners/balking_training.h"
#include "engine/queueing/learners/leave_rule.h"
#include "engine/queueing/open_queue.h"
#include "engine/queueing/team_model.h"

namespace flotilla::queueing {
namespace {

void team_events(benchmark::State& state, bool dynamic_threshold) {
  TeamConfig c;
  c.tasks = 1'000'000;  // long episodes: the loop, not the episode set-up
  c.events_per_episode = 100'000;
  TeamSim sim(c, 1);
  AlwaysJoin always;
  DynamicThreshold dt(10.0, 3.0, 0.27);
  BalkingPolicy* p = dynamic_threshold ? static_cast<BalkingPolicy*>(&dt) : &always;
  PolicyAgent agent(std::vector<BalkingPolicy*>(5, p));
  std::int64_t events = 0;
  for (auto _ : state) {  // NOLINT(clang-analyzer-deadcode.DeadStores): the benchmark loop
    const EpisodeStats e = sim.run_episode(agent);
    benchmark::DoNotOptimize(e.total_wait_s);
    events += e.requests;
  }
  state.counters["events_per_s"] =
      benchmark::Counter(static_cast<double>(events), benchmark::Counter::kIsRate);
}

void bm_team_model_events_dynamic_threshold(benchmark::State& state) {
  team_events(state, true);
}
BENCHMARK(bm_team_model_events_dynamic_threshold)->Unit(benchmark::kMillisecond);

void bm_team_model_events_thesis_episodes(benchmark::State& state) {
  // 30-event episodes as in Table 6.2 (episode set-up included).
  TeamSim sim(TeamConfig{}, 1);
  DynamicThreshold dt(10.0, 3.0, 0.27);
  PolicyAgent agent(std::vector<BalkingPolicy*>(5, &dt));
  std::int64_t events = 0;
  for (auto _ : state) {  // NOLINT(clang-analyzer-deadcode.DeadStores): the benchmark loop
    const EpisodeStats e = sim.run_episode(agent);
    benchmark::DoNotOptimize(e.total_wait_s);
    events += e.requests;
  }
  state.counters["events_per_s"] =
      benchmark::Counter(static_cast<double>(events), benchmark::Counter::kIsRate);
}
BENCHMARK(bm_team_model_events_thesis_episodes);

void bm_table62(benchmark::State& state) {
  for (auto _ : state) {  // NOLINT(clang-analyzer-deadcode.DeadStores): the benchmark loop
    double sum = 0.0;
    for (int row = 0; row < 3; ++row) {
      for (int run = 0; run < 20; ++run) {
        TeamConfig t;
        if (row == 1) t.discipline = Discipline::kSjf;
        DynamicThreshold dt(10.0, 3.0, 0.27);
        AlwaysJoin always;
        BalkingPolicy* p = row == 0 ? static_cast<BalkingPolicy*>(&dt) : &always;
        PolicyAgent agent(std::vector<BalkingPolicy*>(5, p));
        sum += test_run(agent, t, derive_seed(1, "experiment/run" + std::to_string(run)),
                        RewardKind::kTimeCost, {})
                   .total_wait_s;
      }
    }
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(bm_table62)->Unit(benchmark::kMicrosecond);

void bm_oq_training5000_episodes(benchmark::State& state) {
  TeamConfig team;
  team.events_per_episode = 20;
  const LearnerConfig lc = default_learner_config(LearnMethod::kOq);
  for (auto _ : state) {  // NOLINT(clang-analyzer-deadcode.DeadStores): the benchmark loop
    const TrainingResult r = train_learner(lc, team, {5000, -1, 0.0, {}}, 1);
    benchmark::DoNotOptimize(r.curve.back().reward);
  }
}
BENCHMARK(bm_oq_training5000_episodes)->Unit(benchmark::kMillisecond);

// The Leave rule asked for every waiting request at each event (eq. 6.1 decides the joins).
void bm_team_model_events_leave_rule(benchmark::State& state) {
  TeamConfig c;
  c.tasks = 1'000'000;
  c.events_per_episode = 100'000;
  TeamSim sim(c, 1);
  DynamicThreshold dt(10.0, 3.0, 0.27);
  PolicyAgent joins(std::vector<BalkingPolicy*>(5, &dt));
  LeaveRuleAgent agent(joins, RewardParams{});
  std::int64_t events = 0;
  for (auto _ : state) {  // NOLINT(clang-analyzer-deadcode.DeadStores): the benchmark loop
    const EpisodeStats e = sim.run_episode(agent);
    benchmark::DoNotOptimize(e.total_wait_s);
    events += e.requests;
  }
  state.counters["events_per_s"] =
      benchmark::Counter(static_cast<double>(events), benchmark::Counter::kIsRate);
}
BENCHMARK(bm_team_model_events_leave_rule)->Unit(benchmark::kMillisecond);

// Fig. 6.8 as `experiment balking --figure 6.8` computes it: FullState, UQ and OQ trained on 10
// seeds x 5000 episodes, then 5 bars x 30 test runs, on one thread.
void bm_figure68(benchmark::State& state) {
  for (auto _ : state) {  // NOLINT(clang-analyzer-deadcode.DeadStores): the benchmark loop
    FigureLab lab(default_balking_settings(), FigureOptions{});
    const BarFigure f = lab.bars("6.8");
    benchmark::DoNotOptimize(f.bars.back().runs.back());
  }
}
BENCHMARK(bm_figure68)->Unit(benchmark::kMillisecond)->Iterations(2);

void bm_plain_queue_arrivals(benchmark::State& state) {
  OpenQueueConfig c;
  c.arrival_rate_per_s = 0.135;
  c.service_rate_per_s = 0.27;
  c.arrivals = 1'000'000;
  std::int64_t arrivals = 0;
  for (auto _ : state) {  // NOLINT(clang-analyzer-deadcode.DeadStores): the benchmark loop
    const OpenQueueResult r = simulate_open_queue(c, nullptr, 1);
    benchmark::DoNotOptimize(r.wait_s.mean);
    arrivals += static_cast<std::int64_t>(c.arrivals + c.warmup_arrivals);
  }
  state.counters["arrivals_per_s"] =
      benchmark::Counter(static_cast<double>(arrivals), benchmark::Counter::kIsRate);
}
BENCHMARK(bm_plain_queue_arrivals)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace flotilla::queueing
