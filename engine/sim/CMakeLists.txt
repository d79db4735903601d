# engine/sim: the fixed-step loop, batteries, boat controllers, recorder and trace format.
flotilla_library(sim
  SOURCES battery.cc boat_controller.cc simulation.cc trace_format.cc trace_writer.cc
          trace_reader.cc csv_writer.cc run_summary.cc scenario_setup.cc
  PUBLIC_DEPS flotilla::core flotilla::fields flotilla::model flotilla::physics
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
