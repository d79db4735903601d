# engine/spn: the SAMI Petri Net plan runtime (nets, events, requirements, sub-missions, variables,
# interrupts, plan files, recording, replay). Depends only on engine/core.
flotilla_library(spn
  SOURCES value.cc requirement.cc catalogue.cc markup.cc net.cc plan_loader.cc plan_validator.cc
          runtime.cc runtime_state_hash.cc firing.cc recorder.cc replay.cc dot_export.cc pnml_import.cc
          pt_analysis.cc pt_compiled_net.cc pt_generators.cc pt_liveness.cc pt_state_store.cc pt_stubborn.cc
  PUBLIC_DEPS yaml-cpp)
