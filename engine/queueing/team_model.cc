// The event loop of the team model (team_model.h).
#include "engine/queueing/team_model.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "engine/queueing/random_draws.h"

namespace flotilla::queueing {

std::string config_problem(const TeamConfig& c) {
  if (c.boats < 1) return "boats must be >= 1";
  if (c.tasks < c.boats) return "tasks must be at least one per boat";
  if (!(c.arrival_rate_per_s > 0.0)) return "the arrival rate must be > 0";
  if (!(c.service_rate_per_s > 0.0)) return "the service rate must be > 0";
  if (c.events_per_episode < 1) return "events per episode must be >= 1";
  if (c.types.empty()) return "at least one request type is needed";
  double sum = 0.0;
  for (const RequestType& t : c.types) {
    if (t.p_fail < 0.0 || t.p_fail > 1.0) return "p_fail of '" + t.name + "' must be in [0, 1]";
    if (t.share < 0.0) return "the share of '" + t.name + "' must be >= 0";
    if (t.service_rate_per_s < 0.0) return "the service rate of '" + t.name + "' must be >= 0";
    sum += t.share;
  }
  if (std::abs(sum - 1.0) > 1e-6) return "the type shares must sum to 1";
  if (c.failure == FailureMode::kRepair && !(c.repair_mean_s > 0.0)) {
    return "the repair mean must be > 0";
  }
  return "";
}

TeamSim::TeamSim(TeamConfig config, std::uint64_t master_seed)
    : config_(std::move(config)),
      arrivals_(master_seed, "balking/arrivals"),
      types_(master_seed, "balking/types"),
      boat_pick_(master_seed, "balking/boat_pick"),
      service_(master_seed, "balking/service"),
      failure_(master_seed, "balking/failure"),
      leave_(master_seed, "balking/leave"),
      queue_(config_.discipline) {
  std::vector<double> shares;
  for (const RequestType& t : config_.types) shares.push_back(t.share);
  set_type_shares(shares);
  const auto n = static_cast<std::size_t>(config_.boats);
  status_.assign(n, BoatStatus::kAutonomy);
  tasks_.assign(n, 0);
  pending_.assign(n, 0);
  eligible_.reserve(n);
}

void TeamSim::set_rates(double arrival_rate_per_s, double service_rate_per_s) {
  config_.arrival_rate_per_s = arrival_rate_per_s;
  config_.service_rate_per_s = service_rate_per_s;
}

void TeamSim::set_type_shares(const std::vector<double>& shares) {
  cumulative_share_.clear();
  double sum = 0.0;
  for (std::size_t i = 0; i < config_.types.size(); ++i) {
    config_.types[i].share = i < shares.size() ? shares[i] : 0.0;
    sum += config_.types[i].share;
    cumulative_share_.push_back(sum);
  }
  for (double& c : cumulative_share_) c /= sum;
  cumulative_share_.back() = 1.0;
}

double TeamSim::service_rate_of(int type) const {
  if (type < 0) return 1.0 / config_.repair_mean_s;
  const double r = config_.types[static_cast<std::size_t>(type)].service_rate_per_s;
  return r > 0.0 ? r : config_.service_rate_per_s;
}

void TeamSim::reset() {
  const int n = config_.boats;
  for (int b = 0; b < n; ++b) {
    const auto i = static_cast<std::size_t>(b);
    status_[i] = BoatStatus::kAutonomy;
    tasks_[i] = config_.tasks / n + (b < config_.tasks % n ? 1 : 0);
    pending_[i] = 0;
  }
  queue_.clear();
  in_service_ = false;
  busy_until_s_ = 0.0;
  now_s_ = 0.0;
  sequence_ = 0;
  stats_ = EpisodeStats{};
}

void TeamSim::start_next(double now_s) {
  current_ = queue_.pop_next();
  current_start_s_ = now_s;
  busy_until_s_ = now_s + current_.service_s;
  in_service_ = true;
}

void TeamSim::complete_current() {
  const double end = busy_until_s_;
  stats_.total_wait_s += end - current_.arrival_s;
  stats_.queue_wait_s += current_start_s_ - current_.arrival_s;
  ++stats_.served;
  if (served_out_ != nullptr) served_out_->push_back({current_, current_start_s_, end});
  if (current_.boat >= 0) {
    const auto b = static_cast<std::size_t>(current_.boat);
    if (--pending_[b] == 0 && status_[b] == BoatStatus::kWaiting) {
      status_[b] = BoatStatus::kAutonomy;
    }
  }
  in_service_ = false;
  if (!queue_.empty()) start_next(end);
}

void TeamSim::advance_to(double t_s) {
  while (in_service_ && busy_until_s_ <= t_s) complete_current();
  now_s_ = t_s;
}

int TeamSim::pick_boat(bool autonomous_only) {
  eligible_.clear();
  for (int b = 0; b < config_.boats; ++b) {
    const auto i = static_cast<std::size_t>(b);
    if (tasks_[i] <= 0 || status_[i] == BoatStatus::kFailed) continue;
    if (autonomous_only && status_[i] != BoatStatus::kAutonomy) continue;
    eligible_.push_back(b);
  }
  if (eligible_.empty()) return -1;
  return eligible_[static_cast<std::size_t>(boat_pick_.below(eligible_.size()))];
}

void TeamSim::offer_leave(TeamAgent& agent) {
  leave_scratch_.clear();
  for (std::size_t i = 0; i < queue_.size(); ++i) leave_scratch_.push_back(queue_.at(i));
  // Asked in arrival order, whatever the storage order of the discipline.
  std::sort(leave_scratch_.begin(), leave_scratch_.end(),
            [](const Request& a, const Request& b) { return a.sequence < b.sequence; });
  for (const Request& r : leave_scratch_) {
    if (r.boat < 0 || r.type < 0) continue;  // repair jobs stay
    const auto b = static_cast<std::size_t>(r.boat);
    const RequestType& rt = config_.types[static_cast<std::size_t>(r.type)];
    Observation o;
    o.boat = r.boat;
    o.type = r.type;
    o.p_fail = rt.p_fail;
    o.queue_length = static_cast<int>(queue_.ahead_of(r)) + (in_service_ ? 1 : 0);
    o.tasks_left = tasks_[b];
    o.time_s = now_s_;
    o.statuses = status_;
    o.tasks = tasks_;
    if (!agent.leave(o, now_s_ - r.arrival_s)) continue;
    queue_.remove(r.sequence);
    ++stats_.leaves;
    stats_.total_wait_s += now_s_ - r.arrival_s;
    stats_.queue_wait_s += now_s_ - r.arrival_s;
    const bool failed = leave_.uniform01() < rt.p_fail;
    if (--pending_[b] == 0 && status_[b] == BoatStatus::kWaiting) {
      status_[b] = BoatStatus::kAutonomy;
    }
    if (failed) {
      ++stats_.failures;
      if (config_.failure == FailureMode::kAbsorbing) status_[b] = BoatStatus::kFailed;
    }
    agent.left(o, failed);
  }
}

EpisodeStats TeamSim::run_episode(TeamAgent& agent) {
  reset();
  const bool autonomous = config_.arrivals == ArrivalProcess::kAutonomous;
  for (int e = 0; e < config_.events_per_episode; ++e) {
    double remaining = exponential(arrivals_, config_.arrival_rate_per_s);
    int boat = -1;
    if (!autonomous) {
      advance_to(now_s_ + remaining);
      boat = pick_boat(false);
    } else {
      // The clock runs only while some boat is autonomous: spend the draw across completions.
      for (;;) {
        const bool any = pick_boat(true) >= 0;
        if (!any) {
          if (!in_service_) break;
          advance_to(busy_until_s_);
          continue;
        }
        if (!in_service_ || now_s_ + remaining < busy_until_s_) {
          advance_to(now_s_ + remaining);
          break;
        }
        remaining -= busy_until_s_ - now_s_;
        advance_to(busy_until_s_);
      }
      boat = pick_boat(true);
    }
    if (boat < 0) break;  // no boat can get an event: the episode is over
    if (agent.offers_leave()) offer_leave(agent);
    const auto b = static_cast<std::size_t>(boat);
    const double u_type = types_.uniform01();
    int type = 0;
    while (u_type >= cumulative_share_[static_cast<std::size_t>(type)]) ++type;
    const RequestType& rt = config_.types[static_cast<std::size_t>(type)];
    const double service_s = exponential(service_, service_rate_of(type));
    const double u_fail = failure_.uniform01();

    Observation o;
    o.boat = boat;
    o.type = type;
    o.p_fail = rt.p_fail;
    o.queue_length = static_cast<int>(queue_.size()) + (in_service_ ? 1 : 0);
    o.tasks_left = tasks_[b];
    o.time_s = now_s_;
    status_[b] = BoatStatus::kDeciding;
    o.statuses = status_;
    o.tasks = tasks_;
    const bool joined = agent.join(o);
    ++stats_.requests;
    --tasks_[b];  // one task per event, whatever the outcome (spec 2.4)
    bool failed = false;
    if (joined) {
      ++stats_.joins;
      ++pending_[b];
      status_[b] = BoatStatus::kWaiting;
      queue_.push({now_s_, service_s, sequence_++, boat, type});
      if (!in_service_) start_next(now_s_);
    } else {
      ++stats_.balks;
      failed = u_fail < rt.p_fail;
      status_[b] = pending_[b] > 0 ? BoatStatus::kWaiting : BoatStatus::kAutonomy;
      if (failed) {
        ++stats_.failures;
        if (config_.failure == FailureMode::kAbsorbing) {
          status_[b] = BoatStatus::kFailed;
        } else if (config_.failure == FailureMode::kRepair) {
          ++pending_[b];
          status_[b] = BoatStatus::kWaiting;
          queue_.push(
              {now_s_, exponential(failure_, 1.0 / config_.repair_mean_s), sequence_++, boat, -1});
          if (!in_service_) start_next(now_s_);
        }
      }
    }
    if (agent.outcome(o, joined, failed)) {
      stats_.stopped_by_agent = true;
      break;
    }
  }
  if (config_.drain) {
    while (in_service_) complete_current();
    now_s_ = std::max(now_s_, busy_until_s_);
  }
  stats_.end_s = now_s_;
  agent.episode_end();
  return stats_;
}

}  // namespace flotilla::queueing
