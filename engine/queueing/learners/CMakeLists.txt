# engine/queueing/learners (library `balking`): the single and IQL learners of thesis ch. 6 on the
# team model, their rewards, training with curves and test runs (docs/balking.md).
flotilla_library(balking
  SOURCES balking_rewards.cc balking_learner.cc balking_training.cc balking_config.cc
          balking_figures.cc queue_blind.cc leave_rule.cc)
