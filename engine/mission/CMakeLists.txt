# engine/mission: SPN team plans on the simulated boats (proxies, agent services, the simulated
# operator, incidents) and the scenario runner the CLI, tests and benchmarks share.
flotilla_library(mission
  SOURCES mission_loader.cc boat_proxy.cc agent_services.cc simulated_operator.cc plan_runs.cc
          mission_run.cc mission_control_impl.cc mission_observations.cc mission_handlers.cc
          mission_records.cc mission_summary.cc scenario_run.cc battery_reserve.cc
          help_queue_spec.cc help_queue_loader.cc help_queue.cc mission_help.cc
  PUBLIC_DEPS nlohmann_json::nlohmann_json)
