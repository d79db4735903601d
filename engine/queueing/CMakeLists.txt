# engine/queueing: the abstract help-queue model of thesis chapter 6 (docs/balking.md): request
# types, the operator's FIFO/SJF queue, balking policies, the team model, the plain queue and the
# closed-form oracles it is checked against.
flotilla_library(queueing
  SOURCES request_types.cc help_queue.cc balking_policy.cc team_model.cc open_queue.cc
          closed_forms.cc oracles.cc bn_expression.cc)
add_subdirectory(learners)
