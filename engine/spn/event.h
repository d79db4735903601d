// Event instances exchanged with the world: output events sent to registered handlers when tokens
// enter a place, and input events posted back (replies and observations).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/spn/markup.h"
#include "engine/spn/token.h"
#include "engine/spn/value.h"

namespace flotilla::spn {

// One field of an output event as the handler sees it.
struct OutputField {
  std::string name;
  std::optional<Value> value;      // constant or variable value; empty when operator_supplied
  bool operator_supplied = false;  // the operator provides this value at run time
  std::string prompt;              // for operator-supplied fields: what to ask
};

struct OutputEvent {
  OutputId id = 0;  // unique per runtime; replies carry it as their cause
  ClassId class_id = -1;
  std::string class_name;
  InstanceId instance = 0;    // the plan instance whose place sent it
  InstanceId root = 0;        // the mission (root instance) it belongs to
  std::string plan;           // plan name
  std::string place;          // place name
  double time_s = 0.0;        // simulated time
  std::vector<Token> tokens;  // the tokens that just entered the place
  std::vector<OutputField> fields;
  Markup markup;

  // Field by name (nullptr when the plan did not set it).
  const OutputField* field(const std::string& name) const;
};

// A reply or observation. Matching (docs/spn-semantics.md): by class, and by `cause` when non-zero
// (the output-event instance it answers), else among the armed transitions of `plan_instance`
// (0 = any mission) that listen for the class.
struct InputEvent {
  std::string class_name;
  InstanceId plan_instance = 0;
  OutputId cause = 0;
  std::vector<ProxyId> relevant_proxies;
  std::vector<TaskId> relevant_tasks;
  std::map<std::string, Value> fields;                  // must match the catalogue's types
  std::vector<std::pair<TaskId, ProxyId>> allocations;  // sets task tokens' proxy fields

  friend bool operator==(const InputEvent&, const InputEvent&) = default;
};

}  // namespace flotilla::spn
