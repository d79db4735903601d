# engine/physics: Bullet rigid bodies with buoyancy, hydrodynamic drag, currents, wind and fans.
flotilla_library(physics
  SOURCES hydrodynamics.cc actuators.cc buoyancy.cc static_shapes.cc water_world.cc
  PRIVATE_DEPS PkgConfig::BULLET)
