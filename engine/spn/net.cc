// Name lookups on compiled plans.
#include "engine/spn/net.h"

namespace flotilla::spn {

int PlanModel::find_place(const std::string& place_name) const {
  for (std::size_t i = 0; i < places.size(); ++i) {
    if (places[i].name == place_name) return static_cast<int>(i);
  }
  return -1;
}

int PlanModel::find_transition(const std::string& transition_name) const {
  for (std::size_t i = 0; i < transitions.size(); ++i) {
    if (transitions[i].name == transition_name) return static_cast<int>(i);
  }
  return -1;
}

int PlanModel::find_variable(const std::string& variable_name) const {
  for (std::size_t i = 0; i < variables.size(); ++i) {
    if (variables[i].name == variable_name) return static_cast<int>(i);
  }
  return -1;
}

int PlanLibrary::find_global(const std::string& name) const {
  for (std::size_t i = 0; i < globals.size(); ++i) {
    if (globals[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace flotilla::spn
