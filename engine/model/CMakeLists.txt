# engine/model: boat models from URDF (urdfdom) + meshes (assimp) + a YAML parameter sidecar.
flotilla_library(model
  SOURCES boat_model.cc model_loader.cc urdf_reader.cc sidecar_reader.cc mesh_loader.cc
          primitive_meshes.cc inertia.cc
  PRIVATE_DEPS urdfdom::urdfdom_model assimp::assimp)
