# Tabular Q-learning (toy MDP with known Q*), Q-table files (round trip and every refusal), and
# the balking learners (determinism, the literal 6.2.2 reward's always-join property, encodings).
flotilla_test(learning_tests
  SOURCES q_learning_test.cc q_table_file_test.cc balking_learner_test.cc balking_config_test.cc
          balking_figures_test.cc queue_blind_test.cc
  DEPS flotilla::learning flotilla::balking flotilla::stats flotilla::test_support)
