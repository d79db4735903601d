# engine/planning: the agent services' geometry (paths around islands, auctions, assembly points,
# measurement locations); used by engine/mission.
flotilla_library(planning
  SOURCES path_planner.cc allocation.cc assembly_points.cc location_generator.cc)
