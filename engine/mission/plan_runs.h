// The plan runs of one mission: the root plan (kMainRun) and the resolution plans the operator
// starts, each an SPN runtime with the mission it runs and which boat each of its proxies is.
// Answers the questions the operator asks about a run (active, offered, who is in a place).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/mission/mission_ids.h"
#include "engine/spn/runtime.h"

namespace flotilla::mission {

struct PlanRun {
  std::string label;
  std::shared_ptr<const spn::PlanLibrary> library;
  std::unique_ptr<spn::Runtime> runtime;
  spn::InstanceId mission = 0;  // 0 before its mission starts
  // While its runtime's start() runs: the mission's first outputs are handled then, before
  // `mission` is known, and replies to them (a path already done) must not be dropped.
  bool starting = false;
  std::vector<BoatIndex> proxy_boat;  // by ProxyId
  bool finished = false;              // its current mission is over and was reported

  // Starts a new mission of the runtime's root plan (`starting` while it runs).
  void start_mission() {
    starting = true;
    mission = runtime->start();
    starting = false;
  }
};

class PlanRuns {
 public:
  // A new run of `library` (no mission started yet). Throws std::invalid_argument when the
  // library is not loaded.
  RunIndex add(const std::string& label, std::shared_ptr<const spn::PlanLibrary> library);
  // Joins `boat` to the run as its next proxy. The boat is known before the proxy joins: a
  // running mission's join place sends output events at once.
  spn::ProxyId add_proxy(RunIndex run, BoatIndex boat, const std::string& name);

  int size() const { return static_cast<int>(runs_.size()); }
  bool contains(RunIndex run) const { return run.value >= 0 && run.value < size(); }
  PlanRun& at(RunIndex run) { return *runs_.at(run.slot()); }
  const PlanRun& at(RunIndex run) const { return *runs_.at(run.slot()); }

  bool active(RunIndex run) const;                            // its mission is running
  bool completed(RunIndex run) const;                         // its mission reached an end place
  spn::ProxyId proxy_of(RunIndex run, BoatIndex boat) const;  // spn::kNoProxy when not in it
  std::optional<BoatIndex> boat_of(RunIndex run, spn::ProxyId proxy) const;
  // Boats whose proxy token is in `place` of the run's root instance, in token order.
  std::vector<BoatIndex> boats_in_place(RunIndex run, const std::string& place) const;
  // An armed transition of the run's mission listens for `input_class` (where name = name).
  bool offered(RunIndex run, const std::string& input_class, const std::string& name) const;
  // Tokens per "plan/place" over the run's live instances (sorted by name).
  std::vector<std::pair<std::string, int>> marking(RunIndex run) const;

 private:
  std::vector<std::unique_ptr<PlanRun>> runs_;
};

}  // namespace flotilla::mission
