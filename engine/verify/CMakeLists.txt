# engine/verify: verification of SPN plans on their own state space (docs/plan-verification.md),
# built by driving engine/spn's runtime (one semantics), and PNML export of plans that are P/T nets.
flotilla_library(verify
  SOURCES key_store.cc state_key.cc environment.cc state_space.cc properties.cc counterexample.cc
          trace_file.cc pnml_export.cc
  PUBLIC_DEPS yaml-cpp)
