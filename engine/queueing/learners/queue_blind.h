// Thesis 7.2 (future work): the queue's state observable only in the learning phase. LocalState-OQ
// is trained as usual (the boats see N_q); still in the learning phase, its greedy policy is run
// for a number of calibration episodes and each boat counts, per local state <E_j, N_tasks>, the
// queue lengths it meets and whether OQ joins there. After learning a boat sees only its local
// state and joins with the probability that OQ would have joined over the queue lengths of that
// state (a stochastic policy over the hidden N_q, as the thesis suggests for this case; unlike
// LocalState-UQ, whose boats never see the queue). A boat may still see the queue at a decision
// with a probability `p_observed` (0: never), then it acts on the OQ table.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/core/rng.h"
#include "engine/learning/q_table.h"
#include "engine/queueing/learners/balking_learner.h"
#include "engine/queueing/team_model.h"

namespace flotilla::queueing {

struct QueueBlindModel {
  LearnerConfig oq;                         // the OQ learner the tables belong to
  std::vector<learning::QTable> tables;     // OQ, one per boat
  std::vector<std::vector<double>> p_join;  // [boat][type * max_tasks + tasks_left - 1]
};

// Calibrates the blind policy from trained OQ tables: `episodes` greedy OQ episodes of `team`
// (streams under derive_seed(seed, "calibrate")). A local state never met joins (p = 1), as an
// unseen state of the learners does.
QueueBlindModel calibrate_queue_blind(const LearnerConfig& oq, const TeamConfig& team,
                                      std::vector<learning::QTable> tables, int episodes,
                                      std::uint64_t seed);

class QueueBlindAgent final : public TeamAgent {
 public:
  // Draws from derive_seed(seed, "balking/blind").
  QueueBlindAgent(const QueueBlindModel& model, const TeamConfig& team, std::uint64_t seed,
                  double p_observed = 0.0);
  bool join(const Observation& o) override;

 private:
  const QueueBlindModel& model_;
  BalkingLearner oq_;  // greedy, for the decisions where the queue is seen
  int max_tasks_;
  double p_observed_;
  RngStream rng_;
};

}  // namespace flotilla::queueing
