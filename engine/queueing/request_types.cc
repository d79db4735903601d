// Table 6.1 and the Fig. 6.5 type mixes.
#include "engine/queueing/request_types.h"

namespace flotilla::queueing {

std::vector<RequestType> table_6_1_types() {
  const double third = 1.0 / 3.0;
  return {{"battery_recharge", "high", 0.9, third, 0.0},
          {"dangerous_area", "med", 0.4, third, 0.0},
          {"losing_connection", "low", 0.2, third, 0.0}};
}

std::vector<std::string> type_mix_names() {
  return {"uniform", "H100", "H80-ML20", "H50-ML50", "H10-ML90", "ML100"};
}

std::vector<double> named_type_mix(const std::string& name) {
  const double third = 1.0 / 3.0;
  if (name == "uniform") return {third, third, third};
  if (name == "H100") return {1.0, 0.0, 0.0};
  if (name == "H80-ML20") return {0.8, 0.1, 0.1};
  if (name == "H50-ML50") return {0.5, 0.25, 0.25};
  if (name == "H10-ML90") return {0.1, 0.45, 0.45};
  if (name == "ML100") return {0.0, 0.5, 0.5};
  return {};
}

}  // namespace flotilla::queueing
