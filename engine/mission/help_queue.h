// The operator as the single server of thesis chapter 6 inside a mission (docs/balking.md, "Help
// queue in missions"). A boat that needs the operator raises a request (battery recharge,
// dangerous area, losing connection); it decides to join or balk with the scenario's balking
// policy from its own mission state (its request's type, the locations left on its path, the
// requests in the operator's system); a joined request gets its drawn service time and is served
// one at a time in FIFO or SJF order; a balked one may fail (sampled with the type's p_fail, or,
// for a battery request, when the battery really runs flat). Every request, decision, failure and
// service is a mission record. What the operator does once a request is served, and the boat
// holding station while it waits, are the operator's and MissionRun's (simulated_operator.cc,
// mission_help.cc).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "engine/core/rng.h"
#include "engine/mission/help_queue_spec.h"
#include "engine/mission/mission_control.h"
#include "engine/mission/mission_stats.h"
#include "engine/queueing/balking_policy.h"

namespace flotilla::mission {

struct HelpDecision {
  int request = 0;  // its number (from 1)
  bool joined = false;
  bool failed = false;  // balked and the sampled failure happened (types other than battery)
};

struct ServedHelp {
  int request = 0;
  BoatIndex boat;
  HelpType type = HelpType::kBatteryRecharge;
};

// The balking policy a spec names (a learned one reads its checked Q-table greedily).
std::unique_ptr<queueing::BalkingPolicy> make_help_policy(const HelpQueueSpec& spec);

class HelpDesk {
 public:
  // Draws from the streams "mission/help_queue/service" and "mission/help_queue/failure" of seed.
  HelpDesk(const HelpQueueSpec& spec, MissionControl& control, std::uint64_t seed);
  ~HelpDesk();

  // The boat raises a request of `type` now; `tasks_left` is what it still has to visit.
  HelpDecision raise(BoatIndex boat, HelpType type, int tasks_left);
  // Moves the server to now: ends the service in progress when its time is up and starts the
  // next in the discipline's order. Returns the requests whose service ended, in order.
  std::vector<ServedHelp> advance();
  // A balked battery request's boat ran flat: the failure that balking risked (recorded once).
  void on_battery_empty(BoatIndex boat);

  bool served(int request) const;
  // Requests of the boat queued or in service.
  int pending_of(BoatIndex boat) const;
  int in_system() const;  // N_q: waiting plus the one in service
  const HelpQueueStats& stats() const { return stats_; }
  const HelpQueueSpec& spec() const { return spec_; }

 private:
  struct Entry {
    BoatIndex boat;
    HelpType type = HelpType::kBatteryRecharge;
    double raised_s = 0.0;
    double service_s = 0.0;
    bool joined = false, served = false, failed = false;
  };
  double draw_service(HelpType type);
  void start_next(double now);

  const HelpQueueSpec& spec_;
  MissionControl& control_;
  std::unique_ptr<queueing::BalkingPolicy> policy_;
  RngStream service_rng_, failure_rng_;
  queueing::HelpQueue queue_;
  std::vector<Entry> entries_;     // by request number - 1
  std::optional<int> in_service_;  // request number
  double service_started_s_ = 0.0;
  HelpQueueStats stats_;
};

}  // namespace flotilla::mission
