# engine/physics: Bullet rigid bodies with buoyancy, hydrodynamic drag, currents, wind and fans.
flotilla_library(physics
  SOURCES hydrodynamics.cc actuators.cc buoyancy.cc static_shapes.cc water_world.cc
  PUBLIC_DEPS flotilla::core flotilla::fields flotilla::model
  PRIVATE_DEPS PkgConfig::BULLET)
