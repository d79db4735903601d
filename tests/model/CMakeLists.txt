# Tests of engine/model: loading the shipped boat models, meshes, inertia checks and every loading error.
flotilla_test(model_tests
  SOURCES model_load_test.cc model_error_test.cc sidecar_test.cc mesh_loader_test.cc inertia_test.cc
          model_test_files.cc sanitizer_options.cc
  DEPS flotilla::model flotilla::test_support)
