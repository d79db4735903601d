# engine/sim: the fixed-step loop, batteries, boat controllers, recorder and trace format.
# The trace records and reader are their own library (flotilla::trace, no Bullet), so the renderer
# can play traces back without linking the physics.
flotilla_library(trace
  SOURCES sim_event.cc mission_record.cc trace_format.cc trace_reader.cc
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
flotilla_library(sim
  SOURCES battery.cc boat_controller.cc collision_avoidance.cc path_tracking.cc simulation.cc trace_writer.cc csv_writer.cc run_summary.cc
          scenario_setup.cc shore_back_off.cc
  PUBLIC_DEPS nlohmann_json::nlohmann_json)
