// Markup on events: hints for the operator interface and autonomy (relevant proxy display,
// priority, mixed-initiative trigger).
#pragma once

#include <string>

namespace flotilla::spn {

enum class ProxyDisplay : unsigned char { kNone, kRelevant, kAll };
enum class InitiativeTrigger : unsigned char { kNever, kTimeout, kImmediately };

struct Markup {
  ProxyDisplay relevant_proxy = ProxyDisplay::kNone;  // which proxies a GUI should show
  int priority = 0;                                   // higher = more urgent
  InitiativeTrigger trigger =
      InitiativeTrigger::kNever;  // when autonomy decides instead of the operator
  double timeout_s = 0.0;         // for kTimeout: simulated seconds to wait

  friend bool operator==(const Markup&, const Markup&) = default;
};

const char* to_string(ProxyDisplay d);
const char* to_string(InitiativeTrigger t);

}  // namespace flotilla::spn
