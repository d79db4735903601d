// The mission's help desk: requests, the join/balk decision, the drawn service times, the one
// server in FIFO or SJF order, failures, and their mission records.
#include "engine/mission/help_queue.h"

#include <algorithm>
#include <stdexcept>

#include "engine/queueing/random_draws.h"

namespace flotilla::mission {
namespace {

// A learned policy from a checked Q-table: the learner of the table's method, greedy and
// read-only (every boat decides on the table, as QL-All Boats does for the single learner).
class LearnedHelpPolicy final : public queueing::BalkingPolicy {
 public:
  explicit LearnedHelpPolicy(const HelpPolicySpec& p) : learner_(p.learner, p.team, 0) {
    learner_.set_training(false);
    learner_.set_all_boats_learned(true);
    learner_.set_tables(p.q_tables->tables);
  }
  bool join(const queueing::Observation& o) override { return learner_.join(o); }

 private:
  queueing::BalkingLearner learner_;
};

}  // namespace

std::unique_ptr<queueing::BalkingPolicy> make_help_policy(const HelpQueueSpec& spec) {
  const HelpPolicySpec& p = spec.policy;
  const double mu = spec.policy_service_rate_per_s();
  switch (p.kind) {
    case HelpPolicyKind::kAlwaysJoin:
      return std::make_unique<queueing::AlwaysJoin>();
    case HelpPolicyKind::kNaor:
      return std::make_unique<queueing::NaorThreshold>(p.naor_reward, p.naor_cost_per_s, mu);
    case HelpPolicyKind::kDynamicThreshold:
      return std::make_unique<queueing::DynamicThreshold>(p.dt_alpha, p.dt_beta, mu, p.dt_cost);
    case HelpPolicyKind::kQTable:
      if (!p.q_tables) throw std::invalid_argument("help queue: the Q-table is not loaded");
      return std::make_unique<LearnedHelpPolicy>(p);
  }
  return std::make_unique<queueing::AlwaysJoin>();
}

HelpDesk::HelpDesk(const HelpQueueSpec& spec, MissionControl& control, std::uint64_t seed)
    : spec_(spec),
      control_(control),
      policy_(make_help_policy(spec)),
      service_rng_(seed, "mission/help_queue/service"),
      failure_rng_(seed, "mission/help_queue/failure"),
      queue_(spec.discipline) {}

HelpDesk::~HelpDesk() = default;

double HelpDesk::draw_service(HelpType type) {
  const ServiceTimeSpec& s = spec_.types[static_cast<std::size_t>(type)].service;
  switch (s.distribution) {
    case ServiceDistribution::kExponential:
      return queueing::exponential(service_rng_, s.rate_per_s);
    case ServiceDistribution::kFixed:
      return s.fixed_s;
    case ServiceDistribution::kUniform:
      return service_rng_.uniform(s.min_s, s.max_s);
  }
  return 0.0;
}

int HelpDesk::in_system() const {
  return static_cast<int>(queue_.size()) + (in_service_ ? 1 : 0);
}

HelpDecision HelpDesk::raise(BoatIndex boat, HelpType type, int tasks_left) {
  const double now = control_.now_s();
  const auto t = static_cast<std::size_t>(type);
  const int number = static_cast<int>(entries_.size()) + 1;
  // Drawn for every request, joined or not, so policies compared on one seed see the same
  // service times (common random numbers, as in the abstract model).
  Entry e{boat, type, now, draw_service(type)};
  const std::string name = control_.boat_name(boat);
  const std::string type_name = to_string(type);
  const int n_q = in_system();
  ++stats_.requests;
  ++stats_.requests_by_type[t];
  control_.record(sim::HelpRequested{{name, type_name, number}, n_q, tasks_left});
  queueing::Observation o;
  o.boat = boat.value;
  o.type = static_cast<int>(type);
  o.p_fail = spec_.types[t].p_fail;
  o.queue_length = n_q;
  o.tasks_left = std::max(1, tasks_left);  // the policies' N_tasks counts the task it is on
  o.time_s = now;
  HelpDecision d;
  d.request = number;
  d.joined = policy_->join(o);
  e.joined = d.joined;
  if (d.joined) {
    ++stats_.joins;
    control_.record(sim::HelpJoined{{name, type_name, number}, n_q + 1});
    queue_.push(queueing::Request{now, e.service_s, static_cast<std::uint64_t>(number), boat.value,
                                  static_cast<int>(type)});
    stats_.max_queue = std::max(stats_.max_queue, n_q + 1);
  } else {
    ++stats_.balks;
    ++stats_.balks_by_type[t];
    control_.record(sim::HelpBalked{{name, type_name, number}});
    // A battery request's failure is physical (the boat runs on until its battery is empty);
    // the others' is sampled with the type's probability (the physics has no hazard or link
    // loss) and counted: the boat carries on (the abstract model's `failure: counted`).
    if (type != HelpType::kBatteryRecharge && failure_rng_.uniform01() < spec_.types[t].p_fail) {
      d.failed = true;
      e.failed = true;
      ++stats_.failures;
      ++stats_.failures_by_type[t];
      control_.record(sim::HelpFailed{{name, type_name, number}, "sampled"});
    }
  }
  entries_.push_back(e);
  return d;
}

void HelpDesk::start_next(double now) {
  if (in_service_ || queue_.empty()) return;
  const queueing::Request r = queue_.pop_next();
  in_service_ = static_cast<int>(r.sequence);
  // A request raised after the previous service ended (within the same control period) starts
  // when it was raised, not before.
  service_started_s_ = std::max(now, r.arrival_s);
}

std::vector<ServedHelp> HelpDesk::advance() {
  const double now = control_.now_s();
  std::vector<ServedHelp> out;
  start_next(now);
  // Several services may end within one control period (short ones): each starts when the
  // previous one ended, not at the next tick.
  while (in_service_) {
    Entry& e = entries_[static_cast<std::size_t>(*in_service_ - 1)];
    const double end = service_started_s_ + e.service_s;
    if (now + 1e-9 < end) break;
    e.served = true;
    const double wait = service_started_s_ - e.raised_s;
    ++stats_.served;
    stats_.total_wait_s += wait;
    stats_.total_sojourn_s += end - e.raised_s;
    control_.record(sim::HelpServed{
        {control_.boat_name(e.boat), to_string(e.type), *in_service_}, wait, e.service_s});
    out.push_back({*in_service_, e.boat, e.type});
    in_service_.reset();
    start_next(end);
  }
  return out;
}

void HelpDesk::on_battery_empty(BoatIndex boat) {
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    Entry& e = entries_[i];
    if (e.boat != boat || e.joined || e.failed || e.type != HelpType::kBatteryRecharge) continue;
    e.failed = true;
    ++stats_.failures;
    ++stats_.failures_by_type[static_cast<std::size_t>(HelpType::kBatteryRecharge)];
    control_.record(sim::HelpFailed{
        {control_.boat_name(boat), to_string(e.type), static_cast<int>(i) + 1}, "battery_empty"});
  }
}

bool HelpDesk::served(int request) const {
  return request >= 1 && request <= static_cast<int>(entries_.size()) &&
         entries_[static_cast<std::size_t>(request - 1)].served;
}

int HelpDesk::pending_of(BoatIndex boat) const {
  int n = 0;
  for (const Entry& e : entries_) n += e.boat == boat && e.joined && !e.served ? 1 : 0;
  return n;
}

}  // namespace flotilla::mission
