# engine/session: one run of a scenario with its outputs, stop request, end reason, exit status and
# summary (the layer every front end calls: the CLI, the tests, the benchmarks).
flotilla_library(session
  SOURCES run_session.cc
  PUBLIC_DEPS nlohmann_json::nlohmann_json)
