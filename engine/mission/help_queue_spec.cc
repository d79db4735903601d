// The help queue's defaults (Table 6.1) and the names of its request types.
#include "engine/mission/help_queue_spec.h"

namespace flotilla::mission {

const char* to_string(HelpType t) {
  switch (t) {
    case HelpType::kBatteryRecharge:
      return "battery_recharge";
    case HelpType::kDangerousArea:
      return "dangerous_area";
    case HelpType::kLosingConnection:
      return "losing_connection";
  }
  return "?";
}

double ServiceTimeSpec::mean_s() const {
  switch (distribution) {
    case ServiceDistribution::kExponential:
      return 1.0 / rate_per_s;
    case ServiceDistribution::kFixed:
      return fixed_s;
    case ServiceDistribution::kUniform:
      return 0.5 * (min_s + max_s);
  }
  return 0.0;
}

double HelpQueueSpec::policy_service_rate_per_s() const {
  double mean = 0.0;
  for (const HelpTypeSpec& t : types) mean += t.service.mean_s() / kHelpTypes;
  return mean > 0.0 ? 1.0 / mean : 1e9;
}

HelpQueueSpec default_help_queue_spec() {
  HelpQueueSpec q;
  const std::vector<queueing::RequestType> table = queueing::table_6_1_types();
  for (int t = 0; t < kHelpTypes; ++t) {
    q.types[static_cast<std::size_t>(t)].p_fail = table[static_cast<std::size_t>(t)].p_fail;
  }
  return q;
}

}  // namespace flotilla::mission
