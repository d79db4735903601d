// State encodings, the per-method agent and its Q-updates.
#include "engine/queueing/learners/balking_learner.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace flotilla::queueing {
namespace {

int max_tasks_of(const TeamConfig& t) {
  return (t.tasks + t.boats - 1) / t.boats;
}

std::string text(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// S_b of one boat in the joint state: Autonomy, Waiting, Failed, or deciding with type j.
std::uint64_t status_code(BoatStatus s, int deciding_type) {
  switch (s) {
    case BoatStatus::kAutonomy:
      return 0;
    case BoatStatus::kWaiting:
      return 1;
    case BoatStatus::kFailed:
      return 2;
    case BoatStatus::kDeciding:
      return 3 + static_cast<std::uint64_t>(deciding_type);
  }
  return 0;
}

}  // namespace

std::string method_name(LearnMethod m) {
  switch (m) {
    case LearnMethod::kSingle:
      return "single";
    case LearnMethod::kFullState:
      return "fullstate";
    case LearnMethod::kUq:
      return "uq";
    case LearnMethod::kOq:
      return "oq";
  }
  return "?";
}

LearnerConfig default_learner_config(LearnMethod m) {
  LearnerConfig c;
  c.method = m;
  c.reward = m == LearnMethod::kSingle ? RewardKind::kThesis62 : RewardKind::kTimeCost;
  return c;
}

learning::ObservationSchema learner_schema(const LearnerConfig& lc, const TeamConfig& team) {
  const int types = static_cast<int>(team.types.size());
  const int k = max_tasks_of(team);
  learning::ObservationSchema s;
  s.name = "balking/" + method_name(lc.method);
  s.actions = {"join", "balk"};
  switch (lc.method) {
    case LearnMethod::kSingle:
    case LearnMethod::kOq:
      s.fields = {{"type", types}, {"tasks_left", k}, {"queue_length", lc.queue_cap + 1}};
      break;
    case LearnMethod::kUq:
      s.fields = {{"type", types}, {"tasks_left", k}};
      break;
    case LearnMethod::kFullState:
      for (int b = 0; b < team.boats; ++b) {
        s.fields.emplace_back("boat" + std::to_string(b), (3 + types) * (k + 1));
      }
      break;
  }
  return s;
}

learning::ConfigPairs learner_config_pairs(const LearnerConfig& lc, const TeamConfig& team) {
  static const char* kRewards[] = {"thesis62", "time_cost", "literal"};
  learning::ConfigPairs p{
      {"method", method_name(lc.method)},
      {"reward", kRewards[static_cast<int>(lc.reward)]},
      {"target", lc.target == UpdateTarget::kNextDecision ? "next_decision" : "post_action"},
      {"alpha", text(lc.rates.alpha)},
      {"gamma", text(lc.rates.gamma)},
      {"epsilon", text(lc.epsilon)},
      {"queue_cap", std::to_string(lc.queue_cap)},
      {"boats", std::to_string(team.boats)},
      {"tasks", std::to_string(team.tasks)},
      {"events_per_episode", std::to_string(team.events_per_episode)},
      {"arrival_rate_per_s", text(team.arrival_rate_per_s)},
      {"service_rate_per_s", text(team.service_rate_per_s)},
      {"discipline", team.discipline == Discipline::kFifo ? "fifo" : "sjf"},
      {"arrivals", team.arrivals == ArrivalProcess::kOpen ? "open" : "autonomous"}};
  std::string types;
  for (const RequestType& t : team.types) {
    if (!types.empty()) types += ";";
    types += t.name;
    types += ":";
    types += text(t.p_fail);
  }
  p.emplace_back("types", types);
  if (lc.method == LearnMethod::kSingle) {
    p.emplace_back(
        "others", "dynamic_threshold alpha " + text(lc.dt_alpha) + " beta " + text(lc.dt_beta) +
                      (lc.dt_cost == ThresholdCost::kBetaOverK ? " beta_over_k" : " beta_times_k"));
  }
  return p;
}

BalkingLearner::BalkingLearner(LearnerConfig config, const TeamConfig& team, std::uint64_t seed)
    : config_(config),
      types_(static_cast<int>(team.types.size())),
      max_tasks_(max_tasks_of(team)),
      boats_(team.boats),
      others_(config_.dt_alpha, config_.dt_beta, team.service_rate_per_s, config_.dt_cost) {
  const learning::ObservationSchema schema = learner_schema(config_, team);
  std::uint64_t dense = 1;
  for (const auto& f : schema.fields) dense *= static_cast<std::uint64_t>(f.second);
  const bool per_boat = config_.method == LearnMethod::kUq || config_.method == LearnMethod::kOq;
  const int count = per_boat ? boats_ : 1;
  for (int i = 0; i < count; ++i) {
    tables_.emplace_back(2, config_.method == LearnMethod::kFullState ? 0 : dense);
    explorers_.emplace_back(
        config_.epsilon,
        RngStream(seed, "balking/explore/" + method_name(config_.method) + std::to_string(i)));
  }
  pending_.resize(
      static_cast<std::size_t>(per_boat || config_.method == LearnMethod::kSingle ? boats_ : 1));
  set_reward_rates(team.arrival_rate_per_s, team.service_rate_per_s);
}

void BalkingLearner::set_reward_rates(double arrival_rate_per_s, double service_rate_per_s) {
  config_.reward_params.arrival_rate_per_s = arrival_rate_per_s;
  config_.reward_params.mean_service_s = 1.0 / service_rate_per_s;
}

void BalkingLearner::set_tables(std::vector<learning::QTable> tables) {
  if (tables.size() != tables_.size()) throw std::invalid_argument("wrong number of Q-tables");
  tables_ = std::move(tables);
}

bool BalkingLearner::learns_for(int boat) const {
  if (config_.method != LearnMethod::kSingle) return true;
  return boat == 0 || (all_boats_ && !training_);
}

std::size_t BalkingLearner::table_of(int boat) const {
  const bool per_boat = config_.method == LearnMethod::kUq || config_.method == LearnMethod::kOq;
  return per_boat ? static_cast<std::size_t>(boat) : 0;
}

std::size_t BalkingLearner::pending_slot(int boat) const {
  return config_.method == LearnMethod::kFullState ? 0 : static_cast<std::size_t>(boat);
}

std::uint64_t BalkingLearner::encode(const Observation& o) const {
  const auto type = static_cast<std::uint64_t>(o.type);
  const auto k = static_cast<std::uint64_t>(std::clamp(o.tasks_left, 1, max_tasks_) - 1);
  const auto cap = static_cast<std::uint64_t>(config_.queue_cap);
  const auto n_q = static_cast<std::uint64_t>(std::min(o.queue_length, config_.queue_cap));
  const auto tasks = static_cast<std::uint64_t>(max_tasks_);
  switch (config_.method) {
    case LearnMethod::kSingle:
    case LearnMethod::kOq:
      return (type * tasks + k) * (cap + 1) + n_q;
    case LearnMethod::kUq:
      return type * tasks + k;
    case LearnMethod::kFullState: {
      const std::uint64_t base = static_cast<std::uint64_t>(3 + types_) * (tasks + 1);
      std::uint64_t key = 0, scale = 1;
      for (std::size_t b = 0; b < o.statuses.size(); ++b) {
        const auto t = static_cast<std::uint64_t>(std::clamp(o.tasks[b], 0, max_tasks_));
        key += (status_code(o.statuses[b], o.type) * (tasks + 1) + t) * scale;
        scale *= base;
      }
      return key;
    }
  }
  return 0;
}

void BalkingLearner::flush(Pending& p, std::size_t table, std::optional<std::uint64_t> next) {
  if (!p.active) return;
  if (training_) {
    learning::q_update(tables_[table], p.key, p.action, p.reward, next, config_.rates);
  }
  p.active = false;
}

bool BalkingLearner::join(const Observation& o) {
  if (!learns_for(o.boat)) return others_.join(o);
  const std::size_t t = config_.method == LearnMethod::kSingle ? 0 : table_of(o.boat);
  const std::uint64_t key = encode(o);
  flush(pending_[pending_slot(o.boat)], t, key);
  deciding_key_ = key;
  deciding_action_ =
      training_ ? explorers_[t].choose(tables_[t], key) : tables_[t].greedy_action(key);
  return deciding_action_ == 0;
}

bool BalkingLearner::outcome(const Observation& o, bool joined, bool failed) {
  if (!learns_for(o.boat)) return false;
  const double r = balking_reward(config_.reward, config_.reward_params, o, joined, failed);
  episode_reward_ += r;
  const std::size_t t = config_.method == LearnMethod::kSingle ? 0 : table_of(o.boat);
  Pending& p = pending_[pending_slot(o.boat)];
  p = {true, deciding_key_, deciding_action_, r};
  const bool learner_done =
      config_.method == LearnMethod::kSingle && training_ && (failed || o.tasks_left <= 1);
  if (config_.target == UpdateTarget::kPostAction || learner_done) flush(p, t, std::nullopt);
  // 6.2.2: the learner's episode ends when it fails or has finished its tasks.
  return learner_done;
}

void BalkingLearner::episode_end() {
  for (std::size_t i = 0; i < pending_.size(); ++i) {
    const std::size_t t =
        config_.method == LearnMethod::kSingle ? 0 : table_of(static_cast<int>(i));
    flush(pending_[i], std::min(t, tables_.size() - 1), std::nullopt);
  }
  last_episode_reward_ = episode_reward_;
  episode_reward_ = 0.0;
}

}  // namespace flotilla::queueing
