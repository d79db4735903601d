// The compiled, immutable SAMI Petri Net of a plan: places with output events and sub-missions,
// transitions with input events, edges with requirements, variables and tasks. A PlanLibrary holds
// a root plan and every sub-mission plan it includes, with shared precomputed indices.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/diagnostics.h"
#include "engine/spn/catalogue.h"
#include "engine/spn/markup.h"
#include "engine/spn/requirement.h"
#include "engine/spn/value.h"

namespace flotilla::spn {

inline constexpr int kPlanFormatVersion = 1;

enum class VariableScope : unsigned char { kLocal, kInherited, kGlobal };

struct VariableSpec {
  std::string name;
  ValueType type = ValueType::kString;
  VariableScope scope = VariableScope::kLocal;
  std::optional<Value> initial;  // default_of(type) when absent
  SourceLocation where;
};

// How an output-event field gets its value.
struct FieldBinding {
  enum class Kind : unsigned char { kConstant, kVariable, kOperator } kind = Kind::kConstant;
  std::string field;
  std::optional<Value> constant;
  int variable = -1;   // index into PlanModel::variables
  std::string prompt;  // kOperator
};

struct OutputEventSpec {
  ClassId class_id = -1;
  std::vector<FieldBinding> fields;
  Markup markup;
  SourceLocation where;
};

enum class SubMissionMode : unsigned char { kDynamic, kStatic };

struct SubMissionSpec {
  int plan = -1;  // index into PlanLibrary::plans
  SubMissionMode mode = SubMissionMode::kDynamic;
  std::string path;  // as written
  SourceLocation where;
};

struct InputEventSpec {
  ClassId class_id = -1;
  bool blocking = false;  // a per-proxy barrier over the proxy tokens on the input places
  std::vector<std::pair<std::string, int>> writes;   // event field -> variable index
  std::vector<std::pair<std::string, Value>> where;  // field filters (equality)
  Markup markup;
  SourceLocation where_loc;
};

struct InEdge {
  int place = -1;
  std::vector<InRequirement> requirements;
  SourceLocation where;
};

struct OutEdge {
  int place = -1;
  std::vector<OutRequirement> requirements;
  SourceLocation where;
};

struct PlaceSpec {
  std::string name;
  bool is_start = false;
  bool is_end = false;
  // A declared failure end (`terminal: true`, e.g. `stranded`): the run stops when a token enters
  // it, without the mission's goal. The verifier accepts it as an end (docs/plan-verification.md).
  bool is_terminal = false;
  std::vector<OutputEventSpec> outputs;
  std::vector<SubMissionSpec> submissions;
  std::vector<std::string> suppressed;  // warning ids
  SourceLocation where;
  // Derived by the loader:
  std::vector<int> in_transitions;   // transitions with an edge into this place (ascending)
  std::vector<int> out_transitions;  // transitions with an edge from this place (ascending)
  // Reply matching: class -> (transition, input slot) among out_transitions, declaration order.
  std::map<ClassId, std::vector<std::pair<int, int>>> reply_slots;
};

struct TransitionSpec {
  std::string name;
  std::vector<InputEventSpec> inputs;
  std::vector<InEdge> in_edges;
  std::vector<OutEdge> out_edges;
  SourceLocation where;
  // Derived: distinct places of in_edges / out_edges in edge order.
  std::vector<int> in_places;
  std::vector<int> out_places;
};

struct PlanModel {
  std::string name;
  std::string description;
  std::string path;  // file it was read from
  std::vector<VariableSpec> variables;
  std::vector<std::string> tasks;
  std::vector<PlaceSpec> places;
  std::vector<TransitionSpec> transitions;
  int start_place = -1;
  std::vector<int> end_places;
  int join_place = -1;  // where proxies that join while the plan runs enter (-1: they do not)

  int find_place(const std::string& place_name) const;
  int find_transition(const std::string& transition_name) const;
  int find_variable(const std::string& variable_name) const;
};

struct PlanLibrary {
  std::shared_ptr<const EventCatalogue> catalogue;
  std::vector<PlanModel> plans;       // plans[0] is the root plan; sub-missions follow
  std::vector<VariableSpec> globals;  // every global variable of every plan, by name (ascending)

  const PlanModel& root() const { return plans.front(); }
  int find_global(const std::string& name) const;
};

}  // namespace flotilla::spn
