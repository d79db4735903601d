// The help-request types of thesis Table 6.1 (severity, probability that balking ends in failure,
// the sub-mission that serves it) and the type mix of the events.
#pragma once

#include <string>
#include <vector>

namespace flotilla::queueing {

struct RequestType {
  std::string name;                 // "battery_recharge"
  std::string severity;             // "high", "med", "low"
  double p_fail = 0.0;              // probability that balking this request ends in failure
  double share = 0.0;               // share of the events of this type (the shares sum to 1)
  double service_rate_per_s = 0.0;  // 0: the model's common service rate
};

// Table 6.1: E1 battery recharge (high, 0.9), E2 dangerous area (med, 0.4), E3 losing connection
// (low, 0.2), mixed uniformly (1/3 each, the thesis' 6.3 mix, l. 1100).
std::vector<RequestType> table_6_1_types();

// The type mixes of Fig. 6.5 by name: "uniform", "H100" (E1 only), "H80-ML20" (80/10/10),
// "H50-ML50" (50/25/25), "H10-ML90" (10/45/45), "ML100" (0/50/50). Empty for an unknown name.
std::vector<double> named_type_mix(const std::string& name);
std::vector<std::string> type_mix_names();

}  // namespace flotilla::queueing
