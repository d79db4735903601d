// The `mission.help_queue` section as loaded (docs/balking.md, "Help queue in missions"): the
// operator as the single server of thesis chapter 6. Requests of the Table 6.1 types (battery
// recharge, dangerous area, losing connection) get a drawn service time per type, are served one
// at a time in FIFO or SJF order, and each boat decides to join or balk with a balking policy.
// Plain data, checked on load (the Q-table of a learned policy is read and checked there too).
#pragma once

#include <array>
#include <memory>
#include <string>

#include "engine/core/diagnostics.h"
#include "engine/learning/q_table_file.h"
#include "engine/queueing/help_queue.h"
#include "engine/queueing/learners/balking_learner.h"
#include "engine/queueing/team_model.h"

namespace flotilla::mission {

// The three request types of Table 6.1, in its order (an index into HelpQueueSpec::types).
enum class HelpType { kBatteryRecharge = 0, kDangerousArea = 1, kLosingConnection = 2 };
inline constexpr int kHelpTypes = 3;
const char* to_string(HelpType t);  // "battery_recharge", "dangerous_area", "losing_connection"

enum class ServiceDistribution { kExponential, kFixed, kUniform };

// How long the operator takes to serve one request of a type (generalises reaction_delay_s).
struct ServiceTimeSpec {
  ServiceDistribution distribution = ServiceDistribution::kExponential;
  double rate_per_s = 0.27;          // exponential (thesis mu, spec 2.1: a rate)
  double fixed_s = 3.7037037037037;  // fixed
  double min_s = 0.0, max_s = 0.0;   // uniform in [min_s, max_s]
  double mean_s() const;
};

struct HelpTypeSpec {
  ServiceTimeSpec service;
  double p_fail = 0.0;  // probability that balking this request ends in failure (Table 6.1)
};

enum class HelpPolicyKind { kAlwaysJoin, kNaor, kDynamicThreshold, kQTable };

struct HelpPolicySpec {
  HelpPolicyKind kind = HelpPolicyKind::kAlwaysJoin;
  double naor_reward = 10.0, naor_cost_per_s = 1.0;  // Naor: join iff (n + 1) C / mu <= R
  double dt_alpha = 10.0, dt_beta = 3.0;             // eq. 6.1 (kappa = alpha mu / beta)
  queueing::ThresholdCost dt_cost = queueing::ThresholdCost::kBetaOverK;
  // q_table: the file as loaded and checked, and the learner that reads it (greedy, no learning).
  std::string q_table_path;
  queueing::LearnerConfig learner;
  queueing::TeamConfig team;  // what the table was trained under
  std::shared_ptr<const learning::QTableFile> q_tables;
};

struct HelpQueueSpec {
  queueing::Discipline discipline = queueing::Discipline::kFifo;
  // The service rate the policies use (Naor's and eq. 6.1's mu): 1 / the mean service time over
  // the three types.
  double policy_service_rate_per_s() const;
  std::array<HelpTypeSpec, kHelpTypes> types;  // defaults: Table 6.1's p_fail, Exp(0.27)
  HelpPolicySpec policy;
  SourceLocation where;
};

// Table 6.1's defaults: p_fail 0.9, 0.4, 0.2 and an exponential service of rate 0.27 /s.
HelpQueueSpec default_help_queue_spec();

}  // namespace flotilla::mission
