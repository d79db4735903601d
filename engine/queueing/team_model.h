// The discrete-event team model of the balking chapter (docs/balking.md, spec section 2): a team
// of boats, one Poisson stream of typed help requests (open, or only to autonomous boats), one
// operator serving FIFO or SJF, each boat deciding to join or balk (a balk fails with the type's
// probability), episodes of a fixed number of events, drained at the end. Seeded streams per
// purpose, one draw of each per event whatever the policy, so policies compared on one seed see
// the same events and service times. No allocation per event.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "engine/core/rng.h"
#include "engine/queueing/balking_policy.h"
#include "engine/queueing/help_queue.h"
#include "engine/queueing/observation.h"
#include "engine/queueing/request_types.h"

namespace flotilla::queueing {

enum class ArrivalProcess {
  kOpen,        // Poisson for the team; each event to a boat with tasks left (spec 2.3 default)
  kAutonomous,  // only to boats in Autonomy; the clock pauses while none is
};

enum class FailureMode {
  kCounted,    // counted and priced; the boat carries on (spec 2.5 default)
  kRepair,     // a repair job of mean repair_mean_s joins the queue for the boat
  kAbsorbing,  // the boat stops for the rest of the episode
};

struct TeamConfig {
  int boats = 5;
  int tasks = 30;  // split evenly (the first boats take a remainder)
  double arrival_rate_per_s = 0.25;
  double service_rate_per_s = 0.27;
  Discipline discipline = Discipline::kFifo;
  ArrivalProcess arrivals = ArrivalProcess::kOpen;
  FailureMode failure = FailureMode::kCounted;
  double repair_mean_s = (1.0 / 0.27) / 0.25;  // mu_bar / lambda_bar, the R_F term
  int events_per_episode = 30;
  bool drain = true;  // serve what is left after the last event (its times count)
  std::vector<RequestType> types = table_6_1_types();
};

// Checks a config; "" when usable, else what is wrong (for messages).
std::string config_problem(const TeamConfig& c);

struct EpisodeStats {
  int requests = 0;  // events that happened (decisions)
  int joins = 0;
  int balks = 0;
  int failures = 0;
  int served = 0;             // requests and repairs served
  int leaves = 0;             // joined requests withdrawn from the queue (the Leave action)
  double total_wait_s = 0.0;  // sum over joined requests (and repairs) of service end - request
  double queue_wait_s = 0.0;  // sum of service start - request
  double end_s = 0.0;         // the last event, or the end of the drain
  bool stopped_by_agent = false;

  double balk_pct() const { return requests > 0 ? 100.0 * balks / requests : 0.0; }
  double fail_pct() const { return requests > 0 ? 100.0 * failures / requests : 0.0; }
};

// One served request, when the sim records them.
struct ServedRequest {
  Request request;
  double start_s = 0.0;
  double end_s = 0.0;
};

// Decides for the boats and hears the outcomes (policies, learners).
class TeamAgent {
 public:
  virtual ~TeamAgent() = default;
  virtual bool join(const Observation& o) = 0;
  // After each decision (`failed`: balked and failed). Returning true ends the episode there.
  virtual bool outcome(const Observation& o, bool joined, bool failed) {
    (void)o;
    (void)joined;
    (void)failed;
    return false;
  }
  virtual void episode_end() {}

  // The Leave action (thesis 7.2, beyond the thesis' model): an agent that offers it is asked at
  // every event, for each request still waiting (not in service), whether its boat leaves the
  // queue. `o.queue_length` is then the number in the system ahead of it (the one in service
  // included), `waited_s` the time since it joined. A request that leaves is out of the queue, its
  // wait so far counts, and it fails with its type's probability as a balk does (stream
  // balking/leave); `left` hears the outcome.
  virtual bool offers_leave() const { return false; }
  virtual bool leave(const Observation& o, double waited_s) {
    (void)o;
    (void)waited_s;
    return false;
  }
  virtual void left(const Observation& o, bool failed) {
    (void)o;
    (void)failed;
  }
};

// One balking policy per boat (the same object may serve several boats).
class PolicyAgent final : public TeamAgent {
 public:
  explicit PolicyAgent(std::vector<BalkingPolicy*> per_boat) : per_boat_(std::move(per_boat)) {}
  bool join(const Observation& o) override {
    return per_boat_[static_cast<std::size_t>(o.boat)]->join(o);
  }

 private:
  std::vector<BalkingPolicy*> per_boat_;
};

class TeamSim {
 public:
  // Streams: balking/arrivals, balking/types, balking/boat_pick, balking/service,
  // balking/failure (and balking/leave) under `master_seed`; episodes continue them.
  TeamSim(TeamConfig config, std::uint64_t master_seed);

  const TeamConfig& config() const { return config_; }
  // Changes the environment between episodes (rates, type mix: Figs. 6.3-6.5, noise).
  void set_rates(double arrival_rate_per_s, double service_rate_per_s);
  void set_type_shares(const std::vector<double>& shares);

  EpisodeStats run_episode(TeamAgent& agent);

  // Records every served request of the following episodes here (nullptr: none).
  void record_served(std::vector<ServedRequest>* out) { served_out_ = out; }

 private:
  void reset();
  void start_next(double now_s);
  void complete_current();
  void advance_to(double t_s);
  void offer_leave(TeamAgent& agent);
  int pick_boat(bool autonomous_only);
  double service_rate_of(int type) const;

  TeamConfig config_;
  std::vector<double> cumulative_share_;
  RngStream arrivals_, types_, boat_pick_, service_, failure_;
  RngStream leave_;                     // drawn only when a request leaves
  std::vector<Request> leave_scratch_;  // the waiting requests asked at one event
  HelpQueue queue_;
  std::vector<BoatStatus> status_;
  std::vector<int> tasks_;
  std::vector<int> pending_;  // requests each boat has in the operator's system
  std::vector<int> eligible_;
  bool in_service_ = false;
  Request current_;
  double current_start_s_ = 0.0;
  double busy_until_s_ = 0.0;
  double now_s_ = 0.0;
  std::uint64_t sequence_ = 0;
  EpisodeStats stats_;
  std::vector<ServedRequest>* served_out_ = nullptr;
};

}  // namespace flotilla::queueing
