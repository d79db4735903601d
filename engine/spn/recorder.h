// Records of a run: every received event, output event, firing, marking change, plan state change
// and command, with simulated time. Written as JSON lines; replay() reads the in-memory records.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/spn/event.h"
#include "engine/spn/token.h"

namespace flotilla::spn {

enum class RecordKind : unsigned char {
  kProxyJoined,  // text = proxy name
  kPlanStarted,  // a mission was started by start(); instance = its id
  kReceived,     // event = the input event; count = transitions it matched
  kOutput,       // output = the output event sent
  kFiring,       // element = transition
  kMarking,      // element = place; added / removed tokens
  kPlanState,    // text = status ("started", "completed", "aborted", "retired"), sub-missions too
  kCommand,      // text = "abort", "complete", "soft_restart", "hard_restart"
  kError,        // text = what went wrong (e.g. a firing livelock)
};
const char* to_string(RecordKind kind);

struct Record {
  double time_s = 0.0;
  RecordKind kind = RecordKind::kError;
  InstanceId instance = 0;
  int plan = -1;     // plan index in the library
  int element = -1;  // place or transition index
  int count = 0;
  std::string text;
  std::vector<Token> added;
  std::vector<Token> removed;
  std::shared_ptr<const InputEvent> event;
  std::shared_ptr<const OutputEvent> output;
};

}  // namespace flotilla::spn
