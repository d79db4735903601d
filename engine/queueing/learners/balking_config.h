// The balking model's settings file (YAML, strict: unknown keys, wrong types and values out of
// range are `path:line:col: error:` diagnostics). Every key is optional; the defaults are the
// spec's (docs/balking.md, "Config").
#pragma once

#include <optional>
#include <string>

#include "engine/queueing/balking_policy.h"
#include "engine/queueing/learners/balking_learner.h"
#include "engine/queueing/team_model.h"

namespace flotilla::queueing {

struct BalkingSettings {
  TeamConfig team;  // events_per_episode as given (0: the command's default, 30 or 20)
  double dt_alpha = 10.0, dt_beta = 3.0;  // eq. 6.1 (the policy of the DT rows and the others)
  ThresholdCost dt_cost = ThresholdCost::kBetaOverK;
  // Learning (per method defaults apply where not given).
  double alpha = 0.1, gamma = 0.9, epsilon = 0.1;
  int queue_cap = 10;
  std::optional<RewardKind> reward;
  UpdateTarget target = UpdateTarget::kNextDecision;
  int episodes = 0;  // 0: the command's default
};

BalkingSettings default_balking_settings();

// Reads `balking:` from a file or text; throws LoadError with every problem.
BalkingSettings load_balking_settings(const std::string& path);
BalkingSettings load_balking_settings_text(const std::string& text, const std::string& path);

// The learner configuration of `method` under these settings.
LearnerConfig learner_config(const BalkingSettings& s, LearnMethod method);

}  // namespace flotilla::queueing
