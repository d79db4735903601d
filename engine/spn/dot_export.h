// Graphviz DOT of a plan, optionally with a marking (tokens per place, coloured by boat), to draw
// the pictures of the thesis' Fig. 4.3 for any moment of a run.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "engine/spn/net.h"
#include "engine/spn/token.h"

namespace flotilla::spn {

class Runtime;

struct DotToken {
  std::string label;  // "G", "boat0", "task3"
  int colour = -1;    // palette index (the proxy id), -1 = black (generic)
};

// Tokens per place index.
using DotMarking = std::map<int, std::vector<DotToken>>;

// The marking of one plan instance in a runtime.
DotMarking marking_of(const Runtime& runtime, InstanceId instance);

// DOT text of library.plans[plan]; `marking` may be null.
std::string to_dot(const PlanLibrary& library, int plan, const DotMarking* marking = nullptr);

}  // namespace flotilla::spn
