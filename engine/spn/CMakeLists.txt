# engine/spn: the SAMI Petri Net plan runtime (nets, events, requirements, sub-missions, variables,
# interrupts, plan files, recording, replay). Depends only on engine/core.
flotilla_library(spn
  SOURCES value.cc requirement.cc catalogue.cc markup.cc net.cc plan_loader.cc plan_validator.cc
          runtime.cc runtime_state_hash.cc firing.cc recorder.cc replay.cc dot_export.cc pnml_import.cc pt_analysis.cc
  PUBLIC_DEPS yaml-cpp)
