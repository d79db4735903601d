# engine/learning: tabular Q-learning (thesis eq. 3.5 / 6.2), epsilon-greedy with its own stream,
# and Q-table files that carry their observation schema and configuration.
flotilla_library(learning
  SOURCES q_table.cc q_learning.cc q_table_file.cc
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
