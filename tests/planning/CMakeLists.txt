# Planning: paths with clearance, sequential auctions, assembly points, location generation.
flotilla_test(planning_tests
  SOURCES path_planner_test.cc allocation_test.cc assembly_points_test.cc
          location_generator_test.cc
  DEPS flotilla::planning flotilla::world)
