# engine/model: boat models from URDF (urdfdom) + meshes (assimp) + a YAML parameter sidecar.
flotilla_library(model
  SOURCES boat_model.cc
  PUBLIC_DEPS flotilla::core)
